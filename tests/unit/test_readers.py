"""The checked readers and bounds of issue 25: io.read_bytes, jsonfile (depth, schema check), the
environment variables, names against the file system, the --out confinement, the REMUS hull's domain."""

from __future__ import annotations

import json
import math
import os

import pytest
from hypothesis import given
from hypothesis import strategies as st

from auvbench.core import io, jsonfile, limits
from auvbench.core.errors import ConfigError, ResultsError, UsageError

# ------------------------------------------------------------------------------ reading files


def test_read_bytes_refuses_what_is_not_a_regular_file(tmp_path):
    os.mkfifo(tmp_path / "fifo")
    (tmp_path / "folder").mkdir()
    with pytest.raises(ConfigError, match="expected a regular file, got a named pipe"):
        io.read_bytes(tmp_path / "fifo")  # would block forever if opened for reading
    with pytest.raises(ConfigError, match="expected a regular file, got a device"):
        io.read_bytes("/dev/zero")  # would never end
    with pytest.raises(ConfigError, match="expected a regular file, got a folder"):
        io.read_bytes(tmp_path / "folder")
    with pytest.raises(ConfigError, match="cannot read: no such file"):
        io.read_bytes(tmp_path / "absent")


def test_read_bytes_counts_the_size_while_reading(tmp_path, monkeypatch):
    monkeypatch.setenv("AUVBENCH_MAX_RESULT_MB", "0.001")
    path = tmp_path / "f"
    path.write_bytes(b"x" * 1000)
    assert io.read_bytes(path, "RESULT_MB") == b"x" * 1000  # exactly the limit is allowed
    path.write_bytes(b"x" * 1001)
    with pytest.raises(limits.LimitError, match=r"more than 0.001 MB \(in a stored result file read back\), the limit"):
        io.read_bytes(path, "RESULT_MB")


def _depth(obj) -> int:
    if isinstance(obj, dict):
        return 1 + max((_depth(v) for v in obj.values()), default=0)
    if isinstance(obj, list):
        return 1 + max((_depth(v) for v in obj), default=0)
    return 0


JSON = st.recursive(
    st.none() | st.booleans() | st.integers() | st.text(alphabet='[]{}"\\ab', max_size=6),
    lambda inner: (
        st.lists(inner, max_size=3) | st.dictionaries(st.text(alphabet="[]{}\"'", max_size=3), inner, max_size=3)
    ),
    max_leaves=20,
)


@given(JSON)
def test_json_depth_is_the_nesting_of_the_parsed_value(obj):
    assert jsonfile.depth(json.dumps(obj)) == _depth(obj)  # brackets inside strings do not count


def test_read_json_refuses_deep_nesting_and_nan_in_one_line(tmp_path):
    path = tmp_path / "a.json"
    path.write_text("[" * 200_000 + "]" * 200_000)
    with pytest.raises(ResultsError, match=r"a.json: not a record \(nested more than 64 levels deep\)"):
        jsonfile.read_json(path)
    path.write_text('{"x": NaN}')
    with pytest.raises(ResultsError, match="NaN is not JSON"):
        jsonfile.read_json(path)
    assert math.isnan(jsonfile.read_json(path, allow_nan=True)["x"])


SCHEMA = {
    "type": "object",
    "required": ["rows"],
    "properties": {
        "rows": {
            "type": "array",
            "items": {"type": "object", "required": ["n"], "properties": {"n": {"type": "integer"}}},
            "minItems": 1,
        },
        "name": {"type": "string", "pattern": "^[a-z]+$"},
        "kind": {"enum": ["a", "b"]},
        "schema": {"const": "s/1"},
    },
    "additionalProperties": False,
}


@pytest.mark.parametrize(
    "data, problem",
    [
        ({"rows": [{"n": 1}]}, None),
        ([], "(the whole file): expected object, got an array"),
        ({}, "(the whole file): no 'rows'"),
        ({"rows": []}, "rows: expected at least 1 items, got 0"),
        ({"rows": [1]}, "rows[0]: expected object, got an integer"),
        ({"rows": [{"n": True}]}, "rows[0].n: expected integer, got a boolean"),
        ({"rows": [{"n": 1.5}]}, "rows[0].n: expected integer, got a number"),
        ({"rows": [{"n": 1}], "name": "A1"}, "name: expected a string matching ^[a-z]+$, got 'A1'"),
        ({"rows": [{"n": 1}], "kind": "c"}, 'kind: expected one of a, b, got "c"'),
        ({"rows": [{"n": 1}], "schema": "s/2"}, 'schema: expected "s/1", got "s/2"'),
        ({"rows": [{"n": 1}], "extra": 1}, "extra: not a known field"),
    ],
)
def test_check_names_the_first_field_that_breaks_the_schema(data, problem):
    assert jsonfile.check(data, SCHEMA) == problem


def test_the_committed_scoreboard_passes_its_own_schema():
    from pathlib import Path

    from auvbench.studies.scoreboard import read_scoreboard

    path = Path(__file__).resolve().parents[2] / "results" / "suites" / "standard" / "scoreboard.json"
    if not path.is_file():
        pytest.skip("no committed scoreboard")
    assert read_scoreboard(path)["schema"] == "auvbench-scoreboard/1"


def test_a_report_builder_turns_a_missing_key_into_the_files_damage(tmp_path):
    (tmp_path / "r.json").write_text("{}")

    @jsonfile.reads("tuning summary", "r.json")
    def builder(out):
        return jsonfile.read_json(out / "r.json")["heldout"]

    with pytest.raises(ResultsError, match=r"r.json: not a tuning summary \(no 'heldout'\)"):
        builder(tmp_path)


# ------------------------------------------------------------------------------ environment


@pytest.mark.parametrize(
    "name, value, ok",
    [
        ("AUVBENCH_MAX_STEPS", "1e8", True),
        ("AUVBENCH_MAX_STEPS", "nan", False),
        ("AUVBENCH_MAX_STEPS", "inf", False),
        ("AUVBENCH_MAX_STEPS", "0", False),
        ("AUVBENCH_MAX_STEPS", "-5", False),
        ("AUVBENCH_MAX_STEPS", "many", False),
        ("AUVBENCH_MAX_STEP", "1e8", False),  # a typo of a limit's name
        ("AUVBENCH_LANES", "16", True),
        ("AUVBENCH_LANES", "abc", False),
        ("AUVBENCH_LANES", "0", False),
        ("AUVBENCH_LANES", "-8", False),
        ("AUVBENCH_LANES", "257", False),
        ("AUVBENCH_JIT", "0", True),
        ("AUVBENCH_JIT", "off", False),
        ("AUVBENCH_PIPELINE", "numba", True),
        ("AUVBENCH_PIPELINE", "1", False),
        ("AUVBENCH_INLINE_COPY", "1", False),  # the switch of the inliner patch, which is gone
        ("AUVBENCH_SCHEDULER", "tcp://h:1", True),
        ("AUVBENCH_CACHEDIR", "/tmp", False),
    ],
)
def test_every_auvbench_variable_is_checked_like_an_option(name, value, ok):
    if ok:
        limits.check_environment({name: value})
    else:
        with pytest.raises(limits.LimitError, match=name):
            limits.check_environment({name: value})


def test_a_cache_dir_that_is_a_file_is_refused(tmp_path):
    (tmp_path / "f").write_text("x")
    with pytest.raises(limits.LimitError, match="AUVBENCH_CACHE_DIR: expected a folder"):
        limits.check_environment({"AUVBENCH_CACHE_DIR": str(tmp_path / "f")})


# ------------------------------------------------------------------------------ names and --out


def test_names_are_checked_against_the_file_systems_limits(tmp_path):
    assert io.name_length_problem(tmp_path / ("a" * io.MAX_COMPONENT)) is None
    assert "a name of 224 bytes" in io.name_length_problem(tmp_path / ("a" * 224))
    assert "bytes" in io.name_length_problem(tmp_path / ("é" * 120))  # bytes, not characters
    assert "a path of" in io.name_length_problem(tmp_path.joinpath(*["d" * 200] * 21))
    assert io.is_identifier("m" * io.MAX_NAME) and not io.is_identifier("m" * (io.MAX_NAME + 1))


def test_a_link_leading_outside_out_is_refused_before_work_and_at_write(tmp_path):
    out, elsewhere = tmp_path / "out", tmp_path / "elsewhere"
    out.mkdir()
    elsewhere.mkdir()
    (out / "studies").symlink_to(elsewhere)
    with pytest.raises(UsageError, match="studies/s leads outside it"):
        io.check_destination(out, writes=("studies/s",))
    io.check_destination(out, writes=("case2/ndo-absc",))  # a place not behind the link is fine
    try:
        with pytest.raises(io.WriteError, match="refusing to write outside"):
            io.atomic_write_text(out / "studies" / "s" / "x.csv", "x")
        io.atomic_write_text(out / "case2" / "x.csv", "x")
    finally:
        io.confine(None)
    assert not list(elsewhere.iterdir())


def test_a_pid_no_system_can_number_is_not_alive():
    assert not io._alive(10**24) and not io._alive(0) and not io._alive(-1)
    assert io._alive(os.getpid())


# ------------------------------------------------------------------------------ physics


@pytest.mark.parametrize(
    "change, key",
    [
        ({"diam": 1e-100}, "hull.diam"),
        ({"diam": 2.0}, "hull.diam"),  # wider than L = 1.6
        ({"L": 0.1}, "hull.diam"),  # shorter than its diameter
        ({"L": 1e100}, "hull.L"),
        ({"L": 0.2}, "hull.diam"),  # L / diam = 1.05: Lamb's factors would lose their digits
    ],
)
def test_a_remus_hull_outside_its_equations_domain_is_named(change, key):
    import yaml

    from auvbench.model.actuators import RHO
    from auvbench.model.plants import GRAVITY
    from auvbench.model.plants.remus100 import hull_problem
    from tests.trust.cases import ROOT

    hull = yaml.safe_load((ROOT / "vehicles" / "remus100.yaml").read_text())["hull"]
    assert hull_problem(hull, RHO, GRAVITY) is None
    assert hull_problem({**hull, **change}, RHO, GRAVITY).startswith(key)


def test_waypoints_closer_than_a_millimetre_are_refused():
    from auvbench.model.registry import _check_waypoints

    pts = [[0.0, 0.0, 0.0], [10.0, 0.0, 0.0], [20.0, 5.0, 0.0]]
    assert _check_waypoints({"points": pts}) is None
    close = [pts[0], [1e-300, 0.0, 0.0], *pts[1:]]
    assert "waypoints 0 and 1 are 1e-300 m apart" in _check_waypoints({"points": close})
    far = [[0.0, 0.0, 0.0], [1e308, 0.0, 0.0], [-1e308, 0.0, 0.0]]
    assert "finite" in _check_waypoints({"points": far})
