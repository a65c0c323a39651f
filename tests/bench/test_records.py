"""Episode records: the failure of an episode without route progress, old records read with today's reasons."""

import json
from dataclasses import asdict

from lbc.bench.records import FAILURE_REASONS, OFF_ROUTE_FAILURE_M, EpisodeRecord, no_progress_failure
from lbc.bench.report_data import outcomes


def _record(failure, end_off_route_m, success=False):
    return EpisodeRecord(suite="nocrash", task="regular", town="town01", weather="ClearNoon", weather_split="train",
                         seed=0, route_id=0, agent="privileged", label="PV", success=success, failure=failure,
                         time_s=150.0, time_limit_s=400.0, distance_m=800.0, route_length_m=540.0,
                         route_completion=0.2, steps=1500, wall_s=20.0, end_off_route_m=end_off_route_m)


def test_no_progress_far_from_the_route_is_off_route_near_it_stuck():
    assert no_progress_failure(OFF_ROUTE_FAILURE_M + 58.7) == "off_route"
    assert no_progress_failure(0.3) == no_progress_failure(OFF_ROUTE_FAILURE_M) == "stuck"
    assert no_progress_failure(None) == "stuck"  # records before the distance was kept
    # a car that drove on without progress left its route, wherever it ended; one that stood or crawled is stuck
    assert no_progress_failure(5.7, OFF_ROUTE_FAILURE_M + 280.0) == "off_route"
    assert no_progress_failure(0.3, 2.5) == no_progress_failure(0.3, None) == "stuck"
    assert {"stuck", "off_route"} <= set(FAILURE_REASONS)


def test_an_older_stuck_record_that_ended_off_its_route_counts_as_off_route():
    old = EpisodeRecord(**json.loads(json.dumps(asdict(_record("stuck", 78.72)))))  # as read from its JSON line
    records = [old, _record("stuck", 1.5), _record("collision", 0.2), _record(None, 0.0, success=True)]
    assert [r.failure_reason for r in records] == ["off_route", "stuck", "collision", None]
    counts = outcomes(records)
    assert (counts["off_route"], counts["stuck"], counts["collision"], counts["successes"]) == (1, 1, 1, 1)
