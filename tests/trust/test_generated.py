"""Generated hostile input (issue 25): hypothesis mutates a field of a bundled file of every kind (scenario,
method, vehicle, study, suite, scoreboard, a run's metrics and manifest) — with a named hostile value
(tests/trust/generated.MUTATIONS) or one of its own — and the command that reads it must keep the promise:
exit 0 or 1 with results, or exit 2 with one line and nothing written; no traceback, no run past 30 s, no
memory past 2 GB more, no write outside --out. The 30 s are the command's own: the compiled engines it may
use are compiled before it is timed, and each document's own command runs once unmutated, untimed, before its
first case (generated.prime): a first compile or cache load under the alarm made the test depend on the machine.

The examples are derandomised, so CI draws the same ones every time; a deeper search, with fresh draws:
``pytest tests/trust/test_generated.py --hypothesis-profile=trust-deep``.
"""

from __future__ import annotations

import functools
import shutil
import tempfile
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.trust import generated

settings.register_profile("trust-deep", max_examples=2000, derandomize=False)

#: Hostile values of hypothesis's own, beside the named ones.
VALUES = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(2**80), max_value=2**80),
    st.text(max_size=300),
    st.booleans(),
    st.none(),
    st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=5),
    st.dictionaries(st.text(max_size=8), st.integers(), max_size=3),
)


@functools.cache
def _fields() -> dict[str, list[tuple]]:
    sandbox = Path(tempfile.mkdtemp(prefix="auvbench-fields-"))
    try:
        return {d.name: generated.fields(d.base(sandbox)) for d in generated.DOCUMENTS}
    finally:
        shutil.rmtree(sandbox, ignore_errors=True)


@settings(
    max_examples=150,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
@given(data=st.data())
def test_a_mutated_field_of_any_file_kind_keeps_the_promise(data, lanes_on_demand):
    doc = data.draw(st.sampled_from([d.name for d in generated.DOCUMENTS]), label="document")
    if doc.startswith(("study:", "suite:")):  # the 30 s are the command's, not the lanes engine's first compile
        lanes_on_demand()
    assert generated.prime(doc) == [], f"{doc} unmutated"  # compiles and cache loads before the alarm
    path = data.draw(st.sampled_from(_fields()[doc]), label="field")
    mutation = data.draw(st.sampled_from([*generated.MUTATIONS, generated.UNKNOWN_KEY, "value"]), label="mutation")
    value = data.draw(VALUES, label="value") if mutation == "value" else None
    sandbox = Path(tempfile.mkdtemp(prefix="auvbench-gen-"))
    try:
        problems = generated.check(doc, path, mutation, sandbox, value)
    finally:
        shutil.rmtree(sandbox, ignore_errors=True)
    assert problems == [], f"{generated.describe(doc, path, mutation)} (value {value!r}): {problems}"


def test_the_generated_set_covers_every_file_kind_and_every_mutation():
    cases = generated.cases()
    kinds = {c[0].split(":")[0] for c in cases}
    assert kinds == {"scenario", "method", "vehicle", "study", "suite", "scoreboard", "results"}
    assert {c[2] for c in cases} == {*generated.MUTATIONS, generated.UNKNOWN_KEY}
    bundled_methods = {p.stem for p in (generated.ROOT / "methods").glob("*.yaml")}
    assert {c[0].split(":")[1] for c in cases if c[0].startswith("method:")} == bundled_methods
    pairs = {(c[0], c[2]) for c in cases}
    sample = generated.sample(len(pairs))
    assert {(c[0], c[2]) for c in sample} == pairs  # one round of the sample: every (file kind, mutation) once
