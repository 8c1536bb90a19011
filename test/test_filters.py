# Copyright 2026 The rubberfric_ros authors
#
# Licensed under the Apache License, Version 2.0 (the "License");
# you may not use this file except in compliance with the License.
# You may obtain a copy of the License at
#
#     http://www.apache.org/licenses/LICENSE-2.0
#
# Unless required by applicable law or agreed to in writing, software
# distributed under the License is distributed on an "AS IS" BASIS,
# WITHOUT WARRANTIES OR CONDITIONS OF ANY KIND, either express or implied.
# See the License for the specific language governing permissions and
# limitations under the License.

"""
Recursive estimators of the tread passes (tags I2, I4, I5, I10): properties and hand derivations.

The scalar Kalman filter of the friction level against the update written out by hand; a
constant truth is tracked within its reported uncertainty; a real step is accepted within the
stated number of passes; outliers are rejected; the variance grows without updates. The load
filter against a Kalman filter written with numpy matrices, and its load law against the
geometry of a chord; the velocity-offset filter against the same numpy Kalman filter.
"""

import math

from hypothesis import example, given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from rubberfric_ros.core.estimation.filters import (contact_length_load, LevelFilter,
                                                    load_contact_length, load_slope, LoadFilter,
                                                    OffsetFilter, Verdict)


def level(prior=1.0, prior_std=0.3, walk=0.1, model=0.0, gate=3.0, reinit=2):
    """Return a level filter with standard deviations given as such."""
    return LevelFilter(prior, prior_std ** 2, walk ** 2, model ** 2, gate, reinit)


# --- the friction level (I4) -----------------------------------------------------------------

@settings(max_examples=60, deadline=None)
@given(prior=st.floats(0.2, 2.0), prior_std=st.floats(0.05, 1.0), walk=st.floats(0.0, 0.5),
       model=st.floats(0.0, 0.1), z=st.floats(0.1, 2.0), r=st.floats(1e-6, 0.05),
       dt=st.floats(0.0, 2.0))
def test_update_equals_the_hand_derived_kalman_update(prior, prior_std, walk, model, z, r, dt):
    f = level(prior, prior_std, walk, model, gate=1e6)
    f.update(1.0, prior, 0.01)              # a first measurement at the prior: x unchanged
    x0, p0 = f.state.value, f.state.variance
    verdict = f.update(1.0 + dt, z, r)
    p = min(p0 + walk ** 2 * dt, prior_std ** 2)
    big_r = r + model ** 2
    k = p / (p + big_r)
    assert verdict == Verdict.ACCEPTED
    assert f.state.value == pytest.approx(x0 + k * (z - x0), rel=1e-12, abs=1e-15)
    assert f.state.variance == pytest.approx((1.0 - k) * p, rel=1e-12, abs=1e-18)
    value, variance = f.at(1.0 + dt)
    assert variance == pytest.approx((1.0 - k) * p + model ** 2, rel=1e-12)


@settings(max_examples=40, deadline=None)
@given(truth=st.floats(0.3, 1.5), sigma=st.floats(0.002, 0.05), seed=st.integers(0, 2 ** 32))
def test_a_constant_truth_is_tracked_within_the_reported_uncertainty(truth, sigma, seed):
    rng = np.random.default_rng(seed)
    f = level(prior=1.0, prior_std=0.5, walk=0.02, gate=5.0)
    for k in range(200):
        f.update(0.1 * k, truth + rng.normal(0.0, sigma), sigma ** 2)
    value, variance = f.at(20.0)
    # The random walk keeps P above zero; 5 standard deviations is a 6e-7 chance per example.
    assert abs(value - truth) <= 5.0 * math.sqrt(variance)
    assert math.sqrt(variance) < 2.0 * sigma + 0.02


@settings(max_examples=40, deadline=None)
@given(before=st.floats(0.8, 1.2), after=st.floats(0.1, 0.6), reinit=st.integers(1, 5),
       seed=st.integers(0, 2 ** 32))
@example(before=1.0, after=0.5, reinit=5, seed=36270699)
def test_a_real_step_is_accepted_after_reinit_count_passes(before, after, reinit, seed):
    rng = np.random.default_rng(seed)
    sigma = 0.01
    f = level(prior=before, prior_std=0.1, walk=0.01, gate=3.0, reinit=reinit)
    for k in range(30):
        f.update(0.1 * k, before + rng.normal(0.0, sigma), sigma ** 2)
    # The run re-initialises once its passes agree within the gate of their own mean: noise
    # kept within 1.4 sigma keeps any two within 2.8 of it (a normal draw of five passes
    # would disagree by chance about once in a hundred, hypothesis found one: seed 36270699).
    noise = np.clip(rng.normal(0.0, sigma, reinit), -1.4 * sigma, 1.4 * sigma)
    verdicts = [f.update(3.0 + 0.1 * k, after + noise[k], sigma ** 2) for k in range(reinit)]
    # Every pass of the run but the last is rejected; the last re-initialises.
    assert verdicts[:-1] == [Verdict.REJECTED] * (reinit - 1)
    assert verdicts[-1] == Verdict.REINITIALISED
    value, variance = f.at(3.0 + 0.1 * reinit)
    assert abs(value - after) < 5.0 * sigma
    assert variance < 0.02 ** 2


def test_the_first_measurement_is_not_gated_against_the_prior():
    # Ice under a tire whose prior is a dry road: the prior was wrong, not the pass.
    f = level(prior=1.24, prior_std=0.3, gate=3.0)
    assert f.update(1.0, 0.15, 1e-4) == Verdict.ACCEPTED
    assert f.state.value == pytest.approx(0.15, abs=0.002)
    assert f.update(1.1, 0.9, 1e-4) == Verdict.REJECTED


def test_an_outlier_is_rejected_and_does_not_move_the_level():
    f = level(prior=1.0, prior_std=0.05, walk=0.01, gate=3.0, reinit=2)
    for k in range(20):
        f.update(0.1 * k, 1.0, 1e-4)
    x = f.state.value
    assert f.update(2.0, 0.3, 1e-4) == Verdict.REJECTED
    assert f.state.value == x
    # A good pass ends the run, so a second outlier on the other side starts a new one.
    assert f.update(2.1, 1.001, 1e-4) == Verdict.ACCEPTED
    assert f.update(2.2, 1.8, 1e-4) == Verdict.REJECTED
    assert f.update(2.3, 1.0, 1e-4) == Verdict.ACCEPTED
    # Two outliers in a row that disagree with each other are no step either.
    assert f.update(2.4, 0.3, 1e-4) == Verdict.REJECTED
    assert f.update(2.5, 1.8, 1e-4) == Verdict.REJECTED
    assert abs(f.state.value - 1.0) < 0.01


@settings(max_examples=40, deadline=None)
@given(walk=st.floats(0.001, 1.0), gap=st.floats(0.0, 100.0))
def test_the_variance_grows_without_updates_up_to_the_prior(walk, gap):
    f = level(prior=1.0, prior_std=0.3, walk=walk, model=0.02)
    f.update(1.0, 1.0, 1e-4)
    p = f.state.variance
    _, grown = f.at(1.0 + gap)
    assert grown == pytest.approx(min(p + walk ** 2 * gap, 0.09) + 0.02 ** 2, rel=1e-12)
    # predict() (a pass without a sliding part) records the same growth and no change of x.
    f.predict(1.0 + gap)
    assert f.state.value == 1.0
    assert f.state.variance == pytest.approx(min(p + walk ** 2 * gap, 0.09), rel=1e-12)


def test_a_cycle_stamped_before_a_pass_sees_the_state_of_its_own_stamp():
    f = level()
    f.update(1.0, 0.8, 1e-4)
    before = f.at(1.5)
    f.update(2.0, 0.5, 1e-4)
    assert f.at(1.5) == before
    assert f.at(2.0)[0] != before[0]
    f.reset()
    assert f.at(5.0) == (1.0, 0.09)


# --- the load (I2, I5) -----------------------------------------------------------------------

@pytest.mark.parametrize('length', [0.02, 0.1, 0.158, 0.3])
def test_contact_length_law_is_the_chord_of_the_deflected_circle(length):
    k_z, r0 = 4e5, 0.316
    fz = contact_length_load(length, k_z, r0)
    delta = fz / k_z
    # Chord of a circle of radius R0 cut at depth delta: (l/2)^2 + (R0 - delta)^2 = R0^2.
    assert (length / 2) ** 2 + (r0 - delta) ** 2 == pytest.approx(r0 ** 2, rel=1e-14)
    assert load_contact_length(fz, k_z, r0) == pytest.approx(length, rel=1e-12)
    h = 1e-7
    slope = (contact_length_load(length + h, k_z, r0)
             - contact_length_load(length - h, k_z, r0)) / (2 * h)
    assert load_slope(length, k_z, r0) == pytest.approx(slope, rel=1e-6)
    with pytest.raises(ValueError):
        contact_length_load(2.5 * r0, k_z, r0)


def numpy_kalman(passes, r, tau, drift, prior_std):
    """Return (c, P) of Fz = c0 + c1 a_x + c2 a_y after ``passes`` by numpy matrices."""
    c, p, last = None, None, None
    for stamp, z, ax, ay in passes:
        phi = np.array([1.0, ax, ay])
        if c is None:
            # A diffuse static part: the limit P00 -> inf of the Kalman update, c0 = z - 0,
            # var(c0) = r + prior (ax^2 + ay^2), cov(c0, c_k) = -prior a_k.
            q = prior_std ** 2
            c = np.array([z, 0.0, 0.0])
            p = np.array([[r + q * (ax * ax + ay * ay), -q * ax, -q * ay],
                          [-q * ax, q, 0.0], [-q * ay, 0.0, q]])
        else:
            dt = stamp - last
            p = p + np.diag([r / tau * dt, drift * dt, drift * dt])
            s = phi @ p @ phi + r
            k = p @ phi / s
            c = c + k * (z - phi @ c)
            p = p - np.outer(k, phi @ p)
        last = stamp
    return c, p


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2 ** 32), tau=st.floats(0.1, 10.0))
def test_load_filter_equals_the_kalman_filter_written_with_matrices(seed, tau):
    rng = np.random.default_rng(seed)
    f = LoadFilter(tau, 0.0)
    r = 50.0 ** 2
    passes = [(0.1 * k, 4000.0 + rng.normal(0, 50), rng.normal(0, 3), rng.normal(0, 3))
              for k in range(30)]
    for stamp, z, ax, ay in passes:
        f.update(stamp, z, r, (ax, ay))
    c, p = numpy_kalman(passes, r, tau, LoadFilter.COEFFICIENT_DRIFT,
                        LoadFilter.COEFFICIENT_PRIOR_STD)
    np.testing.assert_allclose(f.state.coefficients, c, rtol=1e-9, atol=1e-6)
    np.testing.assert_allclose(f.state.covariance, p, rtol=1e-8, atol=1e-9)
    phi = np.array([1.0, 2.0, -1.5])
    value, variance, age = f.at(3.05, (2.0, -1.5))
    p_at = p + np.diag([r / tau * 0.15, LoadFilter.COEFFICIENT_DRIFT * 0.15,
                        LoadFilter.COEFFICIENT_DRIFT * 0.15])
    assert value == pytest.approx(phi @ c, rel=1e-12)
    assert variance == pytest.approx(phi @ p_at @ phi, rel=1e-9)
    assert age == pytest.approx(0.15)


def test_load_transfer_is_learned_and_followed_between_passes():
    # True load 4000 N + 150 N per m/s^2 of braking, passes every 0.1 s with 50 N of noise.
    rng = np.random.default_rng(4)
    f = LoadFilter(1.0, 0.0)
    for k in range(60):
        ax = 6.0 * math.sin(0.5 * k * 0.1)
        f.update(0.1 * k, 4000.0 - 150.0 * ax + rng.normal(0, 50), 50.0 ** 2, (ax, 0.0))
    c0, c1, _ = f.state.coefficients
    assert c0 == pytest.approx(4000.0, abs=60.0)
    assert c1 == pytest.approx(-150.0, abs=15.0)
    # Between passes the load follows the acceleration of each cycle.
    high, _, _ = f.at(6.0, (-5.0, 0.0))
    low, _, _ = f.at(6.0, (5.0, 0.0))
    assert high - low == pytest.approx(1500.0, rel=0.1)


def test_load_filter_with_no_pass_is_empty_and_a_restart_replaces_it():
    f = LoadFilter(1.0, 0.02)
    assert f.at(1.0) is None
    f.update(1.0, 3000.0, 100.0)
    value, variance, age = f.at(1.0)
    assert value == 3000.0 and variance == pytest.approx(100.0 + (0.02 * 3000.0) ** 2)
    f.update(0.5, 2000.0, 100.0)             # a stamp back in time restarts the filter
    assert f.at(0.5)[0] == 2000.0 and f.state.passes == 1
    with pytest.raises(ValueError):
        LoadFilter(0.0, 0.0)


def test_a_pass_at_the_latest_stamp_is_an_update_not_a_restart():
    # Two passes of one stamp (a re-sent message) are two measurements: the learned load
    # transfer and the shrunken covariance stay; 0.2 restarted the filter and dropped them.
    rng = np.random.default_rng(11)
    f = LoadFilter(1.0, 0.0)
    for k in range(40):
        ax = 5.0 * math.sin(0.7 * k)
        f.update(0.1 * k, 4000.0 - 150.0 * ax + rng.normal(0, 20), 20.0 ** 2, (ax, 0.0))
    before = f.state
    assert before.coefficients[1] == pytest.approx(-150.0, abs=10.0)
    after = f.update(before.stamp, 4000.0 - 150.0 * 2.0, 20.0 ** 2, (2.0, 0.0))
    assert after.passes == before.passes + 1
    assert after.coefficients[1] == pytest.approx(before.coefficients[1], abs=5.0)
    assert after.covariance[1][1] <= before.covariance[1][1]
    # The same update as a numpy Kalman step with dt = 0.
    phi = np.array([1.0, 2.0, 0.0])
    p = np.array(before.covariance)
    k = p @ phi / (phi @ p @ phi + 400.0)
    expected = np.array(before.coefficients) + k * (3700.0 - phi @ np.array(before.coefficients))
    np.testing.assert_allclose(after.coefficients, expected, rtol=1e-12)


@settings(max_examples=40, deadline=None)
@given(ax=st.floats(-8.0, 8.0), ay=st.floats(-8.0, 8.0), c1=st.floats(-200.0, 200.0),
       c2=st.floats(-200.0, 200.0))
def test_the_first_pass_takes_the_acceleration_at_that_pass_into_account(ax, ay, c1, c2):
    # The diffuse limit against a numpy Kalman update from a very wide static prior.
    q = LoadFilter.COEFFICIENT_PRIOR_STD ** 2
    p = np.diag([1e14, q, q])
    phi = np.array([1.0, ax, ay])
    k = p @ phi / (phi @ p @ phi + 30.0 ** 2)
    wide = np.array([0.0, c1, c2]) + k * (4000.0 - phi @ np.array([0.0, c1, c2]))
    np.testing.assert_allclose(
        LoadFilter(1.0, 0.0, prior_coefficients=(c1, c2)).update(0.0, 4000.0, 900.0,
                                                                 (ax, ay)).coefficients,
        wide, rtol=1e-6, atol=1e-3)
    # A first pass while braking: z includes the transfer. With a prior transfer (c1, c2) the
    # static part is z - c1 a_x - c2 a_y, the load at that pass is z with the pass's variance,
    # and at zero acceleration the static part's variance holds the transfer's prior.
    f = LoadFilter(1.0, 0.0, prior_coefficients=(c1, c2))
    z, r = 4000.0, 30.0 ** 2
    state = f.update(0.0, z, r, (ax, ay))
    assert state.coefficients[0] == pytest.approx(z - c1 * ax - c2 * ay, rel=1e-12)
    value, variance, _ = f.at(0.0, (ax, ay))
    assert value == pytest.approx(z, rel=1e-12)
    assert variance == pytest.approx(r, rel=1e-6, abs=1e-6)
    prior = LoadFilter.COEFFICIENT_PRIOR_STD ** 2
    assert f.at(0.0)[1] == pytest.approx(r + prior * (ax * ax + ay * ay), rel=1e-9)


def test_first_pass_while_braking_then_steady_passes_find_the_static_load():
    # 0.2 set c0 = z at the first pass however hard the car braked: a first pass at 6 m/s^2
    # of braking (+900 N) then 0 m/s^2 passes kept the static load wrong for tau, 1 s.
    f = LoadFilter(1.0, 0.0)
    f.update(0.0, 4900.0, 20.0 ** 2, (-6.0, 0.0))
    f.update(0.1, 4000.0, 20.0 ** 2, (0.0, 0.0))
    value, variance, _ = f.at(0.1)
    assert abs(value - 4000.0) < 2.0 * math.sqrt(variance)
    assert value == pytest.approx(4000.0, abs=25.0)


def test_an_equal_stamp_is_no_restart_but_an_earlier_one_is():
    f = LoadFilter(1.0, 0.0)
    f.update(1.0, 3000.0, 100.0)
    f.update(1.0, 3010.0, 100.0)
    assert f.state.passes == 2 and f.at(1.0)[0] == pytest.approx(3005.0, rel=1e-9)
    f.update(0.9, 2000.0, 100.0)
    assert f.state.passes == 1


def test_restart_again_after_a_jump():
    f = LoadFilter(1.0, 0.0)
    f.update(1.0, 3000.0, 100.0)
    f.update(0.5, 2000.0, 100.0)
    assert f.at(0.5)[0] == 2000.0 and f.state.passes == 1
    with pytest.raises(ValueError):
        LoadFilter(0.0, 0.0)


def steady_load(gate=5.0, reinit=2, relative_error=0.0):
    """Return a load filter after 20 passes at 4000 N (50 N noise), and its passes."""
    rng = np.random.default_rng(7)
    f = LoadFilter(1.0, relative_error, gate, reinit)
    passes = [(0.1 * k, 4000.0 + rng.normal(0, 50), rng.normal(0, 2), rng.normal(0, 2))
              for k in range(20)]
    for stamp, z, ax, ay in passes:
        f.update(stamp, z, 50.0 ** 2, (ax, ay))
    return f, passes


@settings(max_examples=40, deadline=None)
@given(z=st.one_of(st.floats(0.0, 3000.0), st.floats(5000.0, 1e9)), dt=st.floats(0.01, 1.0))
def test_a_load_outlier_is_rejected_and_leaves_the_filter_as_if_it_never_came(z, dt):
    """A pass far outside the gate moves nothing: the load after is the twin's without it."""
    f, passes = steady_load()
    twin, _ = steady_load()
    c, p = numpy_kalman(passes, 50.0 ** 2, 1.0, LoadFilter.COEFFICIENT_DRIFT,
                        LoadFilter.COEFFICIENT_PRIOR_STD)
    stamp = passes[-1][0] + dt
    phi = np.array([1.0, 1.0, -1.0])
    s = phi @ (p + np.diag([50.0 ** 2 / 1.0 * dt] + [LoadFilter.COEFFICIENT_DRIFT * dt] * 2)) \
        @ phi + 50.0 ** 2
    if (z - phi @ c) ** 2 <= 25.0 * s:
        return                   # inside the gate: accepted, the matrix test covers it
    state = f.update(stamp, z, 50.0 ** 2, (1.0, -1.0))
    assert state.verdict == Verdict.REJECTED
    assert state.coefficients == twin.state.coefficients
    later = stamp + 0.05
    assert f.at(later, (0.5, 0.5)) == pytest.approx(twin.at(later, (0.5, 0.5)), rel=1e-12)


def test_a_corrupt_contact_length_does_not_collapse_the_load():
    """One pass saying 0 N (a patch of 1e-200 m) among passes at 4000 N: the load stays."""
    f, passes = steady_load()
    # The chord law's load of a 1e-200 m patch underflows to 0 N with a variance of ~0.
    z = contact_length_load(1e-200, 6.35e5, 0.4064)
    assert z == 0.0
    assert f.update(2.05, z, (load_slope(1e-200, 6.35e5, 0.4064) * 1e-3) ** 2).verdict == \
        Verdict.REJECTED
    assert f.update(2.1, 4010.0, 50.0 ** 2).verdict == Verdict.ACCEPTED
    assert f.at(2.1)[0] == pytest.approx(4000.0, abs=60.0)
    # Without a gate (the filter before it had one) the same pass sets the load to 0 N, and
    # the next honest pass barely moves it: its variance is ~0 against 2500 N^2.
    free = LoadFilter(1.0, 0.0)
    for stamp, zk, ax, ay in passes:
        free.update(stamp, zk, 50.0 ** 2, (ax, ay))
    free.update(2.05, z, (load_slope(1e-200, 6.35e5, 0.4064) * 1e-3) ** 2)
    free.update(2.1, 4010.0, 50.0 ** 2)
    assert free.at(2.1)[0] < 100.0


def test_the_calibration_error_is_reported_and_the_law_error_gates():
    """
    A bias every pass shares is not in their innovations; a pass-to-pass error is.

    ``calibration_error`` adds (e Fz)^2 to the reported variance only, ``relative_error`` to
    the gate's and the NIS's only: hand-computed for one pass after a first one.
    """
    split = LoadFilter(1.0, 0.02, 5.0, calibration_error=0.005)
    alike = LoadFilter(1.0, 0.02, 5.0)
    for f in (split, alike):
        f.update(1.0, 4000.0, 50.0 ** 2)
        f.update(1.1, 4100.0, 50.0 ** 2)
    # The estimate and its filter variance do not depend on the split.
    assert split.state.coefficients == alike.state.coefficients
    assert split.state.covariance == alike.state.covariance
    value, variance, _ = split.at(1.1)
    _, variance_alike, _ = alike.at(1.1)
    p00 = split.state.covariance[0][0]
    assert variance == pytest.approx(p00 + (0.005 * value) ** 2, rel=1e-12)
    assert variance_alike == pytest.approx(p00 + (0.02 * value) ** 2, rel=1e-12)
    # The second pass's NIS: innovation^2 / (prior variance predicted + r + (0.02 x 4000)^2).
    p_predicted = 50.0 ** 2 + 50.0 ** 2 / 1.0 * 0.1
    expected = 100.0 ** 2 / (p_predicted + 50.0 ** 2 + (0.02 * 4000.0) ** 2)
    assert split.last_innovation == pytest.approx(100.0, rel=1e-12)
    nis = split.last_innovation ** 2 / split.last_innovation_variance
    assert nis == pytest.approx(expected, rel=1e-12)
    assert alike.last_innovation_variance == split.last_innovation_variance
    with pytest.raises(ValueError):
        LoadFilter(1.0, 0.02, calibration_error=-1.0)


def test_a_real_change_of_load_reinitialises_after_reinit_count_passes():
    """Payload: two passes that agree at 5000 N re-initialise c0 to their weighted mean."""
    f, _ = steady_load(reinit=2, relative_error=0.02)
    _, c1, c2 = f.state.coefficients
    first = f.update(2.1, 5000.0, 40.0 ** 2, (0.0, 0.0))
    assert first.verdict == Verdict.REJECTED and len(first.run) == 1
    second = f.update(2.2, 5100.0 + c1 * 1.0, 60.0 ** 2, (1.0, 0.0))
    assert second.verdict == Verdict.REINITIALISED
    # Hand-derived: static loads 5000 and 5100 N, gate variances r + (0.02 x predicted)^2.
    predicted = [4000.0, 4000.0]
    weights = []
    for r, (k, pred) in zip((40.0 ** 2, 60.0 ** 2), enumerate(predicted)):
        weights.append(1.0 / (r + (0.02 * pred) ** 2))
    expected = (weights[0] * 5000.0 + weights[1] * 5100.0) / sum(weights)
    assert second.coefficients[0] == pytest.approx(expected, abs=1.0)
    assert second.coefficients[1:] == (c1, c2)
    assert second.covariance[0][0] == pytest.approx(1.0 / sum(weights), rel=0.05)
    assert f.update(2.3, 5040.0, 50.0 ** 2).verdict == Verdict.ACCEPTED


def test_rejected_loads_that_disagree_do_not_reinitialise():
    f, _ = steady_load(reinit=2)
    assert f.update(2.1, 100.0, 50.0 ** 2).verdict == Verdict.REJECTED
    # 9000 N disagrees with 100 N: the run keeps only the newest, one pass short of reinit.
    state = f.update(2.2, 9000.0, 50.0 ** 2)
    assert state.verdict == Verdict.REJECTED and len(state.run) == 1
    assert state.coefficients == steady_load(reinit=2)[0].state.coefficients
    with pytest.raises(ValueError):
        LoadFilter(1.0, 0.0, 0.0)
    with pytest.raises(ValueError):
        LoadFilter(1.0, 0.0, 5.0, 0)


# --- the velocity offset (I10) ---------------------------------------------------------------

@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2 ** 32))
def test_offset_filter_equals_the_matrix_kalman_filter_and_finds_the_offset(seed):
    rng = np.random.default_rng(seed)
    truth = np.array([0.012, -0.006])
    f = OffsetFilter(0.05, 0.002, gate=1e9)
    b = np.zeros(2)
    p = np.eye(2) * 0.05 ** 2
    r = 40.0 ** 2
    last = None
    for k in range(80):
        stamp = 0.1 * k
        jac = np.array([[rng.uniform(5e3, 2e4), rng.uniform(-2e3, 2e3)],
                        [rng.uniform(-2e3, 2e3), rng.uniform(5e3, 2e4)]])
        e = jac @ (truth - b) + rng.normal(0.0, 40.0, 2)
        f.update(stamp, tuple(e), tuple(map(tuple, jac)), r)
        if last is not None:
            p = p + np.eye(2) * 0.002 ** 2 * (stamp - last)
            p = np.minimum(p, np.where(np.eye(2) > 0, 0.05 ** 2, np.inf))
        s = jac @ p @ jac.T + np.eye(2) * r
        gain = p @ jac.T @ np.linalg.inv(s)
        b = b + gain @ e
        p = (np.eye(2) - gain @ jac) @ p
        last = stamp
        np.testing.assert_allclose(f.value, b, rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(f.covariance, p, rtol=1e-6, atol=1e-14)
    assert f.at(math.inf) == f.value
    assert OffsetFilter(0.05, 0.002).at(-1.0) == (0.0, 0.0)
    assert np.all(np.abs(np.asarray(f.value) - truth) < 4.0 * np.sqrt(np.diag(p)) + 1e-4)


def test_offset_filter_gate_and_disabled_filter():
    f = OffsetFilter(0.05, 0.0)
    jac = ((1e4, 0.0), (0.0, 1e4))
    assert not f.update(0.0, (1e6, 0.0), jac, 40.0 ** 2)       # 1000 sigma: rejected
    assert f.value == (0.0, 0.0)
    off = OffsetFilter(0.0, 0.0)
    assert not off.enabled and not off.update(0.0, (100.0, 0.0), jac, 1.0)


# --- the friction level with a bias its passes share (item 4 of issue 18) ---------------------

def test_biased_level_update_equals_the_kalman_update_written_with_matrices():
    from rubberfric_ros.core.estimation.filters import BiasedLevelFilter
    f = BiasedLevelFilter(1.0, 0.3 ** 2, 0.01, 0.05, 0.0, 1e9, 2)
    x = np.array([1.0, 0.0])
    p = np.diag([0.3 ** 2, 0.05 ** 2])
    rng = np.random.default_rng(2)
    for k in range(20):
        leverage, r = rng.uniform(1.0, 3.0), 0.02 ** 2
        z = 0.8 * (1 + leverage * 0.03) + rng.normal(0, 0.02)
        if k:
            p = p + np.diag([0.01 * 0.1, 0.0])
        else:
            p[1, 1] = (0.05 * z) ** 2        # the bias is relative: scaled by the first pass
        h = np.array([1.0, leverage])
        s = h @ p @ h + r
        gain = p @ h / s
        x = x + gain * (z - h @ x)
        p = p - np.outer(gain, h @ p)
        f.update(0.1 * k, z, r, leverage)
    np.testing.assert_allclose(f.state.value, x, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(f.state.covariance, p, rtol=1e-8, atol=1e-14)
    assert f.at(f.state.stamp)[1] == pytest.approx(p[0, 0], rel=1e-9)


@pytest.mark.parametrize('leverage_range, learn', [((1.5, 1.5), True), ((1.0, 3.0), True),
                                                   ((1.0, 3.0), False)])
def test_a_shared_bias_is_covered_not_averaged_away(leverage_range, learn):
    # 300 drives, each with its own bias b ~ N(0, 0.05^2) shared by its 60 passes. A bias
    # added to each pass as white noise (0.2) shrinks with the passes and covers mu in about
    # a third of the drives; as a state (learned, or a consider parameter that is not) the
    # 2-sigma band covers mu in about 95 % of them.
    from rubberfric_ros.core.estimation.filters import BiasedLevelFilter
    rng = np.random.default_rng(9)
    covered, white_covered, drives = 0, 0, 300
    for _ in range(drives):
        mu, b = rng.uniform(0.4, 1.1), rng.normal(0.0, 0.05)
        f = BiasedLevelFilter(1.0, 0.5 ** 2, 0.0, 0.05, 0.0, 1e9, 2, learn_bias=learn)
        white = LevelFilter(1.0, 0.5 ** 2, 0.0, 0.0, 1e9, 2)
        for k in range(60):
            leverage = rng.uniform(*leverage_range)
            z = mu * (1.0 + leverage * b) + rng.normal(0.0, 0.01)
            f.update(0.1 * k, z, 0.01 ** 2, leverage)
            white.update(0.1 * k, z, 0.01 ** 2 + (0.05 * leverage * z) ** 2)
        level, variance = f.at(6.0)
        covered += abs(level - mu) <= 2.0 * math.sqrt(variance)
        level, variance = white.at(6.0)
        white_covered += abs(level - mu) <= 2.0 * math.sqrt(variance)
    assert 0.90 <= covered / drives <= 0.99
    assert white_covered / drives < 0.8


def test_passes_of_different_leverage_tell_the_bias_apart():
    from rubberfric_ros.core.estimation.filters import BiasedLevelFilter
    rng = np.random.default_rng(5)
    f = BiasedLevelFilter(1.0, 0.5 ** 2, 0.0, 0.05, 0.0, 1e9, 2)
    mu, b = 0.7, 0.06
    for k in range(400):
        leverage = rng.uniform(1.0, 4.0)
        f.update(0.05 * k, mu * (1 + leverage * b) + rng.normal(0, 0.005), 0.005 ** 2, leverage)
    learned, variance = f.bias()
    assert abs(learned - b) <= 2.0 * math.sqrt(variance) and math.sqrt(variance) < 0.01
    level, level_variance = f.at(20.0)
    assert abs(level - mu) <= 2.0 * math.sqrt(level_variance)


def test_a_step_reinitialises_the_level_and_keeps_the_bias():
    from rubberfric_ros.core.estimation.filters import BiasedLevelFilter
    f = BiasedLevelFilter(1.0, 0.3 ** 2, 0.01, 0.05, 0.0, 3.0, 2)
    for k in range(30):
        f.update(0.1 * k, 1.0 * (1 + 2.0 * 0.04), 0.01 ** 2, 2.0)
    bias_before = f.bias()
    verdicts = [f.update(3.0 + 0.1 * k, 0.5 * (1 + 2.0 * 0.04), 0.01 ** 2, 2.0)
                for k in range(3)]
    assert verdicts[:2] == [Verdict.REJECTED, Verdict.REINITIALISED]
    assert f.at(3.2)[0] == pytest.approx(0.5, abs=0.05)
    assert f.bias()[0] == pytest.approx(bias_before[0], abs=0.01)


def test_a_consider_bias_is_never_moved_and_its_variance_is_that_of_the_weighted_mean():
    from rubberfric_ros.core.estimation.filters import BiasedLevelFilter
    f = BiasedLevelFilter(1.0, 10.0, 0.0, 0.05, 0.0, 1e9, 2, learn_bias=False)
    passes = [(0.8, 1.0), (0.9, 3.0), (0.85, 2.0)]
    for k, (z, lever) in enumerate(passes):
        f.update(0.1 * k, z, 1e-4, lever)
    assert f.state.value[1] == 0.0
    # Hand-derived: weights 1 / (r + (L std(beta))^2), std(beta) = 0.05 x the first pass (0.8);
    # the estimate's error is sum c_k (noise_k + L_k beta) with one beta for all passes.
    var_beta = (0.05 * 0.8) ** 2
    x, p = 1.0, 10.0
    coefficients = []
    for z, lever in passes:
        k = p / (p + 1e-4 + lever ** 2 * var_beta)
        coefficients = [c * (1 - k) for c in coefficients] + [k]
        x, p = x + k * (z - x), (1 - k) * p
    prior_share = 1.0 - sum(coefficients)
    noise = sum(c * c * 1e-4 for c in coefficients) + prior_share ** 2 * 10.0
    leverage = sum(c * lever for c, (_, lever) in zip(coefficients, passes))
    level, variance = f.at(0.2)
    assert level == pytest.approx(x, rel=1e-12)
    assert variance == pytest.approx(noise + leverage ** 2 * var_beta, rel=1e-9)
    assert 0.8 < level < 0.9
    # The bias is counted once: many passes leave about (L std(beta))^2, not 1 / N of it.
    for k in range(200):
        f.update(0.3 + 0.1 * k, 0.85, 1e-4, 2.0)
    assert f.at(20.3)[1] == pytest.approx((2.0 * 0.05 * 0.8) ** 2, rel=0.05)
