"""The lanes engine against the scalar engine (the reference): the paper's runs, perturbed study batches,
failures; and each lane's independence of the block it runs in."""

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from auvbench.config import load_method, load_scenario, load_study
from auvbench.core import jit
from auvbench.core.layout import SIGNALS, STATES
from auvbench.model.paper import PAPER_CASES, PAPER_METHODS
from auvbench.runs.runner import outcome, prepare
from auvbench.sim import engine, lanes
from auvbench.studies.study import draw_conditions, simulate_run, simulate_runs

pytestmark = [
    pytest.mark.skipif(not jit.ENABLED, reason="the lanes engine is a compiled engine"),
    pytest.mark.usefixtures("lanes_compiled"),
]

RTOL = 1e-9  # the bound; the measured agreement is ~1e-13


def assert_same_outcome(a: dict, b: dict, where: str) -> None:
    assert a.keys() == b.keys(), where
    for key, x in a.items():
        y = b[key]
        if isinstance(x, float) and isinstance(y, float):
            if math.isnan(x) or math.isnan(y) or math.isinf(x) or math.isinf(y):
                assert (math.isnan(x) and math.isnan(y)) or x == y, f"{where}: {key} {x} != {y}"
            else:
                assert abs(x - y) <= RTOL * max(abs(x), abs(y), 1e-300), f"{where}: {key} {x} vs {y}"
        else:
            assert x == y, f"{where}: {key} {x!r} != {y!r}"


@pytest.mark.parametrize("case", PAPER_CASES)
def test_the_paper_runs_match_the_scalar_engine(case):
    for method in PAPER_METHODS:
        inp = prepare(load_scenario(case), load_method(method))
        ref, got = engine.simulate(inp), lanes.simulate_lanes([inp])[0]
        assert (got.status, got.n_stored) == (ref.status, ref.n_stored)
        assert_same_outcome(outcome(ref, inp=inp), outcome(got, inp=inp), f"{case}/{method}")
        n = ref.n_stored
        assert np.array_equal(got.t[:n], ref.t[:n])
        np.testing.assert_allclose(got.states[:n], ref.states[:n], rtol=RTOL, atol=1e-9)
        np.testing.assert_allclose(got.signals[:n], ref.signals[:n], rtol=RTOL, atol=1e-9)


def _study(runs: int, **scenario_changes):
    st = load_study("robustness-case2", runs=runs)
    return dataclasses.replace(st, scenario=load_scenario("case2", scenario_changes))


def test_a_perturbed_study_batch_matches_the_scalar_engine():
    """Runs drawn as a study draws them (currents, disturbances, plant +-20 %, start), every method."""
    st = _study(48, duration=100.0)
    draws = {run: draw_conditions(st, run) for run in range(st.runs)}
    for method in st.methods:
        got = simulate_runs(st, method, draws, {}, "lanes")
        ref = simulate_runs(st, method, draws, {}, "scalar")
        for run in draws:
            assert_same_outcome(ref[run], got[run], f"{method.name} run {run}")


def test_failures_are_classified_alike_at_the_same_step():
    st = _study(32, duration=60.0, **{"limits.cross_track": 1.5, "limits.vertical": 1.0})
    draws = {run: draw_conditions(st, run) for run in range(st.runs)}
    failed = 0
    for method in st.methods:
        got = simulate_runs(st, method, draws, {}, "lanes")
        ref = simulate_runs(st, method, draws, {}, "scalar")
        for run in draws:
            assert (got[run]["failure"], got[run]["t_diverged"]) == (ref[run]["failure"], ref[run]["t_diverged"])
            assert_same_outcome(ref[run], got[run], f"{method.name} run {run}")
            failed += bool(ref[run]["diverged"])
    assert 0 < failed < st.runs * len(st.methods)  # both kinds of lane were in the blocks


def test_a_lane_does_not_depend_on_its_block():
    """The same run alone, among others, in another position, beside failing lanes: the same bits."""
    st = _study(12, duration=40.0, **{"limits.cross_track": 2.0})
    method = load_method("ndo-absc")
    inputs = [prepare(st.scenario, method, draw_conditions(st, r), {}, store=False) for r in range(12)]
    together = lanes.simulate_lanes(inputs)
    backwards = lanes.simulate_lanes(inputs[::-1])[::-1]
    assert any(o.status != engine.FAIL_NONE for o in together) and any(o.status == 0 for o in together)
    for i, inp in enumerate(inputs[:4]):
        alone = lanes.simulate_lanes([inp])[0]
        for other in (together[i], backwards[i]):
            assert np.array_equal(other.acc, alone.acc)
            assert (other.status, other.n_stored) == (alone.status, alone.n_stored)
            assert other.t_fail == alone.t_fail or (math.isnan(other.t_fail) and math.isnan(alone.t_fail))
            assert np.array_equal(other.states[: other.n_stored], alone.states[: alone.n_stored])


def test_the_cli_checks_the_engines_the_lanes_module_knows():
    from auvbench.cli.base import _engine
    from auvbench.core.errors import UsageError

    assert all(_engine(e) == e for e in lanes.ENGINES)
    with pytest.raises(UsageError):
        _engine("fast")


def test_no_runs_is_no_results():
    assert lanes.simulate_lanes([]) == []


def test_auto_keeps_small_groups_on_the_scalar_engine():
    st = _study(lanes.MIN_RUNS - 1, duration=20.0)
    method = st.methods[0]
    draws = {run: draw_conditions(st, run) for run in range(st.runs)}
    got = simulate_runs(st, method, draws, {}, "auto")
    for run, conditions in draws.items():
        ref = simulate_run(st, method, conditions, {}, run)
        assert got[run].keys() == ref.keys()
        assert all(got[run][k] == v or (v != v and got[run][k] != got[run][k]) for k, v in ref.items())


def test_runs_the_lanes_engine_cannot_take_say_why():
    from auvbench.model.actuators import IDEAL

    def why(inp):
        return lanes.unsupported(inp)

    short = {"duration": 1.0}
    method = load_method("ndo-absc")
    realistic = prepare(load_scenario("realistic-case2", short), method)
    remus = prepare(load_scenario("remus-case2", short), method)
    assert "sampled control" in why(realistic) and "sampled control" in why(remus)
    continuous = remus._replace(control_every=0)
    assert "actuators" in why(continuous)
    assert "6-DOF" in why(continuous._replace(problem=continuous.problem._replace(actuation=IDEAL)))
    assert "waypoint" in why(prepare(load_scenario("waypoints-case1", short), method))
    with pytest.raises(ValueError, match="simulate_lanes: sampled control"):
        lanes.simulate_lanes([realistic])


def test_a_schedule_phase_beyond_the_sin_range_goes_to_the_scalar_engine():
    inp = prepare(load_scenario("case2", {"duration": 1.0}), load_method("ndo-absc"))
    tab = inp.schedules
    fast = inp._replace(schedules=tab._replace(term_omega=np.full_like(tab.term_omega, 1e9)))
    assert lanes.unsupported(inp) == ""
    assert "range" in lanes.unsupported(fast)


def _gain_points(method, n: int, seed: int = 5):
    """n points of the method's search space (uniform in its bounds, log10 for log-scaled gains)."""
    from auvbench.studies.tuning import search_bounds

    rng = np.random.default_rng(seed)
    return [np.array([rng.uniform(lo, hi) for lo, hi in search_bounds(method)]) for _ in range(n)]


@pytest.mark.parametrize("name", PAPER_METHODS)
def test_lanes_with_different_gains_match_the_scalar_engine(name):
    """A block whose lanes differ in their gains (and draws): each lane as the scalar engine, and as alone."""
    from auvbench.studies.tuning import decode

    st = _study(10, duration=40.0)
    base = load_method(name)
    methods = [base.with_params(decode(base, x)) for x in _gain_points(base, 10)]
    inputs = [prepare(st.scenario, m, draw_conditions(st, r), {}, store=False) for r, m in enumerate(methods)]
    assert len({lanes.block_key(i) for i in inputs}) == 1 and len({repr(i.method) for i in inputs}) == 10
    together = lanes.simulate_lanes(inputs)
    for k, inp in enumerate(inputs):
        ref = engine.simulate(inp)
        assert (together[k].status, together[k].t_fail) == (ref.status, ref.t_fail) or (
            ref.status == together[k].status and math.isnan(ref.t_fail) and math.isnan(together[k].t_fail)
        )
        assert_same_outcome(outcome(ref, inp=inp), outcome(together[k], inp=inp), f"{name} gains {k}")
    alone = lanes.simulate_lanes([inputs[3]])[0]
    assert np.array_equal(alone.acc, together[3].acc)


def test_a_block_shares_laws_not_gains():
    a, b = load_method("ndo-absc"), load_method("ilos-ndobs")
    sc = load_scenario("case2", {"duration": 1.0})
    tuned = a.with_params({"k_alpha": 0.7})
    assert lanes.block_key(prepare(sc, a)) == lanes.block_key(prepare(sc, tuned))
    assert lanes.block_key(prepare(sc, a)) != lanes.block_key(prepare(sc, b))
    with pytest.raises(ValueError, match="share their laws"):
        lanes.simulate_lanes([prepare(sc, a), prepare(sc, b)])
    assert lanes.method_gains(lanes.method_shape(prepare(sc, a).method)) == [0.0] * 44  # 27 + alos3d 6 + autopilot 11


def test_search_objectives_on_lanes_match_the_scalar_engine():
    """tune's and calibrate's objectives: a generation at once on lanes = each point alone = scalar (1e-9)."""
    from auvbench.studies.tuning import CalibrationObjective, TuningObjective

    st = dataclasses.replace(_study(3, duration=30.0), objective=load_study("tuning-case2").objective)
    m = load_method("ilos-ndobs")
    xs = _gain_points(m, 6, seed=11)
    tuned = TuningObjective(st, m, "lanes").many(xs)
    assert tuned == [TuningObjective(st, m, "lanes")(x) for x in xs]  # bit for bit, whatever the share
    np.testing.assert_allclose(tuned, [TuningObjective(st, m)(x) for x in xs], rtol=RTOL)
    scenarios = tuple(load_scenario(c, {"duration": 30.0}) for c in PAPER_CASES)
    cal = CalibrationObjective(scenarios, m, m.name, "auto").many(xs)
    np.testing.assert_allclose(cal, [CalibrationObjective(scenarios, m, m.name)(x) for x in xs], rtol=RTOL)


def test_tune_on_lanes_end_to_end_is_the_same_with_one_or_two_workers(tmp_path):
    from auvbench.studies.tuning import POPULATION, tune

    st = dataclasses.replace(_study(2, duration=10.0), objective=load_study("tuning-case2").objective)
    m = load_method("ndo-absc")
    a = tune(st, m, 2 * POPULATION * st.runs, 3, tmp_path / "a", jobs=1, engine="lanes")
    b = tune(st, m, 2 * POPULATION * st.runs, 3, tmp_path / "b", jobs=2, engine="lanes")
    s = tune(st, m, 2 * POPULATION * st.runs, 3, tmp_path / "s", jobs=1)
    assert (a["values"], a["objective"]) == (b["values"], b["objective"])
    assert a["objective"] == pytest.approx(s["objective"], rel=RTOL)
    assert a["provenance"]["engine"] == "lanes" and s["provenance"]["engine"] == "scalar"
    names = {p.name for p in (tmp_path / "a" / "tuned" / "checkpoints").iterdir()}
    assert names.isdisjoint(p.name for p in (tmp_path / "s" / "tuned" / "checkpoints").iterdir())


def test_calibrate_and_tune_on_lanes_from_the_cli(tmp_path):
    import json

    from typer.testing import CliRunner

    from auvbench.cli import app
    from tests.tuning.test_tuning import _short

    train = _short(tmp_path, duration=5.0)
    out = tmp_path / "out"
    cases = f"{tmp_path / 'case1.yaml'},{tmp_path / 'case2.yaml'}"
    common = ["--budget", "32", "--out", str(out), "--jobs", "2", "--engine", "lanes"]
    res = CliRunner().invoke(app, ["calibrate", "ndo-absc", "--cases", cases, *common])
    assert res.exit_code == 0, res.output
    assert json.loads((out / "calibration.json").read_text())["engine"] == "lanes"
    assert "seed 0, on the lanes engine)" in (out / "calibration.md").read_text()
    res = CliRunner().invoke(app, ["tune", "los-ndobs", "--study", str(train), "--heldout", "4", *common])
    assert res.exit_code == 0, res.output
    summary = json.loads((out / "tuned" / "summary.json").read_text())
    assert summary["engine"] == "lanes" and summary["tuned"][0]["provenance"]["engine"] == "lanes"
    assert "on the lanes engine)" in (out / "tuned" / "summary.md").read_text()
    heldout = json.loads((Path(summary["heldout_folder"]) / "study.json").read_text())
    assert heldout["engine"] == "lanes"


@pytest.mark.parametrize("name", ["ndo-absc-leakage", "ndo-absc-conditional"])
def test_the_anti_windup_remedies_match_the_scalar_engine(name):
    """Leakage, and conditional integration where thrust limits make the commands saturate (issue 24)."""
    method = load_method(name, {"thrust_limits": {"M": 6.0, "N": 6.0}})
    inp = prepare(load_scenario("case2", {"duration": 100.0}), method)
    ref, got = engine.simulate(inp), lanes.simulate_lanes([inp])[0]
    assert (got.status, got.n_stored) == (ref.status, ref.n_stored)
    assert_same_outcome(outcome(ref, inp=inp), outcome(got, inp=inp), name)
    assert np.any(ref.signals[: ref.n_stored, SIGNALS.index("sat_rudder")] == 1.0) or name != "ndo-absc-conditional"


@pytest.mark.parametrize("projection", ["smooth", "freeze"])
def test_the_2024_alos_matches_the_scalar_engine_at_its_bound(projection):
    """alos3d-bs with a bound of 2 deg, which the case-2 estimates reach: both projections (issue 28)."""
    guidance = {**load_method("alos3d-bs").resolved["guidance"], "bound_deg": 2.0, "projection": projection}
    method = load_method("alos3d-bs", {"guidance": guidance})
    inp = prepare(load_scenario("case2", {"duration": 100.0}), method)
    ref, got = engine.simulate(inp), lanes.simulate_lanes([inp])[0]
    assert (got.status, got.n_stored) == (ref.status, ref.n_stored)
    assert_same_outcome(outcome(ref, inp=inp), outcome(got, inp=inp), projection)
    n, b = ref.n_stored, STATES.index("beta_hat")
    np.testing.assert_allclose(got.states[:n], ref.states[:n], rtol=RTOL, atol=1e-9)
    assert np.max(np.abs(ref.states[:n, b])) > math.radians(2.0)  # the projection acted


def test_studies_take_lanes_by_default_where_their_runs_can(tmp_path):
    """The study commands default to --engine auto; a study none of whose runs can go on lanes (sampled
    control, fins) keeps the scalar engine's folder whatever --engine says."""
    import json

    from typer.testing import CliRunner

    from auvbench.cli import app
    from auvbench.studies.study import effective_engine

    assert effective_engine(load_study("robustness-case2"), "auto") == "auto"
    assert effective_engine(load_study("realism-case2"), "auto") == "scalar"
    assert effective_engine(load_study("robustness-case2"), "scalar") == "scalar"
    res = CliRunner().invoke(app, ["montecarlo", "robustness-case2", "--n", "4", "--out", str(tmp_path)])
    assert res.exit_code == 0, res.output
    (record,) = [json.loads(p.read_text()) for p in (tmp_path / "studies").rglob("study.json")]
    assert record["engine"] == "auto"


def test_a_study_that_cannot_use_lanes_does_not_compile_them(tmp_path, monkeypatch):
    """The study commands compile (or load) the lanes engine only for a study some of whose runs go on lanes:
    a sampled study, whatever --engine says, does not pay the lanes engine's first compile."""
    from typer.testing import CliRunner

    from auvbench import api
    from auvbench.cli import app

    asked = []
    monkeypatch.setattr(api, "warm_up_lanes", lambda notify=None: asked.append(True) or False)
    for choice in ("auto", "lanes"):
        args = ["montecarlo", "realism-case2", "--n", "1", "--engine", choice, "--out", str(tmp_path / choice)]
        res = CliRunner().invoke(app, args)
        assert res.exit_code in (0, 1), res.output  # 1: some runs fail on the realistic vehicle
    assert asked == []
    res = CliRunner().invoke(app, ["montecarlo", "robustness-case2", "--n", "2", "--out", str(tmp_path / "ideal")])
    assert res.exit_code == 0, res.output
    assert asked == [True]


@pytest.mark.parametrize("case", ["gauss-markov-case2", "helix-dive"])
def test_every_kind_of_schedule_term_matches_the_scalar_engine(case):
    """Each kind of schedule term (a Gauss-Markov series lane by lane, sinusoids and constants in their own
    vectorised loops) gives each lane the scalar engine's environment."""
    inp = prepare(load_scenario(case, {"duration": 20.0}), load_method("ndo-absc"))
    ref, got = engine.simulate(inp), lanes.simulate_lanes([inp])[0]
    assert (got.status, got.n_stored) == (ref.status, ref.n_stored)
    assert_same_outcome(outcome(ref, inp=inp), outcome(got, inp=inp), case)
    n = ref.n_stored
    np.testing.assert_allclose(got.signals[:n], ref.signals[:n], rtol=RTOL, atol=1e-9)


def test_a_chunk_on_lanes_fills_whole_blocks():
    """On lanes a chunk of WIDTH draws or more is a multiple of WIDTH (whole blocks); a smaller one, and every
    chunk of the scalar engine, is the study's own."""
    from auvbench.studies.study import chunk_draws, plan

    st = load_study("robustness-case2", runs=200)
    assert st.chunk_size == 10
    assert chunk_draws(st, "auto") == chunk_draws(st, "lanes") == lanes.WIDTH * (10 // lanes.WIDTH)
    assert chunk_draws(st, "scalar") == 10
    small = dataclasses.replace(st, chunk_size=3)
    assert chunk_draws(small, "auto") == 3
    tasks = plan(st, {}, "auto")
    assert [t.first for t in tasks] == list(range(0, 200, chunk_draws(st, "auto")))
    assert tasks[-1].last == 200
