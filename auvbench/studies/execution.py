"""The run options of a command that simulates many runs, as one record (light: no engine, no numba)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Execution:
    """How a command's many runs are carried out — declared once (the CLI builds it from its options:
    cli.base.execution) and passed whole through api, studies, suites and the executor."""

    jobs: int = 1  # local workers (threads for compiled laws, processes for Python ones)
    scheduler: str | None = None  # a Dask scheduler address (tcp://HOST:PORT): the chunks go there instead
    connect_timeout: float = 10.0  # seconds to reach the scheduler
    engine: str = "scalar"  # scalar, lanes or auto (auvbench.sim.lanes.ENGINES)
    progress_bar: bool = True  # a tqdm bar on the terminal


#: The default of a library call: one worker, the scalar engine, a progress bar.
ONE_WORKER = Execution()
