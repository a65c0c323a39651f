"""Episode records: the failure of an episode without route progress; reading and resuming an episodes file."""

import pytest

from lbc.benchmark.records import (FAILURE_REASONS, OFF_ROUTE_FAILURE_M, EpisodeRecord, append_record,
                               no_progress_failure, read_records, resume_records)
from lbc.benchmark.report_data import outcomes
from lbc.errors import LbcError


def _record(failure, end_off_route_m, success=False, route_id=0):
    return EpisodeRecord(suite="nocrash", task="regular", town="town01", weather="ClearNoon", weather_split="train",
                         seed=0, route_id=route_id, agent="privileged", label="PV", success=success, failure=failure,
                         time_s=150.0, time_limit_s=400.0, distance_m=800.0, route_length_m=540.0,
                         route_completion=0.2, steps=1500, wall_s=20.0, end_off_route_m=end_off_route_m)


def test_no_progress_far_from_the_route_is_off_route_near_it_stuck():
    assert no_progress_failure(OFF_ROUTE_FAILURE_M + 58.7, 0.0) == "off_route"
    assert no_progress_failure(0.3, 0.0) == no_progress_failure(OFF_ROUTE_FAILURE_M, 0.0) == "stuck"
    # a car that drove on without progress left its route, wherever it ended; one that stood or crawled is stuck
    assert no_progress_failure(5.7, OFF_ROUTE_FAILURE_M + 280.0) == "off_route"
    assert no_progress_failure(0.3, 2.5) == "stuck"
    assert {"stuck", "off_route"} <= set(FAILURE_REASONS)


def test_outcomes_count_each_failure_once():
    records = [_record("off_route", 78.72), _record("stuck", 1.5), _record("collision", 0.2),
               _record(None, 0.0, success=True)]
    counts = outcomes(records)
    assert (counts["off_route"], counts["stuck"], counts["collision"], counts["successes"]) == (1, 1, 1, 1)


def test_a_resume_cuts_the_torn_line_a_kill_left_and_appends_on_a_line_of_its_own(tmp_path):
    path = tmp_path / "episodes.jsonl"
    for i in range(2):
        append_record(path, _record(None, 0.0, success=True, route_id=i))
    whole = path.read_bytes()
    path.write_bytes(whole + _record("collision", 0.2, route_id=2).to_json()[:57].encode())  # killed mid-write
    assert [r.route_id for r in read_records(path)] == [0, 1]  # the torn line is no record
    assert [r.route_id for r in resume_records(path)] == [0, 1]
    assert path.read_bytes() == whole
    append_record(path, _record("collision", 0.2, route_id=2))
    assert [r.route_id for r in read_records(path)] == [0, 1, 2]


def test_a_damaged_complete_line_is_one_clear_error(tmp_path):
    path = tmp_path / "episodes.jsonl"
    append_record(path, _record(None, 0.0, success=True))
    with open(path, "a") as f:
        f.write('{"suite": "nocrash"}\n')
    with pytest.raises(LbcError, match="line 2, is no episode record"):
        read_records(path)
