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
Pressure family p(u) = p0 (1 - |2u - 1|^n) (tag I1) in Gim's and the modified brush model.

Closed forms against adaptive quadrature of the pressure and of the stress over the patch, with
the breakaway found independently (dense scan + brentq on the pressure written out here); the
n = 2 limit of the general formulas against the parabola's closed forms to round-off; the
analytic sensitivities (I8) against central differences of the model.
"""

import math

from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from rubberfric_ros.core.tire import brush, gim
from rubberfric_ros.core.tire.brush import ContactPatch
from rubberfric_ros.core.tire.hyperelastic import LopezPamies
from scipy.integrate import quad
from scipy.optimize import brentq

FILLED = LopezPamies(0.8097e6, 5.313e1, 1.08, 4.40)
STIFF = LopezPamies(3e5, 3e4, 1.5, 8.0)
SOFT = LopezPamies(6e5, 2e5, 0.6, 0.8)
MIXED = LopezPamies(5e5, 1e5, 0.7, 3.0)
LINEAR = LopezPamies.linear(0.81e6)
ALL = [FILLED, STIFF, SOFT, MIXED, LINEAR]
EXPONENTS = [1.0, 1.5, 3.0, 4.0, 8.0]


def patch_n(n, mu=1.241, fz=1962.0, l0=0.008, length=0.10):
    """Return the Table 1 patch with pressure exponent ``n``."""
    return ContactPatch(fz, mu, 0.16, length, l0, 0.4064, pressure_exponent=n)


def pressure(patch, xi):
    """Return p(xi) [Pa] written out from I1 (not from the code under test)."""
    n, length = patch.pressure_exponent, patch.length
    p0 = patch.normal_load * (n + 1.0) / (n * patch.width * length)
    return p0 * (1.0 - abs(2.0 * xi / length - 1.0) ** n)


def first_crossing(mat, patch, slip, mu):
    """Return xi_b [m]: first xi where tau(S xi / L0) >= mu p(xi), by scan and brentq."""
    length = patch.length

    def excess(xi):
        return float(mat.shear_stress(slip * xi / patch.tread_thickness)) \
            - mu * pressure(patch, xi)
    grid = np.linspace(length * 1e-9, length, 8001)
    # The scan on all points at once (the same law and pressure, as arrays); brentq refines on
    # the floats.
    n, p0 = patch.pressure_exponent, pressure(patch, 0.5 * length)
    values = mat.shear_stress(slip * grid / patch.tread_thickness) \
        - mu * p0 * (1.0 - np.abs(2.0 * grid / length - 1.0) ** n)
    if values[0] >= 0:
        return 0.0
    k = int(np.argmax(values >= 0))
    return brentq(excess, grid[k - 1], grid[k], xtol=1e-16, rtol=1e-15)


def quad_patch(mat, patch, slip, mu, lever=False):
    """Return (w int sigma [(l/2 - xi)] dxi, u_b) with the stress of B5 on the I1 pressure."""
    length = patch.length
    xi_b = first_crossing(mat, patch, slip, mu)
    arm = (lambda xi: length / 2 - xi) if lever else (lambda xi: 1.0)
    stick = quad(lambda xi: float(mat.shear_stress(slip * xi / patch.tread_thickness))
                 * arm(xi), 0, xi_b, epsabs=0, epsrel=1e-12)[0] if xi_b > 0 else 0.0
    points = [length / 2] if xi_b < length / 2 else None
    scale = mu * patch.normal_load * length
    slide = quad(lambda xi: mu * pressure(patch, xi) * arm(xi), xi_b, length, points=points,
                 epsabs=1e-14 * scale, epsrel=1e-12, limit=200)[0]
    return patch.width * (stick + slide), xi_b / length


# --- the pressure itself ---------------------------------------------------------------------

@pytest.mark.parametrize('n', EXPONENTS + [2.0])
def test_pressure_integrates_to_the_load_and_peaks_at_p0(n):
    patch = patch_n(n)
    total = patch.width * quad(lambda xi: float(patch.pressure(xi)), 0, patch.length,
                               points=[patch.length / 2], epsabs=0, epsrel=1e-13)[0]
    assert total == pytest.approx(patch.normal_load, rel=1e-12)
    assert float(patch.pressure(patch.length / 2)) == pytest.approx(patch.peak_pressure,
                                                                    rel=1e-15)
    assert float(patch.pressure(0.0)) == 0.0 and float(patch.pressure(patch.length)) == 0.0


def test_parabola_keeps_the_thesis_peak_pressure():
    # Table 1: p_m = 183.9 kPa (A2).
    assert patch_n(2.0).peak_pressure == 1.5 * 1962.0 / (0.16 * 0.10)
    assert patch_n(2.0).peak_pressure == pytest.approx(183.9e3, abs=0.05e3)


@pytest.mark.filterwarnings('ignore::scipy.integrate.IntegrationWarning')
@pytest.mark.parametrize('n', EXPONENTS)
@pytest.mark.parametrize('u', [0.0, 1e-7, 0.05, 0.3, 0.5, 0.62, 0.9, 1.0 - 1e-7, 1.0])
def test_sliding_shares_match_quadrature(n, u):
    def shape(t):
        return 1.0 - abs(2.0 * t - 1.0) ** n
    pts = [0.5] if u < 0.5 else None
    share = (n + 1) / n * quad(shape, u, 1, points=pts, epsabs=1e-16, epsrel=1e-13)[0]
    moment = (n + 1) / n * quad(lambda t: shape(t) * (0.5 - t), u, 1, points=pts,
                                epsabs=1e-16, epsrel=1e-13)[0]
    assert float(gim.sliding_share(u, n)) == pytest.approx(share, rel=1e-12, abs=1e-15)
    assert float(gim.sliding_moment_share(u, n)) == pytest.approx(moment, rel=1e-11,
                                                                  abs=1e-15)
    # The float versions of the node's path agree with the array versions.
    assert brush._share_f(u, n) == pytest.approx(float(gim.sliding_share(u, n)), abs=1e-15)
    assert brush._moment_share_f(u, n) == pytest.approx(
        float(gim.sliding_moment_share(u, n)), abs=1e-15)


def test_general_formulas_reduce_to_the_parabola_to_round_off():
    u = np.linspace(0.0, 1.0, 1001)
    # A few units of the last place of values <= 1: both sides carry their own round-off.
    np.testing.assert_allclose(gim._sliding_share_n(u, 2.0), 1 - 3 * u ** 2 + 2 * u ** 3,
                               rtol=0, atol=1e-15)
    np.testing.assert_allclose(gim._sliding_moment_share_n(u, 2.0),
                               -1.5 * u ** 2 * (1 - u) ** 2, rtol=0, atol=1e-15)
    np.testing.assert_allclose(gim._pressure_ratio_n(u[1:], 2.0), 4 * (1 - u[1:]), rtol=0,
                               atol=2e-15)
    t = np.linspace(0.0, 5.0, 501)
    np.testing.assert_allclose(gim._linear_breakaway_n(t, 2.0), np.clip(1 - t / 4, 0, 1),
                               rtol=0, atol=1e-14)
    np.testing.assert_allclose([brush._linear_breakaway_f(x, 2.0) for x in t],
                               np.clip(1 - t / 4, 0, 1), rtol=0, atol=1e-14)


@pytest.mark.parametrize('mat', ALL)
@pytest.mark.parametrize('slip', [1e-4, 0.003, 0.02, 0.06, 0.2, 1.0])
def test_general_breakaway_and_forces_at_n2_equal_the_parabola(mat, slip):
    patch = patch_n(2.0)
    c = slip * patch.length / patch.tread_thickness
    u_old = brush._solve_u_scalar(mat, c, 4 * patch.mu * patch.peak_pressure)
    u_new = brush._solve_u_scalar_n(mat, c, patch.mu * patch.peak_pressure, 2.0)
    assert u_new == pytest.approx(u_old, abs=2e-14)
    old_f, old_m, old_u, old_r = brush._pure(mat, patch, np.array([slip]), patch.mu,
                                             brush.linear_stiffness(mat, patch))
    new_f, new_m, new_u, new_r = brush._pure_n(mat, patch, np.array([slip]), patch.mu)
    np.testing.assert_allclose(new_f, old_f, rtol=1e-13)
    np.testing.assert_allclose(new_m, old_m, rtol=1e-11, atol=1e-13 * 1962 * 0.1)
    np.testing.assert_allclose(new_r, old_r, rtol=1e-13)
    # The float path of the family against the parabola's float path.
    s, alpha = 0.6 * slip, math.atan(0.8 * slip)
    sa = math.tan(alpha) * (1.0 - s)
    old = brush._combined_scalar(mat, patch, s, alpha, 1.241, 0.0)
    new = brush._combined_scalar_n(mat, patch, s, sa, math.hypot(s, sa), 1.241, 0.0)
    for name in ('fx', 'fy', 'mz', 'adhesion_fraction', 'linear_ratio'):
        assert float(getattr(new, name)) == pytest.approx(float(getattr(old, name)),
                                                          rel=1e-12, abs=1e-12)


# --- closed forms against quadrature, n != 2 -------------------------------------------------

@pytest.mark.parametrize('n', EXPONENTS)
@pytest.mark.parametrize('mat', ALL)
@pytest.mark.parametrize('slip', [0.003, 0.02, 0.05, 0.12, 0.4])
def test_longitudinal_force_matches_quadrature(n, mat, slip):
    patch = patch_n(n)
    r = brush.longitudinal_force(mat, patch, slip)
    force, u = quad_patch(mat, patch, slip, patch.mu)
    assert float(r.force) == pytest.approx(force, rel=1e-9)
    assert float(r.adhesion_fraction) == pytest.approx(u, abs=1e-9)


@pytest.mark.parametrize('n', [1.0, 3.0, 8.0])
@pytest.mark.parametrize('mat', ALL)
@pytest.mark.parametrize('alpha_deg', [0.3, 2.0, 6.0])
def test_lateral_force_and_moment_match_quadrature(n, mat, alpha_deg):
    patch = patch_n(n, mu=1.19)
    alpha = math.radians(alpha_deg)
    r = brush.lateral_force(mat, patch, alpha)
    force, _ = quad_patch(mat, patch, math.tan(alpha), patch.mu)
    moment, _ = quad_patch(mat, patch, math.tan(alpha), patch.mu, lever=True)
    assert float(r.force) == pytest.approx(force, rel=1e-9)
    assert float(r.aligning_moment) == pytest.approx(moment, rel=1e-7, abs=1e-9 * force * 0.1)


@pytest.mark.parametrize('n', [1.5, 4.0])
@pytest.mark.parametrize('mat', [FILLED, STIFF, SOFT])
@pytest.mark.parametrize('s, alpha', [(0.03, 0.02), (-0.05, 0.01), (0.1, -0.05),
                                      (-0.01, -0.2)])
def test_combined_slip_matches_quadrature_on_both_paths(n, mat, s, alpha):
    patch = patch_n(n, mu=1.19)
    sa = math.tan(alpha) * ((1 - s) if s > 0 else 1.0)
    magnitude = math.hypot(s, sa)
    force, u = quad_patch(mat, patch, magnitude, 0.9)
    moment, _ = quad_patch(mat, patch, magnitude, 0.9, lever=True)
    one = brush.combined_slip(mat, patch, s, alpha, mu=0.9)
    many = brush.combined_slip(mat, patch, np.array([s, s]), np.array([alpha, alpha]), mu=0.9)
    for r in (one, many):
        assert float(np.ravel(r.fx)[0]) == pytest.approx(force * s / magnitude, rel=1e-9)
        assert float(np.ravel(r.fy)[0]) == pytest.approx(force * sa / magnitude, rel=1e-9)
        assert float(np.ravel(r.mz)[0]) == pytest.approx(moment * sa / magnitude, rel=1e-7,
                                                         abs=1e-9)
        assert float(np.ravel(r.adhesion_fraction)[0]) == pytest.approx(u, abs=1e-9)
    assert float(one.linear_ratio) == pytest.approx(float(many.linear_ratio[0]), rel=1e-12)


@pytest.mark.parametrize('n', [1.0, 3.0, 6.0])
@pytest.mark.parametrize('mat', ALL)
@pytest.mark.parametrize('gamma_deg', [1.0, 8.0, 40.0])
def test_camber_force_matches_quadrature(n, mat, gamma_deg):
    patch = patch_n(n, mu=1.0, fz=2224.9)
    gamma = math.radians(gamma_deg)
    length = patch.length

    def sigma(xi):
        y_g = xi * (length - xi) * math.sin(gamma) / (2 * patch.radius)
        return min(float(mat.shear_stress(y_g / patch.tread_thickness)),
                   patch.mu * pressure(patch, xi))
    direct = patch.width * quad(sigma, 0, length, limit=800, epsabs=0, epsrel=1e-12)[0]
    r = brush.camber_force(mat, patch, gamma)
    assert float(r.force) == pytest.approx(direct, rel=1e-8)
    assert float(brush.camber_force(mat, patch, -gamma).force) == pytest.approx(-direct,
                                                                                rel=1e-8)
    stick = np.mean([float(mat.shear_stress(x * (length - x) * math.sin(gamma)
                                            / (2 * patch.radius * patch.tread_thickness)))
                     < patch.mu * pressure(patch, x) for x in np.linspace(0, length, 20001)])
    assert float(r.adhesion_fraction) == pytest.approx(stick, abs=2e-3)
    # Combined slip with camber: the thrust over the adhesion zone of the slip, on both paths.
    one = brush.combined_slip(mat, patch, 0.01, 0.005, camber=gamma)
    many = brush.combined_slip(mat, patch, np.array([0.01]), np.array([0.005]),
                               camber=np.array([gamma]))
    assert float(one.fy) == pytest.approx(float(many.fy[0]), rel=1e-10)


@pytest.mark.parametrize('n', EXPONENTS)
def test_gim_linear_closed_forms_match_quadrature(n):
    patch = patch_n(n)
    k_s = brush.linear_stiffness(LINEAR, patch)
    slips = np.array([0.0, 0.004, 0.02, 0.07, 0.3])
    r = gim.longitudinal_force(patch, slips, k_s)
    for slip, force in zip(slips[1:], r.force[1:]):
        expected, _ = quad_patch(LINEAR, patch, slip, patch.mu)
        assert force == pytest.approx(expected, rel=1e-9)
    assert r.force[0] == 0.0
    # The modified brush model with a linear law is Gim's model on the same pressure.
    ours = brush.combined_slip(LINEAR, patch, *np.meshgrid(np.linspace(-0.3, 0.3, 7),
                                                           np.linspace(-0.2, 0.2, 5)))
    s, a = np.meshgrid(np.linspace(-0.3, 0.3, 7), np.linspace(-0.2, 0.2, 5))
    ref = gim.combined_slip(patch, s, a, k_s, k_s)
    for name in ('fx', 'fy', 'mz'):
        np.testing.assert_allclose(getattr(ours, name), getattr(ref, name), rtol=1e-9,
                                   atol=1e-9 * 1962 * 0.1)
    with pytest.raises(ValueError, match='parabolic'):
        gim.camber_force(patch, 0.02, k_s)


# --- the sensitivities of I8 -----------------------------------------------------------------

def central(mat, patch, s, alpha, camber, mu, which):
    """Return d(fx, fy, mz)/d(mu or Fz) by central differences of the array path."""
    def wrench(mu_, fz_):
        p = ContactPatch(fz_, patch.mu, patch.width, patch.length, patch.tread_thickness,
                         patch.radius, patch.pressure_exponent)
        r = brush.combined_slip(mat, p, np.array([s]), np.array([alpha]),
                                camber=np.array([camber]), mu=mu_)
        return np.array([r.fx[0], r.fy[0], r.mz[0]])
    if which == 'mu':
        h = 1e-6 * mu
        return (wrench(mu + h, patch.normal_load) - wrench(mu - h, patch.normal_load)) / (2 * h)
    h = 1e-6 * patch.normal_load
    return (wrench(mu, patch.normal_load + h) - wrench(mu, patch.normal_load - h)) / (2 * h)


@settings(max_examples=60, deadline=None)
@given(mat=st.sampled_from(ALL), n=st.sampled_from([1.0, 2.0, 2.7, 6.0]),
       s=st.floats(-0.4, 0.4), alpha=st.floats(-0.3, 0.3), mu=st.floats(0.3, 1.5))
def test_sensitivities_equal_central_differences(mat, n, s, alpha, mu):
    patch = patch_n(n)
    d = brush.sensitivity(mat, patch, s, alpha, mu=mu)
    by_mu = central(mat, patch, s, alpha, 0.0, mu, 'mu')
    by_fz = central(mat, patch, s, alpha, 0.0, mu, 'fz')
    scale_mu = patch.normal_load
    scale_fz = mu
    np.testing.assert_allclose([d.fx_mu, d.fy_mu], by_mu[:2], rtol=1e-5, atol=1e-6 * scale_mu)
    np.testing.assert_allclose(d.mz_mu, by_mu[2], rtol=1e-5, atol=1e-6 * scale_mu * 0.1)
    np.testing.assert_allclose([d.fx_fz, d.fy_fz], by_fz[:2], rtol=1e-5, atol=1e-6 * scale_fz)
    np.testing.assert_allclose(d.mz_fz, by_fz[2], rtol=1e-5, atol=1e-6 * scale_fz * 0.1)


def test_sensitivities_of_full_sliding_and_of_camber():
    patch = patch_n(3.0)
    full = brush.sensitivity(FILLED, patch, -1.0, 0.0, mu=0.8)
    # The whole patch slides: Fx = -mu Fz.
    assert full.fx_mu == pytest.approx(-patch.normal_load, rel=1e-12)
    assert full.fx_fz == pytest.approx(-0.8, rel=1e-12)
    rolling = brush.sensitivity(FILLED, patch, 0.0, 0.0, mu=0.8)
    assert rolling == brush.Sensitivity(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    cambered = brush.sensitivity(FILLED, patch_n(2.0), 0.02, 0.01, camber=0.05, mu=1.0)
    by_mu = central(FILLED, patch_n(2.0), 0.02, 0.01, 0.05, 1.0, 'mu')
    np.testing.assert_allclose([cambered.fx_mu, cambered.fy_mu, cambered.mz_mu], by_mu,
                               rtol=1e-4, atol=1e-3)
