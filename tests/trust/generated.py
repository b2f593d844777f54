"""Generated hostile input: every field of every bundled file kind, mutated, and the promise checked.

A *mutation* replaces one field of one bundled document (a scenario, method, vehicle, study or suite YAML
file, a scoreboard, a run's metrics.json or manifest.json) by a hostile value — a wrong type, NaN, +-inf,
0, a negative, a huge or tiny number, an empty value, a very long string — or deletes it, or adds an
unknown key beside it. The command that reads that kind of file then runs in-process on the mutated copy,
in a sandbox folder, and must keep the promise of the README:

- exit 0 or 1 with results written, or exit 2 with exactly one line on stderr starting with "error:" and
  nothing written (inside or outside --out);
- never a traceback, never a run past ``TIMEOUT_S`` seconds, never a peak memory more than ``MEMORY_GB`` above
  the process's, never a write outside --out.

:func:`cases` enumerates every (document, field, mutation); tests/trust/test_generated.py draws from them
with hypothesis (and from hypothesis's own values), and ``python -m tests.trust.measure`` counts a
deterministic sample of them beside the listed cases.
"""

from __future__ import annotations

import copy
import json
import math
import multiprocessing
import resource
import shutil
import signal
import sys
import tempfile
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parents[2] / "scenarios"
BOARD = Path(__file__).resolve().parents[2] / "results" / "suites" / "standard" / "scoreboard.json"
TIMEOUT_S = 30
MEMORY_GB = 2.0
DURATION = 1.0  # s: every mutated scenario is this short, unless its duration is the mutated field
DELETE = object()  # the mutation that removes the field

#: The hostile values, by name (a function of the field's current value).
MUTATIONS: dict[str, Callable[[Any], Any]] = {
    "wrong-type": lambda v: "x" if not isinstance(v, str) else [v],
    "nan": lambda v: math.nan,
    "inf": lambda v: math.inf,
    "-inf": lambda v: -math.inf,
    "zero": lambda v: 0,
    "negative": lambda v: -1.0,
    "huge": lambda v: 1e300,
    "huge-int": lambda v: 10**30,
    "tiny": lambda v: 1e-300,
    "empty": lambda v: "" if isinstance(v, str) else {} if isinstance(v, dict) else [],
    "null": lambda v: None,
    "very-long": lambda v: "x" * 5000,
    "nested": lambda v: [[[v]]],
    "delete": lambda v: DELETE,
}
UNKNOWN_KEY = "unknown-key"  # a mutation of a mapping: an extra key beside its own
UNMUTATED = "unmutated"  # no mutation: the document as bundled (prime)


@dataclass(frozen=True)
class Document:
    """A bundled file kind: its base data (built in the sandbox), how it is written, the command reading it."""

    name: str
    base: Callable[[Path], Any]  # sandbox -> the document's data
    command: Callable[[Path, Path], list[str]]  # (sandbox, the written file) -> argv
    suffix: str = ".yaml"
    prepare: Callable[[Path], None] | None = None  # sandbox -> files the command needs besides the document


def _load(rel: str) -> Any:
    return yaml.safe_load((ROOT / rel).read_text())


def _short(rel: str) -> Callable[[Path], Any]:
    def base(_sb: Path) -> Any:
        data = _load(rel)
        data["duration"] = DURATION
        return data

    return base


def _write_yaml(path: Path, data: Any) -> None:
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True))


def _short_case2(sb: Path) -> Path:
    path = sb / "short.yaml"
    if not path.exists():
        _write_yaml(path, _short("case2.yaml")(sb))
    return path


def _run(scenario: str, method: str = "ndo-absc") -> Callable[[Path, Path], list[str]]:
    return lambda sb, f: ["run", scenario if scenario != "{}" else str(f), "-m", method, "--out", str(sb / "out")]


def _method_scenario(text: str) -> str:
    """Where a bundled method runs: open-loop fin commands on REMUS, a policy under sampled control, else case 2."""
    if "commands" in text:
        return "remus-open-loop"
    return "realistic-case2" if "type: policy" in text else "case2"


def _run_method(scenario: str) -> Callable[[Path, Path], list[str]]:
    return lambda sb, f: [
        "run",
        scenario,
        "-m",
        str(f),
        "--set",
        f"{scenario}.duration={DURATION}",
        "--out",
        str(sb / "out"),
    ]


def _vehicle_scenario(rel: str) -> Callable[[Path, Path], list[str]]:
    def command(sb: Path, f: Path) -> list[str]:
        data = _short(rel)(sb)
        data["vehicle"] = str(f)
        _write_yaml(sb / "with-vehicle.yaml", data)
        return ["run", str(sb / "with-vehicle.yaml"), "-m", "ndo-absc", "--out", str(sb / "out")]

    return command


def _study(rel: str, runs: int) -> Callable[[Path], Any]:
    def base(sb: Path) -> Any:
        data = _load(rel)
        scenario = _short(f"{data['scenario']}.yaml")(sb)
        _write_yaml(sb / "study-scenario.yaml", scenario)
        data.update(scenario=str(sb / "study-scenario.yaml"), runs=runs, chunk_size=runs)
        if "sweep" in data:
            data["sweep"] = {k: [v[0], v[1], 2] for k, v in data["sweep"].items()}
        return data

    return base


def _suite(sb: Path) -> Any:
    data = _load("suites/quick.yaml")
    data["families"] = data["families"][:2]
    for fam in data["families"]:
        fam.update(scenario=str(_short_case2(sb)), runs=1)
    return data


def _board(_sb: Path) -> Any:
    from tests.trust.cases_third import minimal_board

    return minimal_board()


def _compare(sb: Path, f: Path) -> list[str]:
    (sb / "valid.json").write_text(json.dumps(_board(sb)))
    return ["suite", "--compare", str(f), str(sb / "valid.json")]


def _finished_run(sb: Path) -> Path:
    """A finished short run of case 2 in <sandbox>/out (made once per sandbox, in-process)."""
    from typer.testing import CliRunner

    from auvbench.cli import app

    folder = sb / "out" / "case2" / "ndo-absc"
    if not folder.is_dir():
        res = CliRunner().invoke(
            app, ["run", "case2", "-m", "ndo-absc", "--set", "case2.duration=1.0", "--out", str(sb / "out")]
        )
        assert res.exit_code == 0, res.output
    return folder


def _run_record(name: str) -> Callable[[Path], Any]:
    return lambda sb: json.loads((_finished_run(sb) / name).read_text())


def _table(sb: Path, f: Path) -> list[str]:
    return ["table", "--out", str(sb / "out")]


DOCUMENTS: list[Document] = [
    Document("scenario:case2", _short("case2.yaml"), _run("{}")),
    Document("scenario:realistic-case2", _short("realistic-case2.yaml"), _run("{}")),
    Document("scenario:remus-case2", _short("remus-case2.yaml"), _run("{}")),
    Document("scenario:waypoints-case1", _short("waypoints-case1.yaml"), _run("{}")),
    Document("scenario:helix-dive", _short("helix-dive.yaml"), _run("{}")),
    Document("scenario:gauss-markov-case2", _short("gauss-markov-case2.yaml"), _run("{}")),
    *(
        Document(f"method:{p.stem}", (lambda _sb, p=p: yaml.safe_load(p.read_text())), _run_method(scenario))
        for p in sorted((ROOT / "methods").glob("*.yaml"))
        for scenario in [_method_scenario(p.read_text())]
    ),
    Document("vehicle:table1", lambda _sb: _load("vehicles/table1.yaml"), _vehicle_scenario("realistic-case2.yaml")),
    Document("vehicle:remus100", lambda _sb: _load("vehicles/remus100.yaml"), _vehicle_scenario("remus-case2.yaml")),
    Document(
        "study:robustness-case2",
        _study("studies/robustness-case2.yaml", 2),
        lambda sb, f: ["montecarlo", str(f), "--out", str(sb / "out")],
    ),
    Document(
        "study:authority-case2",
        _study("studies/authority-case2.yaml", 1),
        lambda sb, f: ["sweep", str(f), "--out", str(sb / "out")],
    ),
    Document("suite:quick", _suite, lambda sb, f: ["suite", str(f), "--out", str(sb / "out")]),
    Document("scoreboard", _board, _compare, ".json"),
    Document("results:metrics.json", _run_record("metrics.json"), _table, ".json"),
    Document("results:manifest.json", _run_record("manifest.json"), _table, ".json"),
]
BY_NAME = {d.name: d for d in DOCUMENTS}


def fields(data: Any, prefix: tuple = ()) -> list[tuple]:
    """The path (keys and indices) of every value of a document, containers included, the root excluded."""
    found = []
    items = data.items() if isinstance(data, dict) else enumerate(data) if isinstance(data, list) else ()
    for key, value in items:
        path = (*prefix, key)
        found.append(path)
        found.extend(fields(value, path))
    return found


def mutate(data: Any, path: tuple, mutation: str, value: Any = None) -> Any:
    """A copy of data with the field at path replaced by the mutation's value (or ``value``), or deleted."""
    out = copy.deepcopy(data)
    if mutation == UNMUTATED:
        return out
    parent = out
    for key in path[:-1]:
        parent = parent[key]
    key = path[-1]
    if mutation == UNKNOWN_KEY:
        target = parent[key]
        if isinstance(target, dict):
            target["no_such_key"] = 1.0
        else:
            parent[key] = {"no_such_key": 1.0}
        return out
    new = value if mutation == "value" else MUTATIONS[mutation](parent[key])
    if new is DELETE:
        del parent[key]
    else:
        parent[key] = new
    return out


def cases() -> list[tuple[str, tuple, str]]:
    """Every (document, field path, mutation) the generated set holds, in a fixed order."""
    out = []
    with _scratch() as sb:
        for doc in DOCUMENTS:
            data = doc.base(sb)
            for path in fields(data):
                out.extend((doc.name, path, m) for m in [*MUTATIONS, UNKNOWN_KEY])
    return out


class _scratch:  # noqa: N801 - a temporary folder as a context
    def __enter__(self) -> Path:
        self.path = Path(tempfile.mkdtemp(prefix="auvbench-gen-"))
        return self.path

    def __exit__(self, *exc) -> None:
        shutil.rmtree(self.path, ignore_errors=True)


_PRIMED: set[str] = set()


def prime(doc_name: str) -> list[str]:
    """Run a document's own command unmutated, once per process and without the alarm, before its first
    timed case: whatever that process has still to compile or to load from the compile cache (the scalar
    engine's loops, the lanes engine, a policy's network) is then done, and the 30 s of a case are its
    command's. What the unmutated document broke of the promise (empty when it held; then never again)."""
    if doc_name in _PRIMED:
        return []
    with _scratch() as sandbox:
        problems = check(doc_name, (), UNMUTATED, sandbox, timeout=0)
    if not problems:
        _PRIMED.add(doc_name)
    return problems


class Hang(BaseException):
    """A case still running after TIMEOUT_S (a BaseException, so no `except Exception` of the code hides it)."""


def _files(root: Path, skip: Path | None = None) -> dict[str, tuple]:
    out = {}
    for path in sorted(root.rglob("*")):
        if skip is not None and (path == skip or skip in path.parents):
            continue
        if "__pycache__" in path.parts:
            continue
        st = path.lstat()
        out[str(path.relative_to(root))] = (path.is_dir(), st.st_size, st.st_mtime_ns)
    return out


def _peak_gb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2**20  # Linux: kB


def check(
    doc_name: str, path: tuple, mutation: str, sandbox: Path, value: Any = None, timeout: int = TIMEOUT_S
) -> list[str]:
    """Run one mutated document's command in-process in ``sandbox``; what it broke of the promise (empty
    when it held). ``timeout`` 0: no alarm (:func:`prime`)."""
    from typer.testing import CliRunner

    from auvbench.cli import app

    doc = BY_NAME[doc_name]
    data = mutate(doc.base(sandbox), path, mutation, value)
    target = sandbox / f"mutated{doc.suffix}"
    if doc.suffix == ".json":
        target.write_text(json.dumps(data))
    else:
        _write_yaml(target, data)
    argv = doc.command(sandbox, target)
    if doc_name.startswith("results:"):  # the mutated record takes its place in the finished run
        shutil.copy(target, sandbox / "out" / "case2" / "ndo-absc" / doc_name.split(":")[1])
    out = sandbox / "out"
    before, before_out = _files(sandbox, out), _files(out) if out.exists() else {}
    peak = _peak_gb()

    where: list[str] = []

    def alarm(_signum, frame):
        stack = traceback.extract_stack(frame)  # what it was doing: the deepest frames, and auvbench's
        ours = [f for f in stack if "/auvbench/" in f.filename][-1:]
        where.extend(f"{Path(f.filename).name}:{f.lineno} {f.name}" for f in [*ours, *stack[-2:]])
        raise Hang

    old = signal.signal(signal.SIGALRM, alarm)
    signal.alarm(timeout)
    try:
        res = CliRunner().invoke(app, argv)
    except Hang:
        for child in multiprocessing.active_children():  # a pool's workers would go on beside the next case
            child.terminate()
        return [f"still running after {timeout} s (at {' < '.join(reversed(where))})"]
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
        for name in [m for m in sys.modules if m.startswith("law_")]:
            del sys.modules[name]
    problems = []
    if res.exception is not None and not isinstance(res.exception, SystemExit):
        problems.append(f"raised {type(res.exception).__name__}: {res.exception}")
    text = res.stderr + res.output
    if "Traceback" in text:
        problems.append("a traceback")
    lines = res.stderr.strip().splitlines()
    after_out = _files(out) if out.exists() else {}
    if res.exit_code == 2:
        if len(lines) != 1 or not lines[0].startswith("error: "):
            problems.append(f"exit 2 with {len(lines)} line(s) on stderr: {res.stderr.strip()[:300]!r}")
        if after_out != before_out:
            problems.append(f"exit 2 but wrote {sorted(set(after_out) ^ set(before_out))[:3] or 'into --out'}")
    elif res.exit_code in (0, 1):
        if after_out == before_out and not doc_name.startswith(("scoreboard", "results:")):
            problems.append(f"exit {res.exit_code} but nothing written under --out")
    else:
        problems.append(f"exit {res.exit_code}: {res.stderr.strip()[-300:]!r}")
    written = {k for k, v in _files(sandbox, out).items() if before.get(k) != v} - {target.name}
    written -= {k for k in written if k.startswith(("with-vehicle.yaml", "valid.json", "short.yaml", "study-scenario"))}
    if written:
        problems.append(f"wrote outside --out: {sorted(written)[:3]}")
    if _peak_gb() - peak > MEMORY_GB:
        problems.append(f"peak memory grew by {_peak_gb() - peak:.1f} GB")
    return [p if len(p) <= 300 else p[:300] + "..." for p in problems]


def sample(n: int, seed: int = 0) -> list[tuple[str, tuple, str]]:
    """n cases drawn deterministically, every (document, mutation) pair in turn before any twice."""
    import random

    rng = random.Random(seed)
    groups: dict[tuple[str, str], list] = {}
    for c in cases():
        groups.setdefault((c[0], c[2]), []).append(c)
    for g in groups.values():
        rng.shuffle(g)
    order = sorted(groups)
    rng.shuffle(order)
    picked, round_ = [], 0
    while len(picked) < n and any(len(g) > round_ for g in groups.values()):
        picked.extend(groups[k][round_] for k in order if len(groups[k]) > round_)
        round_ += 1
    return picked[:n]


def describe(doc_name: str, path: tuple, mutation: str) -> str:
    return f"{doc_name}:{'.'.join(map(str, path))}={mutation}"
