"""Benchmark harness: controller sweeps over SUMO, result tables and charts, speed checks."""
