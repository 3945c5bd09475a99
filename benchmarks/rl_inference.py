"""What the RL advisors cost a run, and how fast their training environment steps (not a test).

``python -m benchmarks.rl_inference [--network shanghai] [--advisor unitsa] [--rounds 3]
[--env-steps 1500]``

In one run of this script, each figure a median over ``--rounds``:

- a one-hour ``lalight run`` under the advisor against the same hour under MaxPressure,
  each alone on the machine;
- two of the advisor's hours started together, each against the advisor's lone hour (two
  processes on this 2-core machine must not fight over threads);
- environment steps per second of ``rl_training.junction_env.JunctionEnv`` (four_way, random
  actions), one environment alone and two at once in two processes (``--jobs 2``).

The children run with the caller's environment less ``OMP_NUM_THREADS`` and
``MKL_NUM_THREADS``: what a user who set nothing gets.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks.timed_run import finish_run, start_run, timing_parser

THREAD_VARS = ("OMP_NUM_THREADS", "MKL_NUM_THREADS")
ENV_STEPS = """
import sys, time
import numpy as np
from rl_training.junction_env import JunctionEnv
from sumo_runtime.run_spec import RunSpec
env = JunctionEnv(RunSpec(network="four_way", horizon=3600), seed=int(sys.argv[2]))
rng = np.random.default_rng(0)
env.reset()
steps, started = int(sys.argv[1]), time.perf_counter()
for _ in range(steps):
    _, _, done, _, _ = env.step(int(rng.integers(0, env.action_space.n)))
    if done:
        env.reset()
print(steps / (time.perf_counter() - started))
env.close()
"""


def child_env() -> dict[str, str]:
    return {k: v for k, v in os.environ.items() if k not in THREAD_VARS}


def env_rates(steps: int, jobs: int) -> list[float]:
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", ENV_STEPS, str(steps), str(k)],
            stdout=subprocess.PIPE,
            text=True,
            env=child_env(),
        )
        for k in range(jobs)
    ]
    return [float(p.communicate()[0].split()[-1]) for p in procs]


def main(argv: list[str] | None = None) -> int:
    parser = timing_parser("python -m benchmarks.rl_inference", rounds=3)
    parser.add_argument("--advisor", default="unitsa")
    parser.add_argument("--env-steps", type=int, default=1500)
    args = parser.parse_args(argv)
    if args.advisor == "max_pressure":
        parser.error("--advisor is compared with max_pressure: name another one")
    lone: dict[str, list[float]] = {"max_pressure": [], args.advisor: []}
    pair: list[float] = []
    rates: dict[int, list[float]] = {1: [], 2: []}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.rounds):
            for controller in lone:
                out = Path(tmp) / f"{controller}-{k}"
                run = start_run(args.network, controller, out, env=child_env())
                lone[controller].append(finish_run(run))
            both = [
                start_run(args.network, args.advisor, Path(tmp) / f"pair{k}-{j}", env=child_env())
                for j in (0, 1)
            ]
            pair += [finish_run(p) for p in both]
            for jobs in rates:
                rates[jobs] += env_rates(args.env_steps, jobs)
    mp, rl = (statistics.median(lone[c]) for c in lone)
    together = statistics.median(pair)
    print(f"{args.network}, one hour, {args.rounds} rounds (medians)")
    print(f"  max_pressure alone     {mp:7.2f} s")
    print(f"  {args.advisor} alone{'':11}{rl:7.2f} s   {rl / mp:.2f}x MaxPressure")
    print(f"  {args.advisor}, two at once {together:7.2f} s each   {together / rl:.2f}x alone")
    one, two = statistics.median(rates[1]), statistics.median(rates[2])
    print(f"  JunctionEnv (four_way) {one:7.0f} steps/s alone, {two:.0f} steps/s each of two")
    return 0


if __name__ == "__main__":
    started = time.perf_counter()
    code = main()
    print(f"  ({time.perf_counter() - started:.0f} s)")
    raise SystemExit(code)
