"""A sampled run stepped one control period at a time (auvbench.runs.stepper) is the run of one march."""

import numpy as np
import pytest

from auvbench.config import load_method, load_scenario
from auvbench.core.errors import UsageError
from auvbench.runs.runner import prepare
from auvbench.runs.stepper import Stepper
from auvbench.sim import engine

#: a fin vehicle whose closed loop amplifies a last-bit difference to 0.2 m in 300 s, REMUS with the LOS
#: observer and MSS's autopilots, and the switching circle of a waypoint mission (its first switch by 60 s)
CASES = [
    ("realistic-case2", "ilos-ndobs", 300.0),
    ("remus-case2", "alos3d-smc", 60.0),
    ("remus-mss-waypoints", "ilos-smc", 60.0),
]


@pytest.mark.parametrize(("scenario", "method", "duration"), CASES)
def test_stepping_with_the_reference_commands_is_one_march_bit_for_bit(scenario, method, duration):
    sc, me = load_scenario(scenario, {"duration": duration}), load_method(method)
    st = Stepper(sc, me)
    rows = [st.reset().X]
    while not st.done:
        rows.append(st.step(st.reference).X)
    out = engine.simulate(prepare(sc, me)._replace(every=sc.control_every))
    assert np.array_equal(np.array(rows), out.states[: out.n_stored])
    assert st.sample.t == pytest.approx(duration)


def test_held_commands_are_what_the_plant_gets():
    """Two steppers from one start: the same commands give the same sample, other commands another."""
    sc, me = load_scenario("realistic-case2", {"duration": 5.0}), load_method("ilos-ndobs")
    a, b = Stepper(sc, me), Stepper(sc, me)
    a.reset(), b.reset()
    full = np.array([1000.0, 0.1, -0.1])
    sa, sb = a.step(full), b.step(full)
    assert np.array_equal(sa.X, sb.X) and sa.n == sb.n == sc.control_every
    sb2 = b.step([0.0, 0.0, 0.0])
    assert not np.array_equal(a.step(full).X, sb2.X)
    assert sa.X[29] > 0.0  # the stern planes moved toward the held +0.1 rad (ix.delta_s)


def test_mistakes_are_one_line():
    sc, me = load_scenario("realistic-case2", {"duration": 0.2}), load_method("ilos-ndobs")
    st = Stepper(sc, me)
    with pytest.raises(UsageError, match="reset"):
        st.step([0.0, 0.0, 0.0])
    st.reset()
    with pytest.raises(UsageError, match="3 finite commands"):
        st.step([0.0, 0.0])
    with pytest.raises(UsageError, match="3 finite commands"):
        st.step([0.0, np.nan, 0.0])
    st.step(st.reference), st.step(st.reference)
    assert st.done
    with pytest.raises(UsageError, match="over"):
        st.step(st.reference)
    with pytest.raises(UsageError, match="sampled control"):
        Stepper(load_scenario("case2"), me)
