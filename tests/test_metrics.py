from __future__ import annotations

from pathlib import Path

from sumo_runtime.metrics import Metrics, compute_metrics, read_tripinfo

TRIPINFO = """<tripinfos>
  <tripinfo id="a" depart="0" departDelay="0" arrival="100" duration="100" waitingTime="20"
            timeLoss="30" vType="lalight_car"/>
  <tripinfo id="b" depart="10" departDelay="5" arrival="-1" duration="200" waitingTime="150"
            timeLoss="170" vType="lalight_car"/>
  <tripinfo id="e" depart="3" departDelay="1" arrival="63" duration="60" waitingTime="4"
            timeLoss="10" vType="lalight_emergency"/>
  <tripinfo id="u" depart="-1" departDelay="300" arrival="-1" duration="0" waitingTime="0"
            vType="lalight_car"/>
  <tripinfo id="rbi0_1" depart="50" departDelay="0" arrival="-1" duration="300"
            waitingTime="300" vType="lalight_incident"/>
</tripinfos>"""


def test_unfinished_and_undeparted_trips_count(tmp_path: Path) -> None:
    path = tmp_path / "tripinfo.xml"
    path.write_text(TRIPINFO)
    m = compute_metrics(read_tripinfo(path))
    assert m.vehicles == 4  # the roadblock vehicle is not a trip
    assert m.unfinished == 2 and m.finished == 2
    assert m.att == (100 + 205 + 61 + 300) / 4
    assert m.awt == (20 + 155 + 5 + 300) / 4
    assert (m.aett, m.aewt, m.emergency_vehicles) == (61.0, 5.0, 1)


def test_resco_delay_counts_finished_and_never_departed_trips(tmp_path: Path) -> None:
    path = tmp_path / "tripinfo.xml"
    path.write_text(TRIPINFO)
    # a: time loss 30; e: 10 + 1 s late departure; u never departed: its whole 300 s wait;
    # b, still driving at the horizon, is left out as RESCO leaves it out
    metrics = compute_metrics(read_tripinfo(path))
    assert metrics.delay == round((30 + 11 + 300) / 3, 3)
    # a record from before delay existed (a resumed sweep's old run) has none, not a 0
    old = {k: v for k, v in metrics.as_dict().items() if k != "delay"}
    assert (
        Metrics.from_dict(old).delay is None and Metrics.from_dict(old).as_dict()["delay"] is None
    )
