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
The fall of the sliding friction with sliding speed as a state of the level filter (tag I12).

The filter against a Kalman filter written with numpy matrices (no shared bias) and against
one update derived by hand; its zero-fall limit against the biased level filter it replaces,
number for number; a synthetic drive from a fall law the estimator does not use (a tanh
fall) recovered within the reported two standard deviations; the bases' limits; the estimator
publishing the static level and saturating the brush model at the friction of the cycle's
sliding speed; and the learned fall in the learned calibration.
"""

import math

from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest

from rubberfric_ros.core.estimation.estimator import _FALL_FORM_ERROR as FORM_ERROR
from rubberfric_ros.core.estimation.estimator import (EstimatorConfig, TireEstimator,
                                                      TreadProfile, VelocitySample)
from rubberfric_ros.core.estimation.fall import FallShape, STATIC_SPEED
from rubberfric_ros.core.estimation.filters import (BiasedLevelFilter, FallingLevelFilter,
                                                    Verdict)


def test_a_pending_run_of_rejected_passes_widens_the_level_until_it_is_resolved():
    """
    Widen the level by a pending run's offset, and by nothing once the run is resolved.

    A rejected pass is an outlier or a new road: until the next pass says which, the reported
    variance holds half its offset from the estimate squared (even odds).
    """
    def steady():
        f = FallingLevelFilter(1.0, 0.09, 0.0, 0.0, 0.0, 3.0, 2)
        for k in range(20):
            assert f.update(0.1 * k, 1.0, 1e-4) == Verdict.ACCEPTED
        return f
    f = steady()
    _, before = f.at(2.0)
    _, _, _, before_slide = f.sliding_at(2.0, 0.5)
    assert f.update(2.0, 0.5, 1e-4) == Verdict.REJECTED
    mu, var = f.at(2.05)
    _, var_static, slide, var_slide = f.sliding_at(2.05, 0.5)
    assert mu == 1.0 and slide == 1.0                       # the estimate does not move
    # No random walk and no fall: the offset is the rejected pass's 0.5 - 1.0, at any speed,
    # at even odds of a new road: 0.5^2 / 2.
    assert var == pytest.approx(before + 0.125, rel=1e-12) and var_static == var
    assert var_slide == pytest.approx(before_slide + 0.125, rel=1e-12)
    # An outlier: the next pass agrees with the estimate; the run and its term are gone.
    assert f.update(2.1, 1.0, 1e-4) == Verdict.ACCEPTED
    assert f.at(2.1)[1] < before
    # A new road: the next pass agrees with the run; the level is re-initialised to it.
    g = steady()
    g.update(2.0, 0.5, 1e-4)
    assert g.update(2.1, 0.5, 1e-4) == Verdict.REINITIALISED
    mu, var = g.at(2.1)
    assert mu == pytest.approx(0.5, rel=1e-12) and var < 1e-4


def test_one_update_against_the_hand_derivation():
    # Prior mu_s 1 (var 0.09), fall f ~ N(0, 0.2^2), no shared bias, no random walk. The first
    # pass z = 0.9 (r = 0.01) at h = 0.5 scales the fall's prior to the pass: var(d) =
    # (0.2 * 0.9)^2 = 0.0324. With H = (1, -0.5): P H^T = (0.09, -0.0162),
    # S = 0.09 + 0.25 * 0.0324 + 0.01 = 0.1081, innovation -0.1.
    f = FallingLevelFilter(1.0, 0.09, 0.0, 0.0, 0.0, 3.0, 2, prior_fall=0.0, fall_std=0.2)
    assert f.update(1.0, 0.9, 0.01, 1.0, 0.5) == Verdict.ACCEPTED
    s = 0.1081
    mu, var = f.at(1.0)
    d, var_d = f.fall_at(1.0)
    assert mu == pytest.approx(1.0 - 0.09 * 0.1 / s, rel=1e-12)
    assert d == pytest.approx(0.0162 * 0.1 / s, rel=1e-12)
    assert var == pytest.approx(0.09 - 0.09 ** 2 / s, rel=1e-12)
    assert var_d == pytest.approx(0.0324 - 0.0162 ** 2 / s, rel=1e-12)
    # The sliding friction at h = 0.5 and its variance H P H^T.
    _, _, slide, var_slide = f.sliding_at(1.0, 0.5)
    assert slide == pytest.approx(mu - 0.5 * d, rel=1e-12)
    cov = -0.09 * -0.0162 / s  # P01 - (P H^T)_0 (P H^T)_1 / S with P01 = 0
    assert var_slide == pytest.approx(var - 2 * 0.5 * cov + 0.25 * var_d, rel=1e-12)


def _numpy_kalman(prior, p0, fall_std, passes):
    """Return (x, P) after ``passes`` (z, r, h): Kalman 1960 with numpy matrices."""
    x = P = None
    for z, r, h in passes:
        if x is None:
            x = np.array([prior, 0.0])
            P = np.diag([p0, (fall_std * z) ** 2])
        H = np.array([[1.0, -h]])
        S = H @ P @ H.T + r
        K = P @ H.T / S
        x = x + (K * (z - H @ x)).ravel()
        P = (np.eye(2) - K @ H) @ P
    return x, P


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(0.5, 1.2), st.floats(1e-4, 0.05), st.floats(0.0, 0.9)),
                min_size=1, max_size=12))
def test_without_a_shared_bias_it_is_the_kalman_filter_of_mu_s_and_d(passes):
    f = FallingLevelFilter(1.0, 0.3 ** 2, 0.0, 0.0, 0.0, 1e9, 2, fall_std=0.3)
    for k, (z, r, h) in enumerate(passes):
        f.update(1.0 + 0.1 * k, z, r, 1.0, h)
    x, P = _numpy_kalman(1.0, 0.3 ** 2, 0.3, passes)
    mu, var = f.at(10.0)
    d, var_d = f.fall_at(10.0)
    assert mu == pytest.approx(x[0], rel=1e-9, abs=1e-12)
    assert d == pytest.approx(x[1], rel=1e-9, abs=1e-12)
    # The reported covariance is the noise part by Joseph's form: the same matrix.
    assert var == pytest.approx(P[0, 0], rel=1e-7, abs=1e-14)
    assert var_d == pytest.approx(P[1, 1], rel=1e-7, abs=1e-14)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.floats(0.05, 0.4), st.floats(-0.8, 0.8), st.floats(1e-5, 0.01),
                          st.floats(0.2, 4.0), st.floats(0.0, 1.0), st.booleans()),
                min_size=1, max_size=15),
       st.integers(1, 3))
def test_zero_fall_is_the_biased_level_filter_number_for_number(passes, reinit):
    # Level steps and outliers (gate 3, re-initialisation) included; any basis h: with no fall
    # allowed (f = 0, std 0) the basis cannot matter.
    old = BiasedLevelFilter(1.0, 0.3 ** 2, 0.01, 0.04, 0.002, 3.0, reinit, learn_bias=False)
    new = FallingLevelFilter(1.0, 0.3 ** 2, 0.01, 0.04, 0.002, 3.0, reinit, prior_fall=0.0,
                             fall_std=0.0, fall_walk=0.01)
    stamp = 0.0
    for dt, jump, r, leverage, h, big in passes:
        stamp += dt
        z = 1.0 + jump * (1.0 if big else 0.05)
        assert new.update(stamp, z, r, leverage, h) == old.update(stamp, z, r, leverage)
        assert new.at(stamp) == old.at(stamp)
        assert new.at(stamp + 0.3) == old.at(stamp + 0.3)
        assert new.last_innovation == old.last_innovation
        assert new.last_innovation_variance == old.last_innovation_variance


def _tanh_world(rng, n, mu_s=1.05, fall=0.12, speed=1.5, noise=0.01):
    """Return passes (stamp, z, r, v) of a tanh fall mu_s (1 - fall tanh(v / speed))."""
    v = rng.uniform(0.05, 3.0, n)
    z = mu_s * (1.0 - fall * np.tanh(v / speed)) + rng.normal(0.0, noise, n)
    return [(0.1 * (k + 1), float(z[k]), noise ** 2, float(v[k])) for k in range(n)]


@pytest.mark.parametrize('seed', range(6))
def test_a_fall_law_the_filter_does_not_use_is_recovered_within_two_sigma(seed):
    rng = np.random.default_rng(seed)
    shape = FallShape.generic(1.0)
    f = FallingLevelFilter(1.0, 0.3 ** 2, 1e-4, 0.0, 0.0, 3.0, 2, fall_std=0.3, fall_walk=0.0,
                           form_error=FORM_ERROR)
    for stamp, z, r, v in _tanh_world(rng, 40):
        f.update(stamp, z, r, 1.0, shape.basis(v))
    mu, var = f.at(4.0)
    assert abs(mu - 1.05) <= 2.0 * math.sqrt(var)
    # The sliding friction at 1 m/s, and the fall learned (not the prior's zero).
    _, _, slide, var_slide = f.sliding_at(4.0, shape.basis(1.0))
    true_slide = 1.05 * (1.0 - 0.12 * math.tanh(1.0 / 1.5))
    assert abs(slide - true_slide) <= 2.0 * math.sqrt(var_slide)
    d, var_d = f.fall_at(4.0)
    assert d > 2.0 * math.sqrt(var_d)


def test_ignoring_the_fall_misses_the_static_level_the_fall_state_finds():
    # The same drive read without a fall: the level is the mean sliding friction, below mu_s
    # by several of its own standard deviations.
    rng = np.random.default_rng(0)
    passes = _tanh_world(rng, 40)
    flat = FallingLevelFilter(1.0, 0.3 ** 2, 1e-4, 0.0, 0.0, 3.0, 2)
    accepted = []
    for stamp, z, r, _ in passes:
        if flat.update(stamp, z, r, 1.0, 0.0) != Verdict.REJECTED:
            accepted.append(stamp)
    # At its last update (a pass rejected after it would widen the band by its offset).
    mu, var = flat.at(accepted[-1])
    assert 1.05 - mu > 4.0 * math.sqrt(var)


def _falls(speed):
    """Return falls g(v) = mu(v) / mu_s of the literature's forms, none of them the basis."""
    return {
        'tanh': lambda v: 1.0 - 0.15 * np.tanh(v / speed),
        'exponential': lambda v: 1.0 - 0.3 * (1.0 - np.exp(-v / speed)),
        'stribeck 1/2': lambda v: 0.7 + 0.3 * np.exp(-np.sqrt(v / speed)),
        'stribeck 2': lambda v: 0.7 + 0.3 * np.exp(-(v / speed) ** 2),
        'logarithmic': lambda v: 1.0 - 0.05 * np.log1p(10.0 * v / speed),
        'rational': lambda v: 1.0 / (1.0 + 0.3 * v / speed),
    }


@pytest.mark.parametrize('top', [0.3, 1.0, 3.0])
@pytest.mark.parametrize('speed', [1.5, 5.0, 15.0])
def test_the_form_error_bounds_the_extrapolation_to_zero_speed(speed, top):
    # Least squares of mu_s - d h(v) over 0.05 m/s to ``top`` to exact falls of other forms:
    # mu_s is off by at most FORM_ERROR times the fitted fall at the passes' mean basis (the
    # consider term of the level).
    v = np.linspace(0.05, top, 200)
    h = FallShape.generic(1.0).basis(v)
    design = np.stack([np.ones_like(v), -h], axis=1)
    for name, g in _falls(speed).items():
        (mu_s, d), *_ = np.linalg.lstsq(design, g(v), rcond=None)
        assert abs(mu_s - 1.0) <= FORM_ERROR * abs(d) * np.mean(h), name


def test_a_road_step_reinitialises_mu_s_and_keeps_the_relative_fall():
    shape = FallShape.generic(1.0)
    f = FallingLevelFilter(1.0, 0.3 ** 2, 1e-4, 0.0, 0.0, 3.0, 2, fall_std=0.3)
    rng = np.random.default_rng(3)
    for stamp, z, r, v in _tanh_world(rng, 40):
        f.update(stamp, z, r, 1.0, shape.basis(v))
    before = f.fall_at(4.0)[0] / f.at(4.0)[0]
    verdicts = [f.update(5.0 + 0.1 * k, z * 0.5, r, 1.0, shape.basis(v))
                for k, (_, z, r, v) in enumerate(_tanh_world(rng, 2))]
    assert verdicts == [Verdict.REJECTED, Verdict.REINITIALISED]
    mu, _ = f.at(5.2)
    assert mu == pytest.approx(0.525, abs=0.03)
    assert f.fall_at(5.2)[0] / mu == pytest.approx(before, rel=1e-9)


def test_the_bases_limits():
    generic = FallShape.generic(2.0)
    assert generic.basis(0.0) == 0.0
    assert generic.basis(2.0) == pytest.approx(0.5)
    assert generic.basis(np.array([0.0, 2.0, 1e9])) == pytest.approx([0.0, 0.5, 1.0])
    # f = 1 is the Magic Formula's slip-speed degradation mu_s / (1 + v / v_f).
    v = 3.0
    assert 1.0 - generic.basis(v) == pytest.approx(1.0 / (1.0 + v / 2.0), rel=1e-12)
    assert FallShape.none().basis(5.0) == 0.0
    assert not FallShape.none().active and generic.prior_fall == 0.0
    # The Heinrich-Klueppel basis is 1 - s of the shape it is given, 0 at the static speed
    # and (below it) towards v = 0.
    hk = FallShape.heinrich_kluppel(lambda v: 1.0 - 0.1 * np.log10(v / STATIC_SPEED))
    assert hk.prior_fall == 1.0
    assert hk.basis(STATIC_SPEED) == pytest.approx(0.0, abs=1e-12)
    assert hk.basis(1.0) == pytest.approx(0.3, rel=1e-9)
    assert hk.basis(0.0) == 0.0
    with pytest.raises(ValueError):
        FallShape.generic(0.0)


def test_the_configured_compound_gives_the_heinrich_kluppel_basis():
    from rubberfric_ros.core.friction.speed_shape import sliding_speed_shape
    c = EstimatorConfig(mu_fall_shape='heinrich_kluppel', flash_heating='off')
    shape = c.fall_shape()
    assert shape.kind == 'heinrich_kluppel'
    own = sliding_speed_shape(c.viscoelastic(), c.surface(), [0.5], c.strain_amplitude,
                              c.normal_stress, STATIC_SPEED, c.mu_adhesion, c.temperature,
                              c.wlf())
    # Interpolated on a 96-point log axis: close to the curve itself.
    assert shape.basis(0.5) == pytest.approx(1.0 - float(own.shape[0]), abs=2e-4)
    # With Heinrich-Klueppel sliding friction mu_H carries the speed dependence (I9).
    assert not EstimatorConfig(sliding_friction='heinrich_kluppel').fall_shape().active
    assert not EstimatorConfig(mu_fall_shape='none').fall_shape().active


# --- the estimator -----------------------------------------------------------------------------

def _sliding_profile(config, mu, samples=32):
    """Return a noiseless profile sliding everywhere at ``mu`` on the I1 pressure family."""
    n, fz, length = config.pressure_exponent, config.normal_load, config.contact_length
    dx = length / samples
    xi = 0.5 * dx + dx * np.arange(samples)
    p0 = fz * (n + 1) / (n * config.contact_width * length)
    pressure = p0 * (1.0 - np.abs(2.0 * xi / length - 1.0) ** n)
    lon = -config.tread_thickness * config.material().shear_strain(mu * pressure)
    return TreadProfile(length, 0.5 * dx, dx, lon, np.zeros(samples), 1e-14)


def _drive(config, law, speeds, radius=0.3):
    """Cycle at each sliding speed then a pass sliding at ``law(v)``; return the estimator."""
    est = TireEstimator(config)
    for k, v in enumerate(speeds):
        stamp = 0.1 * (k + 1)
        est.cycle(stamp, (20.0 - v) / radius, VelocitySample(stamp, 20.0, 0.0, 0.0))
        est.tread(stamp + 0.001, _sliding_profile(config, law(v)))
    return est


BASE = {'load_source': 'parameter', 'effective_radius': 0.3, 'velocity_bias_std': 0.0,
        'mu': 1.0, 'mu_model_error': 0.0}


def test_the_estimator_publishes_the_static_level_and_saturates_at_the_sliding_one():
    config = EstimatorConfig(**BASE)
    assert config.mu_fall_shape == 'generic'
    speeds = np.random.default_rng(1).uniform(0.1, 3.0, 40)
    est = _drive(config, lambda v: 1.05 * (1.0 - 0.12 * math.tanh(v / 1.5)), speeds)
    # Full sliding at 8 m/s: |Fx| = mu(8 m/s) Fz, below the published static level.
    result = est.cycle(5.0, 12.0 / 0.3, VelocitySample(5.0, 20.0, 0.0, 0.0))
    f = result.friction
    assert f.sliding_velocity == pytest.approx(8.0, rel=1e-9)
    level, variance, slide, _ = est.friction_at_speed(5.0, 8.0)
    assert f.mu_estimate == level and f.mu_estimate_variance == variance
    assert f.mu_peak == slide < level
    assert result.wrench.fx == pytest.approx(-slide * config.normal_load, rel=1e-9)
    assert abs(level - 1.05) <= 2.0 * math.sqrt(variance)
    # The array form gives the same numbers.
    many = est.friction_at_speed(5.0, np.array([8.0, 0.5]))[2]
    assert many[0] == pytest.approx(slide, rel=1e-12)
    assert many[1] == pytest.approx(est.friction_at_speed(5.0, 0.5)[2], rel=1e-12)
    # The learned fall, as the calibration reads it.
    mu_s, _, fall, fall_variance = est.friction_fall()
    assert mu_s == pytest.approx(level) and fall > 2.0 * math.sqrt(fall_variance)


def test_without_a_fall_basis_the_level_is_the_sliding_friction():
    config = EstimatorConfig(mu_fall_shape='none', **BASE)
    est = _drive(config, lambda v: 1.05 * (1.0 - 0.12 * math.tanh(v / 1.5)), [2.0] * 10)
    level, _, slide, _ = est.friction_at_speed(2.0, 5.0)
    assert slide == level
    assert level == pytest.approx(1.05 * (1.0 - 0.12 * math.tanh(2.0 / 1.5)), abs=0.01)
    assert math.isnan(est.friction_fall()[2])


def test_a_table_input_restarts_the_level_only_with_the_heinrich_kluppel_basis():
    for shape, restarts in (('generic', False), ('heinrich_kluppel', True)):
        config = EstimatorConfig(mu_fall_shape=shape, **BASE)
        est = _drive(config, lambda v: 0.8, [0.5] * 5)
        moved = est.friction_fall()[0]
        assert moved < 0.9
        assert est.stage(config.with_parameters({'temperature': 300.0})) is None
        est.cycle(1.0, 19.5 / 0.3, VelocitySample(1.0, 20.0, 0.0, 0.0))
        assert math.isnan(est.friction_fall()[0]) == restarts, shape


def test_the_fall_follows_a_change_of_the_tread():
    # The fall doubles at 100 s (a tread warming up); with the estimator's slow random walk
    # the learned fall reaches the new one within 2 sigma by 300 s and not within 2 sigma of
    # the old one. The basis is the truth's here, so only the walk is tested.
    from rubberfric_ros.core.estimation.estimator import _FALL_WALK
    shape = FallShape.generic(1.0)
    f = FallingLevelFilter(1.0, 0.3 ** 2, 0.2 ** 2, 0.0, 0.0, 3.0, 2, fall_std=0.3,
                           fall_walk=_FALL_WALK)
    rng = np.random.default_rng(5)
    for k in range(3000):
        stamp = 0.1 * (k + 1)
        v = float(rng.uniform(0.05, 3.0))
        fall = 0.1 if stamp < 100.0 else 0.2
        z = 1.0 * (1.0 - fall * shape.basis(v)) + float(rng.normal(0.0, 0.01))
        f.update(stamp, z, 1e-4, 1.0, shape.basis(v))
        if k == 990:
            d, var_d = f.fall_at(stamp)
            assert abs(d - 0.1) <= 2.0 * math.sqrt(var_d)
    d, var_d = f.fall_at(300.0)
    assert abs(d - 0.2) <= 2.0 * math.sqrt(var_d) < abs(d - 0.1)
