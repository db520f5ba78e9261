"""Nightly runs: named experiments, run records, history, regression checks."""
