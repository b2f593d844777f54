"""Single runs: preparing a (scenario, method) pair for the engine, and the results folder it writes and reads."""
