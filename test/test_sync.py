"""Latest-sample synchroniser: freshness window, future tolerance, reset on a backward jump."""

import math

import pytest

from rubberfric_ros.core.sync import LatestSampleSync


def test_missing_input_is_none_and_infinitely_old():
    sync = LatestSampleSync()
    assert sync.get('velocity', 1.0, 0.1) is None
    assert sync.age('velocity', 1.0) == math.inf


def test_latest_sample_wins_and_ages_against_the_cycle_stamp():
    sync = LatestSampleSync()
    sync.put('velocity', 10.00, 'a')
    sync.put('velocity', 10.02, 'b')
    sample = sync.get('velocity', 10.05, 0.05)
    assert sample is not None and sample.value == 'b' and sample.stamp == 10.02
    assert sync.age('velocity', 10.05) == pytest.approx(0.03)


def test_stale_sample_is_refused_at_the_boundary():
    sync = LatestSampleSync()
    sync.put('steering', 5.0, 0.1)
    assert sync.get('steering', 5.1, 0.1) is not None
    assert sync.get('steering', 5.1001, 0.1) is None


def test_future_sample_within_tolerance_only():
    sync = LatestSampleSync(future_tolerance=0.01)
    sync.put('velocity', 2.005, 1)
    assert sync.get('velocity', 2.0, 0.1) is not None
    sync.put('velocity', 2.02, 2)
    assert sync.get('velocity', 2.0, 0.1) is None


def test_backward_jump_drops_the_old_timeline():
    sync = LatestSampleSync()
    sync.put('velocity', 20.0, 'old')
    sync.put('steering', 20.0, 'old')
    assert sync.observe(20.0) == 0.0
    assert sync.observe(25.0) == 0.0
    # The bag loops: the cycle stamp falls back to 20.01; the old 20.0 sample would look fresh.
    assert sync.observe(20.01) == pytest.approx(4.99)
    assert sync.resets == 1
    assert sync.latest('velocity') is None and sync.latest('steering') is None


def test_samples_of_the_new_timeline_survive_the_jump():
    sync = LatestSampleSync(future_tolerance=0.01)
    sync.put('velocity', 20.1, 'old')
    sync.observe(20.119)
    # Arrived after the last old cycle, stamped on the new timeline: kept.
    sync.put('velocity', 20.02, 'new')
    # Arrived after the last old cycle but far ahead of the new one: dropped.
    sync.put('steering', 20.5, 'old-ish')
    assert sync.observe(20.02) == pytest.approx(0.099)
    assert sync.latest('velocity').value == 'new'
    assert sync.latest('steering') is None
    assert sync.observe(20.03) == 0.0 and sync.resets == 1


def test_non_finite_stamp_rejected():
    sync = LatestSampleSync()
    with pytest.raises(ValueError, match='stamp'):
        sync.put('velocity', math.nan, 0)
    with pytest.raises(ValueError, match='future_tolerance'):
        LatestSampleSync(future_tolerance=-1.0)
    assert sync.observe(math.inf) == 0.0
