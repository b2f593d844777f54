"""Many runs: the executor (batch), Monte Carlo studies and sweeps, tuning and calibration, suites and their
scoreboard, the factor attribution, and their statistics.
"""
