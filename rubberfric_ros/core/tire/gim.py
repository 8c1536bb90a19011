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
Classical brush model with linear bristles: Gim's analytical closed forms (A1-A9).

Source: G. Gim and P. E. Nikravesh, Int. J. Vehicle Design 11(6) (1990), 12(1), 12(2) (1991);
docs/models.md A1 (slip), A2 (pressure), A3 (stiffness), A4 (breakaway), A5/A6 (forces),
A7 (camber), A8 (aligning moment), A9 (combined slip, friction circle and ellipse). The
contact-patch and result types here are shared with the modified brush model in :mod:`.brush`.

Pressure family (I1): ``p(u) = p0 (1 - |2u - 1|^n)``, ``u = xi / l``, normalised to Fz, so
``p0 = Fz (n + 1) / (n w l)``; ``n = 2`` is the parabola of A2 and keeps its closed forms
exactly (the code branches on it). For any ``n`` the sliding part of the force and of the
moment have closed forms in the breakaway ``u_b`` (:func:`sliding_share`,
:func:`sliding_moment_share`); the breakaway of a linear bristle has one for ``n = 2`` only
(:func:`linear_breakaway` solves it otherwise).
"""

from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np

# The exponent of the parabola (A2): every closed form of the thesis holds for it.
PARABOLA = 2.0
# Range of the pressure exponent n: 1 is the triangle, large n a flat top with steep edges.
MIN_PRESSURE_EXPONENT = 1.0
MAX_PRESSURE_EXPONENT = 50.0


@dataclass(frozen=True)
class ContactPatch:
    """Contact-patch geometry, load, sliding friction and pressure shape (SI units)."""

    normal_load: float          # Fz [N]
    mu: float                   # sliding friction coefficient [-]
    width: float                # w [m]
    length: float               # l [m]
    tread_thickness: float      # L0 [m]
    radius: float = 0.4064      # R [m], used for camber only
    pressure_exponent: float = PARABOLA   # n of p(u) = p0 (1 - |2u - 1|^n) [-] (I1)

    def __post_init__(self) -> None:
        for name, low, high in (('normal_load', 0.0, 1e7), ('mu', 0.0, 100.0),
                                ('width', 0.0, 10.0), ('length', 0.0, 10.0),
                                ('tread_thickness', 0.0, 1.0), ('radius', 0.0, 100.0)):
            value = getattr(self, name)
            try:
                ok = math.isfinite(value) and low < value <= high
            except TypeError:
                ok = False
            if not ok:
                raise ValueError(f'{name} must be in ({low:g}, {high:g}], got {value!r}')
        n = self.pressure_exponent
        try:
            ok = MIN_PRESSURE_EXPONENT <= n <= MAX_PRESSURE_EXPONENT
        except TypeError:
            ok = False
        if not ok:
            raise ValueError(f'pressure_exponent must be in [{MIN_PRESSURE_EXPONENT:g}, '
                             f'{MAX_PRESSURE_EXPONENT:g}], got {n!r}')

    @property
    def is_parabolic(self) -> bool:
        """Return True for the parabolic pressure of A2 (n = 2), where every closed form holds."""
        return self.pressure_exponent == PARABOLA

    @property
    def peak_pressure(self) -> float:
        """
        Return the peak pressure p0 = Fz (n + 1) / (n w l) [Pa] at the patch centre (A2, I1).

        For the parabola (n = 2) this is p_m = 3 Fz / (2 w l).
        """
        if self.pressure_exponent == PARABOLA:
            return 1.5 * self.normal_load / (self.width * self.length)
        n = self.pressure_exponent
        return self.normal_load * (n + 1.0) / (n * self.width * self.length)

    def pressure(self, xi) -> np.ndarray:
        """Return the contact pressure p(xi) [Pa] at ``xi`` [m] from the leading edge (I1)."""
        u = np.asarray(xi, dtype=float) / self.length
        return self.peak_pressure * pressure_shape(u, self.pressure_exponent)

    @classmethod
    def trusted(cls, normal_load: float, mu: float, width: float, length: float,
                tread_thickness: float, radius: float,
                pressure_exponent: float) -> 'ContactPatch':
        """
        Return a patch from values the caller has already checked, without checking them.

        For a per-cycle caller whose load and length change every cycle (the checks cost about
        as much as a third of the force computation); anything else uses the constructor.
        """
        patch = object.__new__(cls)
        for name, value in (('normal_load', normal_load), ('mu', mu), ('width', width),
                            ('length', length), ('tread_thickness', tread_thickness),
                            ('radius', radius), ('pressure_exponent', pressure_exponent)):
            object.__setattr__(patch, name, value)
        return patch


def pressure_shape(u, n=PARABOLA, tilt=0.0) -> np.ndarray:
    """
    Return p / p0 = (1 - |2u - 1|^n)(1 + k (1 - 2u)) [-] at ``u = xi / l`` (0 outside [0, 1]).

    ``tilt`` k [-], ``|k| < 1``: the forward lean of I15 (u = 0 is the leading edge, so k > 0
    moves the centroid forward, by ``k (n + 1) / (6 (n + 3))`` of l); k = 0 is the symmetric
    family of I1, and for n = 2 that is 4 u (1 - u), the parabola of A2. The tilt factor is
    odd about u = 1/2, so the integral, and with it p0, does not depend on k.
    """
    u = np.asarray(u, dtype=float)
    inside = (u >= 0.0) & (u <= 1.0)
    v = np.abs(2.0 * np.clip(u, 0.0, 1.0) - 1.0)
    # -expm1(n log v) keeps the digits of 1 - v^n near the edges, where v -> 1.
    with np.errstate(divide='ignore'):
        shape = -np.expm1(n * np.log(v))
    if tilt != 0.0:
        shape = shape * (1.0 + tilt * (1.0 - 2.0 * np.clip(u, 0.0, 1.0)))
    return np.where(inside, shape, 0.0)


def pressure_centroid_lead(n=PARABOLA, tilt=0.0) -> float:
    """
    Return the lead of the centroid of :func:`pressure_shape` over the patch centre [l] (I15).

    ``k (n + 1) / (6 (n + 3))``: twice k times the variance of u under the symmetric shape,
    ``(n + 1) / (12 (n + 3))``.
    """
    return float(tilt) * (n + 1.0) / (6.0 * (n + 3.0))


def sliding_share(u, n=PARABOLA) -> np.ndarray:
    """
    Return the share of Fz carried behind ``u`` [-]: (n + 1)/n int_u^1 (1 - |2t - 1|^n) dt (I1).

    Closed form with v = |2u - 1|: 1/2 + sign(1 - 2u) ((n + 1) v - v^(n + 1)) / (2 n); for
    n = 2 it is 1 - 3 u^2 + 2 u^3, the sliding share of A5.
    """
    u = np.asarray(u, dtype=float)
    if n == PARABOLA:
        return 1.0 - 3.0 * u * u + 2.0 * u * u * u
    return _sliding_share_n(u, n)


def _sliding_share_n(u, n):
    v = np.abs(2.0 * u - 1.0)
    odd = ((n + 1.0) * v - v ** (n + 1.0)) / (2.0 * n)
    return 0.5 + np.where(u <= 0.5, odd, -odd)


def sliding_moment_share(u, n=PARABOLA) -> np.ndarray:
    """
    Return m(u) [-] such that the sliding zone behind ``u`` gives Mz = mu Fz l m(u) (I1).

    The lever is (l/2 - xi) (A8): m(u) = (n + 1)/n int_u^1 (1 - |2t - 1|^n)(1/2 - t) dt
    = -((n + 1)/(4 n)) ((1 - v^2)/2 - (1 - v^(n + 2))/(n + 2)), v = |2u - 1|; for n = 2 it is
    -(3/2) u^2 (1 - u)^2, the sliding term of A8.
    """
    u = np.asarray(u, dtype=float)
    if n == PARABOLA:
        return -1.5 * (u * (1.0 - u)) ** 2
    return _sliding_moment_share_n(u, n)


def _sliding_moment_share_n(u, n):
    v = np.abs(2.0 * u - 1.0)
    with np.errstate(divide='ignore'):
        lv = np.log(v)
    # 1 - v^k as -expm1(k log v): the moment vanishes at both edges without cancellation.
    inner = -0.5 * np.expm1(2.0 * lv) + np.expm1((n + 2.0) * lv) / (n + 2.0)
    return -(n + 1.0) / (4.0 * n) * inner


def pressure_ratio(u, n=PARABOLA) -> np.ndarray:
    """
    Return r(u) = (1 - |2u - 1|^n) / u [-] (pressure over u; 2n at u = 0) (I1).

    The breakaway of a bristle whose stress grows as a u is where a = mu p0 r(u); r falls
    monotonically from 2n at the leading edge to 0 at the trailing edge (the shape is concave
    for n >= 1). For n = 2, r = 4 (1 - u).
    """
    u = np.asarray(u, dtype=float)
    if n == PARABOLA:
        return 4.0 * (1.0 - u)
    return _pressure_ratio_n(u, n)


def _pressure_ratio_n(u, n):
    with np.errstate(divide='ignore', invalid='ignore'):
        r = pressure_shape(u, n) / u
        # Near the leading edge 1 - (1 - 2u)^n over u, without cancellation.
        near = -np.expm1(n * np.log1p(-2.0 * np.minimum(u, 0.25))) / u
    r = np.where(u < 0.25, near, r)
    return np.where(u > 0.0, r, 2.0 * n)


def linear_breakaway(t, n=PARABOLA) -> np.ndarray:
    """
    Return the breakaway u_b [-] of a linear bristle: the root of r(u) = t, 0 when t >= 2n (A4).

    ``t`` [-] is the bristle stress slope over mu p0 (``t = 2 n K S / ((n + 1) mu Fz)`` in Gim's
    terms). For n = 2 this is the closed form u_b = 1 - t/4 of A4; for other n there is none
    (I1) and the root is found by safeguarded Newton on the concave f(u) = shape(u) - t u.
    """
    t = np.asarray(t, dtype=float)
    if n == PARABOLA:
        return np.clip(1.0 - 0.25 * t, 0.0, 1.0)
    return _linear_breakaway_n(t, n)


def _linear_breakaway_n(t, n):
    slides = t >= 2.0 * n
    lo = np.zeros_like(t)
    hi = np.ones_like(t)
    u = np.clip(1.0 - t / (2.0 * n), 0.0, 1.0)
    for _ in range(200):
        v = np.abs(2.0 * u - 1.0)
        f = pressure_shape(u, n) - t * u
        df = 2.0 * n * np.where(u < 0.5, 1.0, -1.0) * v ** (n - 1.0) - t
        # f > 0 between 0 and the root (concave, f(0) = 0, f'(0) = 2n - t > 0).
        lo = np.where(f > 0, u, lo)
        hi = np.where(f > 0, hi, u)
        with np.errstate(divide='ignore', invalid='ignore'):
            new = u - f / df
        new = np.where((new >= lo) & (new <= hi), new, 0.5 * (lo + hi))
        step = np.abs(new - u)
        u = new
        if np.all((step <= 1e-15) | (hi - lo <= 1e-15)):
            break
    return np.where(slides, 0.0, np.where(t > 0, u, 1.0))


@dataclass(frozen=True)
class BrushResult:
    """Pure-slip result; arrays broadcast like the slip input."""

    force: np.ndarray              # [N], signed like the slip
    adhesion_fraction: np.ndarray  # u_b = xi_b / l [-]
    g_max: np.ndarray              # strain cap tau^-1(mu p_m) [-]; NaN for the linear model
    linear_ratio: np.ndarray       # force / force of linear Gim with the same mu0 [-]
    aligning_moment: np.ndarray    # Mz [N m] (zero where not defined: longitudinal, camber)


@dataclass(frozen=True)
class CombinedResult:
    """Combined-slip result; arrays broadcast like the inputs."""

    fx: np.ndarray                 # [N]
    fy: np.ndarray                 # [N]
    mz: np.ndarray                 # [N m]
    adhesion_fraction: np.ndarray  # [-]
    g_max: np.ndarray              # [-]
    linear_ratio: np.ndarray       # |F_xy| / |F_xy of linear Gim| [-]


def stiffness_to_bristle(stiffness, width, length) -> np.ndarray:
    """Return the bristle stiffness per area k = 2 K / (w l^2) [Pa/m] from K [N] (A3)."""
    return 2.0 * np.asarray(stiffness, dtype=float) / (width * length ** 2)


def bristle_to_stiffness(bristle_stiffness, width, length) -> np.ndarray:
    """Return the slip stiffness K = k w l^2 / 2 [N] from k [Pa/m] (A3)."""
    return 0.5 * np.asarray(bristle_stiffness, dtype=float) * width * length ** 2


def slip_ratio_from_speeds(vx, vc) -> np.ndarray:
    """
    Return the signed slip ratio [-] (+ traction) from wheel-centre and tread speeds [m/s] (A1).

    S_s = |V_x - V_c| / max(V_x, V_c), signed like V_c - V_x; 0 where both speeds are 0.
    """
    vx = np.asarray(vx, dtype=float)
    vc = np.asarray(vc, dtype=float)
    top = np.maximum(vx, vc)
    with np.errstate(divide='ignore', invalid='ignore'):
        s = np.where(top > 0, (vc - vx) / top, 0.0)
    return s


def slip_components(slip_ratio, slip_angle) -> tuple[np.ndarray, np.ndarray]:
    """
    Return (S_s, S_a), signed, from the slip ratio [-] (+ traction) and slip angle [rad] (A1).

    S_a = tan(alpha) in braking or free rolling, (1 - S_s) tan(alpha) in traction; S_s keeps the
    sign of the slip ratio and S_a the sign of alpha.
    """
    s = np.asarray(slip_ratio, dtype=float)
    alpha = np.asarray(slip_angle, dtype=float)
    if np.any(~(np.abs(s) <= 1.0)):
        raise ValueError(f'slip_ratio must be in [-1, 1], got {_worst(s, 1.0)}')
    if np.any(~(np.abs(alpha) < 0.5 * math.pi)):
        raise ValueError(f'slip_angle must be in (-pi/2, pi/2) rad, got {_worst(alpha, 1.5)}')
    sa = np.tan(alpha) * np.where(s > 0, 1.0 - s, 1.0)
    return s, sa


def _worst(values, limit):
    flat = np.atleast_1d(values).ravel()
    bad = flat[~(np.abs(flat) <= limit)]
    return bad[0] if bad.size else flat[0]


def check_slip(slip) -> np.ndarray:
    """Return ``slip`` [-] as an array; raise ValueError outside [0, 1]."""
    s = np.asarray(slip, dtype=float)
    # min/max are NaN if any value is, so NaN fails the test too.
    if s.size and not (s.min() >= 0 and s.max() <= 1):
        bad = np.atleast_1d(s)[~((np.atleast_1d(s) >= 0) & (np.atleast_1d(s) <= 1))][0]
        raise ValueError(f'slip must be in [0, 1], got {bad!r}')
    return s


def _check_angle(name, angle) -> np.ndarray:
    a = np.asarray(angle, dtype=float)
    if np.any(~(np.abs(a) < 0.5 * math.pi)):
        raise ValueError(f'{name} must be in (-pi/2, pi/2) rad, got {_worst(a, 1.5)!r}')
    return a


def adhesion_fraction(stiffness, slip, normal_load, mu, pressure_exponent=PARABOLA) -> np.ndarray:
    """
    Return the breakaway u_b [-] of a linear bristle; K [N], Fz [N] (A4, I1).

    Parabola: u_b = max(0, 1 - K |S| / (3 mu Fz)); other exponents: :func:`linear_breakaway`
    with t = 2 n K |S| / ((n + 1) mu Fz).
    """
    n = pressure_exponent
    if n == PARABOLA:
        return np.maximum(0.0, 1.0 - stiffness * np.abs(slip) / (3.0 * mu * normal_load))
    t = 2.0 * n * stiffness * np.abs(slip) / ((n + 1.0) * mu * normal_load)
    return linear_breakaway(t, n)


def _sliding_share(u):
    return 1.0 - 3.0 * u ** 2 + 2.0 * u ** 3


def _no_camber_off_parabola(patch, camber) -> None:
    if not patch.is_parabolic and np.any(np.asarray(camber, dtype=float) != 0):
        raise ValueError('Gim camber (A7) needs the parabolic pressure (pressure_exponent 2); '
                         'use brush.camber_force with LopezPamies.linear for other exponents')


def _result(force, u, moment) -> BrushResult:
    force = np.asarray(force, dtype=float)
    return BrushResult(force, np.asarray(u, dtype=float), np.full_like(force, np.nan),
                       np.ones_like(force), np.asarray(moment, dtype=float))


def longitudinal_force(patch: ContactPatch, slip, longitudinal_stiffness) -> BrushResult:
    """Return Gim's Fx [N] for slip S_s in [0, 1] and stiffness K_s [N] (A4, A5)."""
    s = check_slip(slip)
    n = patch.pressure_exponent
    u = adhesion_fraction(longitudinal_stiffness, s, patch.normal_load, patch.mu, n)
    share = _sliding_share(u) if n == PARABOLA else sliding_share(u, n)
    fx = longitudinal_stiffness * s * u ** 2 + patch.mu * patch.normal_load * share
    fx = np.where(s > 0, fx, 0.0)
    return _result(fx, u, np.zeros_like(fx))


def lateral_force(patch: ContactPatch, slip_angle, cornering_stiffness) -> BrushResult:
    """
    Return Gim's Fy [N] and Mz [N m] for a signed slip angle [rad], K_a [N] (A6, A8).

    Free rolling: S_a = |tan alpha|; Fy has the sign of alpha, Mz < 0 at small alpha > 0.
    """
    alpha = _check_angle('slip_angle', slip_angle)
    sa = np.abs(np.tan(alpha))
    return _lateral(patch, sa, np.sign(alpha), cornering_stiffness)


def _lateral(patch, sa, sign, k_a) -> BrushResult:
    fz, mu, length = patch.normal_load, patch.mu, patch.length
    n = patch.pressure_exponent
    u = adhesion_fraction(k_a, sa, fz, mu, n)
    if n == PARABOLA:
        fy = k_a * sa * u ** 2 + mu * fz * _sliding_share(u)
        slide_mz = -1.5 * mu * fz * length * u ** 2 * (1.0 - u) ** 2
    else:
        fy = k_a * sa * u ** 2 + mu * fz * sliding_share(u, n)
        slide_mz = mu * fz * length * sliding_moment_share(u, n)
    fy = np.where(sa > 0, fy, 0.0)
    mz = (k_a * sa * length / 6.0) * u ** 2 * (3.0 - 4.0 * u) + slide_mz
    mz = np.where(sa > 0, mz, 0.0)
    return _result(sign * fy, u, sign * mz)


def camber_stiffness(cornering_stiffness, length, radius) -> np.ndarray:
    """Return K_g = K_a l / (6 R) [N] (A7)."""
    return np.asarray(cornering_stiffness, dtype=float) * length / (6.0 * radius)


def camber_force(patch: ContactPatch, camber, cornering_stiffness) -> BrushResult:
    """
    Return Gim's camber thrust F_yg = K_g sin(gamma) [N] for camber ``camber`` [rad] (A7).

    Bristle stress and pressure both scale as xi (l - xi), so the whole patch either adheres or
    (when k_y y_g > mu p everywhere) slides, giving mu Fz.
    """
    gamma = _check_angle('camber', camber)
    _no_camber_off_parabola(patch, gamma)
    k_g = camber_stiffness(cornering_stiffness, patch.length, patch.radius)
    stick = k_g * np.abs(np.sin(gamma))
    slide = patch.mu * patch.normal_load
    force = np.sign(gamma) * np.minimum(stick, slide)
    u = np.where(stick <= slide, 1.0, 0.0)
    return _result(force, u, np.zeros_like(force))


def combined_slip(patch: ContactPatch, slip_ratio, slip_angle, longitudinal_stiffness,
                  cornering_stiffness, camber=0.0, mu=None, mu_x=None,
                  mu_y=None) -> CombinedResult:
    """
    Return Gim's combined-slip Fx, Fy [N], Mz [N m] (A9, friction circle or ellipse).

    ``slip_ratio`` signed (+ traction) [-], ``slip_angle`` signed [rad], ``camber`` [rad];
    ``mu`` overrides patch.mu; ``mu_x``/``mu_y`` (both or neither) select the friction ellipse.
    The camber thrust K_g sin(gamma) u_b^2 (3 - 2 u_b) is added to Fy (A9).
    """
    s, sa = slip_components(slip_ratio, slip_angle)
    gamma = _check_angle('camber', camber)
    _no_camber_off_parabola(patch, gamma)
    fz, length = patch.normal_load, patch.length
    n = patch.pressure_exponent
    mu = patch.mu if mu is None else mu
    if (mu_x is None) != (mu_y is None):
        raise ValueError('give both mu_x and mu_y for the friction ellipse, or neither')
    mu_x = mu if mu_x is None else mu_x
    mu_y = mu if mu_y is None else mu_y
    mu_x, mu_y = np.asarray(mu_x, dtype=float), np.asarray(mu_y, dtype=float)
    if np.any(~(mu_x > 0)) or np.any(~(mu_y > 0)):
        raise ValueError('friction coefficients must be > 0')
    ks = longitudinal_stiffness * np.abs(s)
    ka = cornering_stiffness * np.abs(sa)
    norm = np.hypot(ks, ka)
    sn = np.hypot(ks / (3.0 * mu_x * fz), ka / (3.0 * mu_y * fz))
    if n == PARABOLA:
        u = np.maximum(0.0, 1.0 - sn)
    else:
        # sn = K S / (3 mu Fz), so t = 2 n K S / ((n + 1) mu Fz) = 6 n sn / (n + 1) (I1).
        u = linear_breakaway(sn * (6.0 * n / (n + 1.0)), n)
    with np.errstate(divide='ignore', invalid='ignore'):
        cos_t = np.where(norm > 0, ks / norm, 0.0)
        sin_t = np.where(norm > 0, ka / norm, 0.0)
    share = _sliding_share(u) if n == PARABOLA else sliding_share(u, n)
    fx = ks * u ** 2 + mu_x * fz * cos_t * share
    fy = ka * u ** 2 + mu_y * fz * sin_t * share
    if n == PARABOLA:
        mz = (ka * length / 6.0) * u ** 2 * (3.0 - 4.0 * u) \
            - 1.5 * mu_y * fz * length * u ** 2 * (1.0 - u) ** 2 * sin_t
    else:
        mz = (ka * length / 6.0) * u ** 2 * (3.0 - 4.0 * u) \
            + mu_y * fz * length * sliding_moment_share(u, n) * sin_t
    k_g = camber_stiffness(cornering_stiffness, length, patch.radius)
    fyg = k_g * np.sin(gamma) * u ** 2 * (3.0 - 2.0 * u)
    fx = np.sign(s) * fx
    fy = np.sign(sa) * fy + fyg
    mz = np.sign(sa) * mz
    ones = np.ones_like(fx)
    return CombinedResult(fx, fy, mz, u * ones, np.full_like(fx, np.nan), ones)
