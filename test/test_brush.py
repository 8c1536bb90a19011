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
Modified brush model (docs/models.md B4-B8, F).

Closed forms against quadrature, the linear limit, the reference table, thesis trends, sign
conventions and property tests.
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

FILLED = LopezPamies(0.8097e6, 5.313e-5 * 1e6, 1.08, 4.40)
TRELOAR = LopezPamies(0.2699e6, 1.771e-5 * 1e6, 1.08, 4.40)
STIFF = LopezPamies(3e5, 3e4, 1.5, 8.0)        # strongly nonlinear, to exercise the law
SOFT = LopezPamies(6e5, 2e5, 0.6, 0.8)         # softening: tau(g)/g falls
MIXED = LopezPamies(5e5, 1e5, 0.7, 3.0)        # neither: tau(g)/g falls then rises
TABLE1 = ContactPatch(1962.0, 1.241, 0.16, 0.10, 0.008)
TABLE2 = ContactPatch(1962.0, 1.19, 0.16, 0.10, 0.008)
TABLE3 = ContactPatch(2224.9, 1.00, 0.16, 0.10, 0.008, radius=0.4064)
ALL = [FILLED, TRELOAR, STIFF, SOFT, MIXED]


def _patch(l0, base=TABLE1):
    return ContactPatch(base.normal_load, base.mu, base.width, base.length, l0, base.radius)


def _first_crossing(mat, patch, slip):
    """Breakaway xi_b [m] by a dense scan and brentq: independent of brush._solve_u."""
    length, q = patch.length, patch.mu * 4 * patch.peak_pressure

    def excess(xi):
        return float(mat.shear_stress(slip * xi / patch.tread_thickness)) \
            - q * (xi / length) * (1 - xi / length)
    grid = np.linspace(length * 1e-9, length, 4001)
    # The scan as arrays (the same law and parabola); brentq refines on the floats.
    values = mat.shear_stress(slip * grid / patch.tread_thickness) \
        - q * (grid / length) * (1 - grid / length)
    if values[0] >= 0:
        return 0.0
    k = int(np.argmax(values >= 0))
    return brentq(excess, grid[k - 1], grid[k], xtol=1e-15, rtol=1e-15)


def _quad_patch(mat, patch, slip, lever=False):
    """Integrate w sigma(xi) [(l/2 - xi)] dxi with the B5 stress, by adaptive quadrature."""
    length, q = patch.length, patch.mu * 4 * patch.peak_pressure
    xi_b = _first_crossing(mat, patch, slip)
    arm = (lambda xi: length / 2 - xi) if lever else (lambda xi: 1.0)
    stick = quad(lambda xi: float(mat.shear_stress(slip * xi / patch.tread_thickness))
                 * arm(xi), 0, xi_b, epsabs=0, epsrel=1e-12)[0] if xi_b > 0 else 0.0
    # The sliding moment over the whole patch is zero, so an absolute floor is needed.
    slide = quad(lambda xi: q * (xi / length) * (1 - xi / length) * arm(xi), xi_b, length,
                 epsabs=1e-13 * q * length * length, epsrel=1e-12)[0]
    return patch.width * (stick + slide), xi_b / length


# --- closed forms against quadrature -------------------------------------------------------

@pytest.mark.parametrize('mat', ALL)
@pytest.mark.parametrize('slip', [0.003, 0.02, 0.05, 0.09, 0.2])
def test_longitudinal_force_matches_quadrature(mat, slip):
    r = brush.longitudinal_force(mat, TABLE1, slip)
    force, u = _quad_patch(mat, TABLE1, slip)
    assert float(r.force) == pytest.approx(force, rel=1e-9)
    assert float(r.adhesion_fraction) == pytest.approx(u, abs=1e-9)


@pytest.mark.parametrize('mat', ALL)
@pytest.mark.parametrize('alpha_deg', [0.2, 1.0, 3.0, 6.0])
def test_lateral_force_and_moment_match_quadrature(mat, alpha_deg):
    alpha = math.radians(alpha_deg)
    r = brush.lateral_force(mat, TABLE2, alpha)
    slip = math.tan(alpha)
    force, _ = _quad_patch(mat, TABLE2, slip)
    moment, _ = _quad_patch(mat, TABLE2, slip, lever=True)
    assert float(r.force) == pytest.approx(force, rel=1e-9)
    assert float(r.aligning_moment) == pytest.approx(moment, rel=1e-7, abs=1e-9 * force * 0.1)


@pytest.mark.parametrize('mat', ALL)
@pytest.mark.parametrize('gamma_deg', [1.0, 4.0, 25.0, 60.0])
def test_camber_force_matches_quadrature(mat, gamma_deg):
    patch = TABLE3
    gamma = math.radians(gamma_deg)
    length, q = patch.length, patch.mu * 4 * patch.peak_pressure

    def sigma(xi):
        y_g = xi * (length - xi) * math.sin(gamma) / (2 * patch.radius)
        return min(float(mat.shear_stress(y_g / patch.tread_thickness)),
                   q * (xi / length) * (1 - xi / length))
    direct = patch.width * quad(sigma, 0, length, limit=400, epsabs=0, epsrel=1e-12)[0]
    r = brush.camber_force(mat, patch, gamma)
    assert float(r.force) == pytest.approx(direct, rel=1e-8)
    assert float(brush.camber_force(mat, patch, -gamma).force) == pytest.approx(-direct,
                                                                                rel=1e-8)


@pytest.mark.parametrize('mat', [FILLED, STIFF, SOFT])
@pytest.mark.parametrize('s, alpha', [(0.03, 0.02), (-0.05, 0.01), (0.1, -0.05), (-0.01, -0.2)])
def test_combined_slip_matches_quadrature(mat, s, alpha):
    sa = math.tan(alpha) * ((1 - s) if s > 0 else 1.0)
    magnitude = math.hypot(s, sa)
    force, u = _quad_patch(mat, TABLE2, magnitude)
    moment, _ = _quad_patch(mat, TABLE2, magnitude, lever=True)
    r = brush.combined_slip(mat, TABLE2, s, alpha)
    assert float(r.fx) == pytest.approx(force * s / magnitude, rel=1e-9)
    assert float(r.fy) == pytest.approx(force * sa / magnitude, rel=1e-9)
    assert float(r.mz) == pytest.approx(moment * sa / magnitude, rel=1e-7, abs=1e-9)
    assert float(r.adhesion_fraction) == pytest.approx(u, abs=1e-9)
    # The float fast path and the array path agree.
    v = brush.combined_slip(mat, TABLE2, np.array([s, s]), np.array([alpha, alpha]))
    np.testing.assert_allclose([v.fx[0], v.fy[0], v.mz[0]], [r.fx, r.fy, r.mz], rtol=1e-12)


def test_combined_camber_is_adhesion_zone_camber_stress():
    s, alpha, gamma = 0.02, 0.01, math.radians(3)
    r = brush.combined_slip(FILLED, TABLE3, s, alpha, camber=gamma)
    no_camber = brush.combined_slip(FILLED, TABLE3, s, alpha)
    patch, length = TABLE3, TABLE3.length
    xi_b = float(r.adhesion_fraction) * length
    direct = patch.width * quad(lambda xi: float(FILLED.shear_stress(
        xi * (length - xi) * math.sin(gamma) / (2 * patch.radius * patch.tread_thickness))),
        0, xi_b, epsabs=0, epsrel=1e-12)[0]
    assert float(r.fy - no_camber.fy) == pytest.approx(direct, rel=1e-9)
    assert float(r.fx) == pytest.approx(float(no_camber.fx), rel=1e-14)
    pure = brush.camber_force(FILLED, patch, gamma)
    only = brush.combined_slip(FILLED, patch, 0.0, 0.0, camber=gamma)
    assert float(only.fy) == pytest.approx(float(pure.force), rel=1e-12)


# --- the linear limit reproduces Gim ----------------------------------------------------------

@pytest.mark.parametrize('l0', [0.008, 0.016, 0.024])
def test_linear_limit_reproduces_gim(l0):
    mat = LopezPamies.linear(0.8097e6)
    patch = _patch(l0)
    k_s = brush.linear_stiffness(mat, patch)
    assert k_s == pytest.approx(0.8097e6 * 0.16 * 0.01 / (2 * l0), rel=1e-15)
    slip = np.concatenate([np.linspace(0, 0.3, 61), [1e-6, 1.0]])
    ours, ref = brush.longitudinal_force(mat, patch, slip), gim.longitudinal_force(patch, slip,
                                                                                   k_s)
    np.testing.assert_allclose(ours.force, ref.force, rtol=1e-9, atol=0)
    np.testing.assert_allclose(ours.adhesion_fraction, ref.adhesion_fraction, rtol=0, atol=1e-12)
    np.testing.assert_allclose(ours.linear_ratio, 1.0, rtol=1e-9)
    alpha = np.linspace(-0.2, 0.2, 41)
    ours, ref = brush.lateral_force(mat, patch, alpha), gim.lateral_force(patch, alpha, k_s)
    np.testing.assert_allclose(ours.force, ref.force, rtol=1e-9, atol=0)
    np.testing.assert_allclose(ours.aligning_moment, ref.aligning_moment, rtol=1e-9, atol=1e-12)
    gamma = np.radians([-5.0, 1.0, 3.0, 6.0])
    np.testing.assert_allclose(brush.camber_force(mat, TABLE3, gamma).force,
                               gim.camber_force(TABLE3, gamma, brush.linear_stiffness(mat, TABLE3)
                                                ).force, rtol=1e-9)
    s, a = np.meshgrid(np.linspace(-0.3, 0.3, 13), np.linspace(-0.2, 0.2, 9))
    ours = brush.combined_slip(mat, patch, s, a, camber=0.02)
    ref = gim.combined_slip(patch, s, a, k_s, k_s, camber=0.02)
    for name in ('fx', 'fy', 'mz'):
        np.testing.assert_allclose(getattr(ours, name), getattr(ref, name), rtol=1e-9,
                                   atol=1e-9 * 1962 * 0.1)


# --- docs/models.md F reference table --------------------------------------------------------

REFERENCE = {
    0.008: [0.369, 0.656, 1.028, 1.195, 1.239, 1.241, 1.241, 1.241],
    0.016: [0.195, 0.369, 0.656, 0.873, 1.028, 1.132, 1.195, 1.235],
    0.024: [0.133, 0.255, 0.473, 0.656, 0.808, 0.931, 1.028, 1.132],
}
SLIPS = [0.01, 0.02, 0.04, 0.06, 0.08, 0.10, 0.12, 0.15]


@pytest.mark.parametrize('l0', sorted(REFERENCE))
def test_reference_table_f(l0):
    r = brush.longitudinal_force(FILLED, _patch(l0), np.array(SLIPS))
    # The table is rounded to 3 decimals: 1e-3 relative, or half a unit in the last place.
    np.testing.assert_allclose(r.force / 1962.0, REFERENCE[l0], rtol=1e-3, atol=5e-4)


def test_reference_adhesion_fractions_f():
    u = [float(brush.longitudinal_force(FILLED, _patch(l0), 0.15).adhesion_fraction)
         for l0 in (0.008, 0.012, 0.016, 0.020, 0.024)]
    np.testing.assert_allclose(u, [0, 0, 0.168, 0.334, 0.445], atol=1e-3)


def test_strain_cap_and_linear_ratio_of_physics_finding():
    r = brush.longitudinal_force(FILLED, TABLE1, np.array([0.02, 0.05]))
    assert float(FILLED.shear_stress(r.g_max[0])) == pytest.approx(1.241 * TABLE1.peak_pressure,
                                                                   rel=1e-12)
    assert 0.27 < r.g_max[0] < 0.29
    g_nr = float(brush.longitudinal_force(TRELOAR, TABLE1, 0.02).g_max)
    assert 0.8 < g_nr < 0.87
    assert np.all(np.abs(r.linear_ratio - 1) < 0.005)


# --- trends and sign conventions ---------------------------------------------------------

def test_force_rises_as_tread_thickness_falls():
    slip = np.linspace(0.005, 0.1, 20)
    forces = [brush.longitudinal_force(FILLED, _patch(l0), slip).force
              for l0 in (0.024, 0.016, 0.012, 0.008)]
    for thick, thin in zip(forces[:-1], forces[1:]):
        assert np.all(thin > thick) or np.all(thin >= thick - 1e-9)
        assert np.any(thin > thick * 1.01)


@pytest.mark.parametrize('mat', ALL)
def test_adhesion_shrinks_with_slip_and_forces_saturate(mat):
    slip = np.linspace(0.0, 1.0, 2001)
    r = brush.longitudinal_force(mat, TABLE1, slip)
    assert r.adhesion_fraction[0] == 1.0
    assert np.all(np.diff(r.adhesion_fraction) <= 1e-12)
    assert np.all(r.force <= 1.241 * 1962 * (1 + 1e-12))
    assert r.force[-1] == pytest.approx(1.241 * 1962, rel=1e-12)
    assert r.adhesion_fraction[-1] == 0.0


def test_lateral_signs_and_trail():
    alpha = np.radians([-4.0, -0.5, 1e-7, 0.5, 4.0])
    r = brush.lateral_force(FILLED, TABLE2, alpha)
    assert np.all(np.sign(r.force) == np.sign(alpha))
    assert r.aligning_moment[3] < 0 < r.aligning_moment[1]
    assert -r.aligning_moment[2] / r.force[2] == pytest.approx(TABLE2.length / 6, rel=1e-6)
    c = brush.combined_slip(FILLED, TABLE2, -0.05, 0.02)
    assert c.fx < 0 < c.fy and c.mz < 0


def test_array_paths_agree():
    # Large arrays with one mu use the interpolated breakaway table; compare with Newton.
    slip = np.linspace(0.0, 0.4, 20001)
    for mat in (FILLED, STIFF):
        big = brush.longitudinal_force(mat, TABLE1, slip)
        small = [brush.longitudinal_force(mat, TABLE1, slip[k:k + 50]).force
                 for k in range(0, slip.size, 4000)]
        np.testing.assert_allclose(big.force[::4000], [s[0] for s in small], rtol=1e-10)
        one = brush.combined_slip(mat, TABLE1, 0.0371, 0.0)
        assert float(one.fx) == pytest.approx(
            float(brush.longitudinal_force(mat, TABLE1, 0.0371).force), rel=1e-12)


def test_mu_override_and_bad_inputs():
    low = brush.combined_slip(FILLED, TABLE1, 0.9, 0.0, mu=0.3)
    assert float(low.fx) == pytest.approx(0.3 * 1962, rel=1e-12)
    arr = brush.combined_slip(FILLED, TABLE1, np.array([0.9, 0.9]), 0.0, mu=np.array([0.3, 0.5]))
    np.testing.assert_allclose(arr.fx, [0.3 * 1962, 0.5 * 1962], rtol=1e-12)
    np.testing.assert_allclose(arr.g_max, FILLED.shear_strain(np.array([0.3, 0.5])
                                                              * TABLE1.peak_pressure))
    for call in (lambda: brush.longitudinal_force(FILLED, TABLE1, 1.2),
                 lambda: brush.combined_slip(FILLED, TABLE1, 0.1, 2.0),
                 lambda: brush.combined_slip(FILLED, TABLE1, 0.1, 0.0, mu=-1.0),
                 lambda: brush.camber_force(FILLED, TABLE3, 3.0)):
        with pytest.raises(ValueError):
            call()


def test_stress_profile_is_continuous_at_breakaway():
    xi = np.linspace(0, 0.1, 2001)
    for l0 in (0.008, 0.016, 0.024):
        patch = _patch(l0)
        sigma = brush.stress_profile(FILLED, patch, 0.12, xi)
        assert np.max(np.abs(np.diff(sigma))) < 0.01 * 1.241 * patch.peak_pressure
        assert np.all(sigma <= 1.241 * patch.peak_pressure * (1 + 1e-12))


# --- property tests ----------------------------------------------------------------------

materials = st.builds(
    lambda mu1, frac, a1, a2: LopezPamies(mu1, mu1 * frac, a1, a2),
    st.floats(1e5, 3e6), st.floats(0.0, 0.5), st.floats(0.6, 3.0), st.floats(0.6, 8.0))
patches = st.builds(ContactPatch, st.floats(300.0, 8000.0), st.floats(0.2, 2.0),
                    st.floats(0.05, 0.4), st.floats(0.05, 0.3), st.floats(0.002, 0.03))


@settings(max_examples=40, deadline=None)
@given(mat=materials, patch=patches)
def test_properties_finite_bounded_monotone(mat, patch):
    slip = np.linspace(0.0, 1.0, 301)
    r = brush.longitudinal_force(mat, patch, slip)
    mu_fz = patch.mu * patch.normal_load
    assert np.all(np.isfinite(r.force)) and np.all(np.isfinite(r.linear_ratio))
    assert np.all((r.force >= 0) & (r.force <= mu_fz * (1 + 1e-9)))
    assert np.all(np.diff(r.force) >= -1e-9 * mu_fz)
    assert np.all((r.adhesion_fraction >= 0) & (r.adhesion_fraction <= 1))
    lat = brush.lateral_force(mat, patch, np.radians(np.linspace(-20, 20, 41)))
    assert np.all(np.isfinite(lat.aligning_moment))
    assert np.all(np.abs(lat.force) <= mu_fz * (1 + 1e-9))
    assert np.all(np.diff(lat.force) >= -1e-9 * mu_fz)
    cam = brush.camber_force(mat, patch, np.radians(np.linspace(0, 60, 31)))
    assert np.all(np.isfinite(cam.force)) and np.all(cam.force <= mu_fz * (1 + 1e-9))
    assert np.all((cam.adhesion_fraction >= 0) & (cam.adhesion_fraction <= 1))
    assert np.all(np.diff(cam.force) >= -1e-9 * mu_fz)


@settings(max_examples=40, deadline=None)
@given(mat=materials, patch=patches)
def test_properties_continuous_at_full_sliding(mat, patch):
    # Full sliding starts where the small-strain stress slope mu0 S / L0 meets 4 mu p_m / l.
    s_slide = 4 * patch.mu * patch.peak_pressure * patch.tread_thickness / (mat.mu0 * patch.length)
    if s_slide >= 1.0:
        return
    mu_fz = patch.mu * patch.normal_load
    near = brush.longitudinal_force(mat, patch, np.array([s_slide * (1 - 1e-7), s_slide,
                                                          min(1.0, s_slide * (1 + 1e-7))]))
    np.testing.assert_allclose(near.force, mu_fz, rtol=1e-5)
    assert near.adhesion_fraction[-1] == 0.0 and near.adhesion_fraction[0] < 1e-3


@settings(max_examples=40, deadline=None)
@given(mat=materials, patch=patches, s=st.floats(-1.0, 1.0), alpha=st.floats(-1.2, 1.2))
def test_properties_combined_within_friction_circle(mat, patch, s, alpha):
    r = brush.combined_slip(mat, patch, s, alpha)
    mu_fz = patch.mu * patch.normal_load
    assert math.hypot(float(r.fx), float(r.fy)) <= mu_fz * (1 + 1e-9)
    assert np.sign(float(r.fx)) == np.sign(s) or float(r.fx) == 0
    assert np.sign(float(r.fy)) == np.sign(alpha) or float(r.fy) == 0
    assert math.isfinite(float(r.mz)) and 0 <= float(r.adhesion_fraction) <= 1


@pytest.mark.parametrize('mat', ALL)
@pytest.mark.parametrize('gamma_deg', [-3.0, 2.0, 40.0])
def test_scalar_and_array_paths_agree_with_camber(mat, gamma_deg):
    gamma = math.radians(gamma_deg)
    for s, alpha in ((0.02, 0.01), (0.0, 0.0), (-0.3, 0.1)):
        one = brush.combined_slip(mat, TABLE3, s, alpha, camber=gamma, mu=np.float64(0.9))
        many = brush.combined_slip(mat, TABLE3, np.array([s]), np.array([alpha]),
                                   camber=np.array([gamma]), mu=0.9)
        for name in ('fx', 'fy', 'mz', 'adhesion_fraction', 'g_max', 'linear_ratio'):
            assert float(getattr(one, name)) == pytest.approx(float(getattr(many, name)[0]),
                                                              rel=1e-10, abs=1e-9)


@pytest.mark.parametrize('mat', ALL)
def test_scalar_array_and_table_breakaway_agree(mat):
    # Float path, small-array Newton path, and (stiffening laws) the large-array table path.
    slip = np.linspace(0.0, 0.6, 5001)
    big = brush.breakaway(mat, TABLE1, slip)
    small = np.concatenate([brush.breakaway(mat, TABLE1, slip[k:k + 100])
                            for k in range(0, slip.size, 100)])
    scalar = np.array([float(brush.breakaway(mat, TABLE1, s)) for s in slip[::50]])
    np.testing.assert_allclose(big, small, rtol=0, atol=1e-10)
    np.testing.assert_allclose(small[::50], scalar, rtol=0, atol=1e-12)
    assert np.all(np.diff(small) <= 1e-12)


@pytest.mark.parametrize('mat', ALL)
def test_scalar_camber_path_matches_the_array_path_on_a_grid(mat):
    # The node's per-cycle path (floats, one numpy call for all quadrature nodes) against the
    # array path's rule, over slips from free rolling to full sliding and cambers of both signs.
    slips = [(0.0, 0.0), (0.004, 0.0), (0.0, -0.01), (0.03, 0.02), (-0.08, 0.05), (0.5, -0.3)]
    cambers = np.radians([-40.0, -5.0, -0.5, -1e-6, 1e-6, 0.3, 2.0, 12.0, 40.0])
    for mu in (0.3, 0.9, 1.241):
        s, alpha, gamma = (np.array(v) for v in zip(*[(s, a, g) for s, a in slips
                                                      for g in cambers]))
        many = brush.combined_slip(mat, TABLE3, s, alpha, camber=gamma, mu=mu)
        for i in range(s.size):
            one = brush.combined_slip(mat, TABLE3, float(s[i]), float(alpha[i]),
                                      camber=float(gamma[i]), mu=mu)
            assert float(one.fy) == pytest.approx(float(many.fy[i]), rel=1e-9, abs=1e-9)
            assert float(one.fx) == pytest.approx(float(many.fx[i]), rel=1e-9, abs=1e-9)


# --- slip derivatives in closed form (I8) ---------------------------------------------------

def _wrench(mat, patch, s, alpha, mu):
    return np.array(brush.combined_slip_floats(mat, patch, s, alpha, mu=mu, strain_cap=False)[:3])


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(ALL), st.sampled_from([2.0, 1.3, 4.0]),
       st.floats(1500.0, 6000.0), st.floats(0.08, 0.2), st.floats(0.3, 1.5),
       st.floats(1e-4, 0.4), st.sampled_from([1.0, -1.0]), st.floats(-0.25, 0.25))
def test_slip_derivatives_equal_central_differences_of_the_model(mat, n, fz, length, mu,
                                                                 s_size, sign, alpha):
    # Away from s = 0, where s_a = tan(alpha) (1 - s) changes its law (a kink): there the
    # closed form is the forward derivative and a central difference the mean of both sides.
    s = sign * s_size
    patch = ContactPatch.trusted(fz, 1.0, 0.2, length, 0.008, 0.3, n)
    u_b = brush.combined_slip_floats(mat, patch, s, alpha, mu=mu, strain_cap=False)[3]
    d = np.array(brush.slip_derivatives(mat, fz, length, 0.2, 0.008, s, alpha, mu, u_b, n))
    h = 1e-7
    ds = (_wrench(mat, patch, s + h, alpha, mu) - _wrench(mat, patch, s - h, alpha, mu)) / (2 * h)
    da = (_wrench(mat, patch, s, alpha + h, mu) - _wrench(mat, patch, s, alpha - h, mu)) / (2 * h)
    differences = np.concatenate([ds, da])
    # Scale of each entry: the largest force derivative, and that times l for the moment's.
    scale = max(np.max(np.abs(differences[[0, 1, 3, 4]])), 1.0) * np.array([1, 1, length] * 2)
    assert np.all(np.abs(d - differences) <= 1e-6 * scale), (d, differences)


def test_slip_derivatives_of_a_block_equal_the_float_ones():
    rng = np.random.default_rng(3)
    count = 40
    fz, length = rng.uniform(1500, 6000, count), rng.uniform(0.08, 0.2, count)
    mu, s = rng.uniform(0.3, 1.5, count), rng.uniform(-0.3, 0.3, count)
    alpha = rng.uniform(-0.2, 0.2, count)
    s[:3], alpha[:3] = 0.0, (0.0, 0.01, -0.01)          # zero slip, and s = 0 exactly
    for n in (2.0, 3.0):
        u_b = np.array([brush.combined_slip_floats(
            FILLED, ContactPatch.trusted(f, 1.0, 0.2, x, 0.008, 0.3, n), a, b, mu=m,
            strain_cap=False)[3] for f, x, a, b, m in zip(fz, length, s, alpha, mu)])
        block = brush.slip_derivatives(FILLED, fz, length, 0.2, 0.008, s, alpha, mu, u_b, n)
        for k in range(count):
            one = brush.slip_derivatives(FILLED, float(fz[k]), float(length[k]), 0.2, 0.008,
                                         float(s[k]), float(alpha[k]), float(mu[k]),
                                         float(u_b[k]), n)
            for a, b in zip(block, one):
                assert abs(a[k] - b) <= 1e-12 * max(abs(b), 1.0), (n, k, a[k], b)


def test_slip_derivatives_at_zero_slip_and_in_full_sliding_are_the_hand_derived_ones():
    length, width, l0, fz, mu = 0.12, 0.2, 0.008, 3000.0, 1.0
    mu0 = FILLED.mu0
    d = brush.slip_derivatives(FILLED, fz, length, width, l0, 0.0, 0.0, mu, 1.0)
    # Linear limit: F = mu0 w l^2 S / (2 L0) along the slip, M = -mu0 w l^3 S_a / (12 L0).
    stiffness = mu0 * width * length ** 2 / (2 * l0)
    assert d[0] == pytest.approx(stiffness, rel=1e-12)
    assert d[4] == pytest.approx(stiffness, rel=1e-12)
    assert d[5] == pytest.approx(-mu0 * width * length ** 3 / (12 * l0), rel=1e-12)
    assert d[1] == d[2] == d[3] == 0.0
    # Full sliding in pure longitudinal slip: F = mu Fz along s whatever S, so dFx/ds = 0 and
    # turning the slip by d s_a turns the force by d s_a / S: dFy/dalpha = mu Fz / s.
    s = 0.5
    patch = ContactPatch.trusted(fz, 1.0, width, length, l0, 0.3, 2.0)
    u_b = brush.combined_slip_floats(FILLED, patch, s, 0.0, mu=mu, strain_cap=False)[3]
    assert u_b == 0.0
    d = brush.slip_derivatives(FILLED, fz, length, width, l0, s, 0.0, mu, u_b)
    assert abs(d[0]) <= 1e-9 * fz
    # d s_a / d alpha = (1 - s) at alpha = 0.
    assert d[4] == pytest.approx(mu * fz / s * (1 - s), rel=1e-12)
