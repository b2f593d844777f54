"""The command line: ``auvbench`` (main), its shared group and options (base), the suite and factors
commands, and ``make bench`` (bench). ``python -m auvbench.cli`` runs it.
"""

from auvbench.cli.main import app, main

__all__ = ["app", "main"]
