"""Training of the RL advisors with stable-baselines3, one SUMO per worker process.

Importing the package registers its Gymnasium environment: ``gymnasium.make(JUNCTION_ENV,
spec=RunSpec(network=..., horizon=...))`` is one signalised junction of a SUMO run (the others
follow MaxPressure), with the observation and action of UniTSA's junction matrix by default
(``rl_training.junction_env.JunctionEnv``)."""

import gymnasium

JUNCTION_ENV = "lalight/Junction-v0"

gymnasium.register(id=JUNCTION_ENV, entry_point="rl_training.junction_env:JunctionEnv")
