"""Every shell and Python snippet of the README and of docs/ works exactly as written, in a fresh folder.

The README and then the docs (in :data:`DOCS` order) are read in order: a ```python or ```yaml block whose
first line is a comment naming a file (``# my_law/law.py``) is written to that file; every other ```sh block
runs in bash and every other ```python block runs in Python, all in one sandbox folder, as a user copying them
would. A block preceded by ``<!-- readme-test: skip: why -->`` is not run (the README's own make targets).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
#: The files whose snippets run, in this order, in one sandbox (the tutorial's steps build on each other).
DOCS = [README, *(ROOT / "docs" / f"{name}.md" for name in ("model", "findings", "reference", "formats", "tutorial",
                                                              "speed", "development"))]  # fmt: skip
FENCE = re.compile(r"(<!-- readme-test: skip: [^>]*-->\n)?```(\w+)\n(.*?)\n```", re.S)
FILE_HEADER = re.compile(r"# ([\w./-]+\.(?:py|yaml))\n")


def blocks():
    """(language, text, skipped, file it is written to or None) of every fenced block, in order."""
    for m in FENCE.finditer("\n".join(path.read_text(encoding="utf-8") for path in DOCS)):
        skipped, lang, text = bool(m.group(1)), m.group(2), m.group(3)
        header = FILE_HEADER.match(text + "\n")
        yield lang, text, skipped, header.group(1) if header and lang in ("python", "yaml") else None


def test_every_snippet_runs_as_written(tmp_path, lanes_compiled):
    """(After the lanes engine's background compile: the tutorial's suite runs on lanes, and a subprocess that
    found no cache would compile it a second time beside the first.)"""
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    env.pop("PYTHONPATH", None)
    ran = 0
    for lang, text, skipped, target in blocks():
        if skipped or lang not in ("sh", "python", "yaml"):
            continue
        if target:
            (tmp_path / target).parent.mkdir(parents=True, exist_ok=True)
            (tmp_path / target).write_text(text + "\n")
            continue
        if lang == "yaml":
            continue  # a format sketch with placeholders, not a file
        cmd = ["bash", "-euo", "pipefail", "-c", text] if lang == "sh" else [sys.executable, "-c", text]
        done = subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
        assert done.returncode == 0, f"README/docs {lang} block failed:\n{text}\n--- stderr:\n{done.stderr[-3000:]}"
        ran += 1
    assert ran >= 3  # the API example, the tutorial's commands and its Python line
    assert (tmp_path / "tutorial" / "case2" / "pid" / "metrics.json").is_file()
    board = tmp_path / "tutorial" / "suites" / "quick" / "scoreboard.json"
    assert board.is_file() and '"pid"' in board.read_text()


def test_the_readme_is_short_and_every_doc_is_linked_and_read():
    """A newcomer's five minutes: at most 200 lines, each file of docs/ linked from it, and read by the test."""
    text = README.read_text(encoding="utf-8")
    assert len(text.splitlines()) <= 200
    for path in sorted((ROOT / "docs").glob("*.md")):
        assert f"](docs/{path.name})" in text, path.name
        assert path in DOCS, path.name
    for target in re.findall(r"\]\(([^)#\s]+)\)", text):
        assert target.startswith("http") or (ROOT / target).exists(), target
