from __future__ import annotations

import pytest

from sumo_runtime.demand import emergency_trips, generate_trips
from sumo_runtime.events import RBI_SHARE, build_schedule, parse_scenario
from sumo_runtime.network_file import load_network
from sumo_runtime.scenarios import BUNDLED, bundled_demand

FOUR = load_network(BUNDLED["four_way"].net_file)
SPEC = bundled_demand(FOUR, BUNDLED["four_way"])


def test_parse_scenario() -> None:
    assert parse_scenario("normal") == frozenset()
    assert parse_scenario("emv+so") == {"emv", "so"}
    with pytest.raises(ValueError, match="valid: normal, emv, rbi, so"):
        parse_scenario("fire")


def test_demand_is_seeded_and_peaks_inside_the_hour() -> None:
    a, b, c = generate_trips(SPEC, 1), generate_trips(SPEC, 1), generate_trips(SPEC, 2)
    assert a == b and a != c
    per_minute = [0] * 60
    for t in a:
        per_minute[t.depart // 60] += 1
    peak = max(range(60), key=lambda m: sum(per_minute[max(0, m - 3) : m + 4]))
    assert 20 <= peak <= 50
    assert sum(per_minute[25:45]) / 20 > 1.2 * sum(per_minute[:10]) / 10
    # turning ratios: about 65% through
    through = sum(
        t.destination in ("-E3", "-E1", "-E4", "-E2")
        and (t.origin, t.destination)
        in {("E1", "-E3"), ("E3", "-E1"), ("E2", "-E4"), ("E4", "-E2")}
        for t in a
    )
    assert 0.6 < through / len(a) < 0.7


def test_emergency_vehicles_are_one_percent() -> None:
    base = generate_trips(SPEC, 1)
    emv = emergency_trips(SPEC, len(base), 1)
    share = len(emv) / (len(base) + len(emv))
    assert 0.009 < share < 0.011
    assert all(t.vtype == "lalight_emergency" for t in emv)
    assert len({t.origin for t in emv}) > 1


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_schedules_match_the_design(seed: int) -> None:
    s = build_schedule(FOUR, "rbi+so", seed, 3600.0)
    assert s.to_json() == build_schedule(FOUR, "rbi+so", seed, 3600.0).to_json()
    assert s.to_json() != build_schedule(FOUR, "rbi+so", seed + 10, 3600.0).to_json()
    total = sum(i.end - i.start for i in s.incidents)
    assert total == pytest.approx(RBI_SHARE * 3600, abs=len(s.incidents))
    spans = sorted((i.start, i.end) for i in s.incidents)
    assert all(a[1] <= b[0] for a, b in zip(spans, spans[1:], strict=False))  # one at a time
    for inc in s.incidents:
        assert inc.blocked_movements and set(inc.blocked_movements) <= set(inc.affected_movements)
        assert 0 < len(inc.lanes) < len(FOUR.edge_lanes[inc.edge])
    assert 0.07 <= s.outage_share(4) <= 0.13
    assert all(0 < o.end - o.start <= 90 for o in s.outages if o.start > 0)


def test_scenario_parts_are_independent() -> None:
    """Adding a kind of event never changes the others: same seed, same incidents."""
    alone = build_schedule(FOUR, "rbi", 4, 3600.0)
    combined = build_schedule(FOUR, "emv+rbi+so", 4, 3600.0)
    assert alone.incidents == combined.incidents and alone.outages == []
