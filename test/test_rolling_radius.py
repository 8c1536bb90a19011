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
The rolling radius per load used by the cycles, and the slip's variance in the force bands.

The two-state filter of the radius at the reference load and its fall with load is checked
against a Kalman update computed here with numpy matrices, against the scalar filter when the
slope is not learned, and on synthetic passes of a tire whose radius falls with load by a known
share (made here, the slope recovered within 2 sigma). The cycle with ``radius_source
learned`` against the slip derived by hand from the learned radius. The slip's variance through
the brush model against a central-difference Jacobian of the model's wrench in the wheel-frame
velocity and the circumferential speed, taken here from the slip's definition (A1).
"""

import math

import numpy as np
import pytest
from rubberfric_ros.core.estimation.covariance import (ARRAYS, extrapolation_covariance, FLOATS,
                                                       slip_derivatives)
from rubberfric_ros.core.estimation.estimator import (EstimatorConfig, TireEstimator,
                                                      TreadProfile, VelocitySample)
from rubberfric_ros.core.estimation.filters import GainFilter, OffsetFilter, Verdict
from rubberfric_ros.core.estimation.rolling_radius import RadiusFilter
from rubberfric_ros.core.tire.brush import combined_slip_floats
from rubberfric_ros.core.tire.gim import ContactPatch
from rubberfric_ros.core.tire.hyperelastic import LopezPamies

FILLED = LopezPamies(0.8097e6, 53.13, 1.08, 4.40)
F_REF = 4000.0   # [N]
K_Z = 2.5e5      # [N/m]
BOUNDS = (0.27, 0.34)


def _filter(share=0.0, share_std=0.3, walk=0.0, share_walk=0.0):
    return RadiusFilter(0.309, 0.002, walk, share, share_std, share_walk, F_REF, K_Z, BOUNDS)


def test_one_update_is_the_kalman_update_of_two_states():
    f = _filter(share=0.1)
    h, load, z, r = 3.2, 5500.0, 3.2 * 0.3087, 1e-6
    assert f.update(1.0, z, h, load, r) == Verdict.ACCEPTED
    # The same step with matrices: H = h (1, d), d = -(Fz - F_ref) / k_z.
    x = np.array([0.309, 0.1])
    p = np.diag([0.002 ** 2, 0.3 ** 2])
    row = h * np.array([1.0, -(load - F_REF) / K_Z])
    s = row @ p @ row + r
    gain = p @ row / s
    x = x + gain * (z - row @ np.array([0.309, 0.1]))
    p = p - np.outer(gain, row @ p)
    assert f.value == pytest.approx(tuple(x), rel=1e-12)
    assert f.covariance == pytest.approx((p[0, 0], p[0, 1], p[1, 1]), rel=1e-9)
    # The radius at a load is the linear law, its variance (1, d) P (1, d)^T.
    for fz in (2000.0, 4000.0, 6500.0):
        d = (F_REF - fz) / K_Z
        radius, variance = f.radius_at(2.0, fz)
        assert radius == pytest.approx(x[0] + x[1] * d, rel=1e-12)
        assert variance == pytest.approx(np.array([1.0, d]) @ p @ np.array([1.0, d]), rel=1e-9)


def test_without_a_slope_it_is_the_scalar_filter():
    f = _filter(share=0.05, share_std=0.0, walk=1e-4)
    g = GainFilter(0.309, 0.002, 1e-4, bounds=BOUNDS)
    rng = np.random.default_rng(3)
    for k in range(40):
        load = rng.uniform(2000.0, 6000.0)
        h = rng.uniform(3.0, 3.4)
        z = h * (0.3095 + rng.normal(0.0, 3e-4))
        # The scalar filter sees the radius with the fixed slope's share taken out.
        offset = 0.05 * (F_REF - load) / K_Z
        assert f.update(0.1 * k, z, h, load, 1e-6).value == \
            g.update(0.1 * k, z - h * offset, h, 1e-6).value
        assert f.value[0] == pytest.approx(g.value, rel=1e-12, abs=1e-15)
        assert f.covariance[0] == pytest.approx(g.variance, rel=1e-9)
        assert f.value[1] == 0.05 and f.covariance[2] == 0.0


@pytest.mark.parametrize('share,seed', [(0.11, 1), (0.25, 2)])
def test_a_known_fall_with_load_is_recovered(share, seed):
    """A tire whose rolling radius falls by ``share`` of its deflection, seen near free rolling."""
    truth = 0.3092
    f = _filter()
    rng = np.random.default_rng(seed)
    for k in range(400):
        load = rng.uniform(0.5, 1.5) * F_REF
        speed = rng.uniform(10.0, 30.0)
        true_radius = truth - share * (load - F_REF) / K_Z
        omega = speed / true_radius * (1.0 + rng.uniform(-0.005, 0.005))
        slip = 1.0 - speed / (omega * true_radius) + rng.normal(0.0, 1e-3)
        # The estimator's extended step: linearised at the current radius of this load.
        radius = f.radius_at(0.1 * k, load)[0]
        h = speed / (omega * radius * radius)
        predicted = 1.0 - speed / (omega * radius)
        f.update(0.1 * k, slip - predicted + h * radius, h, load, 1e-6)
    (radius, eta), (p00, _, p11) = f.at(math.inf)
    assert math.sqrt(p11) < 0.05 and math.sqrt(p00) < 1e-4
    assert abs(eta - share) <= 2.0 * math.sqrt(p11)
    assert abs(radius - truth) <= 2.0 * math.sqrt(p00)


def test_the_offset_covariance_grows_by_its_walk_between_updates():
    f = OffsetFilter(0.05, 0.005)
    assert f.covariance_at(0.0) == (0.05 ** 2, 0.05 ** 2, 0.0)
    assert f.update(1.0, (100.0, -50.0), ((5000.0, 0.0), (300.0, 4000.0)), 60.0 ** 2)
    (p00, p01), (_, p11) = f.covariance
    assert f.covariance_at(1.0) == (p00, p11, p01)
    grown = f.covariance_at(3.0)
    assert grown == pytest.approx((p00 + 2 * 0.005 ** 2, p11 + 2 * 0.005 ** 2, p01), rel=1e-12)


def _config(**values):
    base = {'load_source': 'parameter', 'velocity_bias_std': 0.0, 'effective_radius_std': 0.01,
            'radius_source': 'learned'}
    base.update(values)
    return EstimatorConfig(**base)


def test_the_cycles_slip_uses_the_learned_radius():
    est = TireEstimator(_config())
    truth = 0.303
    xi = np.linspace(0.0, 0.1, 101)
    rng = np.random.default_rng(7)
    for k in range(30):
        stamp = 0.1 * k
        omega = 20.0 / truth * (1.0 + rng.uniform(-0.01, 0.01))
        est.cycle(stamp, omega, VelocitySample(stamp, 20.0, 0.0, 0.0))
        lon = (1.0 - 20.0 / (omega * truth)) * xi
        est.tread(stamp + 0.001, TreadProfile(0.1, 0.0, 0.001, lon, np.zeros(0), 4e-12))
    radius = est.rolling_radius(3.5)[0]
    assert abs(radius - truth) < 1e-3 < abs(radius - 0.3)
    # Traction: V_c = omega R > v, slip (V_c - v) / V_c on the learned radius; the reported
    # kinematic slip stays that of effective_radius.
    omega = 20.0 * 1.004 / 0.3
    result = est.cycle(3.5, omega, VelocitySample(3.5, 20.0, -0.1, 0.0))
    corrected = 1.0 - 20.0 / (omega * radius)
    assert result.friction.slip_ratio_corrected == pytest.approx(corrected, rel=1e-12)
    assert result.friction.slip_ratio == pytest.approx(1.0 - 20.0 / (omega * 0.3), rel=1e-12)
    config = est.config
    patch = ContactPatch(config.normal_load, config.mu, config.contact_width,
                         config.contact_length, config.tread_thickness, config.effective_radius,
                         config.pressure_exponent)
    fx = combined_slip_floats(est._material, patch, corrected, math.atan2(0.1, 20.0),
                              mu=result.friction.mu_peak, strain_cap=False)[0]
    assert result.wrench.fx == pytest.approx(fx, rel=1e-9)
    # With the parameter the model's slip is the kinematic one.
    same = TireEstimator(_config(radius_source='parameter'))
    other = same.cycle(3.5, omega, VelocitySample(3.5, 20.0, -0.1, 0.0))
    assert other.friction.slip_ratio_corrected == other.friction.slip_ratio


def _wrench(patch):
    def wrench(ratio, angle):
        return combined_slip_floats(FILLED, patch, ratio, angle, mu=1.0, strain_cap=False)[:3]
    return wrench


def _slip(v_long, v_lat, vc):
    """A1 as the tests read it: (V_c - V_x) / max(|V_x|, |V_c|) and atan2(-v_y, |V_x|)."""
    return (vc - v_long) / max(abs(v_long), abs(vc)), math.atan2(-v_lat, abs(v_long))


@pytest.mark.parametrize('v_long,v_lat,vc', [(20.0, -0.3, 20.06), (15.0, 0.2, 14.9),
                                             (25.0, -0.5, 25.0 * 1.02)])
def test_the_slip_variance_is_the_model_jacobian_times_the_inputs_covariance(v_long, v_lat, vc):
    patch = ContactPatch(4000.0, 1.0, 0.16, 0.13, 0.008, 0.3, 2.0)
    wrench = _wrench(patch)
    ratio, angle = _slip(v_long, v_lat, vc)
    derivatives = slip_derivatives(wrench, ratio, angle, wrench(ratio, angle))
    wheel = (0.004 ** 2, 0.003 ** 2, 0.3 * 0.004 * 0.003)
    speed_variance = (20.0 * 1.5e-4) ** 2
    got = extrapolation_covariance((0.0,) * 6, 0.0, 1.3, 0.8, 0.0, v_long, v_lat, vc,
                                   derivatives, FLOATS, wheel, speed_variance)
    # Central differences of the wrench in (v_long, v_lat, V_c).
    step = 1e-4
    point = np.array([v_long, v_lat, vc])
    jacobian = np.empty((3, 3))
    for axis in range(3):
        up, down = point.copy(), point.copy()
        up[axis] += step
        down[axis] -= step
        jacobian[:, axis] = (np.array(wrench(*_slip(*up))) - np.array(wrench(*_slip(*down)))) \
            / (2.0 * step)
    inputs = np.array([[wheel[0], wheel[2], 0.0], [wheel[2], wheel[1], 0.0],
                       [0.0, 0.0, speed_variance]])
    expected = jacobian @ inputs @ jacobian.T
    entries = (expected[0, 0], expected[1, 1], expected[2, 2], expected[0, 1], expected[0, 2],
               expected[1, 2])
    scale = (expected[0, 0], expected[1, 1], expected[2, 2])
    for index, (a, b) in enumerate(zip(got, entries)):
        i, j = ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))[index]
        assert a == pytest.approx(b, rel=2e-3, abs=2e-3 * math.sqrt(scale[i] * scale[j]))
    # The block's arrays give the same.
    arrays = extrapolation_covariance(
        tuple(np.zeros(2) for _ in range(6)), np.zeros(2), 1.3, 0.8, np.zeros(2),
        np.full(2, v_long), np.full(2, v_lat), np.full(2, vc),
        tuple(np.full(2, d) for d in derivatives), ARRAYS, tuple(np.full(2, w) for w in wheel),
        np.full(2, speed_variance))
    for a, b in zip(arrays, got):
        assert a == pytest.approx([b, b], rel=1e-12)


def test_measured_slip_variance_widens_the_force_band_by_the_radius_share():
    on = TireEstimator(_config(slip_variance='measured'))
    off = TireEstimator(_config())
    omega = 20.0 * 1.003 / 0.3
    a = on.cycle(1.0, omega, VelocitySample(1.0, 20.0, -0.1, 0.0))
    b = off.cycle(1.0, omega, VelocitySample(1.0, 20.0, -0.1, 0.0))
    assert a.wrench.fx == b.wrench.fx
    # The prior radius std 0.01 m: slip std about 0.01 / 0.3 through dFx/ds.
    h = 1e-6
    config = on.config
    patch = ContactPatch(config.normal_load, config.mu, config.contact_width,
                         config.contact_length, config.tread_thickness, config.effective_radius,
                         config.pressure_exponent)
    slip = a.friction.slip_ratio_corrected
    angle = a.friction.slip_angle_corrected
    mu = a.friction.mu_peak
    dfx = (combined_slip_floats(FILLED, patch, slip + h, angle, mu=mu, strain_cap=False)[0]
           - combined_slip_floats(FILLED, patch, slip - h, angle, mu=mu, strain_cap=False)[0]) \
        / (2.0 * h)
    # d slip / d R at V_c > v: v / (omega R^2).
    ds = 20.0 / (omega * 0.3 * 0.3) * 0.01
    assert a.friction.force_x_variance - b.friction.force_x_variance == \
        pytest.approx((dfx * ds) ** 2, rel=1e-3)


def test_the_fall_with_load_stays_within_its_bounds():
    # Passes whose radius rises with load (another error taken for the radius's): eta stops at 0.
    f = RadiusFilter(0.309, 0.002, 0.0, 0.0, 0.3, 0.0, F_REF, K_Z, BOUNDS, share_bounds=(0.0, 1.0))
    for k, load in enumerate((2000.0, 6000.0) * 20):
        f.update(0.1 * k, 3.2 * (0.309 + 0.5 * (load - F_REF) / K_Z), 3.2, load, 1e-6)
    (radius, eta), _ = f.at(math.inf)
    assert eta == 0.0 and BOUNDS[0] <= radius <= BOUNDS[1]
    with pytest.raises(ValueError):
        RadiusFilter(0.309, 0.002, 0.0, -0.1, 0.3, 0.0, F_REF, K_Z, BOUNDS,
                     share_bounds=(0.0, 1.0))
