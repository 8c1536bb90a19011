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
The sine pressure family of free edge exponent and its joint learning with the lean (I15).

The family's integral against adaptive quadrature of the pressure written out here; a
hypothesis property (non-negative, carries Fz through the tread inversion's p0); one zone's fit
of (q, k) against zones written out here from the closed form, and its profiled k against a
brute-force scan; the filter recovering (q, k0, k1); and, with a pressure of another family
written out here (a beta profile leaning forward), what a zone that slides nearly everywhere
does for the level read from a short zone.
"""

import math

from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from rubberfric_ros.core.estimation.pressure import edge_integral, edge_shape, pass_shape, \
    ShapeFilter, sliding_zone
from rubberfric_ros.core.estimation.tread import analyse_profile, TreadProfile, TreadStatus
from rubberfric_ros.core.tire.hyperelastic import LopezPamies
from scipy.integrate import quad

G = 0.81e6
LINEAR = LopezPamies.linear(G)
L0, W, FZ, LENGTH, N = 0.008, 0.16, 3000.0, 0.12, 120


def written_out(u, q, k):
    """Return sin(pi u)^q (1 + k (1 - 2u)), written out independently of the package."""
    if not 0.0 < u < 1.0:
        return 0.0
    return math.sin(math.pi * u) ** q * (1.0 + k * (1.0 - 2.0 * u))


@pytest.mark.parametrize('q', [0.3, 0.8, 1.0, 2.5, 5.0])
def test_edge_integral_against_quadrature(q):
    for k in (-0.6, 0.0, 0.7):
        value = quad(lambda u: written_out(u, q, k), 0.0, 1.0, points=[0.5], limit=200)[0]
        assert value == pytest.approx(edge_integral(q), rel=1e-7)
    # q = 1 and 2 by hand: 2 / pi and 1 / 2.
    assert edge_integral(1.0) == pytest.approx(2.0 / math.pi, rel=1e-12)
    assert edge_integral(2.0) == pytest.approx(0.5, rel=1e-12)


@settings(max_examples=40, deadline=None)
@given(q=st.floats(0.2, 6.0), k=st.floats(-0.99, 0.99), mu=st.floats(0.2, 1.5))
def test_sine_pressure_is_non_negative_and_carries_fz(q, k, mu):
    u = np.linspace(0.0, 1.0, 301)
    assert np.all(edge_shape(u, q, k) >= 0.0)
    # A patch sliding everywhere at mu: its force is mu Fz whatever the shape, only if p0
    # carries Fz; the inversion's p0 is checked through the sliding stress it is fitted to.
    xi = (np.arange(N) + 0.5) * LENGTH / N
    p = FZ / (W * LENGTH * edge_integral(q)) \
        * np.array([written_out(x, q, k) for x in xi / LENGTH])
    d = mu * p / G * L0
    profile = TreadProfile(LENGTH, xi[0], LENGTH / N, d, np.zeros(N), 0.0)
    result = analyse_profile(LINEAR, profile, L0, W, FZ, LENGTH, 2.0, 0.0, pressure_tilt=k,
                             pressure_edge=q)
    assert result.status == TreadStatus.OK
    assert result.mu == pytest.approx(mu, rel=1e-6)


def zone(pressure, mu, start, rng=None, noise=0.0, lateral=0.3):
    """Return the sliding zone behind ``start`` [l] of tau = mu p, with strain noise."""
    xi = (np.arange(N) + 0.5) * LENGTH / N
    p = np.array([pressure(x) for x in xi / LENGTH])
    tau = np.stack((mu * p, lateral * mu * p))
    if rng is not None:
        tau = tau + G * rng.normal(0.0, noise, tau.shape)
    return sliding_zone(xi, LENGTH, tau, np.full(N, G), start * LENGTH)


@pytest.mark.parametrize('q, k, start', [(0.8, 0.3, 0.6), (1.6, -0.2, 0.3), (0.5, 0.1, 0.1)])
def test_one_zone_recovers_q_and_k(q, k, start):
    rng = np.random.default_rng(11)
    noise = 2e-3
    misses = 0
    for _ in range(20):
        estimate = pass_shape(zone(lambda u: 4e5 * written_out(u, q, k), 0.9, start, rng,
                                   noise), noise * noise)
        assert estimate is not None
        (q_hat, k_hat), cov = estimate
        misses += abs(q_hat - q) > 3.0 * math.sqrt(cov[0, 0])
        misses += abs(k_hat - k) > 3.0 * math.sqrt(cov[1, 1])
    # 3-sigma bands: at most a few of 40 outside.
    assert misses <= 3


def test_profiled_tilt_is_the_scans_minimum():
    rng = np.random.default_rng(5)
    z = zone(lambda u: 4e5 * written_out(u, 1.2, 0.25), 0.8, 0.5, rng, 5e-3)
    for q in (0.4, 1.0, 2.0):
        chi, k = z.profile(q)
        scan = np.linspace(-0.9, 0.9, 1801)
        values = [z.chi2(q, float(kk)) for kk in scan]
        assert chi <= min(values) + 1e-12 * abs(min(values))
        assert k == pytest.approx(float(scan[int(np.argmin(values))]), abs=1e-3)


def test_filter_recovers_q_k0_and_k1():
    rng = np.random.default_rng(7)
    q, k0, k1, noise = 0.8, 0.2, 0.006, 2e-3
    filt = ShapeFilter((1.0, 0.0, 0.0), (0.5, 0.4, 0.01), 0.0)
    t = 0.0
    for _ in range(150):
        speed = rng.uniform(5.0, 30.0)
        k = k0 + k1 * speed
        estimate = pass_shape(zone(lambda u: 4e5 * written_out(u, q, k), rng.uniform(0.5, 1.1),
                                   rng.uniform(0.2, 0.7), rng, noise), noise * noise)
        assert estimate is not None
        filt.update(t, speed, *estimate)
        t += 0.1
    x, p = filt.at(t)
    assert filt.updates > 130
    for i, truth in enumerate((q, k0, k1)):
        assert abs(x[i] - truth) <= 3.0 * math.sqrt(p[i, i])
    assert math.sqrt(p[0, 0]) < 0.03 and math.sqrt(p[2, 2]) < 0.003
    assert filt.remaining(t, 20.0) < 0.2
    # Nothing learned without a prior width for q.
    idle = ShapeFilter((1.0, 0.0, 0.0), (0.0, 0.4, 0.01), 0.0)
    assert not idle.enabled and idle.remaining(0.0, 10.0) == 1.0
    assert idle.update(0.0, 10.0, np.array([0.8, 0.1]), np.eye(2) * 0.01).value == 'rejected'


def test_a_zone_that_slides_nearly_everywhere_anchors_the_level():
    # Another family: a beta profile u^a (1 - u)^b leaning forward (centroid 0.03 l ahead),
    # normalised by its beta function, written out here.
    a = 3.6 * (0.5 - 0.03) - 1.0
    b = 3.6 * (0.5 + 0.03) - 1.0
    norm = math.gamma(a + 1.0) * math.gamma(b + 1.0) / math.gamma(a + b + 2.0)

    def beta(u):
        return FZ / (W * LENGTH * norm) * u ** a * (1.0 - u) ** b
    mu = 0.9

    def level(q, k, start):
        # A short zone read through the fitted sine family, as the tread inversion does.
        xi = (np.arange(N) + 0.5) * LENGTH / N
        u = xi / LENGTH
        p = np.array([beta(x) for x in u])
        slip = mu * beta(start) / G * L0 / (start * LENGTH)
        d = np.where(u < start, slip * xi, mu * p / G * L0)
        profile = TreadProfile(LENGTH, xi[0], LENGTH / N, d, np.zeros(N), 0.0)
        return analyse_profile(LINEAR, profile, L0, W, FZ, LENGTH, 2.0, 0.0, pressure_tilt=k,
                               pressure_edge=q).mu
    anchored = pass_shape(zone(beta, mu, 0.05), 1e-12)
    short = pass_shape(zone(beta, mu, 0.7), 1e-12)
    assert anchored is not None and short is not None
    # The whole patch's shape carries the level to zones behind u = 0.3-0.75 within 2 %
    # (0.9-0.91 noise-free: the sine's edge is not the beta's, at u = 0.9 it reads 10 % low)...
    for start in (0.3, 0.6, 0.75):
        assert level(*anchored[0], start) == pytest.approx(mu, rel=0.02)
    assert level(*anchored[0], 0.9) < 0.92 * mu
    # ...a short zone's own shape does not (the family's extrapolation to the front): 12 % low.
    assert level(*short[0], 0.75) < 0.9 * mu


def sine_pass(mu, q, k, start, rng, noise):
    """Return a pass: adhesion line up to ``start`` [l], then tau = mu p of the sine family."""
    xi = (np.arange(N) + 0.5) * LENGTH / N
    u = xi / LENGTH
    p = FZ / (W * LENGTH * edge_integral(q)) * np.array([written_out(x, q, k) for x in u])
    slip = mu * FZ / (W * LENGTH * edge_integral(q)) * written_out(start, q, k) / G * L0 \
        / (start * LENGTH)
    d = np.where(u < start, slip * xi, mu * p / G * L0) + rng.normal(0.0, noise, N)
    return TreadProfile(LENGTH, xi[0], LENGTH / N, d, np.zeros(N), noise * noise)


def test_estimator_learns_the_shape_from_anchoring_passes_only():
    from dataclasses import replace
    from rubberfric_ros.core.estimation.estimator import EstimatorConfig, TireEstimator
    rng = np.random.default_rng(3)
    q, k, mu, noise = 0.7, 0.25, 0.9, 2e-6
    config = EstimatorConfig(load_source='parameter', normal_load=FZ, contact_length=LENGTH,
                             contact_width=W, tread_thickness=L0, lopez_pamies_mu1=G,
                             lopez_pamies_mu2=0.0, lopez_pamies_alpha1=1.0,
                             lopez_pamies_alpha2=1.0, pressure_edge=1.0, pressure_edge_std=0.5,
                             pressure_tilt_std=0.4, mu_fall_shape='none')
    estimator = TireEstimator(config)
    parabola = TireEstimator(replace(config, pressure_edge=0.0, pressure_edge_std=0.0,
                                     pressure_tilt_std=0.0))
    for i in range(60):
        # One pass in three slides from the front fifth of the patch: the anchors.
        start = rng.uniform(0.1, 0.2) if i % 3 == 0 else rng.uniform(0.6, 0.8)
        profile = sine_pass(mu, q, k, start, rng, noise)
        estimator.tread(0.1 * i, profile)
        parabola.tread(0.1 * i, profile)
    edge, edge_variance = estimator.pressure_edge()
    k0, k0_variance, _, _ = estimator.pressure_tilt()
    assert abs(edge - q) <= 3.0 * math.sqrt(edge_variance) and math.sqrt(edge_variance) < 0.05
    assert abs(k0 - k) <= 3.0 * math.sqrt(k0_variance) and math.sqrt(k0_variance) < 0.05
    assert estimator.tilt_updates['short'] == 40
    assert estimator.tilt_updates['accepted'] >= 15
    assert estimator.friction_at(7.0)[0] == pytest.approx(mu, abs=0.03)
    assert abs(parabola.friction_at(7.0)[0] - mu) > 0.05
    # Without the learner the edge exponent is the configured one, its variance not known.
    fixed = TireEstimator(replace(config, pressure_edge_std=0.0))
    assert fixed.pressure_edge()[0] == 1.0 and math.isnan(fixed.pressure_edge()[1])
    assert TireEstimator(EstimatorConfig()).pressure_edge()[0] == 0.0


def test_learned_calibration_keeps_the_edge_exponent():
    from rubberfric_ros.core.estimation.calibration import calibrated_parameters, \
        learned_calibration, TireCalibration
    from rubberfric_ros.core.estimation.estimator import EstimatorConfig
    from rubberfric_ros.core.estimation.vehicle import VehicleEstimator
    own = calibrated_parameters({'fl': TireCalibration('fl', 1.0, 10, pressure_edge=0.63,
                                                       pressure_edge_std=0.04)})['fl']
    assert own['pressure_edge'] == 0.63 and own['pressure_edge_std'] == 0.04
    assert 'pressure_edge' not in calibrated_parameters({'fl': TireCalibration('fl', 1.0,
                                                                               1)})['fl']
    taught = VehicleEstimator({'fl': EstimatorConfig(pressure_edge=0.8, pressure_edge_std=0.3)})
    idle = VehicleEstimator({'fl': EstimatorConfig(pressure_edge=0.8)})
    cal = learned_calibration(taught)['fl']
    assert cal.pressure_edge == 0.8 and cal.pressure_edge_std == pytest.approx(0.3)
    assert math.isnan(learned_calibration(idle)['fl'].pressure_edge)
