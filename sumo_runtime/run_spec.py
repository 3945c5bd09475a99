"""One run specification: what a simulation run is, validated once for every entry point.

``lalight run``, ``bench``, ``agent``, ``serve``, ``train`` and the MCP ``load_scenario`` tool
all build a ``RunSpec``; a new run option is one field here, one argument in
``add_run_arguments`` and one pair of lines in ``from_args`` / ``to_argv``.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import dataclass, field, replace

from .errors import InputError
from .events import SCENARIOS_HELP, parse_scenario
from .interlock import InterlockConfig
from .sources import network_name

MAX_HORIZON = 86400.0  # one simulated day
MAX_INTERVAL = 600
MAX_DETECTOR = 1000.0
DEFAULT_JUNCTION_BLOCKER = 60.0
BLOCKER_NEVER = "never"  # --ignore-junction-blocker's word for no wait limit


# RESCO's timing (Ault & Sharon, NeurIPS 2021): a decision every 10 s, 3 s yellow, 200 m of
# detection; arterial4x4 every 5 s with 2 s yellow. Keyed by the network's name.
TIMINGS = ("default", "resco")
RESCO_TIMING = {"interval": 10.0, "yellow": 3.0, "detector_length": 200.0}
RESCO_TIMING_BY_NETWORK = {"arterial4x4": {"interval": 5.0, "yellow": 2.0}}
TIMED_OPTIONS = {"interval": 5.0, "yellow": 3.0, "detector_length": 150.0}  # their defaults
PHASE_SETS = ("program", "pairs")


class RunSpecError(InputError):
    """A run parameter out of range; the message names it and what is valid."""


def finite(name: str, value: float) -> float:
    """``value`` as a float, or RunSpecError naming ``name`` when it is not a finite number."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise RunSpecError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(number):
        raise RunSpecError(f"{name} must be a finite number, got {value}")
    return number


@dataclass(frozen=True)
class RunSpec:
    """A network (bundled name, .sumocfg, or .net.xml with ``routes``), a scenario and its
    seed, how long to run, the decision interval, the interlock timings and the detector
    length. Constructing one validates it."""

    network: str = "four_way"
    routes: tuple[str, ...] = ()
    scenario: str = "normal"
    seed: int = 1
    horizon: float = 3600.0
    interval: float = 5.0
    interlock: InterlockConfig = field(default_factory=InterlockConfig)
    detector_length: float = 150.0
    # s a vehicle stands inside a junction before its foes drive past it (SUMO's
    # --ignore-junction-blocker); None: never, so a vehicle stuck in the box blocks for good.
    # 60 s by default: without it two lights joined by short links can lock each other's
    # junction boxes for the rest of the hour (docs/results.md, "Real networks")
    ignore_junction_blocker: float | None = DEFAULT_JUNCTION_BLOCKER
    # "resco": interval, yellow and detector length are RESCO's for this network (TIMINGS)
    timing: str = "default"
    # "program": the green phases of each light's own program; "pairs": every useful
    # conflict-free combination of movements (sumo_runtime.phase_pairs)
    phases: str = "program"

    def __post_init__(self) -> None:
        if not isinstance(self.network, str) or not self.network.strip():
            raise RunSpecError("network must be a bundled name or a network file path")
        object.__setattr__(self, "routes", tuple(self.routes))
        try:
            parse_scenario(self.scenario)
        except ValueError:
            raise RunSpecError(
                f"unknown scenario {self.scenario!r}; valid: {SCENARIOS_HELP}"
            ) from None
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise RunSpecError(f"seed must be a non-negative integer, got {self.seed!r}")
        if self.timing not in TIMINGS:
            raise RunSpecError(f"unknown timing {self.timing!r}; valid: {', '.join(TIMINGS)}")
        if self.phases not in PHASE_SETS:
            raise RunSpecError(f"unknown phase set {self.phases!r}; valid: {', '.join(PHASE_SETS)}")
        if self.timing == "resco":  # RESCO's values for this network replace the fields
            resco = RESCO_TIMING | RESCO_TIMING_BY_NETWORK.get(network_name(self.network), {})
            object.__setattr__(self, "interval", resco["interval"])
            object.__setattr__(self, "detector_length", resco["detector_length"])
            object.__setattr__(self, "interlock", replace(self.interlock, yellow=resco["yellow"]))
        horizon = finite("horizon", self.horizon)
        if not 1 <= horizon <= MAX_HORIZON:
            raise RunSpecError(f"horizon must be from 1 to {MAX_HORIZON:g} s, got {horizon:g}")
        interval = finite("interval", self.interval)
        if interval != int(interval) or not 1 <= interval <= MAX_INTERVAL:
            raise RunSpecError(
                f"the decision interval must be a whole number of seconds from 1 to "
                f"{MAX_INTERVAL} (SUMO steps 1 s), got {interval:g}"
            )
        length = finite("detector length", self.detector_length)
        if not 0 < length <= MAX_DETECTOR:
            raise RunSpecError(
                f"detector length must be above 0 and at most {MAX_DETECTOR:g} m, got {length:g}"
            )
        if self.ignore_junction_blocker is not None:
            wait = finite("ignore-junction-blocker", self.ignore_junction_blocker)
            if wait < 0:
                raise RunSpecError(f"ignore-junction-blocker must be >= 0 s, got {wait:g}")
            object.__setattr__(self, "ignore_junction_blocker", wait)
        object.__setattr__(self, "horizon", horizon)
        object.__setattr__(self, "interval", interval)
        object.__setattr__(self, "detector_length", length)

    @property
    def steps_per_decision(self) -> int:
        return int(self.interval)

    def with_seed(self, seed: int) -> RunSpec:
        return replace(self, seed=seed)

    def to_argv(self) -> list[str]:
        """The command-line arguments that ``from_args`` turns back into this spec."""
        cfg = self.interlock
        argv = [
            "--network", self.network,
            "--scenario", self.scenario,
            "--seed", str(self.seed),
            "--horizon", repr(self.horizon),
            "--interval", repr(self.interval),
            "--yellow", repr(cfg.yellow),
            "--all-red", repr(cfg.all_red),
            "--min-green", repr(cfg.min_green),
            "--detector-length", repr(self.detector_length),
        ]  # fmt: skip
        if self.timing != "default":  # it sets the interval, yellow and detector length
            timed = {"--interval", "--yellow", "--detector-length"}
            argv = [x for i, x in enumerate(argv) if x not in timed and argv[i - 1] not in timed]
            argv += ["--timing", self.timing]
        if cfg.max_green is not None:
            argv += ["--max-green", repr(cfg.max_green)]
        if self.routes:
            argv += ["--routes", ",".join(self.routes)]
        # last, so that the argv of a spec from before the option (it meant never) is the old
        # argv with this pair appended
        blocker = self.ignore_junction_blocker
        argv += ["--ignore-junction-blocker", BLOCKER_NEVER if blocker is None else repr(blocker)]
        if self.phases != "program":
            argv += ["--phases", self.phases]
        return argv


def with_junction_blocker(argv: list[str]) -> list[str]:
    """A saved ``to_argv`` as it reads now: one from before --ignore-junction-blocker existed
    (2026-12-17) left it out, which meant never."""
    if "--ignore-junction-blocker" in argv:
        return argv
    return [*argv, "--ignore-junction-blocker", BLOCKER_NEVER]


def add_run_arguments(
    parser: argparse.ArgumentParser,
    *,
    network_default: str | None = None,
    single_run: bool = True,
    network_help: str = "",
    network_required: bool = True,
) -> None:
    """Add the run options to ``parser``. ``single_run=False`` leaves out network, routes,
    scenario and seed, for commands that take lists of them (``bench``). ``network_help``
    is added to the --network help; ``network_required=False`` leaves a missing --network
    to the command (``agent --url`` drives the server's own)."""
    if single_run:
        parser.add_argument(
            "--network",
            required=network_default is None and network_required,
            default=network_default,
            help="three_way, four_way, shanghai, a .sumocfg file, or a .net.xml with --routes"
            + network_help,
        )
        parser.add_argument("--routes", default="", help="route files (comma separated)")
        parser.add_argument("--scenario", default="normal", help=SCENARIOS_HELP)
        parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--horizon", type=float, default=3600.0, help="simulated seconds")
    parser.add_argument(
        "--timing",
        choices=TIMINGS,
        default="default",
        help="resco: RESCO's benchmark timing, a decision every 10 s, 3 s yellow, 200 m "
        "detection (arterial4x4: every 5 s, 2 s yellow); replaces --interval, --yellow and "
        "--detector-length (default: default, those options' own values)",
    )
    parser.add_argument(
        "--interval", type=float, default=None, help="decision interval, whole seconds (default 5)"
    )
    parser.add_argument(
        "--phases",
        choices=PHASE_SETS,
        default="program",
        help="the green phases every controller chooses among: program, each light's own "
        "program; pairs, every useful conflict-free combination of movements from the "
        "network's conflict matrix, as dual-ring controllers use (default: program)",
    )
    parser.add_argument("--yellow", type=float, default=None, help="seconds (default 3)")
    parser.add_argument("--all-red", type=float, default=0.0, help="seconds")
    parser.add_argument("--min-green", type=float, default=5.0, help="seconds")
    parser.add_argument("--max-green", type=float, default=None, help="seconds (default: none)")
    parser.add_argument(
        "--detector-length",
        type=float,
        default=None,
        help="metres of detection per approach (default 150)",
    )
    parser.add_argument(
        "--ignore-junction-blocker",
        type=junction_blocker_wait,
        default=DEFAULT_JUNCTION_BLOCKER,
        metavar=f"SECONDS|{BLOCKER_NEVER}",
        help="let vehicles drive past one that has stood this long inside a junction "
        f"(SUMO's option of that name; default {DEFAULT_JUNCTION_BLOCKER:g}; {BLOCKER_NEVER}: "
        "no limit; teleporting stays off either way)",
    )


def junction_blocker_wait(text: str) -> float | None:
    """--ignore-junction-blocker's value: seconds, or 'never' (None)."""
    if text.strip().lower() == BLOCKER_NEVER:
        return None
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected seconds or '{BLOCKER_NEVER}', got {text!r}"
        ) from None


def check_timing_options(args: argparse.Namespace) -> None:
    """``--timing resco`` sets the interval, yellow and detector length: refuse them besides."""
    if getattr(args, "timing", "default") == "default":
        return
    changed = [n for n in TIMED_OPTIONS if getattr(args, n) is not None]
    if changed:
        options = ", ".join("--" + n.replace("_", "-") for n in changed)
        raise RunSpecError(
            f"--timing resco sets the interval, yellow and detector length itself; "
            f"leave out {options}, or use --timing default"
        )


def _given(args: argparse.Namespace, name: str) -> float:
    """A timing option's value, its default when not given."""
    value = getattr(args, name)
    return TIMED_OPTIONS[name] if value is None else value


def interlock_from_args(args: argparse.Namespace) -> InterlockConfig:
    try:
        return InterlockConfig(
            yellow=_given(args, "yellow"),
            all_red=args.all_red,
            min_green=args.min_green,
            max_green=args.max_green,
        )
    except ValueError as exc:
        raise RunSpecError(str(exc)) from None


def from_args(args: argparse.Namespace, **overrides) -> RunSpec:
    """The spec of parsed ``add_run_arguments`` options; ``overrides`` fill what a
    ``single_run=False`` parser left out, or replace a parsed value."""
    check_timing_options(args)
    fields = {
        "horizon": args.horizon,
        "interval": _given(args, "interval"),
        "interlock": interlock_from_args(args),
        "detector_length": _given(args, "detector_length"),
        "ignore_junction_blocker": args.ignore_junction_blocker,
        "timing": args.timing,
        "phases": args.phases,
    }
    if hasattr(args, "network"):
        fields.update(
            network=args.network,
            routes=tuple(r for r in args.routes.split(",") if r),
            scenario=args.scenario,
            seed=args.seed,
        )
    fields.update(overrides)
    return RunSpec(**fields)
