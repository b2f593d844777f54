"""What the bad-input tests share: a results folder to damage, the sandbox snapshot, and the promise."""

from __future__ import annotations

import re
from pathlib import Path

PROMISE = "exit code, one line on stderr starting with 'error:', no traceback, nothing written"


def snapshot(root: Path) -> dict[str, tuple]:
    """Every file and folder under root, with size and modification time: what 'nothing written' compares."""
    out = {}
    for path in sorted(root.rglob("*")):
        st = path.lstat()
        out[str(path.relative_to(root))] = (path.is_dir(), st.st_size if path.is_file() else 0, st.st_mtime_ns)
    return out


def broken_promises(
    code: int,
    stderr: str,
    output: str,
    before: dict,
    after: dict,
    want_code: int,
    regex: str,
    check_message: bool = True,
) -> list[str]:
    """What a bad input got that the README does not promise (empty when the promise held)."""
    problems = []
    if code != want_code:
        problems.append(f"exit {code} (want {want_code})")
    lines = stderr.strip().splitlines()
    if len(lines) != 1 or not lines[0].startswith("error: "):
        problems.append(f"{len(lines)} line(s) on stderr: {stderr.strip()[:300]!r}")
    if "Traceback" in output or "Traceback" in stderr:
        problems.append("a traceback")
    if after != before:
        added = sorted(set(after) - set(before))
        changed = sorted(k for k in set(after) & set(before) if after[k] != before[k] and not after[k][0])
        if added or changed:
            problems.append(f"wrote {(added + changed)[:4]}")
    if check_message and lines and not re.search(regex, lines[0]):
        problems.append(f"message {lines[0]!r} does not match {regex!r}")
    return problems
