"""Training of the RL advisors with stable-baselines3, one SUMO per worker process.

Importing the package registers its Gymnasium environments, each made with
``gymnasium.make(ID, spec=RunSpec(network=..., horizon=...))``: ``JUNCTION_ENV``, one
signalised junction of a SUMO run (the others follow MaxPressure), with the observation and
action of UniTSA's junction matrix by default (``rl_training.junction_env``); ``NETWORK_ENV``,
every junction at once, one phase each (``rl_training.network_env``)."""

import gymnasium

JUNCTION_ENV = "lalight/Junction-v0"
NETWORK_ENV = "lalight/Network-v0"

gymnasium.register(id=JUNCTION_ENV, entry_point="rl_training.junction_env:JunctionEnv")
gymnasium.register(id=NETWORK_ENV, entry_point="rl_training.network_env:NetworkEnv")
