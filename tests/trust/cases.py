"""The bad-input set: realistic mistakes and hostile inputs, each with the one line the user must get.

Every case builds its files in a fresh sandbox folder (also the working directory) and returns the command
line, the exit code and a regular expression the one-line message must match. The promise checked for each
one (tests/trust/test_bad_input.py): that exit code, exactly one line on stderr starting with "error:", no
traceback, and nothing written anywhere in the sandbox (inside or outside --out).
"""

from __future__ import annotations

import json
import shutil
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2] / "scenarios"


@dataclass(frozen=True)
class Case:
    id: str
    category: str
    build: Callable[[Path], tuple[list[str], int, str]]  # sandbox -> (argv, exit code, message regex)
    needs_results: bool = False  # the sandbox gets a copy of a finished short study in results/
    env: tuple[tuple[str, str], ...] = ()  # environment variables the command runs with


CASES: list[Case] = []


def case(category: str, id: str, needs_results: bool = False, env: dict[str, str] | None = None):
    def add(fn):
        CASES.append(Case(f"{category}:{id}", category, fn, needs_results, tuple((env or {}).items())))
        return fn

    return add


def _yaml(path: Path, data) -> str:
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return str(path)


def scenario(**changes) -> dict:
    data = yaml.safe_load((ROOT / "case2.yaml").read_text())
    data["duration"] = 2.0
    data.update(changes)
    return data


def method(base="ndo-absc", **changes) -> dict:
    data = yaml.safe_load((ROOT / "methods" / f"{base}.yaml").read_text())
    data.update(changes)
    return data


def study(sb: Path, **changes) -> dict:
    _yaml(sb / "short.yaml", scenario())
    data = yaml.safe_load((ROOT / "studies" / "robustness-case2.yaml").read_text())
    data.update(scenario=str(sb / "short.yaml"), runs=2, chunk_size=1)
    data.update(changes)
    return data


def vehicle(**changes) -> dict:
    data = yaml.safe_load((ROOT / "vehicles" / "table1.yaml").read_text())
    data.update(changes)
    return data


RUN = ["run", "case2", "--method", "ndo-absc", "--set", "case2.duration=1.0"]


def run_file(sb: Path, scenario: str) -> list[str]:
    """`auvbench run SCENARIO -m ndo-absc --out <sandbox>/out`: the command of most file cases."""
    return ["run", scenario, "-m", "ndo-absc", "--out", str(sb / "out")]


# ------------------------------------------------------------------------------ names that become paths

for _i, (_name, _regex) in enumerate(
    [
        ("../../../escape", r"name: expected an identifier"),
        ("a/b", r"name: expected an identifier"),
        (".", r"name: expected an identifier"),
        ("..", r"name: expected an identifier"),
        ("", r"name: expected an identifier"),
        ("my law", r"name: expected an identifier"),
        ("-dash-first", r"name: expected an identifier"),
        ("x\\y", r"name: expected an identifier"),
    ]
):

    @case("names", f"method-name-{_i}")
    def _method_name(sb, _name=_name, _regex=_regex):
        path = _yaml(sb / "m.yaml", method(name=_name))
        return ["run", "case2", "-m", path, "--out", str(sb / "out")], 2, _regex


@case("names", "absolute-method-name")
def _abs_name(sb):
    path = _yaml(sb / "m.yaml", method(name=str(sb / "abs-escape")))
    return ["run", "case2", "-m", path, "--out", str(sb / "out")], 2, r"name: expected an identifier"


@case("names", "set-name-escape")
def _set_name(sb):
    return [*RUN, "--set", "ndo-absc.name=../../x", "--out", str(sb / "out")], 2, r"name: expected an identifier"


@case("names", "set-name-absolute")
def _set_abs(sb):
    return [*RUN, "--set", f"ndo-absc.name={sb}/x", "--out", str(sb / "out")], 2, r"name: expected an identifier"


@case("names", "scenario-file-dots")
def _dots(sb):
    path = _yaml(sb / "...yaml", scenario())
    return run_file(sb, path), 2, r"expected an identifier"


@case("names", "scenario-file-space")
def _space(sb):
    path = _yaml(sb / "my case.yaml", scenario())
    return run_file(sb, path), 2, r"expected an identifier"


@case("names", "study-file-dots")
def _study_dots(sb):
    path = _yaml(sb / "..yaml", study(sb))
    return ["montecarlo", path, "--out", str(sb / "out")], 2, r"expected an identifier"


@case("names", "study-method-name-escape")
def _study_method(sb):
    m = _yaml(sb / "m.yaml", method(name="../../escape"))
    path = _yaml(sb / "s.yaml", study(sb, methods=[m, "ndo-absc"]))
    return ["montecarlo", path, "--out", str(sb / "out")], 2, r"name: expected an identifier"


@case("names", "tune-method-name-escape")
def _tune_method(sb):
    m = _yaml(sb / "m.yaml", method(name="../escape"))
    return ["tune", m, "--study", "tuning-case2", "--budget", "64", "--out", str(sb / "out")], 2, r"identifier"


# ------------------------------------------------------------------------------ the destination

_DEST_COMMANDS = {
    "run": lambda out: [*RUN, "--out", out],
    "montecarlo": lambda out: ["montecarlo", "robustness-case2", "--n", "1", "--out", out],
    "sweep": lambda out: ["sweep", "sweep-current-case2", "--n", "1", "--out", out],
    "tune": lambda out: ["tune", "ndo-absc", "--study", "tuning-case2", "--budget", "16", "--out", out],
    "calibrate": lambda out: ["calibrate", "ndo-absc", "--budget", "32", "--out", out],
    "schema": lambda out: ["schema", "--out", out],
}

for _cmd, _argv in _DEST_COMMANDS.items():

    @case("destination", f"{_cmd}-out-is-a-file")
    def _out_file(sb, _argv=_argv):
        (sb / "afile").write_text("x")
        return _argv(str(sb / "afile")), 2, r"--out .*afile: (expected a folder|not a folder)"

    @case("destination", f"{_cmd}-out-under-a-file")
    def _out_under(sb, _argv=_argv):
        (sb / "afile").write_text("x")
        return _argv(str(sb / "afile" / "sub")), 2, r"--out .*afile/sub: "

    @case("destination", f"{_cmd}-out-dev-null")
    def _out_null(sb, _argv=_argv):
        return _argv("/dev/null"), 2, r"--out /dev/null: (expected a folder|not a folder)"

    @case("destination", f"{_cmd}-out-unwritable")
    def _out_proc(sb, _argv=_argv):
        return _argv("/proc/auvbench-results"), 2, r"--out /proc/auvbench-results: cannot write"


for _cmd in ("table", "report", "plot"):

    @case("destination", f"{_cmd}-out-is-a-file")
    def _read_out_file(sb, _cmd=_cmd):
        (sb / "afile").write_text("x")
        argv = [_cmd, *(["all"] if _cmd == "plot" else []), "--out", str(sb / "afile")]
        return argv, 2, r"afile"


# ------------------------------------------------------------------------------ bounds before work


@case("bounds", "file-over-1MB")
def _big(sb):
    path = sb / "big.yaml"
    path.write_text(yaml.safe_dump(scenario()) + "#" + "x" * 1_200_000 + "\n")
    return run_file(sb, str(path)), 2, r"big.yaml: .*MB.*limit"


@case("bounds", "nesting-50000")
def _deep(sb):
    path = sb / "deep.yaml"
    path.write_text("description: deep\nx: " + "[" * 50_000 + "]" * 50_000 + "\n")
    return run_file(sb, str(path)), 2, r"deep.yaml: .*nest"


@case("bounds", "alias-bomb")
def _bomb(sb):
    lines = ['a0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for i in range(1, 10):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]")
    lines.append("description: *a9")
    (sb / "bomb.yaml").write_text("\n".join(lines) + "\n")
    return run_file(sb, str(sb / "bomb.yaml")), 2, r"bomb.yaml: .*alias"


@case("bounds", "alias-bomb-method")
def _bomb_m(sb):
    lines = ['a0: &a0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for i in range(1, 9):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]")
    lines.append("description: *a8")
    (sb / "bomb.yaml").write_text("\n".join(lines) + "\n")
    return ["run", "case2", "-m", str(sb / "bomb.yaml"), "--out", str(sb / "out")], 2, r"bomb.yaml: .*alias"


@case("bounds", "montecarlo-n-1e9")
def _n_huge(sb):
    return ["montecarlo", "robustness-case2", "--n", "1000000000", "--out", str(sb / "out")], 2, r"AUVBENCH_MAX"


@case("bounds", "sweep-grid-1e8")
def _grid(sb):
    argv = ["sweep", "sweep-current-case2", "--param", "current.scale=0:2:100000000", "--out", str(sb / "out")]
    return argv, 2, r"AUVBENCH_MAX"


@case("bounds", "sweep-grid-product")
def _grid2(sb):
    argv = [
        "sweep",
        "sweep-current-case2",
        "--param",
        "current.scale=0.5:2:20000",
        "--param",
        "disturbance.scale=0.5:2:20000",
        "--out",
        str(sb / "out"),
    ]
    return argv, 2, r"AUVBENCH_MAX"


@case("bounds", "gauss-markov-step-1e-9")
def _gm(sb):
    data = scenario(duration=300.0)
    data["current"]["u"] = [{"start": 0.0, "terms": [{"kind": "gauss-markov", "a": 0.1, "tau": 10.0, "step": 1e-9}]}]
    return run_file(sb, _yaml(sb / "gm.yaml", data)), 2, r"AUVBENCH_MAX"


@case("bounds", "duration-1e9")
def _dur(sb):
    return [*RUN[:4], "--set", "case2.duration=1e9", "--out", str(sb / "out")], 2, r"steps.*AUVBENCH_MAX_STEPS"


@case("bounds", "dt-1e-7")
def _dt(sb):
    argv = ["run", "case2", "-m", "ndo-absc", "--set", "case2.dt=1e-7", "--out", str(sb / "out")]
    return argv, 2, r"steps.*AUVBENCH_MAX_STEPS"


@case("bounds", "stored-rows")
def _rows(sb):
    argv = [
        "run",
        "case2",
        "-m",
        "ndo-absc",
        "--set",
        "case2.duration=20000.0",
        "--set",
        "case2.output_interval=0.01",
        "--out",
        str(sb / "out"),
    ]
    return argv, 2, r"rows.*AUVBENCH_MAX_ROWS"


@case("bounds", "tune-budget-huge")
def _budget(sb):
    argv = ["tune", "ndo-absc", "--study", "tuning-case2", "--budget", "1000000000000", "--out", str(sb / "out")]
    return argv, 2, r"AUVBENCH_MAX"


@case("bounds", "tune-heldout-huge")
def _heldout(sb):
    argv = [
        "tune",
        "ndo-absc",
        "--study",
        "tuning-case2",
        "--budget",
        "64",
        "--heldout",
        "1000000000",
        "--out",
        str(sb / "out"),
    ]
    return argv, 2, r"AUVBENCH_MAX"


@case("bounds", "study-runs-huge")
def _study_runs(sb):
    path = _yaml(sb / "s.yaml", study(sb, runs=10**9))
    return ["montecarlo", path, "--out", str(sb / "out")], 2, r"AUVBENCH_MAX"


@case("bounds", "study-sweep-section-huge")
def _study_sweep(sb):
    path = _yaml(sb / "s.yaml", study(sb, sweep={"current.scale": [0.5, 2.0, 10**8]}))
    return ["sweep", path, "--out", str(sb / "out")], 2, r"AUVBENCH_MAX"


def _dup(sb, kind):
    if kind == "scenario":
        text = (ROOT / "case2.yaml").read_text() + "dt: 0.02\n"
        return run_file(sb, str(_write(sb / "dup.yaml", text)))
    if kind == "method":
        text = (ROOT / "methods" / "ndo-absc.yaml").read_text() + "description: again\n"
        return ["run", "case2", "-m", str(_write(sb / "dup.yaml", text)), "--out", str(sb / "out")]
    text = (ROOT / "studies" / "robustness-case2.yaml").read_text() + "runs: 3\n"
    return ["montecarlo", str(_write(sb / "dup.yaml", text)), "--out", str(sb / "out")]


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


for _kind in ("scenario", "method", "study"):

    @case("bounds", f"duplicate-key-{_kind}")
    def _dup_key(sb, _kind=_kind):
        return _dup(sb, _kind), 2, r"dup.yaml: .*duplicate key"

    @case("bounds", f"not-utf8-{_kind}")
    def _latin(sb, _kind=_kind):
        argv = _dup(sb, _kind)
        path = sb / "dup.yaml"
        path.write_bytes(path.read_bytes().replace(b"\n", "\n# caf\xe9\n".encode("latin-1"), 1))
        return argv, 2, r"dup.yaml: not UTF-8 text \(byte 0x[0-9a-f]{2} at offset \d+\)"


@case("bounds", "not-utf8-vehicle")
def _latin_vehicle(sb):
    (sb / "v.yaml").write_bytes((ROOT / "vehicles" / "table1.yaml").read_bytes() + b"# \xff\xfe\n")
    path = _yaml(sb / "s.yaml", scenario(vehicle=str(sb / "v.yaml")))
    return run_file(sb, path), 2, r"not UTF-8 text"


@case("bounds", "binary-scenario")
def _binary(sb):
    (sb / "b.yaml").write_bytes(bytes(range(256)))
    return run_file(sb, str(sb / "b.yaml")), 2, r"b.yaml: not UTF-8"


# ------------------------------------------------------------------------------ physics

_VEHICLE_BAD = [
    ("m-zero", {"m": 0.0}, r"m: expected"),
    ("m-negative", {"m": -33.68}, r"m: expected"),
    ("I_yy-negative", {"I_yy": -3.54}, r"I_yy: expected"),
    ("I_zz-zero", {"I_zz": 0.0}, r"I_zz: expected"),
    ("L-zero", {"L": 0.0}, r"L: expected"),
    ("effective-surge-mass", {"X_udot": 40.0}, r"m - X_udot"),
    ("effective-sway-mass", {"Y_vdot": 40.0}, r"m - Y_vdot"),
    ("effective-pitch-inertia", {"M_qdot": 10.0}, r"I_yy - M_qdot"),
    ("damping-X_u-sign", {"X_u": 8.105}, r"X_u: expected .*<= 0"),
    ("damping-N_rr-sign", {"N_rr": 94.0}, r"N_rr: expected .*<= 0"),
    ("damping-M_q-sign", {"M_q": 42.6}, r"M_q: expected .*<= 0"),
    ("weight-negative", {"G": -347.9}, r"G: expected"),
]
for _id, _change, _regex in _VEHICLE_BAD:

    @case("physics", f"vehicle-{_id}")
    def _veh(sb, _change=_change, _regex=_regex):
        _yaml(sb / "v.yaml", vehicle(**_change))
        path = _yaml(sb / "s.yaml", scenario(vehicle=str(sb / "v.yaml")))
        return run_file(sb, path), 2, _regex


for _id, _plant, _regex in [
    ("scale-m-zero", {"scale": {"m": 0.0}}, r"plant.*m"),
    ("scale-negative", {"scale": {"I_zz": -1.0}}, r"plant.*I_zz"),
    ("set-damping-sign", {"set": {"N_r": 10.0}}, r"plant.*N_r"),
    ("set-mass-negative", {"set": {"m": -1.0}}, r"plant.*m"),
]:

    @case("physics", f"plant-{_id}")
    def _plant_bad(sb, _plant=_plant, _regex=_regex):
        path = _yaml(sb / "s.yaml", scenario(plant=_plant))
        return run_file(sb, path), 2, _regex


@case("physics", "set-plant-scale-zero")
def _set_plant(sb):
    return [*RUN, "--set", "case2.plant.scale.m=0.0", "--out", str(sb / "out")], 2, r"plant"


@case("physics", "nan-in-waypoints")
def _nan_wp(sb):
    text = (ROOT / "waypoints-case1.yaml").read_text().replace("[0.0, 0.0, 0.0]", "[.nan, 0.0, 0.0]", 1)
    path = _write(sb / "wp.yaml", text)
    return run_file(sb, str(path)), 2, r"path.points"


@case("physics", "inf-in-waypoints")
def _inf_wp(sb):
    text = (ROOT / "waypoints-case1.yaml").read_text().replace("[0.0, 0.0, 0.0]", "[0.0, .inf, 0.0]", 1)
    path = _write(sb / "wp.yaml", text)
    return run_file(sb, str(path)), 2, r"path.points"


for _key, _value in [("initial.psi", ".nan"), ("dt", ".inf"), ("duration", ".nan"), ("path.amplitude", ".inf")]:

    @case("physics", f"set-nonfinite-{_key}")
    def _set_nan(sb, _key=_key, _value=_value):
        argv = ["run", "case2", "-m", "ndo-absc", "--set", f"case2.{_key}={_value}", "--out", str(sb / "out")]
        return argv, 2, r"finite|number"


for _key in ("guidance.k_alpha", "controller.k_u", "controller.h_1"):

    @case("physics", f"set-nan-gain-{_key}")
    def _set_gain(sb, _key=_key):
        argv = ["run", "case2", "-m", "ndo-absc", "--set", f"ndo-absc.{_key}=.nan", "--out", str(sb / "out")]
        return argv, 2, r"finite|number"


@case("physics", "study-draws-can-make-mass-negative")
def _draw_neg(sb):
    data = study(sb)
    data["draws"]["plant"] = {"scale": {"uniform": [-0.5, 1.5]}}
    return ["montecarlo", _yaml(sb / "s.yaml", data), "--out", str(sb / "out")], 2, r"draws.plant.scale"


@case("physics", "study-draws-normal-unbounded")
def _draw_normal(sb):
    data = study(sb)
    data["draws"]["plant"] = {"scale": {"normal": [1.0, 0.5]}}
    return ["montecarlo", _yaml(sb / "s.yaml", data), "--out", str(sb / "out")], 2, r"draws.plant.scale"


@case("physics", "sweep-plant-scale-to-zero")
def _sweep_zero(sb):
    argv = ["sweep", _yaml(sb / "s.yaml", study(sb)), "--param", "plant.scale=0:1:3", "--out", str(sb / "out")]
    return argv, 2, r"plant.scale"


@case("physics", "sweep-plant-scale-negative-section")
def _sweep_neg(sb):
    path = _yaml(sb / "s.yaml", study(sb, sweep={"plant.scale": [-1.0, 1.0, 3]}))
    return ["sweep", path, "--out", str(sb / "out")], 2, r"plant.scale"


# ------------------------------------------------------------------------------ realism


def realistic(**changes) -> dict:
    data = yaml.safe_load((ROOT / "realistic-case2.yaml").read_text())
    data.update(duration=2.0, vehicle=str(ROOT / "vehicles" / "table1.yaml"))
    data.update(changes)
    return data


def _run_realistic(sb: Path, data: dict) -> list[str]:
    return run_file(sb, _yaml(sb / "r.yaml", data))


@case("realism", "sweep-authority-of-ideal-actuators")
def _sweep_ideal_fins(sb):
    path = _yaml(sb / "s.yaml", study(sb, sweep={"actuators.scale": [0.5, 2.0, 2]}))
    return ["sweep", path, "--out", str(sb / "out")], 2, r"actuators.scale: the study's scenario has ideal actuators"


@case("realism", "sweep-authority-to-zero")
def _sweep_fins_zero(sb):
    data = study(sb, sweep={"actuators.scale": [0.0, 2.0, 2]})
    data["scenario"] = _yaml(sb / "r.yaml", realistic())
    path = _yaml(sb / "s.yaml", data)
    return ["sweep", path, "--out", str(sb / "out")], 2, r"actuators.scale: expected factors > 0, got 0"


@case("realism", "sweep-noise-without-sensors")
def _sweep_no_sensors(sb):
    path = _yaml(sb / "s.yaml", study(sb, sweep={"sensors.scale": [0.0, 2.0, 2]}))
    return ["sweep", path, "--out", str(sb / "out")], 2, r"sensors.scale: the study's scenario has no `sensors:`"


@case("realism", "sweep-noise-negative")
def _sweep_noise_negative(sb):
    data = study(sb, sweep={"sensors.scale": [-1.0, 2.0, 2]})
    data["scenario"] = _yaml(sb / "r.yaml", realistic())
    path = _yaml(sb / "s.yaml", data)
    return ["sweep", path, "--out", str(sb / "out")], 2, r"sensors.scale: expected factors >= 0, got -1"


@case("realism", "control-rate-not-dividing")
def _rate(sb):
    return _run_realistic(sb, realistic(control={"rate_hz": 30.0})), 2, r"control.rate_hz: expected a rate that divides"


@case("realism", "sensor-sigma-negative")
def _sigma(sb):
    data = realistic()
    data["sensors"]["depth"] = {"sigma": -0.1}
    return _run_realistic(sb, data), 2, r"sensors.depth.sigma"


@case("realism", "sensor-unknown-group")
def _group(sb):
    data = realistic()
    data["sensors"]["gps"] = {"sigma": 1.0}
    return _run_realistic(sb, data), 2, r"sensors.gps"


@case("realism", "vehicle-without-actuators")
def _no_fins(sb):
    v = vehicle()
    del v["actuators"]
    data = realistic(vehicle=_yaml(sb / "v.yaml", v))
    return _run_realistic(sb, data), 2, r"actuators: 'vehicle' needs a vehicle file with an `actuators:` section"


@case("realism", "fin-limit-negative")
def _fin_limit(sb):
    v = vehicle()
    v["actuators"]["rudder"]["max_deg"] = -15.0
    data = realistic(vehicle=_yaml(sb / "v.yaml", v))
    return _run_realistic(sb, data), 2, r"rudder.max_deg"


@case("realism", "propeller-unknown-key")
def _prop_key(sb):
    v = vehicle()
    v["actuators"]["propeller"]["max_rmp"] = 1525.0
    data = realistic(vehicle=_yaml(sb / "v.yaml", v))
    return _run_realistic(sb, data), 2, r"propeller.max_rmp"


@case("realism", "remus-with-ideal-actuators")
def _remus_ideal(sb):
    data = realistic(vehicle="remus100", actuators="ideal")
    return _run_realistic(sb, data), 2, r"actuators: a remus100 vehicle has only its own propeller and fins"


@case("realism", "remus-plant-perturbation")
def _remus_plant(sb):
    data = realistic(vehicle="remus100", plant={"scale": {"m": 1.1}})
    return _run_realistic(sb, data), 2, r"plant: perturbations of the Table 1 entries apply to table1 vehicles only"


@case("realism", "remus-study-plant-draws")
def _remus_draws(sb):
    data = study(sb)
    data["scenario"] = _yaml(sb / "r.yaml", realistic(vehicle="remus100"))
    return ["montecarlo", _yaml(sb / "s.yaml", data), "--out", str(sb / "out")], 2, r"draws.plant: perturbs"


@case("realism", "remus-hull-unknown-key")
def _remus_hull(sb):
    v = yaml.safe_load((ROOT / "vehicles" / "remus100.yaml").read_text())
    v["hull"]["diameter"] = 0.19
    data = realistic(vehicle=_yaml(sb / "v.yaml", v))
    return _run_realistic(sb, data), 2, r"hull.diameter"


@case("realism", "remus-hull-negative-length")
def _remus_length(sb):
    v = yaml.safe_load((ROOT / "vehicles" / "remus100.yaml").read_text())
    v["hull"]["L"] = -1.6
    data = realistic(vehicle=_yaml(sb / "v.yaml", v))
    return _run_realistic(sb, data), 2, r"hull.L"


@case("realism", "open-loop-commands-on-ideal-actuators")
def _commands_ideal(sb):
    m = {
        "description": "x",
        "guidance": {"type": "none"},
        "controller": {"type": "open-loop", "commands": {"rpm": 900}},
    }
    argv = ["run", "case2", "-m", _yaml(sb / "m.yaml", m), "--set", "case2.duration=1.0", "--out", str(sb / "out")]
    return argv, 2, r"controller.commands: rpm and fin commands need a scenario with `actuators: vehicle`"


@case("realism", "open-loop-thrust-and-commands")
def _thrust_and_commands(sb):
    m = {"description": "x", "guidance": {"type": "none"},
         "controller": {"type": "open-loop", "thrust": {"X": 10.0}, "commands": {"rpm": 900}}}  # fmt: skip
    return ["run", "remus-open-loop", "-m", _yaml(sb / "m.yaml", m), "--out", str(sb / "out")], 2, r"one of `thrust`"


# ------------------------------------------------------------------------------ damaged results


def _first_run(sb: Path) -> Path:
    return sb / "results" / "case2" / "ndo-absc"


_DAMAGE = {
    "metrics-empty-list": ("metrics.json", b"[]"),
    "metrics-empty-object": ("metrics.json", b"{}"),
    "metrics-binary": ("metrics.json", bytes(range(256))),
    "metrics-truncated": ("metrics.json", None),
    "metrics-empty-file": ("metrics.json", b""),
    "manifest-empty-list": ("manifest.json", b"[]"),
    "manifest-empty-object": ("manifest.json", b"{}"),
    "manifest-binary": ("manifest.json", bytes(range(256))),
    "manifest-empty-file": ("manifest.json", b""),
    "trajectory-empty": ("trajectory.csv", b""),
    "trajectory-header-only": ("trajectory.csv", "header"),
    "trajectory-binary": ("trajectory.csv", bytes(range(256)) * 4),
    "trajectory-truncated-mid-row": ("trajectory.csv", "mid-row"),
    "trajectory-truncated-at-row": ("trajectory.csv", "at-row"),
    "trajectory-foreign-columns": ("trajectory.csv", "foreign"),
}


def _damage(sb: Path, name: str, how) -> None:
    path = _first_run(sb) / name
    raw = path.read_bytes()
    if how is None:
        data = raw[: len(raw) // 2]
    elif how == "header":
        data = raw.split(b"\n", 1)[0] + b"\n"
    elif how == "mid-row":
        data = raw[: len(raw) - 37]
    elif how == "at-row":
        lines = raw.split(b"\n")
        data = b"\n".join(lines[: len(lines) // 2]) + b"\n"
    elif how == "foreign":
        data = b"a,b,c\n1,2,3\n"
    else:
        data = how
    path.write_bytes(data)


for _id, (_file, _how) in _DAMAGE.items():
    for _cmd in ("table", "plot", "report"):

        @case("damaged-results", f"{_cmd}-{_id}", needs_results=True)
        def _damaged(sb, _file=_file, _how=_how, _cmd=_cmd):
            _damage(sb, _file, _how)
            argv = [_cmd, *(["case2"] if _cmd == "plot" else []), "--out", str(sb / "results")]
            return argv, 2, rf"{_file}.*auvbench run case2 --method ndo-absc"


@case("damaged-results", "mixed-config-hashes", needs_results=True)
def _mixed(sb):
    folder = _first_run(sb)
    other = sb / "results" / "case2" / "alos-bs" / "manifest.json"
    shutil.copy(other, folder / "manifest.json")
    return ["table", "--out", str(sb / "results")], 2, r"config hash"


@case("damaged-results", "report-mixed-config-hashes", needs_results=True)
def _mixed_report(sb):
    folder = _first_run(sb)
    metrics = json.loads((folder / "metrics.json").read_text())
    metrics["config_hash"] = "0" * 64
    (folder / "metrics.json").write_text(json.dumps(metrics))
    return ["report", "--out", str(sb / "results")], 2, r"config hash"


# ------------------------------------------------------------------------------ option values

_OPTION_BAD = [
    ("run-jobs-0", [*RUN, "--jobs", "0"], r"--jobs: expected an integer >= 1, got 0"),
    ("run-jobs-negative", [*RUN, "--jobs", "-3"], r"--jobs: expected an integer >= 1"),
    ("run-jobs-text", [*RUN, "--jobs", "many"], r"--jobs"),
    ("montecarlo-n-negative", ["montecarlo", "robustness-case2", "--n", "-5"], r"--n: expected an integer >= 1"),
    ("montecarlo-n-zero", ["montecarlo", "robustness-case2", "--n", "0"], r"--n: expected an integer >= 1"),
    ("montecarlo-seed-negative", ["montecarlo", "robustness-case2", "--seed", "-1"], r"--seed: expected"),
    ("montecarlo-jobs-0", ["montecarlo", "robustness-case2", "--jobs", "0"], r"--jobs: expected"),
    (
        "montecarlo-engine-unknown",
        ["montecarlo", "robustness-case2", "--engine", "gpu"],
        r"--engine: expected one of auto, scalar, lanes, got 'gpu'",
    ),
    ("sweep-engine-unknown", ["sweep", "sweep-current-case2", "--engine", "fast"], r"--engine: expected one of"),
    ("suite-engine-unknown", ["suite", "quick", "--engine", "LANES"], r"--engine: expected one of"),
    (
        "tune-engine-unknown",
        ["tune", "ndo-absc", "--study", "tuning-case2", "--budget", "64", "--engine", "simd"],
        r"--engine: expected one of auto, scalar, lanes, got 'simd'",
    ),
    ("calibrate-engine-unknown", ["calibrate", "ndo-absc", "--engine", "vector"], r"--engine: expected one of"),
    ("sweep-n-zero", ["sweep", "sweep-current-case2", "--n", "0"], r"--n: expected"),
    ("sweep-seed-negative", ["sweep", "sweep-current-case2", "--seed", "-2"], r"--seed: expected"),
    ("sweep-param-bad", ["sweep", "sweep-current-case2", "--param", "current.scale=1:2"], r"NAME=LO:HI:N"),
    ("tune-budget-0", ["tune", "ndo-absc", "--study", "tuning-case2", "--budget", "0"], r"--budget: expected"),
    (
        "tune-seed-negative",
        ["tune", "ndo-absc", "--study", "tuning-case2", "--budget", "64", "--seed", "-1"],
        r"--seed: expected",
    ),
    (
        "tune-heldout-negative",
        ["tune", "ndo-absc", "--study", "tuning-case2", "--budget", "64", "--heldout", "-1"],
        r"--heldout: expected",
    ),
    (
        "tune-train-zero",
        ["tune", "ndo-absc", "--study", "tuning-case2", "--budget", "64", "--train", "0"],
        r"--train: expected",
    ),
    (
        "tune-jobs-0",
        ["tune", "ndo-absc", "--study", "tuning-case2", "--budget", "64", "--jobs", "0"],
        r"--jobs: expected",
    ),
    (
        "tune-heldout-seed-negative",
        ["tune", "ndo-absc", "--study", "tuning-case2", "--budget", "64", "--heldout-seed", "-4"],
        r"--heldout-seed: expected",
    ),
    (
        "tune-budget-below-a-generation",
        ["tune", "ndo-absc", "--study", "tuning-case2", "--budget", "5"],
        r"below one generation",
    ),
    ("calibrate-budget-0", ["calibrate", "ndo-absc", "--budget", "0"], r"--budget: expected"),
    ("calibrate-frame-bad", ["calibrate", "ndo-absc", "--frame", "paper"], r"variants.frame"),
    ("calibrate-window-negative", ["calibrate", "ndo-absc", "--window-start", "-5"], r"window_start"),
    ("calibrate-jobs-0", ["calibrate", "ndo-absc", "--jobs", "0"], r"--jobs: expected"),
    ("run-empty-case", ["run", "", "-m", "ndo-absc"], r"no case"),
    ("run-comma-method", ["run", "case2", "--method", ","], r"no method"),
    ("run-empty-method", ["run", "case2", "--method", ""], r"no method"),
    ("run-comma-case", ["run", ",", "-m", "ndo-absc"], r"no case"),
    ("plot-empty-case", ["plot", ""], r"no case|no stored"),
    ("tune-comma-method", ["tune", ",", "--study", "tuning-case2", "--budget", "64"], r"no method"),
    ("calibrate-empty-cases", ["calibrate", "ndo-absc", "--cases", ","], r"--cases"),
    ("calibrate-one-case", ["calibrate", "ndo-absc", "--cases", "case1"], r"--cases"),
    ("table-format-html", ["table", "--format", "html"], r"--format: expected one of markdown, csv, latex"),
    ("plot-format-jpg", ["plot", "case2", "--format", "jpg"], r"--format: expected png, pdf or svg"),
    (
        "scheduler-not-a-url",
        ["montecarlo", "robustness-case2", "--n", "1", "--scheduler", "notaurl"],
        r"--scheduler notaurl: expected",
    ),
    (
        "scheduler-ftp",
        ["montecarlo", "robustness-case2", "--n", "1", "--scheduler", "ftp://127.0.0.1:21"],
        r"--scheduler ftp://127.0.0.1:21: expected",
    ),
    (
        "scheduler-refused",
        ["montecarlo", "robustness-case2", "--n", "1", "--scheduler", "tcp://127.0.0.1:9"],
        r"tcp://127.0.0.1:9: ",
    ),
    (
        "scheduler-bad-port",
        ["montecarlo", "robustness-case2", "--n", "1", "--scheduler", "tcp://127.0.0.1:99999"],
        r"--scheduler",
    ),
    (
        "connect-timeout-zero",
        ["montecarlo", "robustness-case2", "--n", "1", "--scheduler", "tcp://127.0.0.1:9", "--connect-timeout", "0"],
        r"--connect-timeout: expected",
    ),
    ("set-without-value", [*RUN, "--set", "ndo-absc.guidance.k_alpha"], r"--set"),
    ("set-unknown-target", [*RUN, "--set", "case1.dt=0.02"], r"not a selected case or method"),
    ("set-into-a-list", [*RUN, "--set", "case2.initial.x.y=1"], r"--set|initial"),
    ("unknown-study", ["montecarlo", "robustnes-case2"], r"did you mean 'robustness-case2'"),
    ("unknown-vehicle", ["run", "case2", "-m", "ndo-absc", "--set", "case2.vehicle=table9"], r"unknown vehicle"),
]
for _id, _argv, _regex in _OPTION_BAD:

    @case("options", _id)
    def _opt(sb, _argv=_argv, _regex=_regex):
        return [*_argv, "--out", str(sb / "out")], 2, _regex


# ------------------------------------------------------------------------------ plugins

_LAWS = {
    "exit-at-import": ("import sys\nsys.exit(0)\n", r"SystemExit"),
    "exit-1-at-import": ("raise SystemExit(1)\n", r"SystemExit"),
    "raise-at-import": ("raise RuntimeError('broken plugin')\n", r"RuntimeError: broken plugin"),
    "syntax-error": ("def make(:\n", r"SyntaxError"),
    "keyboard-interrupt-at-import": ("raise ImportError('no numpy here')\n", r"ImportError"),
    "factory-exits": ("def make(p, v):\n    raise SystemExit(3)\n", r"factory"),
    "factory-raises": ("def make(p, v):\n    raise ValueError('bad gains')\n", r"factory failed: ValueError"),
    "factory-returns-none": ("def make(p, v):\n    return None\n", r"callable law"),
    "law-raises": (
        "def make(p, v):\n    def law(t, x, s, z):\n        raise KeyError('q')\n    return law\n",
        r"the law raised KeyError",
    ),
    "law-exits": (
        "def make(p, v):\n    def law(t, x, s, z):\n        raise SystemExit(0)\n    return law\n",
        r"the law raised SystemExit",
    ),
    "law-returns-strings": (
        "def make(p, v):\n    def law(t, x, s, z):\n        return 'a', 'b', 'c', ()\n    return law\n",
        r"non-number|not a number",
    ),
    "law-returns-none": (
        "def make(p, v):\n    def law(t, x, s, z):\n        return None\n    return law\n",
        r"must return \(X, M, N, dz\)",
    ),
    "law-returns-three": (
        "def make(p, v):\n    def law(t, x, s, z):\n        return 1.0, 2.0, 3.0\n    return law\n",
        r"must return \(X, M, N, dz\)",
    ),
    "law-wrong-dz": (
        "def make(p, v):\n    def law(t, x, s, z):\n        return 1.0, 0.0, 0.0, (1.0,)\n    return law\n",
        r"state derivatives",
    ),
    "law-dz-strings": (
        "class L:\n    state_names = ('a',)\n    def initial_state(self, s):\n        return [0.0]\n"
        "    def __call__(self, t, x, s, z):\n        return 1.0, 0.0, 0.0, ('x',)\n"
        "def make(p, v):\n    return L()\n",
        r"non-number|not a number",
    ),
    "initial-state-wrong": (
        "class L:\n    state_names = ('a', 'b')\n    def initial_state(self, s):\n"
        "        return [0.0]\n    def __call__(self, t, x, s, z):\n"
        "        return 0.0, 0.0, 0.0, (0.0, 0.0)\ndef make(p, v):\n    return L()\n",
        r"initial_state",
    ),
    "state-names-not-strings": (
        "class L:\n    state_names = (1, 2)\n    def __call__(self, t, x, s, z):\n"
        "        return 0.0, 0.0, 0.0, ()\ndef make(p, v):\n    return L()\n",
        r"state_names",
    ),
    "no-factory": ("x = 1\n", r"has no callable 'make'"),
}
for _id, (_source, _regex) in _LAWS.items():

    @case("plugins", _id)
    def _plugin(sb, _id=_id, _source=_source, _regex=_regex):
        module = "law_" + _id.replace("-", "_")
        (sb / f"{module}.py").write_text(_source)
        data = {
            "description": "a user law",
            "name": "mylaw",
            "guidance": {"type": "los"},
            "controller": {"type": "python", "entry": f"{module}:make"},
        }
        path = _yaml(sb / "mylaw.yaml", data)
        return ["run", "case2", "-m", path, "--set", "case2.duration=1.0", "--out", str(sb / "out")], 2, _regex


def _law_file(sb: Path, module: str, source: str) -> str:
    """A user law's module in the sandbox and its method file (mylaw.yaml, LOS guidance)."""
    (sb / f"{module}.py").write_text(source)
    data = {
        "description": "a user law",
        "name": "mylaw",
        "guidance": {"type": "los"},
        "controller": {"type": "python", "entry": f"{module}:make"},
    }
    return _yaml(sb / "mylaw.yaml", data)


@case("plugins", "study-with-raising-law")
def _plugin_study(sb):
    m = _law_file(sb, "law_bad_study", "def make(p, v):\n    raise ValueError('no')\n")
    path = _yaml(sb / "s.yaml", study(sb, methods=[m, "ndo-absc"]))
    return ["montecarlo", path, "--out", str(sb / "out")], 2, r"factory failed"


# ------------------------------------------------------------------------------ files and keys


@case("files", "scenario-is-a-folder")
def _folder(sb):
    (sb / "d.yaml").mkdir()
    return run_file(sb, str(sb / "d.yaml")), 2, r"d.yaml"


@case("files", "scenario-empty-file")
def _empty(sb):
    (sb / "e.yaml").write_text("")
    return run_file(sb, str(sb / "e.yaml")), 2, r"e.yaml: expected a mapping"


@case("files", "scenario-a-list")
def _list(sb):
    (sb / "l.yaml").write_text("- 1\n- 2\n")
    return run_file(sb, str(sb / "l.yaml")), 2, r"l.yaml: expected a mapping"


@case("files", "python-tag")
def _pytag(sb):
    (sb / "p.yaml").write_text("description: !!python/object/apply:os.system ['touch pwned']\n")
    return run_file(sb, str(sb / "p.yaml")), 2, r"p.yaml: not valid YAML"


@case("files", "tabs-in-yaml")
def _tabs(sb):
    (sb / "t.yaml").write_text("description: x\n\tdt: 0.01\n")
    return run_file(sb, str(sb / "t.yaml")), 2, r"t.yaml: not valid YAML"


@case("files", "vehicle-unknown-key")
def _veh_key(sb):
    _yaml(sb / "v.yaml", vehicle(mass=3.0))
    path = _yaml(sb / "s.yaml", scenario(vehicle=str(sb / "v.yaml")))
    return run_file(sb, path), 2, r"v.yaml: mass: unknown key"


@case("files", "study-scenario-missing")
def _study_missing(sb):
    data = study(sb, scenario=str(sb / "nowhere.yaml"))
    return ["montecarlo", _yaml(sb / "s.yaml", data), "--out", str(sb / "out")], 2, r"no such scenario file"


@case("files", "method-search-bound-order")
def _search(sb):
    data = method()
    data["search"]["k_alpha"]["bounds"] = [5.0, 0.05]
    return ["run", "case2", "-m", _yaml(sb / "m.yaml", data), "--out", str(sb / "out")], 2, r"search.k_alpha.bounds"


@case("files", "waypoints-two-points")
def _wp2(sb):
    data = yaml.safe_load((ROOT / "waypoints-case1.yaml").read_text())
    data["path"]["points"] = [[0, 0, 0], [1, 1, 1]]
    return run_file(sb, _yaml(sb / "w.yaml", data)), 2, r"path.points"


@case("files", "schedule-start-order")
def _order(sb):
    data = scenario()
    data["current"]["u"][2]["start"] = 50.0
    return run_file(sb, _yaml(sb / "s.yaml", data)), 2, r"increasing order"


# ------------------------------------------------------------------------------------------ suites


def suite_file(sb: Path, **changes) -> str:
    _yaml(sb / "short.yaml", scenario())
    family = {"name": "short", "group": "paper", "scenario": str(sb / "short.yaml"), "runs": 2}
    data = {"description": "x", "seed": 1, "families": [family]}
    data.update(changes)
    return _yaml(sb / "mysuite.yaml", data)


@case("suites", "unknown-key")
def _suite_key(sb):
    return ["suite", suite_file(sb, colour="red"), "--out", str(sb / "out")], 2, r"mysuite.yaml: colour: unknown key"


@case("suites", "family-twice")
def _suite_twice(sb):
    fam = {"name": "a", "group": "g", "scenario": "case2", "runs": 1}
    cmd = ["suite", suite_file(sb, families=[fam, fam]), "--out", str(sb / "out")]
    return cmd, 2, r"families\[1\]: name: the family 'a' is listed twice"


@case("suites", "family-scenario-missing")
def _suite_scenario(sb):
    fam = {"name": "a", "group": "g", "scenario": str(sb / "nowhere.yaml"), "runs": 1}
    cmd = ["suite", suite_file(sb, families=[fam]), "--out", str(sb / "out")]
    return cmd, 2, r"families\[0\] \(a\): scenario: .*no such scenario file"


@case("suites", "unknown-baseline")
def _suite_baseline(sb):
    cmd = ["suite", suite_file(sb, baselines=["nope"]), "--out", str(sb / "out")]
    return cmd, 2, r"baselines: unknown method 'nope'"


@case("suites", "family-name-a-path")
def _suite_name(sb):
    fam = {"name": "../escape", "group": "g", "scenario": "case2", "runs": 1}
    return ["suite", suite_file(sb, families=[fam]), "--out", str(sb / "out")], 2, r"families\[0\]: name: expected"


@case("suites", "runs-past-the-limit")
def _suite_runs(sb):
    return ["suite", suite_file(sb), "--n", "1000000000", "--out", str(sb / "out")], 2, r"runs \(or --n\)"


@case("suites", "no-suite")
def _suite_none(sb):
    return ["suite", "--out", str(sb / "out")], 2, r"expected a suite"


@case("suites", "compare-not-a-scoreboard")
def _suite_cmp(sb):
    (sb / "a.json").write_text(json.dumps({"rows": []}))
    return ["suite", "--compare", str(sb / "a.json"), str(sb / "a.json")], 2, r"a.json: not a scoreboard"


@case("suites", "compare-not-json")
def _suite_cmp_text(sb):
    (sb / "a.json").write_text("{")
    return ["suite", "--compare", str(sb / "a.json"), str(sb / "a.json")], 2, r"not a scoreboard \(not JSON"


@case("suites", "compare-missing")
def _suite_cmp_missing(sb):
    return ["suite", "--compare", str(sb / "a.json"), str(sb / "b.json")], 2, r"a.json: cannot read"


@case("suites", "compare-damaged")
def _suite_cmp_damaged(sb):
    (sb / "a.json").write_text(json.dumps({"schema": "auvbench-scoreboard/1", "rows": 3}))
    return ["suite", "--compare", str(sb / "a.json"), str(sb / "a.json")], 2, r"a.json: not a scoreboard: .*no "


# ---------------------------------------------------------------------------------- anti-windup (issue 24)


def _alos_method(sb: Path, **guidance) -> str:
    data = method("ndo-absc")
    data["guidance"] = {**data["guidance"], **guidance}
    return _yaml(sb / "m.yaml", data)


@case("antiwindup", "leakage-negative")
def _leak_negative(sb):
    path = _alos_method(sb, leakage=-0.1)
    return ["run", "case2", "-m", path, "--out", str(sb / "out")], 2, r"guidance.leakage"


@case("antiwindup", "leakage-not-a-number")
def _leak_text(sb):
    path = _alos_method(sb, leakage="some")
    return ["run", "case2", "-m", path, "--out", str(sb / "out")], 2, r"guidance.leakage"


@case("antiwindup", "freeze-not-a-bool")
def _freeze_text(sb):
    path = _alos_method(sb, freeze_on_saturation="sometimes")
    return ["run", "case2", "-m", path, "--out", str(sb / "out")], 2, r"guidance.freeze_on_saturation"


@case("antiwindup", "leakage-on-los")
def _leak_los(sb):
    data = method("los-ndobs")
    data["guidance"] = {**data["guidance"], "leakage": 0.1}
    path = _yaml(sb / "m.yaml", data)
    return ["run", "case2", "-m", path, "--out", str(sb / "out")], 2, r"leakage"


@case("antiwindup", "adaptation-scale-zero")
def _adapt_zero(sb):
    path = _yaml(sb / "s.yaml", study(sb, sweep={"guidance.adaptation_scale": [0.0, 2.0, 2]}))
    return ["sweep", path, "--out", str(sb / "out")], 2, r"guidance.adaptation_scale: expected factors > 0, got 0"


@case("antiwindup", "adaptation-scale-negative-high-end")
def _adapt_negative(sb):
    path = _yaml(sb / "s.yaml", study(sb, sweep={"guidance.adaptation_scale": [1.0, -1.0, 2]}))
    return ["sweep", path, "--out", str(sb / "out")], 2, r"guidance.adaptation_scale: expected factors > 0"


@case("antiwindup", "adaptation-scale-without-alos")
def _adapt_no_alos(sb):
    data = study(sb, sweep={"guidance.adaptation_scale": [0.5, 2.0, 2]}, methods=["los-ndobs", "ilos-ndobs"])
    data["reference"] = "los-ndobs"
    path = _yaml(sb / "s.yaml", data)
    return ["sweep", path, "--out", str(sb / "out")], 2, r"no method of the study has an ALOS law"


@case("antiwindup", "adaptation-scale-param-zero")
def _adapt_param(sb):
    path = _yaml(sb / "s.yaml", study(sb))
    argv = ["sweep", path, "--param", "guidance.adaptation_scale=0:1:2", "--out", str(sb / "out")]
    return argv, 2, r"guidance.adaptation_scale: expected factors > 0"


# ---------------------------------------------------------------------------------- factors (issue 24)


@case("factors", "scenario-without-realism")
def _factors_ideal(sb):
    return (
        ["factors", "case2", "-m", "los-ndobs", "--out", str(sb / "out")],
        2,
        r"factors: the scenario needs all three",
    )


@case("factors", "scenario-without-sensors")
def _factors_no_sensors(sb):
    data = realistic()
    del data["sensors"]
    path = _yaml(sb / "r.yaml", data)
    return ["factors", path, "-m", "los-ndobs", "--out", str(sb / "out")], 2, r"it lacks sensors"


@case("factors", "python-law-under-sampling")
def _factors_python(sb):
    m = _law_file(sb, "law_ok_factors", "def make(p, v):\n    return lambda obs: (0.0, 0.0, 0.0)\n")
    path = _yaml(sb / "r.yaml", realistic())
    return ["factors", path, "-m", m, "--out", str(sb / "out")], 2, r"python controller runs under continuous control"


@case("factors", "unknown-method")
def _factors_method(sb):
    path = _yaml(sb / "r.yaml", realistic())
    return ["factors", path, "-m", "nope", "--out", str(sb / "out")], 2, r"unknown method 'nope'"


@case("factors", "jobs-zero")
def _factors_jobs(sb):
    path = _yaml(sb / "r.yaml", realistic())
    return ["factors", path, "-m", "los-ndobs", "--jobs", "0", "--out", str(sb / "out")], 2, r"--jobs"


@case("factors", "out-is-a-file")
def _factors_out(sb):
    (sb / "f").write_text("x")
    path = _yaml(sb / "r.yaml", realistic())
    return ["factors", path, "-m", "los-ndobs", "--out", str(sb / "f")], 2, r"--out"


from tests.trust import cases_third  # noqa: E402,F401,I001 - the third round's cases, registered in CASES
from tests.trust import cases_contenders  # noqa: E402,F401,I001 - the contenders' method files (issue 28)
from tests.trust import cases_policy  # noqa: E402,F401,I001 - the learned controller's files (issue 29)
