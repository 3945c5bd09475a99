"""UniTSA's junction matrix (Wang et al., IEEE TVT 2024): one row per movement, fixed width.

Each row describes one movement with features that mean the same at any junction, so one
model serves every layout; rows beyond the junction's movements are zero (``valid`` = 0).
Columns: occupancy, queue, flow, sensor ok, through/left/right flags, lanes, in the current
phase, in the next phase, current phase age, valid. Failed readings (-1) become 0 with the
sensor flag cleared, so the model can tell "unknown" from "empty".
"""

from __future__ import annotations

from collections import deque

import numpy as np

from sumo_runtime.observation import JunctionObservation, MovementObservation

MAX_MOVEMENTS = 12
HISTORY = 4  # decision steps of history fed to the model
COLUMNS = (
    "occupancy",
    "queue",
    "flow",
    "sensor_ok",
    "through",
    "left",
    "right",
    "lanes",
    "in_current",
    "in_next",
    "phase_age",
    "valid",
)
FEATURES = len(COLUMNS)
QUEUE_SCALE = 20.0  # vehicles
FLOW_SCALE = 1800.0  # veh/h, one lane's saturation flow
AGE_SCALE = 60.0  # seconds


def waited_for(m: MovementObservation) -> bool:
    """A vehicle stands or drives on the movement's detectors; a failed reading counts as one,
    so a blind sensor never makes a phase look unwanted."""
    return m.queue != 0 or m.occupancy != 0


def releasing(obs: JunctionObservation) -> list[int]:
    """The phases after the current one, in program order, that release a movement it does not.

    A phase that only keeps some of the current movements green (a protected turn after a
    permissive one, as in cologne1) adds nothing to move on to, and passing through it costs a
    minimum green and two yellows."""
    n = len(obs.phases)
    served = set(obs.phases[obs.current_phase])
    ahead = ((obs.current_phase + k) % n for k in range(1, n))
    return [p for p in ahead if not set(obs.phases[p]) <= served]


def next_in_cycle(obs: JunctionObservation) -> int:
    """The first of ``releasing`` (the following phase when there is none). The matrix's
    ``in_next`` column marks this phase's movements, as the shipped weights were trained with."""
    return next(iter(releasing(obs)), (obs.current_phase + 1) % len(obs.phases))


def next_phase(obs: JunctionObservation) -> int:
    """Where UniTSA's "next" leads: the first of ``releasing`` that a vehicle waits for.

    A phase with no vehicle on the detectors of any of its movements is skipped, as an
    actuated controller skips a phase nobody has called; a vehicle on a movement it shares with
    the current phase counts (skipping on new movements alone gridlocked ingolstadt21 seed 1:
    ATT 398.0 s against 215.5 s). When no phase is wanted, ``next_in_cycle``."""
    readings = {m.movement_id: m for m in obs.movements}
    for phase in releasing(obs):
        if any(waited_for(readings[m]) for m in obs.phases[phase]):
            return phase
    return next_in_cycle(obs)


def rows_of(obs: JunctionObservation) -> list:
    """The movements that get a row: u-turns give way first when a junction has too many."""
    movements = list(obs.movements)
    if len(movements) > MAX_MOVEMENTS:
        movements = [m for m in movements if m.direction != "t"] + [
            m for m in movements if m.direction == "t"
        ]
    return movements[:MAX_MOVEMENTS]


def junction_matrix(obs: JunctionObservation, order: list[int] | None = None) -> np.ndarray:
    """The (MAX_MOVEMENTS, FEATURES) matrix of one observation.

    ``order`` permutes the movements (the training augmentation "movement shuffling").
    """
    out = np.zeros((MAX_MOVEMENTS, FEATURES), dtype=np.float32)
    n = len(obs.phases)
    current = set(obs.phases[obs.current_phase]) if n else set()
    upcoming = set(obs.phases[next_in_cycle(obs)]) if n else set()
    movements = rows_of(obs)
    rows = order if order is not None else list(range(len(movements)))
    age = 0.0 if obs.in_transition else min(obs.phase_age / AGE_SCALE, 2.0)
    for row, index in enumerate(rows):
        m = movements[index]
        ok = m.sensor_ok and m.queue >= 0
        out[row] = (
            max(m.occupancy, 0.0) / 100.0 if ok else 0.0,
            min(max(m.queue, 0.0) / QUEUE_SCALE, 3.0) if ok else 0.0,
            min(max(m.flow, 0.0) / FLOW_SCALE, 3.0) if ok else 0.0,
            1.0 if ok else 0.0,
            1.0 if m.direction == "s" else 0.0,
            1.0 if m.direction == "l" else 0.0,
            1.0 if m.direction == "r" else 0.0,
            len(m.lanes) / 3.0,
            1.0 if m.movement_id in current else 0.0,
            1.0 if m.movement_id in upcoming else 0.0,
            age,
            1.0,
        )
    return out


class MatrixHistory:
    """The last HISTORY matrices of one junction, oldest first, zero-filled at the start."""

    def __init__(self) -> None:
        self.frames: deque[np.ndarray] = deque(maxlen=HISTORY)

    def reset(self) -> None:
        self.frames.clear()

    def push(self, matrix: np.ndarray) -> np.ndarray:
        if not self.frames:
            for _ in range(HISTORY - 1):
                self.frames.append(np.zeros_like(matrix))
        self.frames.append(matrix)
        return np.stack(self.frames)  # (HISTORY, MAX_MOVEMENTS, FEATURES)
