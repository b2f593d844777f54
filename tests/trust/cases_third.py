"""The third round of bad inputs (issue 25): every reader and every bound, one case per kind the second
hostile set found, registered in tests.trust.cases.CASES (the same promise: its exit code, one line, no
traceback, nothing written)."""

from __future__ import annotations

import copy
import json
import os
from pathlib import Path

import yaml

from tests.trust.cases import ROOT, _law_file, _yaml, case, realistic, run_file, scenario, study

BOARD = Path(__file__).resolve().parents[2] / "results" / "suites" / "standard" / "scoreboard.json"


def _board() -> dict:
    """A valid scoreboard to damage: the committed standard one, else a minimal one."""
    return json.loads(BOARD.read_text()) if BOARD.is_file() else minimal_board()


def minimal_board() -> dict:
    """The smallest valid scoreboard: one family, one method."""
    row = {"family": "f", "group": "g", "method": "a", "n": 1, "failures": 0}
    row.update({f"{k}{e}": 0.5 for k in ("failure_rate", "score_iqm", "score_mean") for e in ("", "_low", "_high")})
    return {
        "schema": "auvbench-scoreboard/1",
        "auvbench_version": "0",
        "suite": "s",
        "description": "d",
        "suite_hash": "0" * 64,
        "draws_hash": "0" * 64,
        "seed": 0,
        "baselines": ["a"],
        "methods": ["a"],
        "targets_m": [0.5],
        "families": [
            {
                "name": "f",
                "group": "g",
                "scenario": "case2",
                "runs": 1,
                "seed": 0,
                "methods": ["a"],
                "excluded": [],
                "worst_baseline_mean": 1.0,
            }
        ],
        "rows": [row],
        "common_families": ["f"],
        "aggregate": [{k: v for k, v in row.items() if k not in ("family", "group")}],
        "poi": [{"method": "a", "over": [[None, None, None]]}],
        "profiles": {"taus": [1.0], "curves": {"a": [1.0]}},
    }


def _compare(sb: Path, board) -> list[str]:
    (sb / "a.json").write_text(board if isinstance(board, str) else json.dumps(board))
    (sb / "b.json").write_text(json.dumps(_board()))
    return ["suite", "--compare", str(sb / "a.json"), str(sb / "b.json")]


def _damaged_board(change):
    def build(sb):
        board = copy.deepcopy(_board())
        change(board)
        return _compare(sb, board), 2, r"a.json: not a scoreboard"

    return build


for _id, _change in {
    "rows-numbers": lambda b: b.update(rows=[1, 2]),
    "rows-empty-objects": lambda b: b.update(rows=[{}]),
    "scores-strings": lambda b: [r.update(score_iqm="x") for r in b["rows"]],
    "family-a-list": lambda b: b["rows"][0].update(family=[1]),
    "families-empty": lambda b: b.update(families=[]),
    "row-of-an-unknown-method": lambda b: b["rows"][0].update(method="nobody"),
    "poi-short": lambda b: b["poi"][0].update(over=[]),
}.items():
    case("readers", f"compare-{_id}")(_damaged_board(_change))


@case("readers", "compare-nested-200000-deep")
def _deep(sb):
    return _compare(sb, "[" * 200_000 + "]" * 200_000), 2, r"a.json: not a scoreboard \(nested more than"


@case("readers", "compare-nan")
def _nan_board(sb):
    board = _board()
    text = json.dumps(board).replace(f'"seed": {board["seed"]}', '"seed": NaN', 1)
    return _compare(sb, text), 2, r"a.json: not a scoreboard \(not JSON: NaN is not JSON"


@case("readers", "compare-a-fifo")
def _fifo(sb):
    os.mkfifo(sb / "a.json")
    (sb / "b.json").write_text(json.dumps(_board()))
    return ["suite", "--compare", str(sb / "a.json"), str(sb / "b.json")], 2, r"a.json: expected a regular file"


@case("readers", "compare-dev-zero")
def _zero(sb):
    (sb / "b.json").write_text(json.dumps(_board()))
    return (
        ["suite", "--compare", "/dev/zero", str(sb / "b.json")],
        2,
        r"/dev/zero: expected a regular file, got a device",
    )


@case("readers", "compare-a-folder")
def _board_folder(sb):
    (sb / "a.json").mkdir()
    (sb / "b.json").write_text(json.dumps(_board()))
    argv = ["suite", "--compare", str(sb / "a.json"), str(sb / "b.json")]
    return argv, 2, r"scoreboard.json: cannot read: no such file"


@case("readers", "scenario-a-fifo")
def _yaml_fifo(sb):
    os.mkfifo(sb / "s.yaml")
    return run_file(sb, str(sb / "s.yaml")), 2, r"s.yaml: expected a regular file, got a named pipe"


for _id, _text in {"truncated": '{"schema": "auvbench-scoreboard/1", "rows": [', "a-list": "[]"}.items():

    @case("readers", f"report-with-{_id}-scoreboard", needs_results=True)
    def _report_board(sb, _text=_text):
        folder = sb / "results" / "suites" / "standard"
        folder.mkdir(parents=True)
        (folder / "scoreboard.json").write_text(_text)
        return ["report", "--out", str(sb / "results")], 2, r"scoreboard.json: not a scoreboard"


@case("readers", "report-with-damaged-tuning-summary", needs_results=True)
def _report_tuned(sb):
    (sb / "results" / "tuned").mkdir()
    (sb / "results" / "tuned" / "summary.json").write_text(json.dumps({"heldout": {"stats": 3}}))
    return ["report", "--out", str(sb / "results")], 2, r"summary.json: not a tuning (summary|record)"


# ------------------------------------------------------------------------------ environment variables

for _var, _value in [
    ("AUVBENCH_LANES", "abc"),
    ("AUVBENCH_LANES", "0"),
    ("AUVBENCH_LANES", "-8"),
    ("AUVBENCH_MAX_STEPS", "nan"),
    ("AUVBENCH_MAX_STEPS", "inf"),
    ("AUVBENCH_MAX_STEPS", "-1"),
    ("AUVBENCH_MAX_FILE_MB", "0"),
    ("AUVBENCH_JIT", "maybe"),
    ("AUVBENCH_MAX_STEP", "1e9"),
]:

    @case("environment", f"{_var}={_value}", env={_var: _value})
    def _env(sb, _var=_var):
        return ["run", "case2", "-m", "ndo-absc", "--set", "case2.duration=1.0", "--out", str(sb / "out")], 2, _var


# ------------------------------------------------------------------------------ bounds at both ends


for _param in ("actuators.scale=2:0:2", "actuators.scale=1:-1:2", "sensors.scale=1:-1:2"):

    @case("bounds", f"sweep-{_param}")
    def _sweep_end(sb, _param=_param):
        data = study(sb)
        data["scenario"] = _yaml(sb / "r.yaml", realistic())
        path = _yaml(sb / "st.yaml", data)
        argv = ["sweep", path, "--param", _param, "--out", str(sb / "out")]
        return argv, 2, _param.split("=")[0] + r": expected factors"


@case("bounds", "study-sweep-section-upper-end-zero")
def _sweep_section(sb):
    data = study(sb, sweep={"actuators.scale": [1.0, 0.0, 2]})
    data["scenario"] = _yaml(sb / "r.yaml", realistic())
    return ["sweep", _yaml(sb / "st.yaml", data), "--out", str(sb / "out")], 2, r"actuators.scale: expected factors > 0"


for _key in ("rpm", "delta_s_deg"):

    @case("bounds", f"open-loop-commands-{_key}-switch-between-steps")
    def _commands_switch(sb, _key=_key):
        m = yaml.safe_load((ROOT / "methods" / "remus-step.yaml").read_text())
        m["controller"]["commands"][_key] = [{"start": 0.0, "terms": []}, {"start": 1.005, "terms": []}]
        argv = ["run", "remus-open-loop", "-m", _yaml(sb / "m.yaml", m), "--set", "remus-open-loop.duration=2.0"]
        return (
            [*argv, "--out", str(sb / "out")],
            2,
            rf"controller.commands.{_key}\[1\].start = 1.005: expected a multiple",
        )


@case("bounds", "open-loop-thrust-switch-between-steps")
def _thrust_switch(sb):
    m = yaml.safe_load((ROOT / "methods" / "open-loop.yaml").read_text())
    m["controller"]["thrust"]["X"] = [{"start": 0.0, "terms": []}, {"start": 1.005, "terms": []}]
    argv = ["run", "case2", "-m", _yaml(sb / "m.yaml", m), "--set", "case2.duration=2.0"]
    return [*argv, "--out", str(sb / "out")], 2, r"controller.thrust.X\[1\].start = 1.005: expected a multiple"


@case("bounds", "output-interval-past-the-duration")
def _out_dt(sb):
    return run_file(sb, _yaml(sb / "s.yaml", scenario(output_interval=5.0))), 2, r"output_interval: expected at most"


@case("names", "method-name-240-characters")
def _long_name(sb):
    m = yaml.safe_load((ROOT / "methods" / "ndo-absc.yaml").read_text())
    m["name"] = "m" * 240
    return ["run", "case2", "-m", _yaml(sb / "m.yaml", m), "--out", str(sb / "out")], 2, r"name: expected an identifier"


@case("names", "out-component-300-bytes")
def _long_out(sb):
    return ["run", "case2", "-m", "ndo-absc", "--out", str(sb / ("o" * 300))], 2, r"--out .*a name of 300 bytes"


# ------------------------------------------------------------------------------ physics of every plant

for _id, _hull in {
    "diam-1e-100": {"diam": 1e-100},
    "diam-wider-than-L": {"diam": 2.0},
    "L-0.1": {"L": 0.1},
    "L-1e100": {"L": 1e100},
}.items():

    @case("physics", f"remus-hull-{_id}")
    def _hull_case(sb, _hull=_hull):
        v = yaml.safe_load((ROOT / "vehicles" / "remus100.yaml").read_text())
        v["hull"].update(_hull)
        data = yaml.safe_load((ROOT / "remus-case2.yaml").read_text())
        data.update(duration=2.0, vehicle=_yaml(sb / "v.yaml", v))
        return run_file(sb, _yaml(sb / "r.yaml", data)), 2, r"v.yaml: hull\.(L|diam)"


@case("physics", "waypoints-1e-300-apart")
def _close_waypoints(sb):
    data = yaml.safe_load((ROOT / "waypoints-case1.yaml").read_text())
    p = data["path"]["points"]
    p.insert(1, [p[0][0] + 1e-300, p[0][1], p[0][2]])
    return run_file(sb, _yaml(sb / "wp.yaml", data)), 2, r"path.points: waypoints 0 and 1 are .* apart"


# ------------------------------------------------------------------------------ user laws' numbers

for _id, _value in {"returns-10**400": "10**400", "returns-nan": "float('nan')", "returns-inf": "1e308*10"}.items():

    @case("plugins", f"law-{_id}")
    def _law_number(sb, _id=_id, _value=_value):
        module = "law_" + _id.replace("-", "_").replace("*", "")
        src = f"def make(p, v):\n    def law(t, x, s, z):\n        return {_value}, 0.0, 0.0, ()\n    return law\n"
        m = _law_file(sb, module, src)
        return (
            ["run", "case2", "-m", m, "--set", "case2.duration=1.0", "--out", str(sb / "out")],
            2,
            r"the law returned",
        )


@case("plugins", "compiled-law-not-compiled")
def _compiled_plain(sb):
    src = (
        "from auvbench.model.plugins import CompiledLaw\n"
        "def fn(t, x, sig, z, p, out):\n    out[0] = 1.0\n"
        "def make(p, v):\n    return CompiledLaw(fn=fn, params=(0.0,))\n"
    )
    m = _law_file(sb, "law_compiled_plain", src)
    argv = ["run", "case2", "-m", m, "--set", "case2.duration=1.0", "--out", str(sb / "out")]
    return argv, 2, r"CompiledLaw.fn must be a numba.njit function"


# ------------------------------------------------------------------------------ writes outside --out


_LINKED = {  # the folder under --out made a link to elsewhere -> (the command, the place it names)
    "studies": (lambda sb: ["montecarlo", _yaml(sb / "st.yaml", study(sb))], "studies/st"),
    "suites": (lambda sb: ["suite", "quick", "--n", "1"], "suites/quick"),
    "case2": (lambda sb: ["run", "case2", "-m", "ndo-absc"], "case2/ndo-absc"),
    "tuned": (lambda sb: ["tune", "ndo-absc", "--study", "tuning-case2", "--budget", "64"], "tuned"),
    "factors": (lambda sb: ["factors", _yaml(sb / "r.yaml", realistic()), "-m", "los-ndobs"], "factors/r"),
    "calibrated": (lambda sb: ["calibrate", "ndo-absc", "--budget", "64"], "calibrated"),
}
for _folder, (_argv, _place) in _LINKED.items():

    @case("destination", f"{_folder}-a-link-outside")
    def _linked(sb, _folder=_folder, _argv=_argv, _place=_place):
        (sb / "elsewhere").mkdir()
        (sb / "out").mkdir()
        (sb / "out" / _folder).symlink_to(sb / "elsewhere")
        return [*_argv(sb), "--out", str(sb / "out")], 2, f"{_place} leads outside it"


@case("destination", "report-a-link-outside", needs_results=True)
def _report_link(sb):
    (sb / "elsewhere.md").write_text("mine")
    (sb / "results" / "report.md").symlink_to(sb / "elsewhere.md")
    return ["report", "--out", str(sb / "results")], 2, r"report.md leads outside it"


@case("options", "tune-heldout-1")
def _heldout_one(sb):
    argv = ["tune", "ndo-absc", "--study", "tuning-case2", "--budget", "64", "--heldout", "1"]
    return [*argv, "--out", str(sb / "out")], 2, r"--heldout: expected 0 or at least 2"
