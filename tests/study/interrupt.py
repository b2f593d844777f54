"""Kill a command part-way: what the resume tests of studies and suites share."""

import os
import signal
import subprocess
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def kill_part_way(cmd: list[str], done: Callable[[], int], at_least: int = 3, timeout: float = 240.0) -> int:
    """Start cmd in its own process group, SIGKILL the group once done() >= at_least (or at the timeout), and
    return done() after the kill."""
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and done() < at_least:
        time.sleep(0.02)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    return done()
