"""Simulation: scenario files validated into typed records (scenario.py), turned
into the harness configuration (config.py), built, run and summarised (runner.py),
with figures (plots.py) and the results table (report.py)."""
