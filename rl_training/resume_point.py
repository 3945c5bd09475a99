"""What ``lalight train --resume`` continues from, and how it is read without running code.

A resume point is four files beside the weights: the SB3 model (``.resume.zip``, with its
optimiser), a DQN's replay buffer (``.resume.buffer.npz``), the best policy so far
(``.resume.best.pt``) and the record (``.resume.json``). Nothing is unpickled: SB3 stores some
of a model's settings (its spaces, schedules, policy class) as pickles inside the zip, and a
pickle can run any code when read, so those entries are never read: the same settings are
taken from a fresh model of the same recipe (SB3's ``custom_objects``), and an entry this
training does not make refuses the point. The weights and the optimiser are read by PyTorch
with ``weights_only``, the buffer as plain arrays (``allow_pickle=False``). A file that is
missing, truncated or not what it should be is one error naming it."""

from __future__ import annotations

import json
import pickle
import zipfile
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from stable_baselines3 import DQN

from sumo_runtime.errors import InputError
from sumo_runtime.run_spec import with_junction_blocker

SERIALIZED = ":serialized:"  # how SB3 marks a pickled entry of the model's data
BUFFER_ARRAYS = ("observations", "next_observations", "actions", "rewards", "dones", "timeouts")
# what reading a damaged file raises: zip, JSON, torch's safe unpickler, numpy, SB3's checks
UNREADABLE = (OSError, ValueError, KeyError, EOFError, RuntimeError, AssertionError,
              zipfile.BadZipFile, pickle.UnpicklingError)  # fmt: skip


class ResumeError(InputError):
    """The resume point cannot be used; the message names the file and what to do."""


@dataclass
class ResumePoint:
    """Saved beside the weights at every validation (``BestCheckpoint.after_score``)."""

    folder: Path
    advisor: str

    def file(self, suffix: str) -> Path:
        return self.folder / f"{self.advisor}.resume{suffix}"

    @property
    def files(self) -> list[Path]:
        """The point's files, its record last."""
        return [self.file(s) for s in (".zip", ".best.pt", ".buffer.npz", ".json")]

    def exists(self) -> bool:
        return self.file(".json").is_file() and self.file(".zip").is_file()

    def save(self, model, best: tuple[float, int, dict], record: dict) -> None:
        """Every file is written aside, then all are moved in place, the record last: an
        interruption while saving leaves the previous point whole or the new one."""
        aside = {path: path.with_name(path.name + ".new") for path in self.files}
        model.save(aside[self.file(".zip")])
        if isinstance(model, DQN):
            buffer = model.replay_buffer
            arrays = {name: getattr(buffer, name) for name in BUFFER_ARRAYS}
            meta = np.array([buffer.pos, int(buffer.full)])
            with aside[self.file(".buffer.npz")].open("wb") as out:
                np.savez(out, meta=meta, **arrays)
        torch.save(best[2], aside[self.file(".best.pt")])
        aside[self.file(".json")].write_text(json.dumps(record, indent=1))
        for final, new in aside.items():
            if new.exists():
                new.replace(final)

    def record(self) -> dict:
        state = self._read(".json", lambda path: json.loads(path.read_text()))
        if not isinstance(state, dict):
            raise ResumeError(f"{self.file('.json')} is not a resume record; start afresh")
        if isinstance(state.get("run"), list):
            state["run"] = with_junction_blocker(state["run"])
        return state

    def load_model(self, fresh, vec, tensorboard: str | None):
        """The saved model on ``vec``; ``fresh``: a new model of the same recipe, whose
        settings stand in for the zip's pickled entries."""

        def read(path: Path):
            with zipfile.ZipFile(path) as archive:
                data = json.loads(archive.read("data"))
            pickled = [k for k, v in data.items() if isinstance(v, dict) and SERIALIZED in v]
            foreign = [k for k in pickled if not hasattr(fresh, k)]
            if foreign:
                raise ResumeError(
                    f"{path} holds pickled entries this training does not make "
                    f"({', '.join(foreign[:5])}); it is not read: start afresh"
                )
            custom = {k: getattr(fresh, k) for k in pickled}
            algorithm = type(fresh)
            return algorithm.load(
                path, env=vec, device="cpu", tensorboard_log=tensorboard, custom_objects=custom
            )

        model = self._read(".zip", read)
        if isinstance(model, DQN):
            self._read(".buffer.npz", lambda p: _restore_buffer(model.replay_buffer, p))
        return model

    def best(self) -> dict:
        return self._read(
            ".best.pt", lambda p: torch.load(p, map_location="cpu", weights_only=True)
        )

    def _read(self, suffix: str, read: Callable[[Path], object]):
        path = self.file(suffix)
        try:
            return read(path)
        except ResumeError:
            raise
        except UNREADABLE as exc:
            raise ResumeError(
                f"the resume point's {path} cannot be read ({type(exc).__name__}: "
                f"{str(exc)[:120]}); start afresh without --resume"
            ) from None

    def remove(self) -> None:
        for path in [*self.files, self.file(".buffer.pkl")]:  # .pkl: points from before
            path.unlink(missing_ok=True)
            path.with_name(path.name + ".new").unlink(missing_ok=True)


def _restore_buffer(buffer, path: Path) -> None:
    """Fill ``buffer`` (a fresh one of the same shape) from the arrays at ``path``."""
    with np.load(path, allow_pickle=False) as saved:
        for name in BUFFER_ARRAYS:
            array, wanted = saved[name], getattr(buffer, name)
            if array.shape != wanted.shape or array.dtype != wanted.dtype:
                raise InputError(f"{name} is {array.shape} {array.dtype}, not {wanted.shape}")
            setattr(buffer, name, array.copy())
        buffer.pos, full = (int(v) for v in saved["meta"])
        buffer.full = bool(full)
