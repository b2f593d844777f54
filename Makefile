# auvbench: `make run` reproduces the paper's study, `make test` runs the test suite (both install first).
PYTHON ?= python3

.PHONY: install run realism test regen lint bench

install:
	@echo "installing auvbench and its dependencies with pip (about a minute on a fresh machine) ..."
	$(PYTHON) -m pip install -q -e '.[dev]'

# The paper's study: the 8 runs with their figures, the paired Monte Carlo studies of both cases (the
# report judges near-ties with them), the table beside the paper, and the report.
run: install
	auvbench run all --method all --figures
	auvbench montecarlo robustness-case1
	auvbench montecarlo robustness-case2
	auvbench table --paper
	auvbench report

# Does the ranking survive a real vehicle? The paper's cases through the vehicle's propeller and fins with
# 10 Hz control and navigation errors (plus IV with a projected ALOS), their paired Monte Carlo study, the
# fin-authority and navigation-noise sweeps, equal-budget tuning under realism, and the report's section (after `make run`).
realism: install
	auvbench run realistic-case1 realistic-case2 realistic-case2-wide --method all,ndo-absc-projected --figures
	auvbench montecarlo realism-case2
	auvbench sweep authority-case2
	auvbench sweep noise-case2
	auvbench tune all --study tuning-realistic-case2 --budget 1024 --heldout 200 --out results/realism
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
