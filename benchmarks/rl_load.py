"""Load-and-decide benchmark of the shipped RL advisors (not a test).

``python -m benchmarks.rl_load [--repeats 20] [--out FILE]``

For each shipped policy (the baselines' four_way weights): the wall time of loading its
weights from disk (no cache) plus its first decision on a real four_way observation, median
over ``repeats``; PyTorch's own import is measured once, apart, since any process that runs a
network pays it once.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from .result_file import report


def _observation():
    from sumo_runtime.run_setup import prepare_run
    from sumo_runtime.run_spec import RunSpec

    with tempfile.TemporaryDirectory() as out:
        prepared = prepare_run(RunSpec(horizon=600), Path(out))
        sim = prepared.simulation()
        sim.start()
        sim.step(300)  # traffic on the detectors
        obs = sim.observe(sorted(prepared.network.junctions)[0])
        sim.close()
    return obs, prepared.network


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--out", default="runs/rl_load.json")
    args = parser.parse_args()
    started = time.perf_counter()
    import torch  # noqa: F401

    torch_import = time.perf_counter() - started
    from advisors import make_advisor
    from advisors.registry import RL_ADVISORS
    from advisors.rl import baseline_models, unitsa
    from advisors.rl.baseline_models import shipped_weights
    from advisors.rl.weights_folders import SHIPPED, unitsa_weights

    obs, four_way = _observation()
    result: dict[str, object] = {"torch_import_ms": round(1000 * torch_import, 1)}
    for name in RL_ADVISORS:
        samples = []
        for _ in range(args.repeats):
            unitsa._load.cache_clear()
            baseline_models._load.cache_clear()
            t = time.perf_counter()
            make_advisor(name, four_way).decide(obs)
            samples.append(time.perf_counter() - t)
        weights = unitsa_weights() if name == "unitsa" else shipped_weights(name, four_way)
        result[name] = {
            "load_and_decide_median_ms": round(1000 * statistics.median(samples), 2),
            "weights_bytes": weights.stat().st_size,
        }
    result["total_weights_bytes"] = sum(p.stat().st_size for p in SHIPPED.rglob("*.pt"))
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    return report(result, args.out)


if __name__ == "__main__":
    raise SystemExit(main())
