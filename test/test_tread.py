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

"""Tread-profile inversion: forces against Gim's closed form, mu from the sliding part, checks."""

import math

from hypothesis import given, settings, strategies as st
import numpy as np
import pytest

from rubberfric_ros.core.estimation import tread
from rubberfric_ros.core.estimation.tread import analyse_profile, estimate_noise_correlation, \
    FALSE_ALARM_RATE, TreadProfile, TreadStatus, validate_profile
from rubberfric_ros.core.tire.brush import combined_slip, ContactPatch
from rubberfric_ros.core.tire.gim import slip_components
from rubberfric_ros.core.tire.hyperelastic import LopezPamies
from scipy.signal import lfilter

FZ, W, L, L0, MU = 1962.0, 0.16, 0.10, 0.008, 1.241
LINEAR = LopezPamies.linear(0.81e6)
FILLED = LopezPamies(0.8097e6, 5.313e1, 1.08, 4.40)


def brush_profile(material, slip_x, slip_y, mu=MU, n=201, noise=0.0, seed=0):
    """Return a brush-model deformation profile [m] (B8): adhesion line, then mu p."""
    xi = np.linspace(0.0, L, n)
    p_m = 1.5 * FZ / (W * L)
    pressure = 4.0 * p_m * (xi / L) * (1.0 - xi / L)
    slip = np.hypot(slip_x, slip_y)
    g_adh = slip * xi / L0
    sliding = material.shear_stress(g_adh) >= mu * pressure
    sliding[0] = False
    # Sliding starts at the first crossing; everything behind it slides (B5).
    first = np.argmax(sliding) if sliding.any() else n
    g = g_adh.copy()
    g[first:] = material.shear_strain(mu * pressure[first:])
    ux, uy = (slip_x / slip, slip_y / slip) if slip > 0 else (1.0, 0.0)
    rng = np.random.default_rng(seed)
    lon = g * ux * L0 + rng.normal(0.0, noise, n) * (noise > 0)
    lat = g * uy * L0 + rng.normal(0.0, noise, n) * (noise > 0)
    return TreadProfile(L, 0.0, xi[1] - xi[0], lon, lat, noise ** 2), first / (n - 1)


def gim_fx(slip):
    """Return Gim's longitudinal force [N] (A4, A5) for the linear material."""
    k_s = LINEAR.mu0 * W * L ** 2 / (2.0 * L0)
    u = max(0.0, 1.0 - k_s * slip / (3.0 * MU * FZ))
    return k_s * slip * u ** 2 + MU * FZ * (1.0 - 3.0 * u ** 2 + 2.0 * u ** 3)


@pytest.mark.parametrize('slip', [0.005, 0.02, 0.04, 0.08])
def test_longitudinal_force_matches_gim(slip):
    profile, _ = brush_profile(LINEAR, slip, 0.0, n=2001)
    result = analyse_profile(LINEAR, profile, L0, W, FZ, L)
    assert result.fx == pytest.approx(gim_fx(slip), rel=2e-3)
    assert result.fy == pytest.approx(0.0, abs=1e-9)
    assert result.mz == pytest.approx(0.0, abs=1e-9)


def test_lateral_profile_gives_force_and_aligning_moment_signs():
    profile, _ = brush_profile(FILLED, 0.0, 0.01)
    result = analyse_profile(FILLED, profile, L0, W, FZ, L)
    assert result.fy > 0.0
    # Adhesion stress rises rearwards, behind the patch centre: Mz < 0 at small slip (A8).
    assert result.mz < 0.0


@pytest.mark.parametrize('slip', [1e-4, 0.01, 0.03])
def test_aligning_moment_matches_gim(slip):
    profile, _ = brush_profile(LINEAR, 0.0, slip, n=2001)
    result = analyse_profile(LINEAR, profile, L0, W, FZ, L)
    k_a = LINEAR.mu0 * W * L ** 2 / (2.0 * L0)
    u = max(0.0, 1.0 - k_a * slip / (3.0 * MU * FZ))
    # A8 with sin(theta) = 1 (pure lateral slip).
    mz = (k_a * slip * L / 6.0) * u ** 2 * (3.0 - 4.0 * u) \
        - 1.5 * MU * FZ * L * u ** 2 * (1.0 - u) ** 2
    assert result.mz == pytest.approx(mz, rel=2e-3)
    assert result.fy == pytest.approx(gim_fx(slip), rel=2e-3)


@pytest.mark.parametrize('slip_x, slip_y', [(0.04, 0.0), (-0.06, 0.0), (0.03, 0.03), (0.2, 0.0)])
def test_mu_recovered_from_noiseless_sliding_part(slip_x, slip_y):
    profile, u_b = brush_profile(FILLED, slip_x, slip_y)
    result = analyse_profile(FILLED, profile, L0, W, FZ, L)
    assert result.status == TreadStatus.OK
    assert result.mu == pytest.approx(MU, rel=1e-6)
    assert result.breakaway == pytest.approx(u_b * L, abs=2.0 * profile.x_increment)
    assert result.mu_variance >= 0.0


def test_mu_with_noise_is_within_its_standard_deviation():
    errors = []
    for seed in range(40):
        profile, _ = brush_profile(FILLED, 0.05, 0.0, n=101, noise=2e-5, seed=seed)
        result = analyse_profile(FILLED, profile, L0, W, FZ, L)
        assert result.status == TreadStatus.OK
        errors.append((result.mu - MU) / math.sqrt(result.mu_variance))
    errors = np.asarray(errors)
    # Standardised errors: mean near 0, spread near 1 when the variance is right.
    assert abs(errors.mean()) < 0.6
    assert 0.5 < errors.std() < 1.6


def test_unknown_noise_uses_residual_variance():
    profile, _ = brush_profile(FILLED, 0.05, 0.0, n=101, noise=2e-5, seed=1)
    blind = TreadProfile(profile.contact_length, profile.x_start, profile.x_increment,
                         profile.longitudinal, profile.lateral, 0.0)
    known = analyse_profile(FILLED, profile, L0, W, FZ, L)
    unknown = analyse_profile(FILLED, blind, L0, W, FZ, L)
    assert unknown.status == TreadStatus.OK
    assert unknown.mu == pytest.approx(known.mu, rel=0.05)
    assert unknown.mu_variance == pytest.approx(known.mu_variance, rel=0.7)


def test_adhesion_only_profile_is_low_excitation():
    # A brush profile always slides near the trailing edge (p -> 0); here less than one sample.
    profile, u_b = brush_profile(FILLED, 0.0005, 0.0, n=101, noise=2e-6)
    assert u_b > 0.99
    result = analyse_profile(FILLED, profile, L0, W, FZ, L)
    assert result.status == TreadStatus.LOW_EXCITATION
    assert math.isnan(result.mu) and math.isnan(result.mu_variance)
    assert result.fx > 0.0


def test_free_rolling_is_low_excitation():
    profile = TreadProfile(L, 0.0, L / 50, np.zeros(51), np.zeros(51), 0.0)
    result = analyse_profile(FILLED, profile, L0, W, FZ, L)
    assert result.status == TreadStatus.LOW_EXCITATION
    assert result.fx == 0.0


def test_unknown_contact_length_uses_the_default():
    profile, _ = brush_profile(FILLED, 0.05, 0.0)
    unknown = TreadProfile(0.0, 0.0, profile.x_increment, profile.longitudinal,
                           profile.lateral, 0.0)
    assert analyse_profile(FILLED, unknown, L0, W, FZ, L).mu == pytest.approx(MU, rel=1e-6)


@pytest.mark.parametrize('kwargs, words', [
    ({'longitudinal': np.zeros(0)}, 'at least 2'),
    ({'longitudinal': np.zeros(1)}, 'at least 2'),
    ({'longitudinal': np.array([0.0, math.nan, 0.0]), 'lateral': np.zeros(0)}, 'finite'),
    ({'x_increment': 0.0}, 'x_increment'),
    ({'x_increment': -1e-3}, 'x_increment'),
    ({'x_start': math.inf}, 'x_start'),
    ({'lateral': np.zeros(2)}, 'lateral'),
    ({'variance': -1.0}, 'variance'),
    ({'x_increment': 0.01}, 'beyond the contact length'),
])
def test_invalid_profiles_have_reasons(kwargs, words):
    fields = {'contact_length': L, 'x_start': 0.0, 'x_increment': 1e-3,
              'longitudinal': np.zeros(20), 'lateral': np.zeros(20), 'variance': 0.0}
    fields.update(kwargs)
    profile = TreadProfile(**fields)
    assert words in validate_profile(profile, L)
    result = analyse_profile(FILLED, profile, L0, W, FZ, L)
    assert result.status == TreadStatus.INVALID_INPUT
    assert result.fx is None and words in result.reason


def test_a_contact_length_of_the_tires_diameter_or_more_is_invalid():
    """A chord of the tire is shorter than its diameter; a longer one is a corrupt length."""
    profile, _ = brush_profile(FILLED, 0.05, 0.0)
    diameter = 2.0 * 0.4064
    for length in (diameter, 1e100):
        long = TreadProfile(length, 0.0, profile.x_increment, profile.longitudinal,
                            profile.lateral, 0.0)
        result = analyse_profile(FILLED, long, L0, W, FZ, L, longest=diameter)
        assert result.status == TreadStatus.INVALID_INPUT and result.fx is None
        assert 'diameter' in result.reason and math.isnan(result.mu)
    # Without the bound the same 1e100 m is taken at its word (a profile on a vast patch).
    assert analyse_profile(FILLED, long, L0, W, FZ, L).status != TreadStatus.INVALID_INPUT
    just_below = TreadProfile(diameter * (1.0 - 1e-9), 0.0, profile.x_increment,
                              profile.longitudinal, profile.lateral, 0.0)
    assert analyse_profile(FILLED, just_below, L0, W, FZ, L, longest=diameter).status != \
        TreadStatus.INVALID_INPUT


_PROFILE = brush_profile(FILLED, 0.05, 0.02)[0]
# The profile at scale 1 and its analysis: the same for every example below.
_UNIT_REFERENCE = (_PROFILE, analyse_profile(FILLED, _PROFILE, L0, W, FZ, L))


@settings(max_examples=60, deadline=None)
@given(exponent=st.floats(-250.0, 2.0))
def test_mu_does_not_depend_on_the_unit_of_length(exponent):
    """
    Patch, spacing and load scaled by s leave the pressure, the strains and so mu unchanged.

    The fit once formed squared positions, which underflowed for patches under ~1e-160 m into
    a singular system (an exception, not a result); it must give mu at any scale.
    """
    s = 10.0 ** exponent
    profile, reference = _UNIT_REFERENCE
    scaled = TreadProfile(L * s, 0.0, profile.x_increment * s, profile.longitudinal,
                          profile.lateral, profile.variance)
    result = analyse_profile(FILLED, scaled, L0, W, FZ * s, L * s)
    assert result.status == TreadStatus.OK
    assert result.mu == pytest.approx(reference.mu, rel=1e-9)
    assert result.breakaway == pytest.approx(reference.breakaway * s, rel=1e-9)


def test_overflowing_deformation_is_invalid():
    profile = TreadProfile(L, 0.0, L, np.array([0.0, 1e308]), np.zeros(0), 0.0)
    result = analyse_profile(FILLED, profile, L0, W, FZ, L)
    assert result.status == TreadStatus.INVALID_INPUT and 'overflow' in result.reason
    assert result.fx is None


def test_one_axis_profile_is_accepted():
    profile, _ = brush_profile(FILLED, 0.05, 0.0)
    one_axis = TreadProfile(L, 0.0, profile.x_increment, profile.longitudinal, np.zeros(0), 0.0)
    result = analyse_profile(FILLED, one_axis, L0, W, FZ, L)
    assert result.status == TreadStatus.OK and result.fy == 0.0


# The bags' tread element: 32 samples at the cell centres, 5e-6 m noise per sample.
BAG_SAMPLES, BAG_NOISE = 32, 5e-6


def ar1_noise(rng, rho, size, sigma=BAG_NOISE):
    """
    Return stationary AR(1) noise along a profile: marginal std ``sigma`` [m], lag-1 ``rho``.

    e_0 ~ N(0, sigma^2), e_i = rho e_(i-1) + sqrt(1 - rho^2) N(0, sigma^2), by a first-order
    recursive filter (scipy.signal.lfilter), so every sample has variance sigma^2.
    """
    innovations = rng.normal(0.0, sigma, size)
    innovations[1:] *= math.sqrt(1.0 - rho * rho)
    return lfilter([1.0], [1.0, -rho], innovations)


def bag_profile(rng, slip_ratio=0.0, slip_angle=0.0, mu=MU, axes=2, known_noise=True, rho=0.0):
    """
    Return a noisy profile as rubberfric_ros/sim/ideal.py makes it, and the adhesion fraction.

    Adhesion ``S xi`` ahead of the brush model's breakaway, the inverse shear law of ``mu p``
    behind it, along the slip direction; ``axes`` = 1 drops the lateral channel; ``rho`` > 0
    makes the noise AR(1) along the profile (same marginal variance).
    """
    dx = L / BAG_SAMPLES
    xi = 0.5 * dx + dx * np.arange(BAG_SAMPLES)
    s_s, s_a = (float(v) for v in slip_components(slip_ratio, slip_angle))
    u_b = float(combined_slip(FILLED, ContactPatch(FZ, mu, W, L, L0), slip_ratio, slip_angle,
                              mu=mu).adhesion_fraction)
    magnitude = math.hypot(s_s, s_a)
    cos_t, sin_t = (s_s / magnitude, s_a / magnitude) if magnitude > 0 else (0.0, 0.0)
    u = xi / L
    sliding = u > u_b
    g_slide = np.zeros(xi.size)
    if sliding.any():
        g_slide[sliding] = FILLED.shear_strain(mu * 6.0 * FZ / (W * L) * u * (1.0 - u))[sliding]
    if rho:
        noise_x, noise_y = ar1_noise(rng, rho, xi.size), ar1_noise(rng, rho, xi.size)
    else:
        noise_x = rng.normal(0.0, BAG_NOISE, xi.size)
        noise_y = rng.normal(0.0, BAG_NOISE, xi.size)
    lon = np.where(sliding, g_slide * L0 * cos_t, s_s * xi) + noise_x
    lat = np.where(sliding, g_slide * L0 * sin_t, s_a * xi) + noise_y
    variance = BAG_NOISE ** 2 if known_noise else 0.0
    return TreadProfile(L, 0.5 * dx, dx, lon, lat if axes == 2 else np.zeros(0), variance), u_b


@pytest.mark.parametrize('axes', [1, 2])
@pytest.mark.parametrize('known_noise', [True, False])
def test_pure_noise_profiles_are_low_excitation_at_the_nominal_rate(axes, known_noise):
    # No slip at all: the profile is noise only. The test's nominal false-alarm rate is a
    # Bonferroni bound, so the measured rate must not exceed it (beyond binomial scatter).
    rng = np.random.default_rng(20261214 + axes)
    runs = 4000
    false_alarms = 0
    for _ in range(runs):
        profile, u_b = bag_profile(rng, axes=axes, known_noise=known_noise)
        assert u_b == 1.0
        result = analyse_profile(FILLED, profile, L0, W, FZ, L)
        if result.status != TreadStatus.LOW_EXCITATION:
            false_alarms += 1
        else:
            assert math.isnan(result.mu) and math.isnan(result.mu_variance)
    # At most 3 x the nominal rate (P < 1e-4 for a Binomial(4000, 1e-3)); at least 95 % hold.
    assert false_alarms <= 3.0 * FALSE_ALARM_RATE * runs, false_alarms
    assert false_alarms <= 0.05 * runs


@pytest.mark.parametrize('slip_ratio, slip_angle', [(0.001, 0.0), (0.0, 0.001), (-0.001, 0.001)])
def test_nearly_free_rolling_is_low_excitation(slip_ratio, slip_angle):
    # The brush model slides behind u_b ~ 0.99 here: at most one of the 32 samples is in it.
    rng = np.random.default_rng(7)
    statuses = []
    for _ in range(500):
        profile, u_b = bag_profile(rng, slip_ratio, slip_angle)
        assert u_b > 1.0 - 1.5 / BAG_SAMPLES
        statuses.append(analyse_profile(FILLED, profile, L0, W, FZ, L).status)
    low = np.mean(np.asarray(statuses) == TreadStatus.LOW_EXCITATION)
    assert low >= 1.0 - 3.0 * FALSE_ALARM_RATE


# A one-axis sensor is for pure longitudinal slip; a two-axis one for any slip.
SLIDING_CASES = [(axes, slip_ratio, 0.0) for axes in (1, 2) for slip_ratio in (0.03, -0.05, 0.2)]
SLIDING_CASES += [(2, 0.0, 0.04), (2, -0.03, 0.03), (2, 0.02, -0.05)]


@pytest.mark.parametrize('mu', [0.4, MU])
@pytest.mark.parametrize('axes, slip_ratio, slip_angle', SLIDING_CASES)
def test_sliding_brush_profiles_give_mu_within_005(axes, slip_ratio, slip_angle, mu):
    rng = np.random.default_rng(11)
    for _ in range(50):
        profile, u_b = bag_profile(rng, slip_ratio, slip_angle, mu=mu, axes=axes)
        assert u_b < 0.85
        result = analyse_profile(FILLED, profile, L0, W, FZ, L)
        assert result.status == TreadStatus.OK, result.reason
        assert abs(result.mu - mu) < 0.05
        # The breakaway is found within a sample of the brush model's. When all of the patch
        # slides it is not observable: near the leading edge mu p ~ xi is an adhesion line too.
        if u_b > 0.0:
            assert result.breakaway == pytest.approx(u_b * L, abs=1.5 * profile.x_increment)


# --- correlated noise along the profile (I7) --------------------------------------------------

def pure_noise_profile(rng, rho, known_noise):
    """Return a profile of AR(1) noise only (no slip), 32 cell-centred samples, two axes."""
    dx = L / BAG_SAMPLES
    lon, lat = ar1_noise(rng, rho, BAG_SAMPLES), ar1_noise(rng, rho, BAG_SAMPLES)
    return TreadProfile(L, 0.5 * dx, dx, lon, lat, BAG_NOISE ** 2 if known_noise else 0.0)


@pytest.mark.parametrize('rho', [0.5, 0.8])
@pytest.mark.parametrize('known_noise', [True, False])
@pytest.mark.parametrize('given', [False, True])
def test_ar1_noise_gives_at_most_one_percent_false_sliding(rho, known_noise, given):
    # Before whitening, rho = 0.8 gave 12 % (known noise) and 37 % (unknown) false alarms.
    rng = np.random.default_rng(int(1000 * rho) + 2 * known_noise + given)
    runs = 2000
    false_alarms = 0
    for _ in range(runs):
        profile = pure_noise_profile(rng, rho, known_noise)
        result = analyse_profile(FILLED, profile, L0, W, FZ, L,
                                 noise_correlation=rho if given else None)
        false_alarms += result.status != TreadStatus.LOW_EXCITATION
    assert false_alarms <= 0.01 * runs, false_alarms


@pytest.mark.parametrize('rho', [0.0, 0.5, 0.8])
def test_pooled_residual_moments_estimate_the_noise_correlation(rho):
    rng = np.random.default_rng(77)
    pooled = None
    single = []
    for _ in range(300):
        profile = pure_noise_profile(rng, rho, True)
        result = analyse_profile(FILLED, profile, L0, W, FZ, L)
        pooled = result.moments if pooled is None else pooled + result.moments
        single.append(result.noise_correlation)
    # 300 profiles of 64 samples: the standard error is about sqrt((1 - rho^2) / 19200) < 0.01.
    assert pooled.estimate() == pytest.approx(rho, abs=0.03)
    assert np.std(single) < 0.2
    sliding = [analyse_profile(FILLED, bag_profile(rng, -0.05, 0.0, rho=rho)[0], L0, W, FZ, L)
               for _ in range(100)]
    pooled = sliding[0].moments
    for result in sliding[1:]:
        pooled = pooled + result.moments
    assert pooled.estimate() == pytest.approx(rho, abs=0.05)


@pytest.mark.parametrize('rho', [0.0, 0.8])
@pytest.mark.parametrize('known_noise', [True, False])
def test_mu_variance_stays_honest_under_ar1_noise(rho, known_noise):
    rng = np.random.default_rng(5)
    z = []
    for _ in range(300):
        profile, _ = bag_profile(rng, -0.05, 0.02, rho=rho, known_noise=known_noise)
        result = analyse_profile(FILLED, profile, L0, W, FZ, L)
        assert result.status == TreadStatus.OK, result.reason
        z.append((result.mu - MU) / math.sqrt(result.mu_variance))
    z = np.asarray(z)
    # Standardised errors: a spread of 1 means the variance is right (300 draws: +-0.1).
    assert abs(z.mean()) < 0.25
    assert 0.8 < z.std() < 1.25
    assert np.mean(np.abs(z) < 2.0) >= 0.9


def test_ar1_moments_add_and_scale():
    rng = np.random.default_rng(3)
    one = analyse_profile(FILLED, pure_noise_profile(rng, 0.6, True), L0, W, FZ, L).moments
    two = analyse_profile(FILLED, pure_noise_profile(rng, 0.6, True), L0, W, FZ, L).moments
    both = one + two
    assert both.lag1 == pytest.approx(one.lag1 + two.lag1)
    np.testing.assert_allclose(both.energy_poly, one.energy_poly + two.energy_poly)
    assert one.scaled(2.0).estimate() == pytest.approx(one.estimate(), abs=1e-9)
    assert estimate_noise_correlation(None) == 0.0


@pytest.mark.parametrize('fit_rho, k', [(0.0, 32), (0.5, 32), (0.0, 20), (0.6, 12)])
def test_expected_residual_moments_match_simulation(fit_rho, k):
    # E[sum r_i r_(i+1)] and E[sum r_i^2] from the residual-maker polynomial against Monte
    # Carlo means, for fixed designs (adhesion only, k = 32, or a breakpoint k) fitted with and
    # without whitening, on AR(1) noise of rho 0.7: checks the bias correction itself.
    rng = np.random.default_rng(11)
    rho = 0.7
    dx = L / BAG_SAMPLES
    xs = 0.5 * dx + dx * np.arange(BAG_SAMPLES)
    pp = 4.0 * (xs / L) * (1.0 - xs / L)
    lag1, energy = [], []
    for _ in range(4000):
        ya = (ar1_noise(rng, rho, xs.size, 1.0), ar1_noise(rng, rho, xs.size, 1.0))
        ys = (ar1_noise(rng, rho, xs.size, 1.0), ar1_noise(rng, rho, xs.size, 1.0))
        # Adhesion samples ahead of k, sliding samples from k on: one noise sequence each.
        ya = np.stack([np.where(np.arange(xs.size) < k, a, b) for a, b in zip(ya, ys)])
        fit = tread._two_regime_fit(xs, ya, ya, pp, fit_rho, 1.0)
        a = fit.a_all if k == xs.size else fit.a[:, k]
        m = np.zeros(2) if k == xs.size else fit.m[:, k]
        moments = tread._residual_moments(xs, ya, ya, pp, fit_rho, k, a, m, 2)
        lag1.append(moments.lag1)
        energy.append(moments.energy)
    powers = rho ** np.arange(moments.lag1_poly.size)
    # 4000 draws: the means carry about 1 % of sampling error.
    assert np.mean(lag1) == pytest.approx(moments.lag1_poly @ powers, rel=0.04)
    assert np.mean(energy) == pytest.approx(moments.energy_poly @ powers, rel=0.02)


@pytest.mark.parametrize('n, k, rho', [
    (8, 3, 0.0), (33, 12, 0.4), (33, 33, -0.3), (130, 0, 0.8), (130, 77, 0.6)])
def test_residual_moment_polynomials_equal_the_matrix_formula(n, k, rho):
    # The residual-maker M = I - X (X' W X)^-1 X' W written out as n x n matrices (W the
    # inverse AR(1) correlation, built from its whitening matrix L, W = L' L), and the sums of
    # M' M and M' S M along their diagonals counted entry by entry: the code sums them as
    # correlations of its outer products instead.
    rng = np.random.default_rng(n + k)
    xs = np.sort(rng.uniform(0.01, 1.0, n))
    pp = rng.uniform(0.1, 1.0, n)
    ya, ys = rng.normal(size=(2, n)), rng.normal(size=(2, n))
    moments = tread._residual_moments(xs, ya, ys, pp, rho, k, np.zeros(2), np.zeros(2), 2)
    ahead = np.arange(n) < k
    columns = [c for c in (np.where(ahead, xs, 0.0), np.where(ahead, 0.0, pp)) if np.any(c)]
    x = np.stack(columns, axis=1)
    s = 1.0 / math.sqrt(1.0 - rho * rho)
    whitening = np.diag(np.r_[1.0, np.full(n - 1, s)]) - np.diag(np.full(n - 1, s * rho), -1)
    w = whitening.T @ whitening
    maker = np.eye(n) - x @ np.linalg.inv(x.T @ w @ x) @ x.T @ w
    shift = np.eye(n, k=1)
    lag = np.abs(np.subtract.outer(np.arange(n), np.arange(n)))
    for matrix, poly in ((maker.T @ maker, moments.energy_poly),
                         (maker.T @ shift @ maker, moments.lag1_poly)):
        expected = np.array([2.0 * matrix[lag == d].sum() for d in range(n)])
        np.testing.assert_allclose(poly, expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())


@pytest.mark.parametrize('n', [1.5, 4.0])
def test_inversion_uses_the_pressure_exponent(n):
    # Noiseless full sliding on the pressure p0 (1 - |2u - 1|^n): mu exactly with the same n.
    dx = L / 64
    xi = 0.5 * dx + dx * np.arange(64)
    p0 = FZ * (n + 1) / (n * W * L)
    pressure = p0 * (1.0 - np.abs(2.0 * xi / L - 1.0) ** n)
    lon = -L0 * FILLED.shear_strain(0.9 * pressure)
    profile = TreadProfile(L, 0.5 * dx, dx, lon, np.zeros(0), 1e-14)
    right = analyse_profile(FILLED, profile, L0, W, FZ, L, pressure_exponent=n)
    assert right.status == TreadStatus.OK and right.mu == pytest.approx(0.9, rel=1e-6)
    wrong = analyse_profile(FILLED, profile, L0, W, FZ, L)
    assert abs(wrong.mu - 0.9) > 0.01


def test_long_profiles_estimate_rho_without_square_matrices():
    # Beyond a few hundred samples the residual bias is O(1/n): the noise's own moments are
    # used, so a pathological 100 000-sample message costs memory O(n), not O(n^2).
    rng = np.random.default_rng(21)
    n = 4000
    dx = L / n
    profile = TreadProfile(L, 0.5 * dx, dx, ar1_noise(rng, 0.6, n), ar1_noise(rng, 0.6, n),
                           BAG_NOISE ** 2)
    result = analyse_profile(FILLED, profile, L0, W, FZ, L)
    assert result.status == TreadStatus.LOW_EXCITATION
    assert result.noise_correlation == pytest.approx(0.6, abs=0.03)
    assert result.moments.lag1_poly.size == 2
