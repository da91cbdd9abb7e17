"""Stepping: the MuJoCo engine, the runner with its hook points, end-to-end simulation."""
