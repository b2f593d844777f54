# auvbench: `make run` reproduces the paper's study, `make test` runs the test suite (both install first).
PYTHON ?= python3

.PHONY: install run tune train calibrate suite test test-fast regen lint bench

install:
	@echo "installing auvbench and its dependencies with pip (about a minute on a fresh machine) ..."
	$(PYTHON) -m pip install -q -e '.[dev]'

# The paper's study: the 8 runs with their figures, the paired Monte Carlo studies of both cases (the
# report judges near-ties with them); then "does the ranking survive a real vehicle?": the paper's cases
# through the vehicle's propeller and fins with 10 Hz control and navigation errors (plus IV with each
# anti-windup remedy), their paired Monte Carlo studies and the fin-authority and navigation-noise sweeps; the table beside
# the paper, and the report. `run` exits 1 when a run fails: on the realistic cases that is a finding (the
# ALOS methods fail there), so that exit is let through; a mistake (exit 2) still stops make. On the real
# vehicles IV also runs with each anti-windup remedy of its ALOS law, and an adaptation-gain sweep; `factors`
# attributes what breaks which method to the actuators, the sampling and the navigation errors.
REMEDIES = ndo-absc-projected,ndo-absc-leakage,ndo-absc-conditional
# The field's current laws (issue 28): the 2024 ALOS with the paper's controller, and MSS's REMUS configuration
# (the 2024 ALOS or ILOS through the LOS observer into fin autopilots); they fly MSS's REMUS mission beside the four.
CONTENDERS = alos3d-bs,alos3d-smc,ilos-smc

run: install
	auvbench run all --method all --figures
	auvbench montecarlo robustness-case1
	auvbench montecarlo robustness-case2
	auvbench run realistic-case1 realistic-case2 realistic-case2-wide --method all,$(REMEDIES) --figures \
	  || test $$? -eq 1
	auvbench montecarlo realism-case2
	auvbench montecarlo realism-case2-wide
	auvbench sweep authority-case2
	auvbench sweep noise-case2
	auvbench sweep adaptation-case2
	auvbench run remus-open-loop --method remus-step,remus-turn
	auvbench run remus-case1 remus-case2 remus-survey --method all,$(CONTENDERS),$(REMEDIES) --figures || test $$? -eq 1
	auvbench montecarlo remus-case2
	auvbench run remus-mss-waypoints --method all,$(CONTENDERS),$(REMEDIES) --figures || test $$? -eq 1
	auvbench montecarlo remus-mss-waypoints
	auvbench sweep adaptation-remus-case2
	auvbench factors realistic-case2 remus-case2 --method all,$(REMEDIES)
	auvbench table --paper
	auvbench report

# Equal-budget tuning of the four, on the ideal, the realistic and the REMUS vehicle (about 7 minutes each on two
# cores); rewrites the committed results/tuned/, results/realism/tuned/ and results/remus/tuned/ summaries the
# report reads.
tune: install
	auvbench tune all --study tuning-case2 --budget 1024 --heldout 200
	auvbench tune all --study tuning-realistic-case2 --budget 1024 --heldout 200 --out results/realism
	auvbench tune all --study tuning-remus-case2 --budget 1024 --heldout 200 --out results/remus
	auvbench report

# The learned contender: the policy network of scenarios/methods/policy.yaml trained by OpenAI-ES on the REMUS
# and the realistic Table-1 training draws (tune's), each judged on 200 held-out draws; rewrites the committed
# results/learned/ (its policies, curves and summaries), beside the laws make tune tuned on the same draws.
# TRAIN_BUDGET simulations each, 450 generations (tune spends 1024 per method: the summaries say what the network
# had reached at that budget too; at 300 generations the Table-1 network had only just left its plateau).
TRAIN_BUDGET ?= 30600
REMUS_TUNED = results/remus/tuned/alos-bs.yaml,results/remus/tuned/los-ndobs.yaml,results/remus/tuned/ilos-ndobs.yaml,results/remus/tuned/ndo-absc.yaml
REALISM_TUNED = results/realism/tuned/alos-bs.yaml,results/realism/tuned/los-ndobs.yaml,results/realism/tuned/ilos-ndobs.yaml,results/realism/tuned/ndo-absc.yaml
train: install
	auvbench train policy --study tuning-remus-case2 --budget $(TRAIN_BUDGET) --heldout 200 --against $(REMUS_TUNED)
	auvbench train policy --study tuning-realistic-case2 --budget $(TRAIN_BUDGET) --heldout 200 --against $(REALISM_TUNED)

# Calibration to the paper's Tables 2-3 (a fidelity probe): 16000 simulations per method on the lanes engine,
# about 12 minutes on two cores; rewrites the committed results/calibration.{md,json} and results/calibrated/.
calibrate: install
	auvbench calibrate all --to paper --budget 16000
	auvbench report

# The standard suite (9 scenario families x 50 paired draws) for the four, IV with a bounded ALOS and the 2024
# ALOS with the paper's controller; the fin-vehicle suite (its 3 families with fins) adds MSS's fin autopilots
# and the two learned policies of make train (a policy runs on sampled control only: the ideal families of the
# standard suite have none). Rewrites the committed scoreboards (results/suites/<suite>/scoreboard.{md,csv,json})
# that the report reads.
LEARNED = results/learned/policy-tuning-remus-case2.yaml,results/learned/policy-tuning-realistic-case2.yaml
suite: install
	auvbench suite standard --method all,ndo-absc-projected,alos3d-bs
	auvbench suite fin-vehicles --method all,ndo-absc-projected,alos3d-bs,alos3d-smc,ilos-smc,$(LEARNED)
	auvbench report

test: install
	$(PYTHON) -m pytest -q -n auto --maxprocesses 4

# The inner loop: the unit and property tests of the equations, the layers and the readers (no end-to-end
# run, no lanes compile; the slow tier is the rest, marked in tests/conftest.py).
test-fast: install
	$(PYTHON) -m pytest -q -n auto --maxprocesses 4 -m "not slow"

# Rewrite tests/regression/golden_metrics.json from the code; explain every change in its commit.
regen: install
	$(PYTHON) -m tests.regression.regen

lint:
	ruff check .
	ruff format --check .

# Speed, measured (never asserted in a test): prints a table and writes results/bench.json.
bench: install
	$(PYTHON) -m auvbench.cli.bench
