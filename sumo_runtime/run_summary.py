"""What every runner writes: one ``summary.json`` per run, and its one-screen text."""

from __future__ import annotations

import json
from dataclasses import MISSING, asdict, dataclass, fields
from pathlib import Path

from .errors import InputError
from .interlock import InterlockConfig
from .metrics import DEADLOCK_SHARE, Metrics
from .run_setup import PreparedRun
from .run_spec import RunSpec

SUMMARY_FILE = "summary.json"


@dataclass(frozen=True)
class AgentFigures:
    """The agent controllers' own counts (absent for the signal controllers). The LLM's
    requests are measured in characters of what was sent (tools, system prompt, messages, as
    JSON), ``cacheable_chars`` the part that repeats the start of a recent request (what a
    provider's prompt cache can serve), and in the provider's tokens."""

    llm: str
    decisions: int
    fallbacks: int
    blocked_phase_greens: int
    llm_calls: int
    request_chars: int = 0
    cacheable_chars: int = 0
    response_chars: int = 0
    tokens_in: int = 0
    tokens_out: int = 0
    tokens_cached: int = 0
    pace: float = 0.0  # network mode: simulated s per wall s asked for; 0 = unpaced
    wall_per_simulated: float = 0.0  # paced runs only: wall s per simulated s (1.0 on time)
    # simulated s at which the agent joined the run: with --url another client, or the
    # server's autopilot, may have driven it before (the metrics cover the whole run)
    started_at: float = 0.0

    def rates(self, horizon: float) -> dict[str, float]:
        """Per simulated hour and per request, and the cacheable share of the requests."""
        hours = horizon / 3600
        per_request = self.request_chars / self.llm_calls if self.llm_calls else 0.0
        return {
            "llm_calls_per_hour": round(self.llm_calls / hours, 1),
            "request_chars_per_hour": round(self.request_chars / hours),
            "tokens_in_per_hour": round(self.tokens_in / hours),
            "request_chars_per_call": round(per_request),
            "cacheable_share": round(self.cacheable_chars / self.request_chars, 4)
            if self.request_chars
            else 0.0,
            "llm_decision_share": round(1 - self.fallbacks / self.decisions, 4)
            if self.decisions
            else 0.0,
        }


@dataclass(frozen=True)
class RunSummary:
    network: str  # the network's label: a bundled name or the file stem
    scenario: str
    controller: str
    seed: int
    horizon: float
    metrics: Metrics
    junctions: int
    incidents: int
    sensor_outage_share: float
    synthetic_network: bool
    agent: AgentFigures | None = None
    spec: RunSpec | None = None  # what was asked for; None when a remote server chose
    wall_seconds: float | None = None  # not written: it differs between identical runs

    @classmethod
    def of_run(
        cls,
        prepared: PreparedRun,
        controller: str,
        metrics: Metrics,
        agent: AgentFigures | None = None,
        wall_seconds: float | None = None,
    ) -> RunSummary:
        network = prepared.network
        approaches = sum(len(j.incoming_edges) for j in network.junctions.values())
        bundled = prepared.source.bundled
        return cls(
            network=prepared.source.label,
            scenario=prepared.spec.scenario,
            controller=controller,
            seed=prepared.spec.seed,
            horizon=prepared.spec.horizon,
            metrics=metrics,
            junctions=len(network.junctions),
            incidents=len(prepared.schedule.incidents),
            sensor_outage_share=round(prepared.schedule.outage_share(approaches), 4),
            synthetic_network=bool(bundled and bundled.synthetic),
            agent=agent,
            spec=prepared.spec,
            wall_seconds=wall_seconds,
        )

    def as_dict(self) -> dict:
        """The flat record of summary.json (and of a benchmark row)."""
        data = {
            "network": self.network,
            "scenario": self.scenario,
            "controller": self.controller,
            "seed": self.seed,
            "horizon": self.horizon,
            **self.metrics.as_dict(),
            "junctions": self.junctions,
            "incidents": self.incidents,
            "sensor_outage_share": self.sensor_outage_share,
            "synthetic_network": self.synthetic_network,
        }
        if self.agent is not None:
            data.update(asdict(self.agent))
            data.update(self.agent.rates(self.horizon))
        if self.spec is not None:
            data["spec"] = asdict(self.spec)
        return data

    def write(self, folder: Path) -> Path:
        path = Path(folder) / SUMMARY_FILE
        path.write_text(json.dumps(self.as_dict(), indent=1, sort_keys=True))
        return path

    @classmethod
    def read(cls, path: Path) -> RunSummary:
        """A summary.json as written by ``write``; ValueError names the file and the field
        that is missing or malformed."""
        try:
            data = json.loads(Path(path).read_text())
        except json.JSONDecodeError as exc:
            raise InputError(f"{path}: not JSON ({exc.msg})") from None
        if not isinstance(data, dict):
            raise InputError(f"{path}: not a run summary (expected a JSON object)")
        try:
            metrics = Metrics.from_dict(data, _number)
            agent = None
            if "llm" in data:
                agent = AgentFigures(
                    llm=str(data["llm"]),
                    **{
                        # a summary written before a figure existed lacks it: its default
                        f.name: (float if f.type == "float" else int)(_number(data, f.name))
                        if f.name in data or f.default is MISSING
                        else f.default
                        for f in fields(AgentFigures)
                        if f.name != "llm"
                    },
                )
            return cls(
                network=str(data["network"]),
                scenario=str(data["scenario"]),
                controller=str(data["controller"]),
                seed=int(_number(data, "seed")),
                horizon=_number(data, "horizon"),
                metrics=metrics,
                junctions=int(_number(data, "junctions")),
                incidents=int(_number(data, "incidents")),
                sensor_outage_share=_number(data, "sensor_outage_share"),
                synthetic_network=bool(data["synthetic_network"]),
                agent=agent,
                spec=_spec(data["spec"]) if "spec" in data else None,
            )
        except KeyError as exc:
            raise InputError(f"{path}: field {exc.args[0]!r} is missing") from None
        except (TypeError, ValueError) as exc:
            raise InputError(f"{path}: {exc}") from None

    def text(self) -> str:
        """The few lines ``lalight run`` and ``lalight agent`` print."""
        m = self.metrics
        # no emergency vehicle: no emergency figures (0.0 would read as a perfect one)
        emergency = f"   AETT {m.aett:.1f} s   AEWT {m.aewt:.1f} s" if m.emergency_vehicles else ""
        lines = [
            f"{self.network} / {self.scenario} / {self.controller} / seed {self.seed}: "
            f"{_count(m.vehicles, 'vehicle')} ({m.emergency_vehicles} emergency), "
            f"{m.unfinished} unfinished at t={self.horizon:g} s",
            f"  ATT {m.att:.1f} s   AWT {m.awt:.1f} s{emergency}",
        ]
        if m.delay is not None:
            lines.append(
                f"  delay {m.delay:.1f} s (RESCO's: finished trips' time loss and departure "
                "delay, never-departed vehicles' wait)"
            )
        if m.stuck_vehicles:
            lines.append(
                f"  {_count(m.stuck_vehicles, 'vehicle')} stuck (stood still >= 300 s at once; "
                f"{m.stuck_emergency} emergency), longest stop {m.longest_stop:.0f} s"
            )
            if m.stuck_at:
                where = ", ".join(f"{light} ({n})" for light, n in m.stuck_at)
                lines.append(f"  lights with the most of them: {where}")
            else:  # "2 vehicles stuck" and no place: say where they are not
                lines.append("  none of them on a light's approaches or inside a junction")
            if m.stuck_share >= DEADLOCK_SHARE:
                lines.append(
                    f"  DEADLOCK: stuck vehicles account for {m.stuck_share:.0%} of all "
                    "waiting; these metrics measure a gridlock more than the signal control"
                )
        if self.agent is not None:
            a = self.agent
            lines.append(
                f"  decisions {a.decisions} by {a.llm}, fallbacks {a.fallbacks}, "
                f"LLM calls {a.llm_calls}"
            )
            if a.started_at:
                lines.append(
                    f"  the agent joined at t={a.started_at:g} s: before that the server's "
                    "autopilot or another client drove, and the metrics cover the whole run"
                )
            if a.llm_calls:
                r = a.rates(self.horizon)
                lines.append(
                    f"  per simulated hour: {r['llm_calls_per_hour']:g} LLM calls, "
                    f"{r['request_chars_per_hour'] / 1e6:.2f} M request chars "
                    f"({r['cacheable_share']:.0%} cacheable), "
                    f"{r['tokens_in_per_hour'] / 1e6:.2f} M input tokens"
                )
            if a.pace:
                lines.append(
                    f"  paced at {a.pace:g}x real time: wall / simulated time "
                    f"{a.wall_per_simulated:.3f}"
                )
        if self.synthetic_network:
            lines.append("  (shanghai is a synthetic reconstruction of the paper's network)")
        return "\n".join(lines)


def _count(n: int, thing: str) -> str:
    return f"{n} {thing}" if n == 1 else f"{n} {thing}s"


def _number(data: dict, name: str) -> float:
    value = data[name]
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise InputError(f"field {name!r} must be a number, got {value!r}")
    return value


def _spec(data: dict) -> RunSpec:
    # summaries from before 2026-12-17 have no such field: those runs had no wait limit
    fields_ = {"ignore_junction_blocker": None, **data, "routes": tuple(data.get("routes", ()))}
    fields_["interlock"] = InterlockConfig(**data["interlock"])
    return RunSpec(**fields_)
