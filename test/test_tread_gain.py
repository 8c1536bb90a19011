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
The tread sensor's learned gain and the rolling radius (issue 18 item 2).

Its filter, the adhesion slope it measures, and the estimator that divides every pass by it.
The filter is checked against a scalar Kalman update derived by hand; the slope fit against
exact lines; the estimator against passes of a brush generator written here (a bristle sticks
from the leading edge at the true slip until its stress reaches mu p, then slides), reported
through a known gain with slip noise the estimator does not see: the learned gain must cover
the truth within 2 sigma. Gain 1 with prior std 0 is the estimator without the gain, exactly.
"""

import math

from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from rubberfric_ros.core.estimation.calibration import calibrated_parameters, TireCalibration
from rubberfric_ros.core.estimation.estimator import (EstimatorConfig, Status, TireEstimator,
                                                      VelocitySample)
from rubberfric_ros.core.estimation.filters import GainFilter, Verdict
from rubberfric_ros.core.estimation.tread import (adhesion_slopes, analyse_profile,
                                                  scaled_profile, TreadProfile)

R = 0.3          # [m], the default effective radius
L0 = 0.008       # [m], the default tread thickness
LENGTH = 0.1     # [m], the default contact length
FZ = 1962.0      # [N], the default normal load
WIDTH = 0.16     # [m]


# --- the filter --------------------------------------------------------------------------------

def test_one_update_is_the_hand_derived_kalman_update():
    # P = 0.01, h = 0.02, r = 1e-6: S = 4e-6 + 1e-6, K = h P / S = 40,
    # x = 1 + 40 (0.021 - 0.02) = 1.04, P' = (1 - K h) P = 0.2 * 0.01.
    f = GainFilter(1.0, 0.1, 0.0)
    assert f.update(1.0, 0.021, 0.02, 1e-6) == Verdict.ACCEPTED
    assert f.value == pytest.approx(1.04, rel=1e-12)
    assert f.variance == pytest.approx(0.002, rel=1e-12)
    assert f.last_innovation == pytest.approx(0.001, rel=1e-9)
    assert f.last_innovation_variance == pytest.approx(5e-6, rel=1e-12)


@settings(max_examples=30, deadline=None)
@given(st.floats(1e-4, 1e-2), st.floats(0.0, 100.0))
def test_the_variance_grows_by_the_walk_up_to_the_prior(walk, gap):
    f = GainFilter(1.0, 0.05, walk)
    f.update(1.0, 0.0102, 0.01, 1e-8)
    _, p = f.at(1.0)
    _, grown = f.at(1.0 + gap)
    assert grown == pytest.approx(min(p + walk * walk * gap, 0.05 ** 2), rel=1e-12)
    # inf: the latest update's own variance, not one grown without bound.
    assert f.at(math.inf)[1] == pytest.approx(p, rel=1e-12)


def test_an_outlier_is_rejected_and_a_run_of_agreeing_ones_restarts_the_gain():
    f = GainFilter(1.0, 0.05, 0.0, gate=3.0, reinit_count=3)
    for k in range(20):
        f.update(0.1 * k, 0.01, 0.01, 1e-10)
    value, variance = f.value, f.variance
    assert f.update(2.0, 0.02, 0.01, 1e-10) == Verdict.REJECTED
    assert (f.value, f.variance) == (value, variance)
    assert f.update(2.1, 0.020001, 0.01, 1e-10) == Verdict.REJECTED
    assert f.update(2.2, 0.019999, 0.01, 1e-10) == Verdict.REINITIALISED
    assert f.value == pytest.approx(2.0, rel=0.01)
    # Rejected ones that disagree with each other do not restart it.
    g = GainFilter(1.0, 0.05, 0.0, gate=3.0, reinit_count=2)
    for k in range(20):
        g.update(0.1 * k, 0.01, 0.01, 1e-10)
    g.update(2.0, 0.02, 0.01, 1e-10)
    assert g.update(2.1, 0.005, 0.01, 1e-10) == Verdict.REJECTED
    assert g.value == pytest.approx(1.0, rel=1e-6)


def test_the_gain_stays_within_its_bounds():
    # A lateral axis mounted the other way round: every slope has the opposite sign.
    f = GainFilter(1.0, 0.1, 0.0, bounds=(0.5, 2.0))
    for k in range(50):
        # Each is gated; their run agrees on G = -1, outside the bounds: no restart there.
        assert f.update(0.1 * k, -0.01, 0.01, 1e-8) == Verdict.REJECTED
    assert f.value == 1.0
    # An accepted update that would pass a bound stops at it: P = 0.25, S = 1.25e-4, K = 20,
    # 1.9 + 20 (0.03 - 0.019) = 2.12 -> 2.
    g = GainFilter(1.9, 0.5, 0.0, bounds=(0.5, 2.0))
    assert g.update(1.0, 0.03, 0.01, 1e-4) == Verdict.ACCEPTED
    assert g.value == 2.0
    with pytest.raises(ValueError):
        GainFilter(3.0, 0.1, 0.0, bounds=(0.5, 2.0))


def test_a_filter_without_prior_variance_learns_nothing():
    f = GainFilter(1.03, 0.0, 0.01)
    assert not f.enabled
    assert f.update(1.0, 0.02, 0.01, 1e-8) == Verdict.REJECTED
    assert f.at(5.0) == (1.03, 0.0)
    with pytest.raises(ValueError):
        GainFilter(1.0, -0.1, 0.0)


# --- the slope of the adhesion zone -------------------------------------------------------------

@settings(max_examples=30, deadline=None)
@given(st.floats(-0.05, 0.05), st.floats(-0.05, 0.05), st.floats(-2e-5, 2e-5))
def test_the_adhesion_slope_of_an_exact_line_is_its_slope(sx, sy, edge):
    xi = 0.001 * np.arange(101)
    profile = TreadProfile(LENGTH, 0.0, 0.001, edge + sx * xi, sy * xi, 1e-12)
    sx_, sy_, vx, vy = adhesion_slopes(profile, LENGTH, math.nan)
    assert sx_ == pytest.approx(sx, abs=1e-9) and sy_ == pytest.approx(sy, abs=1e-9)
    # Known noise: sigma^2 / sum (xi - mean)^2 over the 99 samples inside the patch.
    inside = xi[1:-1]
    expected = 1e-12 / np.sum((inside - inside.mean()) ** 2)
    assert vx == pytest.approx(expected, rel=1e-9) and vy == pytest.approx(expected, rel=1e-9)


def test_the_samples_behind_the_breakaway_are_not_in_the_slope():
    xi = 0.001 * np.arange(101)
    d = np.where(xi < 0.06, 0.01 * xi, 0.0006 - 0.02 * (xi - 0.06))
    profile = TreadProfile(LENGTH, 0.0, 0.001, np.zeros(101), d, 0.0)
    _, sy, _, vy = adhesion_slopes(profile, LENGTH, 0.06)
    assert sy == pytest.approx(0.01, rel=1e-9) and vy == pytest.approx(0.0, abs=1e-20)
    assert adhesion_slopes(profile, LENGTH, 0.003) is None
    # AR(1) noise: the variance grows by (1 + rho) / (1 - rho).
    noisy = TreadProfile(LENGTH, 0.0, 0.001, np.zeros(101), d, 1e-12)
    white = adhesion_slopes(noisy, LENGTH, 0.06)[3]
    assert adhesion_slopes(noisy, LENGTH, 0.06, 0.5)[3] == pytest.approx(3.0 * white, rel=1e-12)


def test_a_scaled_profile_divides_deformation_and_noise():
    profile = TreadProfile(LENGTH, 0.0, 0.001, np.full(5, 2e-4), np.full(5, -1e-4), 4e-12)
    assert scaled_profile(profile, 1.0) is profile
    half = scaled_profile(profile, 2.0)
    assert np.array_equal(half.longitudinal, np.full(5, 1e-4))
    assert np.array_equal(half.lateral, np.full(5, -5e-5))
    assert half.variance == pytest.approx(1e-12, rel=1e-15)


# --- the estimator -----------------------------------------------------------------------------

def brush_pass(material, slip, mu, gain, rng, noise_std):
    """
    Return a reported lateral pass of a steady brush at the theoretical slip ``slip`` [-].

    A bristle sticks from the leading edge, deformation ``slip xi``, until its stress reaches
    mu p (parabolic pressure of FZ on LENGTH x WIDTH), then carries mu p; the sensor reports
    ``gain`` times the deformation plus white noise of ``noise_std`` [m].
    """
    xi = np.linspace(0.0, LENGTH, 101)
    pressure = 6.0 * FZ / (WIDTH * LENGTH) * (xi / LENGTH) * (1.0 - xi / LENGTH)
    sliding = L0 * np.sign(slip) * material.shear_strain(mu * pressure)
    sticking = slip * xi
    # Once the stuck deformation reaches the sliding one the bristle slides for good.
    broke = np.cumsum(np.abs(sticking) >= np.abs(sliding)) > 1
    broke[0] = False
    d = np.where(broke, sliding, sticking)
    reported = gain * d + rng.normal(0.0, noise_std, xi.size)
    return TreadProfile(LENGTH, 0.0, LENGTH / 100, np.zeros(xi.size), reported, noise_std ** 2)


def _drive(est, gains, rng, slip_noise=0.001, speed=20.0, mu=0.9):
    """Run passes at 10 Hz through ``est``; ``gains`` the true gain of each pass."""
    material = est.config.material()
    results = []
    for k, gain in enumerate(gains):
        stamp = 0.1 * k
        kinematic = rng.uniform(0.004, 0.03) * rng.choice((-1.0, 1.0))
        # The velocity sensor says this slip; the tire runs at a slightly different one.
        est.cycle(stamp, speed / R, VelocitySample(stamp, speed, -kinematic * speed, 0.0))
        true_slip = kinematic + rng.normal(0.0, slip_noise)
        results.append(est.tread(stamp + 0.001, brush_pass(material, true_slip, mu, gain, rng,
                                                           2e-6)))
    return results


def _config(**values):
    base = {'load_source': 'parameter', 'velocity_bias_std': 0.0, 'tread_gain_std': 0.1}
    base.update(values)
    return EstimatorConfig(**base)


@pytest.mark.parametrize('truth,seed', [(1.05, 1), (0.96, 2), (1.0, 3), (1.12, 4)])
def test_a_known_gain_is_recovered_within_two_sigma(truth, seed):
    est = TireEstimator(_config())
    _drive(est, [truth] * 200, np.random.default_rng(seed))
    gain, variance = est.tread_gain()
    assert est.gain_updates['accepted'] > 150
    assert 0.0 < variance < 0.03 ** 2
    assert abs(gain - truth) <= 2.0 * math.sqrt(variance)


def test_a_change_of_gain_is_followed():
    est = TireEstimator(_config(tread_gain_walk=0.01))
    _drive(est, [1.0] * 150 + [1.1] * 300, np.random.default_rng(5))
    gain, variance = est.tread_gain()
    assert abs(gain - 1.1) <= 2.0 * math.sqrt(variance)


def test_the_passes_are_divided_by_the_learned_gain():
    material = EstimatorConfig().material()
    rng = np.random.default_rng(6)
    profile = brush_pass(material, 0.03, 0.9, 1.08, rng, 2e-6)
    est = TireEstimator(_config(tread_gain=1.08, tread_gain_std=0.0))
    got = est.tread(1.0, profile)
    # The same pass reported by a perfect sensor, analysed directly.
    truth = TreadProfile(LENGTH, 0.0, LENGTH / 100, profile.longitudinal / 1.08,
                         profile.lateral / 1.08, profile.variance / 1.08 ** 2)
    direct = analyse_profile(material, truth, L0, WIDTH, FZ, LENGTH)
    assert got.wrench.fy == pytest.approx(direct.fy, rel=1e-9)
    assert got.profile.mu == pytest.approx(direct.mu, rel=1e-9) or math.isnan(direct.mu)


def test_gain_one_without_prior_std_is_the_estimator_without_the_gain():
    est = TireEstimator(EstimatorConfig(load_source='parameter', tread_gain_std=0.0,
                                        effective_radius_std=0.0))
    assert est.config.tread_gain == 1.0
    material = est.config.material()
    rng = np.random.default_rng(7)
    for k in range(20):
        profile = brush_pass(material, rng.uniform(-0.05, 0.05), 0.9, 1.04, rng, 2e-6)
        # The pooled noise correlation the estimator whitens this pass with (I7).
        rho = est._noise_correlation()
        got = est.tread(0.1 * k, profile)
        direct = analyse_profile(material, profile, L0, WIDTH, FZ, LENGTH,
                                 noise_correlation=rho, longest=2.0 * R)
        assert got.profile.status == direct.status
        assert got.wrench.fy == direct.fy and got.wrench.fx == direct.fx
        assert got.profile.mu == direct.mu or (math.isnan(got.profile.mu)
                                               and math.isnan(direct.mu))
    assert est.tread_gain()[0] == 1.0 and math.isnan(est.tread_gain()[1])
    assert not est.gain_updates and not est.radius_updates
    # By default the gain is not learned (docs/accuracy.md: it uncovers the level's
    # pressure-shape bias), the radius is, per load, and the cycles' slip uses it (I13).
    assert EstimatorConfig().tread_gain_std == 0.0
    assert EstimatorConfig().effective_radius_std == 0.002
    assert EstimatorConfig().radius_source == 'learned'


def test_free_rolling_leaves_the_gain_alone():
    est = TireEstimator(_config())
    material = est.config.material()
    rng = np.random.default_rng(8)
    for k in range(20):
        stamp = 0.1 * k
        est.cycle(stamp, 20.0 / R, VelocitySample(stamp, 20.0, 0.0, 0.0))
        result = est.tread(stamp + 0.001, brush_pass(material, 0.0, 0.9, 1.1, rng, 2e-6))
        assert result.status in (Status.OK, Status.LOW_EXCITATION)
    assert est.tread_gain()[0] == 1.0 and not est.gain_updates


def test_the_learned_gain_is_kept_in_the_calibration():
    learned = {'fl': TireCalibration('fl', 1.0, 10, tread_gain=1.043, tread_gain_std=0.012)}
    assert calibrated_parameters(learned)['fl'] == {'tread_gain': 1.043, 'tread_gain_std': 0.012}


@pytest.mark.parametrize('truth,seed', [(0.303, 11), (0.2985, 12)])
def test_a_rolling_radius_is_recovered_near_free_rolling(truth, seed):
    """The config says R = 0.3 m; the tire rolls on ``truth``: its longitudinal slope says so."""
    est = TireEstimator(_config(tread_gain=1.05, tread_gain_std=0.0, effective_radius_std=0.01))
    rng = np.random.default_rng(seed)
    xi = np.linspace(0.0, LENGTH, 101)
    for k in range(200):
        stamp = 0.1 * k
        speed = rng.uniform(10.0, 30.0)
        omega_ = speed / truth * (1.0 + rng.uniform(-0.01, 0.01))
        est.cycle(stamp, omega_, VelocitySample(stamp, speed, 0.0, 0.0))
        # Theoretical slip on the true radius, plus what the velocity sensor does not see.
        slip = 1.0 - speed / (omega_ * truth) + rng.normal(0.0, 0.001)
        lon = 1.05 * slip * xi + rng.normal(0.0, 2e-6, xi.size)
        est.tread(stamp + 0.001, TreadProfile(LENGTH, 0.0, LENGTH / 100, lon, np.zeros(0),
                                              4e-12))
    radius, variance = est.rolling_radius()
    assert est.radius_updates['accepted'] > 150 and variance < 0.001 ** 2
    assert abs(radius - truth) <= 2.0 * math.sqrt(variance)
    # The configured radius stays the parameter (a saved calibration restarts from the learned).
    assert est.config.effective_radius == 0.3


def test_the_learned_radius_is_kept_in_the_calibration():
    learned = {'fl': TireCalibration('fl', 1.0, 10, effective_radius=0.3071,
                                     effective_radius_std=2e-4)}
    assert calibrated_parameters(learned)['fl'] == {'effective_radius': 0.3071,
                                                    'effective_radius_std': 2e-4}
    # Its fall with load is kept beside it, as learned; where eta was not learned (NaN, its
    # prior std 0) nothing is written and the parameter stays the user's.
    learned = {'fl': TireCalibration('fl', 1.0, 10, effective_radius=0.3071,
                                     effective_radius_std=2e-4,
                                     effective_radius_deflection=0.137,
                                     effective_radius_deflection_std=0.021),
               'fr': TireCalibration('fr', 1.0, 10, effective_radius=0.3071,
                                     effective_radius_std=2e-4,
                                     effective_radius_deflection=0.0)}
    kept = calibrated_parameters(learned)
    assert kept['fl'] == {'effective_radius': 0.3071, 'effective_radius_std': 2e-4,
                          'effective_radius_deflection': 0.137,
                          'effective_radius_deflection_std': 0.021}
    assert kept['fr'] == {'effective_radius': 0.3071, 'effective_radius_std': 2e-4}
    # A std of 0 would fix eta for good (the parameter's meaning of 0): it stays learnable.
    sure = calibrated_parameters({'fl': TireCalibration(
        'fl', 1.0, 10, effective_radius_deflection=0.2, effective_radius_deflection_std=0.0)})
    assert sure['fl']['effective_radius_deflection_std'] > 0.0
