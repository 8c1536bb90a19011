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
Modified brush model: nonlinear shear law and tread thickness L0 (B4-B8, thesis ch. 4).

Source: thesis Eqs. 4.8-4.14 and appendix D, reconstructed in docs/models.md B4 (tread strain
g = S xi / L0), B5 (longitudinal), B6 (lateral, aligning moment with the lever of A8), B7 (camber),
B8 (combined slip, 2-D simple shear), on the pressure of A2 or of the family I1.
The shear law is any :class:`~rubberfric_ros.core.tire.hyperelastic.LopezPamies` (B1-B3).

With u = xi / l and c = S l / L0 the adhesion strain is g = c u, and the breakaway u_b is the first
u where tau(c u) >= mu p(u) = 4 mu p_m u (1 - u), i.e. the first root of
h(u) = c phi(c u) - 4 mu p_m (1 - u) with phi(g) = tau(g) / g. Forces follow in closed form:
F = w l W(3 + g_b^2) / c + mu Fz (1 - 3 u_b^2 + 2 u_b^3).

Pressure family (I1, ``patch.pressure_exponent`` n != 2): p(u) = p0 (1 - |2u - 1|^n), and the
breakaway is the first root of h(u) = c phi(c u) - mu p0 r(u), r(u) = (1 - |2u - 1|^n) / u
(:func:`gim.pressure_ratio`); the adhesion part of every force is unchanged, the sliding part is
mu Fz ``gim.sliding_share(u_b, n)`` and its moment mu Fz l ``gim.sliding_moment_share(u_b, n)``.
The parabola keeps its own code, so n = 2 gives the closed forms above bit for bit.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
import functools
import math

import numpy as np

from rubberfric_ros.core.tire import gim
from rubberfric_ros.core.tire.gim import (BrushResult, check_slip, CombinedResult, ContactPatch,
                                          linear_breakaway, pressure_shape,
                                          sliding_moment_share, sliding_share, slip_components)
from rubberfric_ros.core.tire.hyperelastic import LopezPamies
from scipy.special import cython_special, hyp2f1 as _hyp2f1

__all__ = ['BrushResult', 'CombinedResult', 'ContactPatch', 'Sensitivity', 'adhesion_strain_cap',
           'breakaway', 'camber_force', 'combined_slip', 'combined_slip_block',
           'combined_slip_floats', 'linear_stiffness', 'sensitivity_block', 'slip_derivatives',
           'longitudinal_force', 'lateral_force', 'sensitivity', 'stress_profile']

# Grid used to bracket the first breakaway root when tau(g)/g is not monotone increasing. For
# softening laws the first crossing can sit very near the leading edge and be followed by a
# dip (h = c phi(c u) - q (1 - u) rises with slope q, then falls), so the grid is geometric
# there as well as uniform.
_SCAN_GRID = np.unique(np.concatenate([[0.0], np.geomspace(1e-13, 1.0, 140),
                                       np.linspace(0.0, 1.0, 65)]))
# Gauss-Legendre rule for the camber stress (smooth on each segment between crossings).
_GL_X, _GL_W = np.polynomial.legendre.leggauss(24)
# Laws neither stiffening nor softening (tau(g)/g not monotone): uniform panels of that rule.
_CAMBER_PANELS = 32
_TOL = 1e-15
_TINY_SLIP = 1e-100
# Large arrays of slip with one friction value use an interpolated breakaway table.
_TABLE_MIN_SIZE = 4096
_TABLE_NODES = 1024
# Plain scalar types: the per-cycle call is recognised without numpy's ndim.
_FLOATS = (float, int)
# The float paths call the Gauss function directly: the kernel of the hyp2f1 ufunc (the same
# values bit for bit, test_brush checks), without a ufunc dispatch per call (0.4 us, not 1.7 us).
_hyp2f1_f = cython_special.hyp2f1


def linear_stiffness(material: LopezPamies, patch: ContactPatch) -> float:
    """Return K_s = mu0 w l^2 / (2 L0) [N], the small-slip stiffness of the linear limit (B5)."""
    return material.mu0 * patch.width * patch.length ** 2 / (2.0 * patch.tread_thickness)


def adhesion_strain_cap(material: LopezPamies, patch: ContactPatch, mu=None) -> float:
    """Return g_max = tau^-1(mu p_m) [-], the largest adhesion-zone shear strain (B)."""
    mu = patch.mu if mu is None else mu
    return _shear_strain_scalar(material, float(mu) * patch.peak_pressure)


def _shear_strain_scalar(material: LopezPamies, tau: float) -> float:
    # Pure-float Newton: the node calls this once per cycle and numpy overhead would dominate.
    terms = material._terms()
    hi = tau / material.mu0
    for m, a in terms:
        if a > 1.0:
            try:
                hi = min(hi, (tau * 3.0 ** (a - 1.0) / m) ** (1.0 / (2.0 * a - 1.0)))
            except OverflowError:   # a tiny mu_r gives no useful bound
                pass
    if not material.is_stiffening:
        while _tau_f(terms, hi) < tau:
            hi = 2.0 * hi + 1.0
    lo, g = 0.0, hi
    for k in range(200):
        x = g * g / 3.0
        f = _tau_f(terms, g) - tau
        if f <= 0:
            lo = g
        if f >= 0:
            hi = g
        df = sum(m * (1.0 + x) ** (a - 2.0) * (1.0 + (2.0 * a - 1.0) * x) for m, a in terms)
        new = g - f / df
        if not lo <= new <= hi or k % 5 == 4:
            new = 0.5 * (lo + hi)
        if abs(new - g) <= 1e-14 * max(g, 1e-300):
            return new
        g = new
    return g


def _tau_f(terms, g):
    x = g * g / 3.0
    return g * sum(m * (1.0 + x) ** (a - 1.0) for m, a in terms)


def breakaway(material: LopezPamies, patch: ContactPatch, slip, mu=None) -> np.ndarray:
    """
    Return the adhesion fraction u_b = xi_b / l [-] for a slip magnitude |S| [-] (B5).

    xi_b is the first point of the patch where tau(S xi / L0) >= mu p(xi); u_b = 0 when the whole
    patch slides, 1 at zero slip. Correct for stiffening, softening and mixed laws; vectorised.
    """
    s = np.abs(np.asarray(slip, dtype=float))
    mu = patch.mu if mu is None else mu
    c = s * patch.length / patch.tread_thickness
    if not patch.is_parabolic:
        q = np.asarray(mu, dtype=float) * patch.peak_pressure
        return _solve_u_n(material, c, q, patch.pressure_exponent)
    return _solve_u(material, c, 4.0 * np.asarray(mu, dtype=float) * patch.peak_pressure)


def _solve_u(material, c, q):
    """Return the first root u in [0, 1] of h(u) = c phi(c u) - q (1 - u)."""
    if np.ndim(c) == 0 and np.ndim(q) == 0:
        return np.asarray(_solve_u_scalar(material, float(c), float(q)))
    if np.ndim(q) == 0 and np.size(c) >= _TABLE_MIN_SIZE and material.is_stiffening:
        c = np.asarray(c, dtype=float)
        return _solve_u_table(material, c.ravel(), float(q)).reshape(c.shape)
    return _solve_u_newton(material, c, q)


def _solve_u_newton(material, c, q):
    c, q = np.broadcast_arrays(np.asarray(c, dtype=float), np.asarray(q, dtype=float))
    terms = material._terms()
    mu0 = material.mu0
    slides = c * mu0 >= q
    if material.is_stiffening:
        # h is increasing; the linear root 1 - c mu0 / q lies right of the true root.
        lo = np.zeros_like(c)
        with np.errstate(divide='ignore', invalid='ignore'):
            hi = np.minimum(np.maximum(1.0 - c * mu0 / q, 0.0), 1.0)
    else:
        lo, hi = _scan_bracket(terms, c, q)
    with np.errstate(divide='ignore', invalid='ignore', over='ignore'):
        u = _newton_breakaway(_ARRAYS, terms, c, q, None, hi, lo, hi)
    return np.where(slides, 0.0, np.where(c > 0, u, 1.0))


@functools.lru_cache(maxsize=64)
def _breakaway_table(material, q):
    """Return (c_end, Hermite coefficients per interval) of u(c) on [0, c_end] (stiffening)."""
    c_end = q / material.mu0
    c = np.linspace(0.0, c_end, _TABLE_NODES + 1)
    u = _solve_u_newton(material, c, q)
    g = c * u
    x1 = 1.0 + g * g / 3.0
    phi = sum(m * x1 ** (a - 1.0) for m, a in material._terms())
    dphi = sum(m * (a - 1.0) * (2.0 * g / 3.0) * x1 ** (a - 2.0) for m, a in material._terms())
    # Implicit derivative of h(u, c) = 0, scaled to one interval.
    d = -(phi + g * dphi) / (c * c * dphi + q) * (c_end / _TABLE_NODES)
    u0, u1, d0, d1 = u[:-1], u[1:], d[:-1], d[1:]
    # One contiguous row per power of f (np.take on 1-D rows is the fastest gather); the extra
    # last column (all zero) is full sliding, c >= c_end.
    coef = np.zeros((4, _TABLE_NODES + 1))
    coef[:, :-1] = [u0, d0, 3.0 * (u1 - u0) - 2.0 * d0 - d1, 2.0 * (u0 - u1) + d0 + d1]
    return c_end, coef


def _solve_u_table(material, c, q):
    # Cubic Hermite interpolation of the exact root at the nodes, with its exact slope: the
    # interpolation error is below 1e-10 and this is several times cheaper than Newton.
    c_end, coef = _breakaway_table(material, q)
    t = c * (_TABLE_NODES / c_end)
    np.minimum(t, _TABLE_NODES, out=t)
    i = t.astype(np.intp)
    f = t
    f -= i
    u = coef[3].take(i)
    for k in (2, 1, 0):
        u *= f
        u += coef[k].take(i)
    return u


def _breakaway_slope(terms, c, q, ratio, u):
    """
    Return h(u) = c phi(c u) - q r(u) and dh/du, for floats or arrays alike (B5, I1).

    ``ratio`` None is the parabola (r = 1 - u with q = 4 mu p_m); otherwise ``ratio(u)``
    returns r and dr/du of the pressure family (q = mu p0). The same operations in the same
    order for a float and for every element of an array.
    """
    g = c * u
    x1 = 1.0 + g * g / 3.0
    phi = 0.0
    dphi = 0.0
    for m, a in terms:
        phi = phi + m * x1 ** (a - 1.0)
        if a != 1.0:
            dphi = dphi + m * (a - 1.0) * (2.0 * g / 3.0) * x1 ** (a - 2.0)
    if ratio is None:
        return c * phi - q * (1.0 - u), c * c * dphi + q
    r, dr = ratio(u)
    return c * phi - q * r, c * c * dphi - q * dr


class _FloatOps:
    """The Newton kernel's branch operations on plain floats (one cycle, no numpy)."""

    @staticmethod
    def where(condition, a, b):
        return a if condition else b

    @staticmethod
    def step(u, h, dh):
        return u - h / dh if dh > 0 else -1.0

    @staticmethod
    def active(u):
        return True

    @staticmethod
    def finish(active, done):
        return active and not done

    running = staticmethod(bool)
    tan = staticmethod(math.tan)
    hypot = staticmethod(math.hypot)
    expm1 = staticmethod(math.expm1)
    log1p = staticmethod(math.log1p)
    hyp2f1 = staticmethod(_hyp2f1_f)

    @staticmethod
    def shares(u, n):
        return _share_f(u, n), _moment_share_f(u, n)


class _ArrayOps:
    """The same operations element by element on arrays (a block of cycles)."""

    where = staticmethod(np.where)

    @staticmethod
    def step(u, h, dh):
        return np.where(dh > 0, u - h / dh, -1.0)

    @staticmethod
    def active(u):
        return np.ones(np.shape(u), dtype=bool)

    @staticmethod
    def finish(active, done):
        return active & ~done

    running = staticmethod(np.any)
    tan = staticmethod(np.tan)
    hypot = staticmethod(np.hypot)
    expm1 = staticmethod(np.expm1)
    log1p = staticmethod(np.log1p)
    hyp2f1 = staticmethod(_hyp2f1)

    @staticmethod
    def shares(u, n):
        pairs = [(_share_f(v, n), _moment_share_f(v, n)) for v in np.ravel(u).tolist()]
        share, moment = (np.array(col, dtype=float) for col in zip(*pairs)) if pairs \
            else (np.zeros(0), np.zeros(0))
        return share.reshape(np.shape(u)), moment.reshape(np.shape(u))


_FLOAT_OPS = _FloatOps()
_ARRAYS = _ArrayOps()


def _newton_breakaway(ops, terms, c, q, ratio, u, lo, hi, iterations=200):
    """
    Return the safeguarded Newton root of h (:func:`_breakaway_slope`) on [lo, hi] from ``u``.

    The one breakaway iteration of the model: ``ops`` is :class:`_FloatOps` for one cycle and
    :class:`_ArrayOps` for a block, where each element stops at the iterate where it alone
    would have stopped, so a block gives every element the iterates of its own float solve.
    A step leaving the bracket (or with dh <= 0) is replaced by bisection.
    """
    where, step, finish, any_ = ops.where, ops.step, ops.finish, ops.running
    slope = _breakaway_slope
    tol = _TOL
    active = ops.active(u)
    for _ in range(iterations):
        h, dh = slope(terms, c, q, ratio, u)
        lo = where(h <= 0, u, lo)
        hi = where(h >= 0, u, hi)
        new = step(u, h, dh)
        new = where((lo <= new) & (new <= hi), new, 0.5 * (lo + hi))
        done = (abs(new - u) <= tol) | (hi - lo <= tol)
        u = where(active, new, u)
        active = finish(active, done)
        if not any_(active):
            return u
    return u


def _scan_bracket(terms, c, q):
    # First sign change of h on a grid of u: the adhesion zone ends at the first crossing.
    grid = _SCAN_GRID
    h, _ = _breakaway_slope(terms, c[..., None], q[..., None], None, grid)
    positive = h >= 0
    positive[..., -1] = True
    first = np.argmax(positive, axis=-1)
    first = np.maximum(first, 1)
    return grid[first - 1], grid[first]


def _scan_bracket_float(terms, c, q, ratio):
    """Return _scan_bracket's (lo, hi) for one float (c, q), stopping at the first crossing."""
    previous = 0.0
    for point in _SCAN_GRID[1:].tolist():
        if _breakaway_slope(terms, c, q, ratio, point)[0] >= 0:
            return previous, point
        previous = point
    return 0.0, 1.0


def _solve_u_scalar(material, c, q):
    if c <= 0:
        return 1.0
    mu0 = material.mu0
    if c * mu0 >= q:
        return 0.0
    terms = material._terms()
    if material.is_stiffening:
        lo, hi = 0.0, min(1.0, 1.0 - c * mu0 / q)
    else:
        lo, hi = _scan_bracket_float(terms, c, q, None)
    return _newton_breakaway(_FLOAT_OPS, terms, c, q, None, hi, lo, hi)


def _sliding_share(u):
    return 1.0 - 3.0 * u * u + 2.0 * u * u * u


# --- breakaway for the pressure family (I1), n != 2 ----------------------------------------

def _ratio_scalar(n, u):
    """Return r(u) = (1 - |2u - 1|^n) / u and dr/du for a float u in (0, 1]."""
    if u < 1e-5:
        # Series of 1 - (1 - 2u)^n over u: r = 2n - 2n(n-1) u + (4/3) n(n-1)(n-2) u^2 - ...
        k = n * (n - 1.0)
        return (2.0 * n - 2.0 * k * u + (4.0 / 3.0) * k * (n - 2.0) * u * u,
                -2.0 * k + (8.0 / 3.0) * k * (n - 2.0) * u)
    if u < 0.5:
        v = 1.0 - 2.0 * u
        shape = -math.expm1(n * math.log1p(-2.0 * u))
        dshape = 2.0 * n * v ** (n - 1.0)
    else:
        v = 2.0 * u - 1.0
        shape = 1.0 - v ** n
        dshape = -2.0 * n * v ** (n - 1.0)
    return shape / u, (dshape * u - shape) / (u * u)


def _share_f(u, n):
    """Return gim.sliding_share(u, n) for a float (the node's per-cycle path)."""
    v = abs(2.0 * u - 1.0)
    odd = ((n + 1.0) * v - v ** (n + 1.0)) / (2.0 * n)
    return 0.5 + odd if u <= 0.5 else 0.5 - odd


def _moment_share_f(u, n):
    """Return gim.sliding_moment_share(u, n) for a float."""
    v = abs(2.0 * u - 1.0)
    if v == 0.0:
        inner = 0.5 - 1.0 / (n + 2.0)
    else:
        lv = math.log(v)
        inner = -0.5 * math.expm1(2.0 * lv) + math.expm1((n + 2.0) * lv) / (n + 2.0)
    return -(n + 1.0) / (4.0 * n) * inner


def _linear_breakaway_f(t, n):
    """Return gim.linear_breakaway(t, n) for a float: the root of 1 - |2u - 1|^n = t u."""
    if t <= 0.0:
        return 1.0
    if t >= 2.0 * n:
        return 0.0
    lo, hi = 0.0, 1.0
    u = min(1.0, max(1e-3, 1.0 - t / (2.0 * n)))
    for _ in range(200):
        if u < 0.5:
            v = 1.0 - 2.0 * u
            f = -math.expm1(n * math.log1p(-2.0 * u)) - t * u
            df = 2.0 * n * v ** (n - 1.0) - t
        else:
            v = 2.0 * u - 1.0
            f = 1.0 - v ** n - t * u
            df = -2.0 * n * v ** (n - 1.0) - t
        if f == 0.0:
            return u
        if f > 0:
            lo = u
        else:
            hi = u
        new = u - f / df if df != 0.0 else -1.0
        if not lo <= new <= hi:
            new = 0.5 * (lo + hi)
        if abs(new - u) <= _TOL or hi - lo <= _TOL:
            return new
        u = new
    return u


def _solve_u_scalar_n(material, c, q, n, u_lin=None):
    """
    Return the first root u in [0, 1] of h(u) = c phi(c u) - q r(u), q = mu p0 [Pa] (I1, B5).

    r falls from 2n to 0, so the whole patch slides when c mu0 >= 2 n q; for stiffening laws
    h rises and the root is unique and lies left of the linear law's root ``u_lin`` (computed
    when not given), where Newton starts, so a linear law converges in one step; otherwise
    the first sign change is bracketed on the grid.
    """
    if c <= 0:
        return 1.0
    mu0 = material.mu0
    if c * mu0 >= 2.0 * n * q:
        return 0.0
    terms = material._terms()
    lo, hi = 0.0, 1.0
    ratio = functools.partial(_ratio_scalar, n)
    if material.is_stiffening:
        if u_lin is None:
            u_lin = _linear_breakaway_f(c * mu0 / q, n)
        hi = u = u_lin
    else:
        lo, hi = _scan_bracket_float(terms, c, q, ratio)
        u = hi
    return _newton_breakaway(_FLOAT_OPS, terms, c, q, ratio, u, lo, hi)


def _solve_u_n(material, c, q, n):
    """Return the breakaway u_b for the pressure family (I1): arrays element by element."""
    c = np.asarray(c, dtype=float)
    q = np.asarray(q, dtype=float)
    if c.ndim == 0 and q.ndim == 0:
        return np.asarray(_solve_u_scalar_n(material, float(c), float(q), n))
    c, q = np.broadcast_arrays(c, q)
    flat = [_solve_u_scalar_n(material, float(a), float(b), n)
            for a, b in zip(c.ravel().tolist(), q.ravel().tolist())]
    return np.asarray(flat, dtype=float).reshape(c.shape)


def _linear_ratio_n(material, patch, c, mu, force):
    """Return force / linear Gim with the same mu0 for the pressure family (I1)."""
    n = patch.pressure_exponent
    q = mu * patch.peak_pressure
    u_lin = linear_breakaway(c * material.mu0 / q, n)
    stiffness = linear_stiffness(material, patch)
    slip = c * (patch.tread_thickness / patch.length)
    linear = stiffness * slip * u_lin ** 2 + mu * patch.normal_load * sliding_share(u_lin, n)
    with np.errstate(divide='ignore', invalid='ignore'):
        return np.where(c > 0, force / linear, 1.0)


def _pure_n(material, patch, slip, mu, with_moment=True):
    """_pure for the pressure family (I1): adhesion part as B5, sliding part in closed form."""
    n = patch.pressure_exponent
    fz, length = patch.normal_load, patch.length
    slip = np.where(slip < _TINY_SLIP, 0.0, slip)
    c = slip * (length / patch.tread_thickness)
    mu = np.asarray(mu, dtype=float)
    u = _solve_u_n(material, c, mu * patch.peak_pressure, n)
    mu_fz = mu * fz
    force = _adhesion_force(material, patch, c, u) + mu_fz * sliding_share(u, n)
    moment = None
    if with_moment:
        moment = _adhesion_moment(material, patch, c, u) \
            + length * mu_fz * sliding_moment_share(u, n)
        moment = np.where(slip > 0, moment, 0.0)
    return force, moment, u, _linear_ratio_n(material, patch, c, mu, force)


def _adhesion_force(material, patch, c, u):
    """Return w int_0^{xi_b} tau = w l W(3 + (c u)^2) / c = w l c u^2 W(3 + g^2) / g^2 [N]."""
    g = c * u
    with np.errstate(divide='ignore', invalid='ignore'):
        f = (patch.width * patch.length) * material.shear_energy(g) / c
    # c = 0 (no slip) gives no force; the limit is finite, so NaN only there.
    return np.where(c > 0, f, 0.0)


def _adhesion_moment(material, patch, c, u):
    """Return w int_0^{xi_b} tau (l/2 - xi) dxi = w l^2 (W / (2c) - M / c^2) [N m]."""
    g = c * u
    with np.errstate(divide='ignore', invalid='ignore'):
        m = patch.width * patch.length ** 2 * (
            material.shear_energy(g) / (2.0 * c) - material.shear_moment_integral(g) / c ** 2)
    return np.where(c > 0, m, 0.0)


def _pure(material, patch, slip, mu, stiffness, with_moment=True):
    """Shared longitudinal/lateral evaluation for a slip magnitude; returns F, Mz, u, ratio."""
    if not patch.is_parabolic:
        return _pure_n(material, patch, np.asarray(slip, dtype=float), mu, with_moment)
    if not with_moment and np.ndim(mu) == 0 and np.ndim(slip) > 0:
        return _pure_force_only(material, patch, np.asarray(slip, dtype=float), float(mu),
                                stiffness)
    fz, length = patch.normal_load, patch.length
    # Slips below 1e-100 would underflow c^2 below; their forces are zero to round-off anyway.
    slip = np.where(slip < _TINY_SLIP, 0.0, slip)
    c = slip * (length / patch.tread_thickness)
    u = _solve_u(material, c, 4.0 * mu * patch.peak_pressure)
    mu_fz = mu * fz
    force = _adhesion_force(material, patch, c, u) + mu_fz * _sliding_share(u)
    if with_moment:
        moment = _adhesion_moment(material, patch, c, u) \
            - (1.5 * length) * mu_fz * (u * (1 - u)) ** 2
        moment = np.where(slip > 0, moment, 0.0)
    else:
        moment = None
    u_lin = np.maximum(0.0, 1.0 - slip * (stiffness / 3.0) / mu_fz)
    linear = stiffness * slip * u_lin ** 2 + mu_fz * _sliding_share(u_lin)
    with np.errstate(divide='ignore', invalid='ignore'):
        ratio = np.where(slip > 0, force / linear, 1.0)
    return force, moment, u, ratio


def _pure_force_only(material, patch, slip, mu, stiffness):
    """
    Return _pure's (F, None, u, ratio) for a slip array and one mu, with few temporaries.

    Same formulas as _pure; in-place arithmetic keeps the 100 000-point curve of the benchmark
    within a few times the Magic Formula.
    """
    tiny = slip < _TINY_SLIP
    if np.any(tiny & (slip != 0)):
        slip = np.where(tiny, 0.0, slip)
    mu_fz = mu * patch.normal_load
    c = slip * (patch.length / patch.tread_thickness)
    u = _solve_u(material, c, 4.0 * mu * patch.peak_pressure)
    energy = material.shear_energy(c * u)
    force = np.divide(energy, c, out=np.zeros_like(c), where=c > 0)
    force *= patch.width * patch.length
    # + mu Fz (1 - 3 u^2 + 2 u^3), written as ((2u - 3) u^2 + 1); zero at zero slip (u = 1).
    share = 2.0 * u
    share -= 3.0
    share *= u
    share *= u
    share += 1.0
    share *= mu_fz
    force += share
    # Linear Gim (A4, A5) with the same stiffness, for linear_ratio.
    u_lin = slip * (-stiffness / (3.0 * mu_fz))
    u_lin += 1.0
    np.maximum(u_lin, 0.0, out=u_lin)
    linear = u_lin * u_lin
    lin_share = 2.0 * u_lin
    lin_share -= 3.0
    lin_share *= linear
    lin_share += 1.0
    lin_share *= mu_fz
    linear *= slip
    linear *= stiffness
    linear += lin_share
    ratio = np.divide(force, linear, out=np.ones_like(force), where=slip > 0)
    return force, None, u, ratio


def longitudinal_force(material: LopezPamies, patch: ContactPatch, slip) -> BrushResult:
    """
    Return Fx [N] for slip ratio S_s in [0, 1] with the nonlinear law and tread L0 (B5).

    aligning_moment is zero (pure longitudinal slip has no lateral stress).
    """
    s = check_slip(slip)
    force, _, u, ratio = _pure(material, patch, s, patch.mu, linear_stiffness(material, patch),
                               with_moment=False)
    g_max = adhesion_strain_cap(material, patch)
    # Read-only broadcasts: constant columns need no memory.
    force = np.asarray(force)
    return BrushResult(force, np.asarray(u), np.broadcast_to(g_max, force.shape),
                       np.asarray(ratio), np.broadcast_to(0.0, force.shape))


def lateral_force(material: LopezPamies, patch: ContactPatch, slip_angle) -> BrushResult:
    """
    Return Fy [N] and Mz [N m] for a signed slip angle [rad], free rolling (B6, A8 lever).

    S_a = |tan alpha|; Fy has the sign of alpha and Mz < 0 at small alpha > 0 (trail l/6).
    """
    alpha = np.asarray(slip_angle, dtype=float)
    if np.any(~(np.abs(alpha) < 0.5 * math.pi)):
        raise ValueError('slip_angle must be in (-pi/2, pi/2) rad')
    sa = np.abs(np.tan(alpha))
    force, moment, u, ratio = _pure(material, patch, sa, patch.mu,
                                    linear_stiffness(material, patch))
    sign = np.sign(alpha)
    g_max = adhesion_strain_cap(material, patch)
    return BrushResult(np.asarray(sign * force), u, np.full_like(force, g_max), ratio,
                       np.asarray(sign * moment))


def camber_force(material: LopezPamies, patch: ContactPatch, camber) -> BrushResult:
    """
    Return the camber thrust F_yg = w int_0^l min(tau(y_g/L0), mu p) dxi [N] (B7).

    y_g(xi) = xi (l - xi) sin(gamma) / (2 R) (A7); Fy follows the sign of sin(gamma). The stress
    is symmetric about the patch centre, so aligning_moment is zero. adhesion_fraction is the
    share of the patch length that adheres (not necessarily a leading-edge zone).
    """
    gamma = np.asarray(camber, dtype=float)
    if np.any(~(np.abs(gamma) < 0.5 * math.pi)):
        raise ValueError('camber must be in (-pi/2, pi/2) rad')
    mu = patch.mu
    kappa = _camber_kappa(patch, gamma)
    if patch.is_parabolic:
        force, share = _camber_integral(material, patch, kappa, 4.0 * mu * patch.peak_pressure,
                                        np.ones_like(kappa))
        lin = gim.camber_force(patch, gamma, linear_stiffness(material, patch)).force
    else:
        q = mu * patch.peak_pressure
        force, share = _camber_integral_n(material, patch, kappa, q, np.ones_like(kappa))
        lin = np.sign(gamma) * _camber_integral_n(LopezPamies.linear(material.mu0), patch,
                                                  kappa, q, np.ones_like(kappa))[0]
    force = np.sign(gamma) * force
    with np.errstate(divide='ignore', invalid='ignore'):
        ratio = np.where(lin != 0, force / lin, 1.0)
    g_max = adhesion_strain_cap(material, patch)
    return BrushResult(np.asarray(force), np.asarray(share), np.full_like(force, g_max),
                       np.asarray(ratio), np.zeros_like(force))


def _camber_kappa(patch, gamma):
    # Camber strain y_g / L0 = kappa u (1 - u).
    return patch.length ** 2 * np.abs(np.sin(gamma)) / (2.0 * patch.radius * patch.tread_thickness)


def _camber_integral(material, patch, kappa, q, u_end):
    """Return (w l int_0^{u_end} min(tau(kappa u(1-u)), q u(1-u)) du [N], adhering share)."""
    kappa, q, u_end = np.broadcast_arrays(np.asarray(kappa, float), np.asarray(q, float),
                                          np.asarray(u_end, float))
    terms = material._terms()
    alphas = [a for _, a in terms]
    if all(a >= 1.0 for a in alphas) or all(a <= 1.0 for a in alphas):
        edges, adhere_mid = _camber_crossings(material, kappa, q)
        bounds = [np.zeros_like(kappa), edges, 1.0 - edges, np.ones_like(kappa)]
    else:
        bounds = [np.full_like(kappa, k / _CAMBER_PANELS) for k in range(_CAMBER_PANELS + 1)]
        adhere_mid = None
    total = np.zeros_like(kappa)
    for a, b in zip(bounds[:-1], bounds[1:]):
        a = np.minimum(a, u_end)
        b = np.minimum(b, u_end)
        half = 0.5 * (b - a)
        u = (0.5 * (a + b))[..., None] + half[..., None] * _GL_X
        qu = u * (1.0 - u)
        stress = np.minimum(material.shear_stress(kappa[..., None] * qu), q[..., None] * qu)
        total = total + half * (stress @ _GL_W)
    force = patch.width * patch.length * total
    if adhere_mid is None:
        share = _adhering_share_dense(material, kappa, q, u_end)
    else:
        inner = np.clip(np.minimum(1.0 - edges, u_end) - edges, 0.0, None)
        outer = np.minimum(edges, u_end) + np.clip(u_end - (1.0 - edges), 0.0, None)
        share = np.where(adhere_mid, inner, outer)
    return force, share


def _camber_integral_n(material, patch, kappa, q, u_end):
    """
    Return _camber_integral's (force [N], adhering share) for the pressure family (I1).

    Camber strain kappa u (1 - u) and pressure q (1 - |2u - 1|^n), q = mu p0, no longer scale
    alike, so the patch can split into several zones: the crossings of tau and mu p on the half
    patch [0, 1/2] (the stress is symmetric about the centre) are bracketed on the scan grid and
    bisected, and each zone is integrated with the Gauss-Legendre rule. Element by element.
    """
    kappa, q, u_end = np.broadcast_arrays(np.asarray(kappa, float), np.asarray(q, float),
                                          np.asarray(u_end, float))
    force = np.empty(kappa.shape)
    share = np.empty(kappa.shape)
    for index in np.ndindex(kappa.shape):
        force[index], share[index] = _camber_zones_n(material, patch, float(kappa[index]),
                                                     float(q[index]), float(u_end[index]))
    return force, share


_HALF_GRID = 0.5 * _SCAN_GRID


def _camber_zones_n(material, patch, kappa, q, u_end):
    n = patch.pressure_exponent
    if not kappa > 0.0 or not u_end > 0.0:
        return 0.0, min(max(u_end, 0.0), 1.0) if kappa <= 0.0 else 0.0

    def excess(u):
        return material.shear_stress(kappa * u * (1.0 - u)) - q * pressure_shape(u, n)
    d = excess(_HALF_GRID)
    # At the leading edge both vanish; the sign is that of the slopes, mu0 kappa vs 2 n q.
    d[0] = material.mu0 * kappa - 2.0 * n * q
    roots = []
    for k in np.flatnonzero(np.signbit(d[:-1]) != np.signbit(d[1:])).tolist():
        lo, hi = float(_HALF_GRID[k]), float(_HALF_GRID[k + 1])
        negative_lo = d[k] < 0
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            if (float(excess(mid)) < 0) == negative_lo:
                lo = mid
            else:
                hi = mid
        roots.append(0.5 * (lo + hi))
    half = [0.0] + roots + [0.5]
    bounds = half + [1.0 - b for b in reversed(half[:-1])]
    b = np.minimum(np.asarray(bounds, dtype=float), u_end)
    mid = 0.5 * (b[:-1] + b[1:])
    width = b[1:] - b[:-1]
    adhere = (excess(mid) < 0) & (width > 0)
    force = _gauss_legendre_n(material, patch, kappa, q, b)
    return force, float(np.sum(width[adhere]))


def _gauss_legendre_n(material, patch, kappa, q, b):
    """Return w l sum over [b[i], b[i+1]] of GL(min(tau(kappa s), q shape_n)) [N]."""
    half = 0.5 * (b[1:] - b[:-1])
    u = (0.5 * (b[:-1] + b[1:]))[:, None] + half[:, None] * _GL_X
    stress = np.minimum(material.shear_stress(kappa * u * (1.0 - u)),
                        q * pressure_shape(u, patch.pressure_exponent))
    return float(patch.width * patch.length * (half @ (stress @ _GL_W)))


def _camber_crossings(material, kappa, q):
    """
    Return the edge width u1 where the camber stress meets mu p, and whether the middle adheres.

    Adhesion holds where kappa phi(kappa s) < q, s = u (1 - u) in [0, 1/4]; phi = tau/g is
    monotone here, so there is at most one crossing s* and u1 = (1 - sqrt(1 - 4 s*)) / 2.
    """
    stiff = material.is_stiffening
    with np.errstate(divide='ignore', invalid='ignore'):
        target = np.where(kappa > 0, q / kappa, np.inf)
    g_end = 0.25 * kappa
    phi_end = material.secant_modulus(g_end)
    lo = np.zeros_like(kappa)
    hi = g_end.copy()
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        below = material.secant_modulus(mid) < target
        # Stiffening: phi rises through the target; softening: it falls through it.
        rising = below if stiff else ~below
        lo = np.where(rising, mid, lo)
        hi = np.where(rising, hi, mid)
    with np.errstate(divide='ignore', invalid='ignore'):
        s_star = np.where(kappa > 0, 0.5 * (lo + hi) / kappa, 0.25)
    mu0 = material.mu0
    if stiff:
        # Edges adhere, the middle slides; all slides when even the small-strain stress is over.
        s_star = np.where(target <= mu0, 0.0, np.where(phi_end < target, 0.25, s_star))
    else:
        # Edges slide, the middle adheres.
        s_star = np.where(target >= mu0, 0.0, np.where(phi_end >= target, 0.25, s_star))
    edges = 0.5 * (1.0 - np.sqrt(np.clip(1.0 - 4.0 * s_star, 0.0, 1.0)))
    return edges, np.full(kappa.shape, not stiff)


def _adhering_share_dense(material, kappa, q, u_end, points=2001):
    u = np.linspace(0.0, 1.0, points)
    qu = u * (1.0 - u)
    stick = material.shear_stress(kappa[..., None] * qu) < q[..., None] * qu
    stick &= u <= u_end[..., None]
    return stick.mean(axis=-1)


def combined_slip(material: LopezPamies, patch: ContactPatch, slip_ratio, slip_angle,
                  camber=0.0, mu=None, strain_cap: bool = True) -> CombinedResult:
    """
    Return Fx, Fy [N], Mz [N m] for combined slip with the nonlinear law (B8, A9).

    ``slip_ratio`` signed (+ traction) [-] in [-1, 1], ``slip_angle`` signed [rad], ``camber``
    [rad]; ``mu`` [-] overrides patch.mu (scalar or broadcasting array). Strains are 2-D simple
    shear along (S_s, S_a) with I1 = 3 + g_x^2 + g_y^2, so the breakaway uses |S| and the forces
    are resolved along (S_s, S_a). Camber (simplification, as Gim's A9): its thrust is the B7
    integrand over the adhesion zone [0, xi_b] of the slip, added to Fy; the camber strain is not
    added to the slip strain in I1 or in the breakaway condition, and adds no Mz.
    linear_ratio compares |F_xy| with linear Gim of the same mu0. ``strain_cap`` False leaves
    g_max NaN on the scalar path (it costs a Newton solve whenever mu p0 changes, and a
    per-cycle caller whose load varies every cycle does not need it).
    """
    mu = patch.mu if mu is None else mu
    if type(slip_ratio) in _FLOATS and type(slip_angle) in _FLOATS and type(mu) in _FLOATS \
            and type(camber) in _FLOATS or np.ndim(slip_ratio) == 0 \
            and np.ndim(slip_angle) == 0 and np.ndim(mu) == 0 and np.ndim(camber) == 0:
        return _combined_scalar(material, patch, float(slip_ratio), float(slip_angle), float(mu),
                                float(camber), strain_cap)
    s, sa = slip_components(slip_ratio, slip_angle)
    if np.ndim(mu) == 0:
        if not (math.isfinite(mu) and mu > 0):
            raise ValueError(f'mu must be > 0, got {mu!r}')
    elif np.any(~(np.asarray(mu, dtype=float) > 0)):
        raise ValueError('mu must be > 0')
    fz, length = patch.normal_load, patch.length
    magnitude = np.hypot(s, sa)
    force, moment_y, u, ratio = _pure(material, patch, magnitude, mu,
                                      linear_stiffness(material, patch))
    with np.errstate(divide='ignore', invalid='ignore'):
        cos_t = np.where(magnitude > 0, s / magnitude, 0.0)
        sin_t = np.where(magnitude > 0, sa / magnitude, 0.0)
    fx = force * cos_t
    fy = force * sin_t
    # _pure's moment is the pure-lateral one with sin(theta) = 1; project it.
    mz = moment_y * sin_t
    gamma = np.asarray(camber, dtype=float)
    if np.any(gamma != 0):
        if np.any(~(np.abs(gamma) < 0.5 * math.pi)):
            raise ValueError('camber must be in (-pi/2, pi/2) rad')
        kappa = _camber_kappa(patch, gamma)
        if patch.is_parabolic:
            q = 4.0 * np.asarray(mu, dtype=float) * patch.peak_pressure
            fyg, _ = _camber_integral(material, patch, kappa, q, u)
        else:
            q = np.asarray(mu, dtype=float) * patch.peak_pressure
            fyg, _ = _camber_integral_n(material, patch, kappa, q, u)
        fy = fy + np.sign(gamma) * fyg
    if np.ndim(mu) == 0:
        g_max = adhesion_strain_cap(material, patch, mu)
        g_max = np.full_like(fx, g_max)
    else:
        tau = np.asarray(mu, dtype=float) * patch.peak_pressure
        g_max = np.broadcast_to(material.shear_strain(tau), fx.shape).copy()
    del length, fz
    return CombinedResult(np.asarray(fx), np.asarray(fy), np.asarray(mz),
                          np.asarray(u, dtype=float), g_max,
                          np.asarray(np.asarray(ratio, dtype=float) * np.ones_like(fx)))


@dataclass(frozen=True)
class Sensitivity:
    """
    Derivatives of the combined-slip wrench at fixed slip and patch length (tag I8).

    ``fx_mu``, ``fy_mu`` [N] and ``mz_mu`` [N m] per unit of the sliding friction mu [-];
    ``fx_fz``, ``fy_fz`` [-] and ``mz_fz`` [m] per newton of normal load Fz.
    """

    fx_mu: float
    fy_mu: float
    mz_mu: float
    fx_fz: float
    fy_fz: float
    mz_fz: float


_SENSITIVITY_FIELDS = tuple(f.name for f in fields(Sensitivity))
_new = object.__new__


def sensitivity(material: LopezPamies, patch: ContactPatch, slip_ratio: float,
                slip_angle: float, camber: float = 0.0, mu=None,
                adhesion_fraction=None) -> Sensitivity:
    """
    Return dF/dmu and dF/dFz of :func:`combined_slip` for scalar inputs (tag I8).

    The adhesion stress equals mu p at the breakaway (that is what defines it), so moving the
    breakaway changes neither force nor moment: dF/du_b = w l (tau(c u_b) - mu p(u_b)) = 0.
    Only the explicit mu Fz of the sliding part remains, and in closed form

        dFx/dmu = Fz S(u_b) cos(theta),   dFy/dmu = Fz S(u_b) sin(theta),
        dMz/dmu = Fz l m(u_b) sin(theta), dF/dFz = (mu / Fz) dF/dmu,

    with S and m the sliding shares of the pressure (A5, A8, I1) and theta the slip direction
    (B8). ``adhesion_fraction`` may pass the u_b of a result already computed. With camber the
    camber thrust's zone boundaries move with mu, so its derivatives are central differences
    of the scalar model (relative step 1e-5).
    """
    mu = patch.mu if mu is None else float(mu)
    fz = patch.normal_load
    if camber != 0.0:
        return _sensitivity_by_differences(material, patch, slip_ratio, slip_angle, camber, mu)
    s = float(slip_ratio)
    sa = math.tan(slip_angle) * (1.0 - s if s > 0 else 1.0)
    magnitude = math.hypot(s, sa)
    if magnitude < _TINY_SLIP:
        return Sensitivity(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    if adhesion_fraction is None:
        adhesion_fraction = float(breakaway(material, patch, magnitude, mu))
    u = float(adhesion_fraction)
    n = patch.pressure_exponent
    if patch.is_parabolic:
        share = 1.0 - 3.0 * u * u + 2.0 * u * u * u
        moment_share = -1.5 * (u * (1.0 - u)) ** 2
    else:
        share = _share_f(u, n)
        moment_share = _moment_share_f(u, n)
    cos_t, sin_t = s / magnitude, sa / magnitude
    fx_mu = fz * share * cos_t
    fy_mu = fz * share * sin_t
    mz_mu = fz * patch.length * moment_share * sin_t
    k = mu / fz
    # Filled at once rather than through the frozen __init__ (one per cycle; test_fast_paths).
    result = _new(Sensitivity)
    result.__dict__.update(zip(_SENSITIVITY_FIELDS,
                               (fx_mu, fy_mu, mz_mu, k * fx_mu, k * fy_mu, k * mz_mu)))
    return result


def _sensitivity_by_differences(material, patch, slip_ratio, slip_angle, camber, mu):
    def wrench(mu_, fz_):
        p = ContactPatch(fz_, patch.mu, patch.width, patch.length, patch.tread_thickness,
                         patch.radius, patch.pressure_exponent)
        r = combined_slip(material, p, slip_ratio, slip_angle, camber=camber, mu=mu_)
        return np.array([float(r.fx), float(r.fy), float(r.mz)])
    fz = patch.normal_load
    h_mu, h_fz = 1e-5 * mu, 1e-5 * fz
    d_mu = (wrench(mu + h_mu, fz) - wrench(mu - h_mu, fz)) / (2.0 * h_mu)
    d_fz = (wrench(mu, fz + h_fz) - wrench(mu, fz - h_fz)) / (2.0 * h_fz)
    return Sensitivity(*(float(v) for v in d_mu), *(float(v) for v in d_fz))


def stress_profile(material: LopezPamies, patch: ContactPatch, slip, xi) -> np.ndarray:
    """
    Return the longitudinal shear stress sigma_x(xi) [Pa] along the patch at slip S_s (B5).

    tau(S_s xi / L0) in the adhesion zone xi <= xi_b, mu p(xi) behind it; ``xi`` [m] from the
    leading edge. ``slip`` must be a scalar.
    """
    s = float(check_slip(slip))
    xi = np.asarray(xi, dtype=float)
    u_b = float(breakaway(material, patch, s))
    u = xi / patch.length
    if patch.is_parabolic:
        sliding = patch.mu * 4.0 * patch.peak_pressure * u * (1.0 - u)
    else:
        sliding = patch.mu * patch.peak_pressure * pressure_shape(u, patch.pressure_exponent)
    adhesion = material.shear_stress(s * xi / patch.tread_thickness)
    return np.where(u <= u_b, adhesion, sliding)


def combined_slip_floats(material: LopezPamies, patch: ContactPatch, slip_ratio: float,
                         slip_angle: float, camber: float = 0.0, mu: float = None,
                         strain_cap: bool = True) -> tuple[float, ...]:
    """
    Return :func:`combined_slip` of plain numbers as floats (fx, fy, mz, u_b, g_max, ratio).

    Units as in :func:`combined_slip` (Fx, Fy [N], Mz [N m], the rest [-]). It is the very
    computation combined_slip makes for scalars, without the six 0-d arrays of its result,
    which at one call per cycle cost as much as the arithmetic.
    """
    mu = patch.mu if mu is None else mu
    return _combined_floats(material, patch, float(slip_ratio), float(slip_angle), float(mu),
                            float(camber), strain_cap)


def _combined_scalar(material, patch, s, alpha, mu, camber, strain_cap=True):
    """Return combined_slip for plain numbers as the CombinedResult of 0-d arrays."""
    return CombinedResult(*map(np.asarray, _combined_floats(material, patch, s, alpha, mu,
                                                            camber, strain_cap)))


def _combined_floats(material, patch, s, alpha, mu, camber, strain_cap=True):
    """Return combined_slip for plain numbers, in float arithmetic (the node's per-cycle path)."""
    if not abs(s) <= 1.0:
        raise ValueError(f'slip_ratio must be in [-1, 1], got {s!r}')
    if not abs(alpha) < 0.5 * math.pi:
        raise ValueError(f'slip_angle must be in (-pi/2, pi/2) rad, got {alpha!r}')
    if not abs(camber) < 0.5 * math.pi:
        raise ValueError(f'camber must be in (-pi/2, pi/2) rad, got {camber!r}')
    if not (math.isfinite(mu) and mu > 0):
        raise ValueError(f'mu must be > 0, got {mu!r}')
    sa = math.tan(alpha) * (1.0 - s if s > 0 else 1.0)
    magnitude = math.hypot(s, sa)
    if not patch.is_parabolic:
        return _combined_floats_n(material, patch, s, sa, magnitude, mu, camber, strain_cap)
    fz, w, length = patch.normal_load, patch.width, patch.length
    p_m = patch.peak_pressure
    q = 4.0 * mu * p_m
    g_max = _strain_cap_cached(material, mu * p_m) if strain_cap else math.nan
    fx = fy = mz = 0.0
    u = ratio = 1.0
    if magnitude >= _TINY_SLIP:
        c = magnitude * length / patch.tread_thickness
        u = _solve_u_scalar(material, c, q)
        g = c * u
        x = g * g / 3.0
        energy = 0.0
        moment_integral = 0.0
        for m, a in material._terms():
            energy += 1.5 * m / a * math.expm1(a * math.log1p(x))
            moment_integral += m * g ** 3 / 3.0 * (
                1.0 if a == 1.0 else _hyp2f1_f(1.0 - a, 1.5, 2.5, -x))
        mu_fz = mu * fz
        force = w * length * energy / c + mu_fz * (1.0 - 3.0 * u * u + 2.0 * u ** 3)
        moment = w * length * length * (energy / (2.0 * c) - moment_integral / (c * c)) \
            - 1.5 * length * mu_fz * (u * (1.0 - u)) ** 2
        stiffness = linear_stiffness(material, patch)
        u_lin = max(0.0, 1.0 - stiffness * magnitude / (3.0 * mu_fz))
        linear = stiffness * magnitude * u_lin ** 2 \
            + mu_fz * (1.0 - 3.0 * u_lin ** 2 + 2.0 * u_lin ** 3)
        cos_t, sin_t = s / magnitude, sa / magnitude
        fx, fy, mz, ratio = force * cos_t, force * sin_t, moment * sin_t, force / linear
    if camber != 0.0:
        kappa = float(_camber_kappa(patch, camber))
        fy += math.copysign(_camber_integral_scalar(material, patch, kappa, q, u), camber)
    return fx, fy, mz, u, g_max, ratio


def _combined_scalar_n(material, patch, s, sa, magnitude, mu, camber, strain_cap=True):
    """Return _combined_floats_n as the CombinedResult of 0-d arrays."""
    return CombinedResult(*map(np.asarray, _combined_floats_n(material, patch, s, sa, magnitude,
                                                              mu, camber, strain_cap)))


def _combined_floats_n(material, patch, s, sa, magnitude, mu, camber, strain_cap=True):
    """Return combined_slip for floats and the pressure family (I1): B8 with I1's closed forms."""
    n = patch.pressure_exponent
    fz, w, length = patch.normal_load, patch.width, patch.length
    q = mu * patch.peak_pressure
    g_max = _strain_cap_cached(material, q) if strain_cap else math.nan
    fx = fy = mz = 0.0
    u = ratio = 1.0
    if magnitude >= _TINY_SLIP:
        c = magnitude * length / patch.tread_thickness
        u_lin = _linear_breakaway_f(c * material.mu0 / q, n)
        u = _solve_u_scalar_n(material, c, q, n, u_lin)
        g = c * u
        x = g * g / 3.0
        energy = 0.0
        moment_integral = 0.0
        for m, a in material._terms():
            energy += 1.5 * m / a * math.expm1(a * math.log1p(x))
            moment_integral += m * g ** 3 / 3.0 * (
                1.0 if a == 1.0 else _hyp2f1_f(1.0 - a, 1.5, 2.5, -x))
        mu_fz = mu * fz
        force = w * length * energy / c + mu_fz * _share_f(u, n)
        moment = w * length * length * (energy / (2.0 * c) - moment_integral / (c * c)) \
            + length * mu_fz * _moment_share_f(u, n)
        stiffness = linear_stiffness(material, patch)
        linear = stiffness * magnitude * u_lin ** 2 + mu_fz * _share_f(u_lin, n)
        cos_t, sin_t = s / magnitude, sa / magnitude
        fx, fy, mz, ratio = force * cos_t, force * sin_t, moment * sin_t, force / linear
    if camber != 0.0:
        kappa = float(_camber_kappa(patch, camber))
        fy += math.copysign(_camber_zones_n(material, patch, kappa, q, u)[0], camber)
    return fx, fy, mz, u, g_max, ratio


def _camber_integral_scalar(material, patch, kappa, q, u_end):
    """
    Return _camber_integral's force [N] for floats, with the same quadrature rule.

    The crossing of a monotone law comes from a float Newton; every Gauss-Legendre node of
    every segment (or of the 32 panels of a mixed law) is evaluated in one numpy call, and the
    adhering share, which the scalar combined slip does not need, is not computed.
    """
    if not kappa > 0.0:
        return 0.0      # no camber strain: tau(0) = 0 everywhere
    terms = material._terms()
    alphas = [a for _, a in terms]
    stiff = all(a >= 1.0 for a in alphas)
    if not (stiff or all(a <= 1.0 for a in alphas)):
        bounds = [min(k / _CAMBER_PANELS, u_end) for k in range(_CAMBER_PANELS + 1)]
        return _gauss_legendre_scalar(material, patch, kappa, q, bounds)
    mu0 = material.mu0
    target = q / kappa
    g_end = 0.25 * kappa
    phi_end = sum(m * (1.0 + g_end * g_end / 3.0) ** (a - 1.0) for m, a in terms)
    if stiff:
        s_star = 0.0 if target <= mu0 else 0.25 if phi_end < target else None
    else:
        s_star = 0.0 if target >= mu0 else 0.25 if phi_end >= target else None
    if s_star is None:
        s_star = _secant_root_scalar(terms, target, g_end) / kappa
    edge = 0.5 * (1.0 - math.sqrt(max(0.0, 1.0 - 4.0 * min(s_star, 0.25))))
    bounds = [min(b, u_end) for b in (0.0, edge, 1.0 - edge, 1.0)]
    return _gauss_legendre_scalar(material, patch, kappa, q, bounds)


def _gauss_legendre_scalar(material, patch, kappa, q, bounds):
    """Return w l sum over [bounds[i], bounds[i+1]] of GL(min(tau(kappa s), q s)) [N]."""
    b = np.asarray(bounds, dtype=float)
    half = 0.5 * (b[1:] - b[:-1])
    u = (0.5 * (b[:-1] + b[1:]))[:, None] + half[:, None] * _GL_X
    qu = u * (1.0 - u)
    stress = np.minimum(material.shear_stress(kappa * qu), q * qu)
    return float(patch.width * patch.length * (half @ (stress @ _GL_W)))


def _secant_root_scalar(terms, target, g_end):
    # phi(g) = target on (0, g_end), phi monotone and crossing the target there.
    lo, hi = 0.0, g_end
    rising = sum(m * (1.0 + g_end * g_end / 3.0) ** (a - 1.0) for m, a in terms) > target
    g = 0.5 * g_end
    for k in range(200):
        x1 = 1.0 + g * g / 3.0
        f = sum(m * x1 ** (a - 1.0) for m, a in terms) - target
        if (f < 0) == rising:
            lo = g
        else:
            hi = g
        df = sum(m * (a - 1.0) * (2.0 * g / 3.0) * x1 ** (a - 2.0) for m, a in terms)
        new = g - f / df if df != 0 else -1.0
        if not lo <= new <= hi or k % 5 == 4:
            new = 0.5 * (lo + hi)
        if abs(new - g) <= 1e-15 * g_end or hi - lo <= 1e-15 * g_end:
            return new
        g = new
    return g


@functools.lru_cache(maxsize=256)
def _strain_cap_cached(material, tau):
    return _shear_strain_scalar(material, tau)


# --- a block of cycles: each its own load, contact length, friction and slip --------------

def combined_slip_block(material: LopezPamies, normal_load, length, width: float,
                        tread_thickness: float, slip_ratio, slip_angle, mu,
                        pressure_exponent: float = gim.PARABOLA, camber: float = 0.0,
                        radius: float = 0.4064) -> tuple[np.ndarray, ...]:
    """
    Return (Fx, Fy [N], Mz [N m], u_b [-]) of :func:`combined_slip_floats` for a block.

    ``normal_load`` [N], ``length`` [m], ``slip_ratio`` [-], ``slip_angle`` [rad] and ``mu``
    [-] are arrays of one block of cycles (a patch per cycle); ``width``, ``tread_thickness``
    [m], the pressure exponent and ``camber`` [rad] are the tire's. The parabola runs as numpy
    over the block with the breakaway kernel the float path uses (each cycle its own
    iterates) and the float path's closed forms in the same order: equal to the per-cycle
    results within 1e-12 relative (numpy's vector functions may differ from libm's in the last
    bit). The pressure family and camber run the float path cycle by cycle. Raises ValueError
    as the float path does for any cycle.
    """
    s = np.asarray(slip_ratio, dtype=float)
    alpha = np.asarray(slip_angle, dtype=float)
    mu = np.asarray(mu, dtype=float)
    fz = np.asarray(normal_load, dtype=float)
    length = np.asarray(length, dtype=float)
    if not (np.all(np.abs(s) <= 1.0) and np.all(np.abs(alpha) < 0.5 * math.pi)
            and np.all(np.isfinite(mu) & (mu > 0))) or not abs(camber) < 0.5 * math.pi:
        bad = next(k for k in range(s.size) if not (abs(s[k]) <= 1.0
                   and abs(alpha[k]) < 0.5 * math.pi and math.isfinite(mu[k]) and mu[k] > 0))
        raise ValueError(f'cycle {bad} of the block: slip_ratio {s[bad]!r}, slip_angle '
                         f'{alpha[bad]!r}, mu {mu[bad]!r} outside the domain of the model')
    if pressure_exponent != gim.PARABOLA or camber != 0.0:
        rows = [_combined_floats(material, ContactPatch.trusted(
                    a, 1.0, width, b, tread_thickness, radius, pressure_exponent),
                    x, y, z, camber, strain_cap=False)
                for a, b, x, y, z in zip(fz.tolist(), length.tolist(), s.tolist(),
                                         alpha.tolist(), mu.tolist())]
        out = np.array(rows, dtype=float).reshape(-1, 6)
        return out[:, 0], out[:, 1], out[:, 2], out[:, 3]
    sa = np.tan(alpha) * np.where(s > 0, 1.0 - s, 1.0)
    magnitude = np.hypot(s, sa)
    moving = magnitude >= _TINY_SLIP
    p_m = 1.5 * fz / (width * length)
    q = 4.0 * mu * p_m
    c = np.where(moving, magnitude * length / tread_thickness, 0.0)
    u = _solve_u_newton(material, c, q)
    g = c * u
    x = g * g / 3.0
    energy = 0.0
    moment_integral = 0.0
    for m, a in material._terms():
        energy = energy + 1.5 * m / a * np.expm1(a * np.log1p(x))
        moment_integral = moment_integral + m * g ** 3 / 3.0 * (
            1.0 if a == 1.0 else _hyp2f1(1.0 - a, 1.5, 2.5, -x))
    mu_fz = mu * fz
    with np.errstate(divide='ignore', invalid='ignore'):
        force = width * length * energy / c + mu_fz * (1.0 - 3.0 * u * u + 2.0 * u ** 3)
        moment = width * length * length * (energy / (2.0 * c) - moment_integral / (c * c)) \
            - 1.5 * length * mu_fz * (u * (1.0 - u)) ** 2
        cos_t, sin_t = s / magnitude, sa / magnitude
    fx = np.where(moving, force * cos_t, 0.0)
    fy = np.where(moving, force * sin_t, 0.0)
    mz = np.where(moving, moment * sin_t, 0.0)
    return fx, fy, mz, np.where(moving, u, 1.0)


def slip_derivatives(material: LopezPamies, normal_load, length, width: float,
                     tread_thickness: float, slip_ratio, slip_angle, mu, adhesion_fraction,
                     pressure_exponent: float = gim.PARABOLA) -> tuple:
    """
    Return d(Fx, Fy, Mz)/d(slip ratio) and d(Fx, Fy, Mz)/d(slip angle) of the model (I8).

    Of :func:`combined_slip_floats` without camber, in closed form: floats for one cycle,
    arrays for a block. ``normal_load`` [N], ``length`` [m], ``slip_ratio`` [-],
    ``slip_angle`` [rad], ``mu`` [-] and ``adhesion_fraction`` u_b [-] (the breakaway of the
    same cycle's model run) per cycle; ``width``, ``tread_thickness`` [m] and the pressure
    exponent the tire's. The force magnitude F(S) and moment M(S) depend on the combined slip
    S = |(s, s_a)| through c = S l / L0 only: as in :func:`sensitivity`, the breakaway's move
    changes nothing (the adhesion stress is mu p there), so with g_b = c u_b, W and I the
    integrals of tau and of tau g up to g_b,

        dF/dS = (l / L0) w l (g_b tau(g_b) - W) / c^2
        dM/dS = (l / L0) w l^2 ((g_b tau(g_b) - W) / (2 c^2) - (g_b^2 tau(g_b) - 2 I) / c^3)

    and Fx = F s / S, Fy = F s_a / S, Mz = M s_a / S with s_a = tan(alpha) (1 - s) for s > 0
    (tan(alpha) otherwise) give the slip derivatives; below a combined slip of 1e-100 the
    linear limits dF/dS = F / S = K_s, dM/dS = M / S = -w l^3 mu0 / (12 L0). Returns
    (dFx/ds, dFy/ds, dMz/ds [N, N, N m], dFx/da, dFy/da, dMz/da [N/rad, N/rad, N m/rad]).
    """
    floats = isinstance(slip_ratio, _FLOATS)
    ops = _FLOAT_OPS if floats else _ARRAYS
    where = ops.where
    s, alpha, u, fz = slip_ratio, slip_angle, adhesion_fraction, normal_load
    if not floats:
        s, alpha, u, fz, length, mu = (np.asarray(v, dtype=float)
                                       for v in (s, alpha, u, fz, length, mu))
    t = ops.tan(alpha)
    ahead = s > 0.0
    sa = t * where(ahead, 1.0 - s, 1.0)
    # The forward derivative at s = 0, where s_a changes its law.
    dsa_ds = where(s >= 0.0, -t, 0.0)
    dsa_da = (1.0 + t * t) * where(ahead, 1.0 - s, 1.0)
    magnitude = ops.hypot(s, sa)
    moving = magnitude >= _TINY_SLIP
    safe = where(moving, magnitude, 1.0)
    c = safe * length / tread_thickness
    g = c * u
    x = g * g / 3.0
    energy = tau = moment_integral = 0.0
    for m, a in material._terms():
        energy = energy + 1.5 * m / a * ops.expm1(a * ops.log1p(x))
        tau = tau + m * (1.0 + x) ** (a - 1.0) * g
        moment_integral = moment_integral + m * g ** 3 / 3.0 * (
            1.0 if a == 1.0 else ops.hyp2f1(1.0 - a, 1.5, 2.5, -x))
    if pressure_exponent == gim.PARABOLA:
        share = 1.0 - 3.0 * u * u + 2.0 * u * u * u
        moment_share = -1.5 * (u * (1.0 - u)) ** 2
    else:
        share, moment_share = ops.shares(u, pressure_exponent)
    mu_fz = mu * fz
    lever = length / tread_thickness
    excess = g * tau - energy
    force = width * length * energy / c + mu_fz * share
    moment = width * length * length * (energy / (2.0 * c) - moment_integral / (c * c)) \
        + length * mu_fz * moment_share
    d_force = lever * width * length * excess / (c * c)
    d_moment = lever * width * length * length * (
        excess / (2.0 * c * c) - (g * g * tau - 2.0 * moment_integral) / (c * c * c))
    linear = material.mu0 * width * length * length / (2.0 * tread_thickness)
    linear_moment = -material.mu0 * width * length ** 3 / (12.0 * tread_thickness)
    d_force = where(moving, d_force, linear)
    d_moment = where(moving, d_moment, linear_moment)
    per_force = where(moving, force / safe, linear)
    per_moment = where(moving, moment / safe, linear_moment)
    cos_t = where(moving, s / safe, 1.0)
    sin_t = where(moving, sa / safe, 0.0)
    cross, cross_m = (d_force - per_force) * cos_t * sin_t, (d_moment - per_moment) * cos_t * sin_t
    fx_sa = cross
    fy_sa = d_force * sin_t * sin_t + per_force * cos_t * cos_t
    mz_sa = d_moment * sin_t * sin_t + per_moment * cos_t * cos_t
    fx_s = d_force * cos_t * cos_t + per_force * sin_t * sin_t
    return (fx_s + dsa_ds * fx_sa, cross + dsa_ds * fy_sa, cross_m + dsa_ds * mz_sa,
            dsa_da * fx_sa, dsa_da * fy_sa, dsa_da * mz_sa)


def sensitivity_block(normal_load, length, slip_ratio, slip_angle, mu, adhesion_fraction,
                      pressure_exponent: float = gim.PARABOLA) -> tuple[np.ndarray, ...]:
    """
    Return :func:`sensitivity`'s six derivatives as arrays for a block without camber (I8).

    (fx_mu, fy_mu [N], mz_mu [N m], fx_fz, fy_fz [-], mz_fz [m]), from each cycle's load
    [N], contact length [m], slip, friction and breakaway (the closed forms of
    :func:`sensitivity`, in its order of operations).
    """
    s = np.asarray(slip_ratio, dtype=float)
    fz = np.asarray(normal_load, dtype=float)
    mu = np.asarray(mu, dtype=float)
    u = np.asarray(adhesion_fraction, dtype=float)
    sa = np.tan(np.asarray(slip_angle, dtype=float)) * np.where(s > 0, 1.0 - s, 1.0)
    magnitude = np.hypot(s, sa)
    moving = magnitude >= _TINY_SLIP
    if pressure_exponent == gim.PARABOLA:
        share = 1.0 - 3.0 * u * u + 2.0 * u * u * u
        moment_share = -1.5 * (u * (1.0 - u)) ** 2
    else:
        n = pressure_exponent
        share = np.array([_share_f(v, n) for v in u.tolist()])
        moment_share = np.array([_moment_share_f(v, n) for v in u.tolist()])
    with np.errstate(divide='ignore', invalid='ignore'):
        cos_t, sin_t = s / magnitude, sa / magnitude
    fx_mu = np.where(moving, fz * share * cos_t, 0.0)
    fy_mu = np.where(moving, fz * share * sin_t, 0.0)
    mz_mu = np.where(moving, fz * np.asarray(length, dtype=float) * moment_share * sin_t, 0.0)
    k = mu / fz
    return fx_mu, fy_mu, mz_mu, k * fx_mu, k * fy_mu, k * mz_mu
