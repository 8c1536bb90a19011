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
The pressure's forward lean (tag I15): the tilted family and its learning from sliding zones.

The family against adaptive quadrature of the pressure written out here (normalisation and
centroid); a hypothesis property (non-negative, carries Fz, for any |k| < 1 and n); the tread
inversion of a profile whose sliding zone follows a tilted pressure written out here; the
tilt filter recovering a known k0 and k1 from sliding-zone stress profiles generated here.
"""

from dataclasses import replace
import math

from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from rubberfric_ros.core.estimation.calibration import calibrated_parameters, TireCalibration
from rubberfric_ros.core.estimation.pressure import pass_tilt, tilt_moments, TiltFilter
from rubberfric_ros.core.estimation.tread import analyse_profile, TreadProfile, TreadStatus
from rubberfric_ros.core.tire import gim
from rubberfric_ros.core.tire.hyperelastic import LopezPamies
from scipy.integrate import quad


def written_out(u, n, k):
    """Return the tilted pressure over p0, written out independently of the package."""
    if not 0.0 <= u <= 1.0:
        return 0.0
    return (1.0 - abs(2.0 * u - 1.0) ** n) * (1.0 + k * (1.0 - 2.0 * u))


@pytest.mark.parametrize('n', [1.0, 2.0, 3.5, 8.0])
@pytest.mark.parametrize('k', [-0.6, 0.0, 0.3, 0.8])
def test_normalisation_and_centroid_against_quadrature(n, k):
    area = quad(written_out, 0.0, 1.0, args=(n, k), points=[0.5])[0]
    moment = quad(lambda u: u * written_out(u, n, k), 0.0, 1.0, points=[0.5])[0]
    # The tilt integrates to 1: p0 = Fz (n + 1) / (n w l) whatever k.
    assert area == pytest.approx(n / (n + 1.0), rel=1e-9)
    assert 0.5 - moment / area == pytest.approx(gim.pressure_centroid_lead(n, k), abs=1e-9)
    u = np.linspace(-0.1, 1.1, 241)
    expected = np.array([written_out(x, n, k) for x in u])
    np.testing.assert_allclose(gim.pressure_shape(u, n, k), expected, rtol=1e-12, atol=1e-15)


def test_zero_tilt_is_the_symmetric_family_bit_for_bit():
    u = np.linspace(0.0, 1.0, 101)
    for n in (2.0, 4.0):
        assert np.array_equal(gim.pressure_shape(u, n, 0.0), gim.pressure_shape(u, n))


@settings(max_examples=60, deadline=None)
@given(k=st.floats(-0.999, 0.999), n=st.floats(1.0, 20.0),
       fz=st.floats(100.0, 1e4), length=st.floats(0.02, 0.3))
def test_tilted_pressure_is_non_negative_and_carries_fz(k, n, fz, length):
    width = 0.16
    p0 = fz * (n + 1.0) / (n * width * length)
    u = np.linspace(0.0, 1.0, 401)
    p = p0 * gim.pressure_shape(u, n, k)
    assert np.all(p >= 0.0)
    carried = width * length * p0 * quad(lambda x: float(gim.pressure_shape(x, n, k)), 0.0, 1.0,
                                         points=[0.5], limit=200)[0]
    assert carried == pytest.approx(fz, rel=1e-7)


# A linear tread (tau = G g) so that a profile can be written from its stress by hand.
G = 0.81e6
LINEAR = LopezPamies.linear(G)
L0, W, FZ, LENGTH, N = 0.008, 0.16, 3000.0, 0.12, 40


def sliding_profile(mu, k, start, slip, n=2.0, rng=None, noise=0.0):
    """Return a pass: adhesion line up to ``start`` [l], then tau = mu p of the tilted p."""
    xi = (np.arange(N) + 0.5) * LENGTH / N
    u = xi / LENGTH
    p0 = FZ * (n + 1.0) / (n * W * LENGTH)
    p = p0 * np.array([written_out(x, n, k) for x in u])
    g = np.where(u < start, slip * xi / L0, mu * p / G)
    d = g * L0
    if rng is not None:
        d = d + rng.normal(0.0, noise, N)
    return TreadProfile(LENGTH, xi[0], LENGTH / N, d, np.zeros(N), noise * noise)


def test_inversion_with_the_tilt_recovers_mu_and_without_is_biased():
    # The adhesion line meets mu p at the breakaway: slip = mu p(u_b) / (G u_b l / L0).
    mu, k, start = 0.9, 0.35, 0.6
    p_b = FZ * 1.5 / (W * LENGTH) * written_out(start, 2.0, k)
    slip = mu * p_b / G * L0 / (start * LENGTH)
    profile = sliding_profile(mu, k, start, slip)
    tilted = analyse_profile(LINEAR, profile, L0, W, FZ, LENGTH, 2.0, 0.0, pressure_tilt=k)
    plain = analyse_profile(LINEAR, profile, L0, W, FZ, LENGTH, 2.0, 0.0)
    assert tilted.status == TreadStatus.OK
    assert tilted.mu == pytest.approx(mu, rel=1e-6)
    # The symmetric family puts more pressure at the trailing edge: mu reads low.
    assert plain.mu < 0.85 * mu


def test_filter_recovers_k0_and_k1_from_sliding_zones():
    rng = np.random.default_rng(7)
    k0, k1, noise = 0.25, 0.006, 2e-6
    filt = TiltFilter((0.0, 0.0), (0.4, 0.01), 0.0)
    t = 0.0
    for _ in range(400):
        speed = rng.uniform(5.0, 30.0)
        k = k0 + k1 * speed
        mu = rng.uniform(0.5, 1.1)
        start = rng.uniform(0.2, 0.7)
        profile = sliding_profile(mu, k, start, 0.02, rng=rng, noise=noise)
        xi = profile.x_start + profile.x_increment * np.arange(N)
        tau = np.stack((G * profile.longitudinal / L0, np.zeros(N)))
        moments = tilt_moments(xi, LENGTH, 2.0, tau, np.full(N, G), start * LENGTH)
        estimate = pass_tilt(moments, (noise / L0) ** 2)
        assert estimate is not None
        filt.update(t, speed, *estimate)
        t += 0.1
    x, p = filt.at(t)
    assert filt.updates > 350
    assert abs(x[0] - k0) <= 3.0 * math.sqrt(p[0, 0])
    assert abs(x[1] - k1) <= 3.0 * math.sqrt(p[1, 1])
    # Informative: the band is narrower than the prior by far.
    assert math.sqrt(p[0, 0]) < 0.05 and math.sqrt(p[1, 1]) < 0.002
    assert filt.remaining(t, 20.0) < 0.2


def test_filter_without_prior_learns_nothing():
    filt = TiltFilter((0.1, 0.0), (0.0, 0.0), 0.01)
    assert not filt.enabled
    assert filt.update(0.0, 10.0, 0.5, 0.01).value == 'rejected'
    assert filt.tilt(1.0, 10.0)[0] == pytest.approx(0.1)
    assert filt.remaining(1.0, 10.0) == 1.0


def test_saved_calibration_keeps_the_tilt():
    cal = TireCalibration('fl', 1.0, 10, pressure_tilt=0.2, pressure_tilt_std=0.05,
                          pressure_tilt_speed=0.004, pressure_tilt_speed_std=0.001)
    own = calibrated_parameters({'fl': cal})['fl']
    assert own['pressure_tilt'] == 0.2 and own['pressure_tilt_std'] == 0.05
    assert own['pressure_tilt_speed'] == 0.004 and own['pressure_tilt_speed_std'] == 0.001
    untaught = calibrated_parameters({'fl': TireCalibration('fl', 1.0, 1)})['fl']
    assert 'pressure_tilt' not in untaught


def test_estimator_learns_the_lean_from_its_passes_and_publishes_it():
    from rubberfric_ros.core.estimation.estimator import EstimatorConfig, TireEstimator
    rng = np.random.default_rng(3)
    k_true, noise = 0.3, 2e-6
    config = EstimatorConfig(load_source='parameter', normal_load=FZ, contact_length=LENGTH,
                             contact_width=W, tread_thickness=L0, lopez_pamies_mu1=G,
                             lopez_pamies_mu2=0.0, lopez_pamies_alpha1=1.0,
                             lopez_pamies_alpha2=1.0, pressure_tilt_std=0.4,
                             mu_fall_shape='none')
    estimator = TireEstimator(config)
    symmetric = TireEstimator(replace(config, pressure_tilt_std=0.0))
    assert not math.isnan(estimator.pressure_tilt()[1])
    mu = 0.9
    for i in range(120):
        profile = sliding_profile(mu, k_true, rng.uniform(0.6, 0.8), 0.02, rng=rng, noise=noise)
        estimator.tread(0.1 * i, profile)
        symmetric.tread(0.1 * i, profile)
    k0, k0_variance, _, _ = estimator.pressure_tilt()
    # No cycles: the rolling speed is 0, so the lean the passes show is k0 itself.
    assert abs(k0 - k_true) <= 3.0 * math.sqrt(k0_variance) and math.sqrt(k0_variance) < 0.05
    assert estimator.tilt_updates['accepted'] > 100
    # With the lean learned the level is the passes' mu; the symmetric family reads it low.
    assert estimator.friction_at(12.0)[0] == pytest.approx(mu, abs=0.03)
    assert symmetric.friction_at(12.0)[0] < mu - 0.1
    untaught = TireEstimator(EstimatorConfig())
    assert math.isnan(untaught.pressure_tilt()[1])
