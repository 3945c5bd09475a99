"""Benchmark harness: controller sweeps over SUMO, result tables and charts, speed checks."""

from .harness import run_sweep

__all__ = ["run_sweep"]
