"""`python -m auvbench.cli`: the command line."""

from auvbench.cli.main import main

main()
