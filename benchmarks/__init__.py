"""Benchmark harness: controller sweeps over SUMO, result tables and charts, speed checks."""

__all__ = ["run_sweep"]


def __getattr__(name: str):
    # lazy, so that `python -m benchmarks.tables` does not import itself twice via the harness
    if name == "run_sweep":
        from .harness import run_sweep

        return run_sweep
    raise AttributeError(name)
