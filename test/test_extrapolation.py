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
The uncertainty an extrapolated velocity adds to a cycle (``sync_wait`` 0), against closed forms.

A quadratic ``v = a + b t + c t^2`` sampled every T is extrapolated from its last sample by h
along the last slope; interpolation towards the next sample would have given a value 2 c T h
away (derived by hand: the slopes of consecutive intervals differ by 2 c T). Its square is the
velocity variance the channel must attach, and, carried through the model, the wrench variance
it adds must equal the square of the force difference between the model run at the
extrapolated and at the interpolated velocity (the model evaluated twice: no derivative used).
A constant velocity adds nothing; the covariance stays symmetric positive semi-definite; the
block path adds what the per-cycle path adds.
"""

import math

from hypothesis import given, settings, strategies as st
import numpy as np
import pytest
from rubberfric_ros.core.estimation.covariance import extrapolation_covariance
from rubberfric_ros.core.estimation.estimator import (EstimatorConfig, Status, SteeringSample,
                                                      TireEstimator, VelocitySample)
from rubberfric_ros.core.estimation.extrapolation import SlopeMoments
from rubberfric_ros.core.estimation.vehicle import TireChannel

T = 0.01        # velocity sample interval [s]
RADIUS = 0.3    # effective radius [m]
AT_ONCE = EstimatorConfig(wheel_joint='w', effective_radius=RADIUS, wheel_x=1.2, wheel_y=0.8,
                          sync_wait=0.0, load_acceleration_window=0.0)
AT_STAMP = AT_ONCE.with_parameters({'sync_wait': 0.03})


def quadratic(t, a, b, c):
    return a + b * t + c * t * t


def feed_quadratic(channel, samples, c_x, c_y, c_r):
    for k in range(samples):
        t = k * T
        channel.velocity(VelocitySample(t, quadratic(t, 20.0, 0.5, c_x),
                                        quadratic(t, 0.4, 0.3, c_y),
                                        quadratic(t, 0.05, 0.02, c_r)))


@pytest.mark.parametrize('h', [0.002, 0.005, 0.009])
def test_a_quadratic_velocity_carries_the_squared_distance_to_interpolation(h):
    c_x, c_y, c_r = 3.0, -1.5, 0.4
    channel = TireChannel(AT_ONCE)
    feed_quadratic(channel, 10, c_x, c_y, c_r)
    sample = channel._at('vehicle_velocity', 9 * T + h)
    gaps = [2.0 * c * T * h for c in (c_x, c_y, c_r)]
    expected = [g * g for g in gaps] + [gaps[0] * gaps[1], gaps[0] * gaps[2],
                                        gaps[1] * gaps[2]]
    # Exact up to the round-off of differencing samples of size 20 m/s over 10 ms.
    np.testing.assert_allclose(sample.extrapolation, expected, rtol=1e-6, atol=1e-14)


def test_the_added_wrench_variance_is_the_squared_force_change_to_the_interpolated_velocity():
    c_x, c_y, c_r = 40.0, -20.0, 2.0     # a hard manoeuvre, so the force change is well above
    h = 0.006                            # the model's round-off
    stamp = 9 * T + h
    wheel = 20.0 * 1.04 / RADIUS         # traction: the slip ratio moves with vx
    at_once = TireChannel(AT_ONCE)
    feed_quadratic(at_once, 10, c_x, c_y, c_r)
    extrapolated = at_once._at('vehicle_velocity', stamp)
    at_stamp = TireChannel(AT_STAMP)
    feed_quadratic(at_stamp, 11, c_x, c_y, c_r)
    interpolated = at_stamp._at('vehicle_velocity', stamp)
    bare = VelocitySample(extrapolated.stamp, extrapolated.vx, extrapolated.vy,
                          extrapolated.yaw_rate)
    carried = TireEstimator(AT_ONCE).cycle(stamp, wheel, extrapolated)
    plain = TireEstimator(AT_ONCE).cycle(stamp, wheel, bare)
    there = TireEstimator(AT_ONCE).cycle(stamp, wheel, interpolated)
    assert carried.status == plain.status == there.status == Status.OK
    added, base = carried.covariance, plain.covariance
    dfx = carried.wrench.fx - there.wrench.fx
    dfy = carried.wrench.fy - there.wrench.fy
    dmz = carried.wrench.mz - there.wrench.mz
    assert abs(dfx) > 1.0 and abs(dfy) > 1.0
    # First order in a velocity change of ~5 mm/s: within 2 % of the model's own difference.
    assert added.fx_fx - base.fx_fx == pytest.approx(dfx * dfx, rel=0.02)
    assert added.fy_fy - base.fy_fy == pytest.approx(dfy * dfy, rel=0.02)
    assert added.fx_fy - base.fx_fy == pytest.approx(dfx * dfy, rel=0.02)
    assert added.mz_mz - base.mz_mz == pytest.approx(dmz * dmz, rel=0.05)
    # The load is unaffected, and the reported standard deviations follow.
    assert added.fz_fz == base.fz_fz or math.isnan(base.fz_fz)
    assert carried.friction.force_x_std == pytest.approx(math.sqrt(added.fx_fx), rel=1e-12)
    assert carried.friction.force_y_variance == added.fy_fy
    # The channel's cycle is that one.
    assert at_once.wheel_speed('x', stamp, wheel)[0].result.covariance == added


def test_a_constant_velocity_adds_no_variance():
    at_once, at_stamp = TireChannel(AT_ONCE), TireChannel(AT_STAMP)
    for k in range(11):
        sample = VelocitySample(k * T, 20.0, 0.4, 0.05)
        if k < 10:
            at_once.velocity(sample)
        at_stamp.velocity(sample)
    stamp = 9 * T + 0.004
    sample = at_once._at('vehicle_velocity', stamp)
    assert sample.extrapolation == (0.0,) * 6
    a = at_once.wheel_speed('x', stamp, 21.0 / RADIUS)[0].result
    b = at_stamp.wheel_speed('x', stamp, 21.0 / RADIUS)[0].result
    assert a.covariance == b.covariance


def test_interpolated_cycles_carry_no_extrapolation():
    channel = TireChannel(AT_STAMP)
    feed_quadratic(channel, 11, 40.0, -20.0, 2.0)
    assert channel._at('vehicle_velocity', 9 * T + 0.004).extrapolation is None


def test_the_moments_are_running_means_and_a_dropout_breaks_the_chain():
    moments = SlopeMoments(1, memory=50)
    # Slopes 1, 3, 3, 7 over 10 ms steps: changes 2, 0, 4.
    for t, v in [(0.0, 0.0), (0.01, 0.01), (0.02, 0.04), (0.03, 0.07), (0.04, 0.14)]:
        moments.add(t, (v,), 0.05)
    assert moments.change_moment[0] == pytest.approx((4.0 + 0.0 + 16.0) / 3.0, rel=1e-9)
    assert moments.slope_moment[0] == pytest.approx((1 + 9 + 9 + 49) / 4.0, rel=1e-9)
    assert moments.covariance(0.005, 0.01)[0] == pytest.approx(0.005 ** 2 * 20.0 / 3.0)
    # Held (no slope): h^2 E[s^2]; beyond one interval the held slope's share is added.
    assert moments.covariance(0.005, 0.0)[0] == pytest.approx(0.005 ** 2 * 17.0)
    assert moments.covariance(0.015, 0.01)[0] == pytest.approx(
        0.015 ** 2 * 20.0 / 3.0 + 0.005 ** 2 * 17.0)
    moments.add(0.2, (1.0,), 0.05)          # after a dropout: no slope across the gap
    moments.add(0.21, (1.0,), 0.05)         # a first slope again, no change yet
    assert moments.changes == 3 and moments.slopes == 5
    assert SlopeMoments(3).covariance(0.005, 0.01) is None


covariances = st.lists(st.floats(-1.0, 1.0), min_size=9, max_size=9)


@settings(max_examples=60, deadline=None)
@given(covariances, st.floats(0.0, 1e-3), st.floats(-0.5, 0.5), st.floats(-40.0, 40.0),
       st.floats(-5.0, 5.0), st.floats(-60.0, 60.0),
       st.lists(st.floats(-1e5, 1e5), min_size=6, max_size=6))
def test_the_added_covariance_is_symmetric_positive_semidefinite(
        root, steering, angle, v_long, v_lat, vc, derivatives):
    a = np.array(root).reshape(3, 3)
    c = a @ a.T                      # any covariance of (vx, vy, r)
    packed = (c[0, 0], c[1, 1], c[2, 2], c[0, 1], c[0, 2], c[1, 2])
    xx, yy, mm, xy, xm, ym = (float(v) for v in extrapolation_covariance(
        packed, steering, 1.2, 0.8, angle, v_long, v_lat, vc, derivatives))
    matrix = np.array([[xx, xy, xm], [xy, yy, ym], [xm, ym, mm]])
    scale = max(1e-300, np.abs(matrix).max())
    assert np.linalg.eigvalsh(matrix / scale).min() >= -1e-9


@pytest.mark.parametrize('relaxation', [0.0, 0.4])
def test_a_block_adds_what_cycle_by_cycle_adds(relaxation):
    config = AT_ONCE.with_parameters({'steering_joint': 's', 'relaxation_length': relaxation})
    velocity = (1e-4, 4e-5, 1e-6, 1e-5, -2e-6, 3e-6)
    stamps = [0.001 * k for k in range(40)]
    wheels = [(20.0 + 0.02 * k) * (1.0 + 0.002 * k) / RADIUS for k in range(40)]
    velocities = [VelocitySample(t, 20.0 + 0.02 * k, 0.1 * k / 40, 0.05, '', math.nan, math.nan,
                                 velocity if k % 3 else None, 0.001 * (1 + k % 5))
                  for k, t in enumerate(stamps)]
    steerings = [SteeringSample(t, 0.02, '', 1e-6 if k % 2 else 0.0, 0.003 * (k % 2))
                 for k, t in enumerate(stamps)]
    block = TireEstimator(config).cycle_block(stamps, wheels, velocities, steerings)
    single = TireEstimator(config)
    one_by_one = [single.cycle(*row) for row in zip(stamps, wheels, velocities, steerings)]
    assert block is not None
    for a, b in zip(block, one_by_one):
        np.testing.assert_allclose(a.covariance.matrix(), b.covariance.matrix(), rtol=1e-9,
                                   atol=1e-9)
    plain = TireEstimator(config)
    bare = [plain.cycle(t, w, VelocitySample(v.stamp, v.vx, v.vy, v.yaw_rate),
                        SteeringSample(s.stamp, s.angle))
            for t, w, v, s in zip(stamps, wheels, velocities, steerings)]
    # Only the cycles with an extrapolated input change, and only by adding.
    # With transient slip a cycle that is not extrapolated itself still holds the relaxed
    # memory of the ones before it; the first cycle has nothing before it.
    for k, (a, b) in enumerate(zip(block, bare)):
        if k % 3 or k % 2:
            assert a.covariance.fx_fx > b.covariance.fx_fx
            assert a.covariance.fy_fy > b.covariance.fy_fy
        elif relaxation == 0.0 or k == 0:
            np.testing.assert_array_equal(a.covariance.matrix(), b.covariance.matrix())
        else:
            assert a.covariance.fx_fx > b.covariance.fx_fx


def test_with_transient_slip_the_added_variance_follows_the_relaxed_slip():
    # A quadratic keeps the slope change the same from interval to interval, so the relaxed
    # slip's velocity error is exactly H' q (first order): the added variance must match the
    # squared force change of the relaxed model between the two channels at every extrapolated
    # cycle, within 10 %: the relaxed slip mixes the errors of the last sigma / V = 20 ms at
    # the slip sensitivities of their own cycles, for which the current cycle's stand in (the
    # speed moves by 0.3 m/s in 20 ms here). Without relaxation the same comparison is 1 %.
    # From 0.1 s on: the first interval is held (no slope yet, its error h s, not h q), and
    # the relaxed slip forgets it by exp(-V t / sigma), 0.7 % at 0.1 s. The cycles at the
    # velocity stamps are not extrapolated but hold the relaxed memory of the ones before.
    # The floor held constant: measured_rate's grows with each channel's own force rate,
    # which the extrapolation moves too (I16), and is not what this compares.
    config = AT_ONCE.with_parameters({'relaxation_length': 0.4, 'mu_source': 'parameter',
                                      'load_source': 'parameter',
                                      'force_model_error_source': 'parameter'})
    at_once = TireChannel(config)
    at_stamp = TireChannel(config.with_parameters({'sync_wait': 0.03}))
    c_x, c_y, c_r = 40.0, -20.0, 2.0
    once, there = {}, {}
    for k in range(100):                       # wheel speed at 500 Hz, velocity at 100 Hz
        t = 0.002 * k
        if k % 5 == 0:
            sample = VelocitySample(t, quadratic(t, 20.0, 0.5, c_x), quadratic(t, 0.4, 0.3, c_y),
                                    quadratic(t, 0.05, 0.02, c_r))
            for channel, out in ((at_once, once), (at_stamp, there)):
                out.update((c.result.stamp, c.result) for c in channel.velocity(sample))
        for channel, out in ((at_once, once), (at_stamp, there)):
            out.update((c.result.stamp, c.result)
                       for c in channel.wheel_speed('x', t, 20.0 * 1.04 / RADIUS))
    checked = 0
    for stamp, a in once.items():
        b = there.get(stamp)
        if stamp < 0.1 or b is None:
            continue
        assert a.status == b.status == Status.OK
        dfx, dfy = a.wrench.fx - b.wrench.fx, a.wrench.fy - b.wrench.fy
        assert a.covariance.fx_fx - b.covariance.fx_fx == pytest.approx(dfx * dfx, rel=0.1)
        assert a.covariance.fy_fy - b.covariance.fy_fy == pytest.approx(dfy * dfy, rel=0.1)
        checked += 1
    assert checked >= 45


def test_white_noise_gives_the_second_differences_moments_and_correlations():
    # q of white noise n (std s) sampled every T is (n_k+1 - 2 n_k + n_k-1) / T: variance
    # 6 s^2 / T^2, correlation -4/6 at lag 1, 1/6 at lag 2, 0 beyond (by hand).
    rng = np.random.default_rng(3)
    moments = SlopeMoments(1, memory=10 ** 9)        # a plain mean over the whole series
    s = 0.005
    for k, n in enumerate(rng.normal(0.0, s, 20000)):
        moments.add(k * T, (20.0 + n,), 0.05)
        if k % 100 == 0:
            assert moments.changes >= 0      # read, as sync_wait 0 does: every sample is folded
    # 20 000 samples: about 2 % on the variance, 0.01 on the correlations (sampling, 4 sigma).
    assert moments.change_moment[0] == pytest.approx(6.0 * s * s / (T * T), rel=0.04)
    np.testing.assert_allclose(moments.correlations(), (-4.0 / 6.0, 1.0 / 6.0) + (0.0,) * 6,
                               atol=0.03)


def test_with_noisy_velocity_and_transient_slip_the_added_variance_matches_the_changes():
    # Velocity noise makes the slope changes anti-correlated; the relaxed slip averages them
    # over sigma / V (about two intervals). Over 2300 cycles (every one: those at the velocity
    # stamps hold the relaxed memory of the extrapolated ones before them) the force change
    # between the two channels, over the added standard deviation, must have a mean square
    # near 1: 0.7-1.3 (the cycles of one interval share their q: some 400 independent ones).
    # The floor held constant: measured_rate's grows with each channel's own force rate,
    # which the extrapolation moves too (I16), and is not what this compares.
    config = AT_ONCE.with_parameters({'relaxation_length': 0.4, 'mu_source': 'parameter',
                                      'load_source': 'parameter',
                                      'force_model_error_source': 'parameter'})
    at_once = TireChannel(config)
    at_stamp = TireChannel(config.with_parameters({'sync_wait': 0.03}))
    rng = np.random.default_rng(5)
    once, there = {}, {}
    for k in range(2600):
        t = 0.002 * k
        if k % 5 == 0:
            noise = rng.normal(0.0, (0.005, 0.005, 0.0005))
            sample = VelocitySample(t, 20.0 + noise[0], 0.4 + noise[1], 0.05 + noise[2])
            for channel, out in ((at_once, once), (at_stamp, there)):
                out.update((c.result.stamp, c.result) for c in channel.velocity(sample))
        for channel, out in ((at_once, once), (at_stamp, there)):
            out.update((c.result.stamp, c.result)
                       for c in channel.wheel_speed('x', t, 20.0 * 1.04 / RADIUS))
    z = []
    for stamp, a in once.items():
        b = there.get(stamp)
        if stamp < 0.5 or b is None:
            continue
        for force, variance in (('fx', 'fx_fx'), ('fy', 'fy_fy')):
            added = getattr(a.covariance, variance) - getattr(b.covariance, variance)
            change = getattr(a.wrench, force) - getattr(b.wrench, force)
            z.append(change / math.sqrt(added))
    z = np.array(z)
    assert z.size > 4000
    assert 0.7 <= float(np.mean(z * z)) <= 1.3


def test_samples_wait_until_asked_for_and_the_oldest_beyond_the_limit_are_left_out():
    from rubberfric_ros.core.estimation.extrapolation import PENDING
    eager, lazy = SlopeMoments(1), SlopeMoments(1)
    series = [(k * T, (0.5 * (k * T) ** 2 + 0.001 * (k % 3),)) for k in range(PENDING + 60)]
    for stamp, values in series:
        eager.add(stamp, values, 0.05)
        assert eager.changes >= 0             # folded at once
        lazy.add(stamp, values, 0.05)
    # The lazy one folded only the last PENDING samples, its chain restarted before them.
    assert lazy.changes == PENDING - 2
    tail = SlopeMoments(1)
    for stamp, values in series[-PENDING:]:
        tail.add(stamp, values, 0.05)
    assert lazy.change_moment == tail.change_moment
    assert lazy.correlations() == tail.correlations()
    # Asked for often enough, waiting changes nothing.
    assert eager.changes == PENDING + 58
