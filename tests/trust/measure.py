"""Count, by category, the bad inputs of tests/trust/cases.py that get what the README promises.

Each case runs as its own process (`python -m auvbench.cli ...`) with a time limit, so an input that makes
a version run for days counts as broken instead of hanging the count. Run it with any installed version:

    python -m tests.trust.measure [--timeout 20] [--promise-only] [--generated 400]

The generated mutations (tests/trust/generated.py) run in this process, each with its own 30 s alarm.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from collections import Counter
from pathlib import Path

from tests.trust.cases import CASES
from tests.trust.sandbox import broken_promises, snapshot


def main(argv=None) -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--timeout", type=float, default=20.0)
    ap.add_argument("--promise-only", action="store_true", help="do not check the exact messages")
    ap.add_argument(
        "--generated", type=int, default=400, help="generated mutations to count (tests/trust/generated.sample)"
    )
    args = ap.parse_args(argv)
    held, total, failures = Counter(), Counter(), {}
    with tempfile.TemporaryDirectory() as tmp:
        results = Path(tmp) / "finished"
        subprocess.run(
            [
                sys.executable,
                "-m",
                "auvbench.cli",
                "run",
                "case2",
                "-m",
                "ndo-absc,alos-bs",
                "--set",
                "case2.duration=2.0",
                "--out",
                str(results),
            ],
            check=True,
            capture_output=True,
        )
        for i, case in enumerate(CASES):
            sandbox = Path(tmp) / f"sb{i}"
            sandbox.mkdir()
            if case.needs_results:
                shutil.copytree(results, sandbox / "results")
            cmd, code, regex = case.build(sandbox)
            before = snapshot(sandbox)
            env = {"PYTHONPATH": str(sandbox), **dict(case.env)}
            try:
                done = _run(
                    [sys.executable, "-m", "auvbench.cli", *cmd],
                    cwd=sandbox,
                    capture_output=True,
                    text=True,
                    timeout=args.timeout,
                    env={**_env(), **env},
                )
                problems = broken_promises(
                    done.returncode,
                    done.stderr,
                    done.stdout,
                    before,
                    snapshot(sandbox),
                    code,
                    regex,
                    not args.promise_only,
                )
            except subprocess.TimeoutExpired:
                problems = [f"still running after {args.timeout:g} s"]
            total[case.category] += 1
            if problems:
                failures[case.id] = problems
            else:
                held[case.category] += 1
            shutil.rmtree(sandbox, ignore_errors=True)
    _count_generated(args.generated, held, total, failures)
    for cat in total:
        print(f"{cat:<16} {held[cat]:>3} of {total[cat]:>3} held")
    print(f"{'all':<16} {sum(held.values()):>3} of {sum(total.values()):>3} held")
    print(json.dumps(failures, indent=1))


def _count_generated(n: int, held: Counter, total: Counter, failures: dict) -> None:
    """The generated set (tests/trust/generated.py): n mutations, every (file kind, mutation) in turn, each run
    in this process against the installed version, counted in the category "generated"."""
    from tqdm import tqdm

    from tests.trust import generated

    for c in tqdm(generated.sample(n), desc="generated", unit="case", disable=None):
        with tempfile.TemporaryDirectory() as tmp:
            try:
                problems = generated.check(*c, Path(tmp))
            except Exception as exc:  # noqa: BLE001 - an old version may break the harness itself: it counts
                problems = [f"the harness failed: {type(exc).__name__}: {exc}"]
        total["generated"] += 1
        if problems:
            failures[generated.describe(*c)] = problems
        else:
            held["generated"] += 1


def _run(cmd, cwd, capture_output, text, timeout, env):
    """subprocess.run in a session of its own, whose whole process group is killed at the time limit (so
    that an older version's pool workers do not outlive the count)."""
    import os
    import signal

    proc = subprocess.Popen(
        cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=text, env=env, start_new_session=True
    )
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        raise
    return subprocess.CompletedProcess(cmd, proc.returncode, out, err)


def _env():
    import os

    return dict(os.environ)


if __name__ == "__main__":
    main()
