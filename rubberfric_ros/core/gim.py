"""
Classical brush model with linear bristles: Gim's analytical closed forms (A1-A9).

Source: G. Gim and P. E. Nikravesh, Int. J. Vehicle Design 11(6) (1990), 12(1), 12(2) (1991);
physics.md A1 (slip), A2 (pressure), A3 (stiffness), A4 (breakaway), A5/A6 (forces), A7 (camber),
A8 (aligning moment), A9 (combined slip, friction circle and ellipse). The contact-patch and
result types here are shared with the modified brush model in :mod:`.brush`.
"""

from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np


@dataclass(frozen=True)
class ContactPatch:
    """Contact-patch geometry, load and sliding friction (SI units)."""

    normal_load: float          # Fz [N]
    mu: float                   # sliding friction coefficient [-]
    width: float                # w [m]
    length: float               # l [m]
    tread_thickness: float      # L0 [m]
    radius: float = 0.4064      # R [m], used for camber only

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

    @property
    def peak_pressure(self) -> float:
        """Return p_m = 3 Fz / (2 w l) [Pa], the peak of the parabolic pressure (A2)."""
        return 1.5 * self.normal_load / (self.width * self.length)

    def with_mu(self, mu) -> 'ContactPatch':
        """Return a copy with another sliding friction coefficient ``mu`` [-]."""
        return ContactPatch(self.normal_load, float(mu), self.width, self.length,
                            self.tread_thickness, self.radius)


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


def adhesion_fraction(stiffness, slip, normal_load, mu) -> np.ndarray:
    """Return u_b = max(0, 1 - K |S| / (3 mu Fz)) [-] (A4); K [N], Fz [N]."""
    return np.maximum(0.0, 1.0 - stiffness * np.abs(slip) / (3.0 * mu * normal_load))


def _sliding_share(u):
    return 1.0 - 3.0 * u ** 2 + 2.0 * u ** 3


def _result(force, u, moment) -> BrushResult:
    force = np.asarray(force, dtype=float)
    return BrushResult(force, np.asarray(u, dtype=float), np.full_like(force, np.nan),
                       np.ones_like(force), np.asarray(moment, dtype=float))


def longitudinal_force(patch: ContactPatch, slip, longitudinal_stiffness) -> BrushResult:
    """Return Gim's Fx [N] for slip S_s in [0, 1] and stiffness K_s [N] (A4, A5)."""
    s = check_slip(slip)
    u = adhesion_fraction(longitudinal_stiffness, s, patch.normal_load, patch.mu)
    fx = longitudinal_stiffness * s * u ** 2 + patch.mu * patch.normal_load * _sliding_share(u)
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
    u = adhesion_fraction(k_a, sa, fz, mu)
    fy = k_a * sa * u ** 2 + mu * fz * _sliding_share(u)
    fy = np.where(sa > 0, fy, 0.0)
    mz = (k_a * sa * length / 6.0) * u ** 2 * (3.0 - 4.0 * u) \
        - 1.5 * mu * fz * length * u ** 2 * (1.0 - u) ** 2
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
    fz, length = patch.normal_load, patch.length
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
    u = np.maximum(0.0, 1.0 - sn)
    with np.errstate(divide='ignore', invalid='ignore'):
        cos_t = np.where(norm > 0, ks / norm, 0.0)
        sin_t = np.where(norm > 0, ka / norm, 0.0)
    share = _sliding_share(u)
    fx = ks * u ** 2 + mu_x * fz * cos_t * share
    fy = ka * u ** 2 + mu_y * fz * sin_t * share
    mz = (ka * length / 6.0) * u ** 2 * (3.0 - 4.0 * u) \
        - 1.5 * mu_y * fz * length * u ** 2 * (1.0 - u) ** 2 * sin_t
    k_g = camber_stiffness(cornering_stiffness, length, patch.radius)
    fyg = k_g * np.sin(gamma) * u ** 2 * (3.0 - 2.0 * u)
    fx = np.sign(s) * fx
    fy = np.sign(sa) * fy + fyg
    mz = np.sign(sa) * mz
    ones = np.ones_like(fx)
    return CombinedResult(fx, fy, mz, u * ones, np.full_like(fx, np.nan), ones)
