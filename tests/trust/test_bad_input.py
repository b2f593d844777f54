"""Every bad input of tests/trust/cases.py gets one line, its exit code, no traceback, and writes nothing."""

from __future__ import annotations

import os
import shutil
import sys

import pytest
from typer.testing import CliRunner

from auvbench.cli import app
from tests.trust.cases import CASES
from tests.trust.sandbox import broken_promises, snapshot

#: AUVBENCH_PROMISE_ONLY=1 checks the promise without the exact messages (to count an older version).
CHECK_MESSAGE = os.environ.get("AUVBENCH_PROMISE_ONLY", "0") != "1"


@pytest.fixture(scope="session")
def finished_results(tmp_path_factory):
    """Two short runs of case 2, as `auvbench run` writes them (copied into each case that damages them)."""
    out = tmp_path_factory.mktemp("finished") / "results"
    res = CliRunner().invoke(
        app, ["run", "case2", "-m", "ndo-absc,alos-bs", "--set", "case2.duration=2.0", "--out", str(out)]
    )
    assert res.exit_code == 0, res.output
    return out


def test_the_set_is_large_and_covers_every_category():
    categories = {c.category for c in CASES}
    assert len(CASES) >= 150 and len({c.id for c in CASES}) == len(CASES)
    assert categories >= {
        "names",
        "destination",
        "bounds",
        "physics",
        "damaged-results",
        "options",
        "plugins",
        "realism",
    }


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_bad_input_is_one_line_and_writes_nothing(case, tmp_path, monkeypatch, finished_results):
    sandbox = tmp_path / "sandbox"
    sandbox.mkdir()
    if case.needs_results:
        shutil.copytree(finished_results, sandbox / "results")
    monkeypatch.chdir(sandbox)
    monkeypatch.syspath_prepend(str(sandbox))
    argv, code, regex = case.build(sandbox)
    before = snapshot(sandbox)
    res = CliRunner().invoke(app, argv, env=dict(case.env))
    after = snapshot(sandbox)
    for name in [m for m in sys.modules if m.startswith("law_")]:
        del sys.modules[name]
    assert res.exception is None or isinstance(res.exception, SystemExit), repr(res.exception)
    assert broken_promises(res.exit_code, res.stderr, res.output, before, after, code, regex, CHECK_MESSAGE) == []
