# auvbench: `make run` reproduces the paper's study, `make test` runs the test suite (both install first).
PYTHON ?= python3

.PHONY: install run test regen lint bench

install:
	$(PYTHON) -m pip install -q -e '.[dev]'

run: install
	auvbench run all --method all --figures
	auvbench table --paper
	auvbench report

test: install
	$(PYTHON) -m pytest -q

# Rewrite tests/regression/golden_metrics.json from the code; explain every change in its commit.
regen: install
	$(PYTHON) -m tests.regression.regen

lint:
	ruff check .
	ruff format --check .

# Speed, measured (never asserted in a test): prints a table and writes results/bench.json.
bench: install
	$(PYTHON) -m auvbench.bench
