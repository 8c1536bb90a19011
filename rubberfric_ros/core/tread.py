"""
Tread-deformation profile -> shear stress, tread forces and a friction estimate.

One pass of a piezo-instrumented tread element gives its shear deformation ``d(xi)`` [m] at
samples ``xi_i = x_start + i * x_increment`` from the leading edge. With the tread
thickness ``L0`` the shear strain is ``g = d / L0`` (B4) and the stress follows the material's
2-D simple-shear law (B8): ``tau_{x,y} = 2 W'(3 + g_x^2 + g_y^2) g_{x,y}``. The forces
integrate the stress over the measured profile with the trapezoid rule::

    Fx = w int tau_x dxi,   Fy = w int tau_y dxi,   Mz = w int (l/2 - xi) tau_y dxi

Friction: in the sliding zone the stress is ``mu p(xi)`` along the slip direction, with the
parabolic pressure of A2, ``p = 4 p_m (xi/l)(1 - xi/l)``, ``p_m = 3 Fz / (2 w l)``; in the
adhesion zone the strain grows linearly from the leading edge (``g = S xi / L0``). Both regimes
are fitted to the measured components, residuals in units of the strain noise (the stress
residuals of the sliding fit through the shear law's tangent), so noise weighs the same in both:
adhesion ``g_c = a_c xi`` on the samples before a breakpoint, sliding ``tau_c = m_c p`` behind
it, ``mu = |m|`` (the direction of ``m`` is the slip direction, taken from the data). The
profile is split at the breakpoint of least chi^2. It has a sliding part only when the chi^2
improvement over adhesion everywhere passes a test at the nominal false-alarm rate
:data:`FALSE_ALARM_RATE` (chi^2 with known noise, F with the noise estimated from the residuals;
Bonferroni-corrected for the choice of breakpoint), the sliding zone holds at least
:data:`MIN_SLIDING_SAMPLES` samples and ``mu`` is :data:`MU_SIGNIFICANCE` standard deviations
above 0. Otherwise the profile is LOW_EXCITATION: ``mu`` is not observable. The variance of
``mu`` comes from the noise (``variance`` [m^2]) or, when the noise is unknown, from the residuals
of the sliding fit.
"""

from __future__ import annotations

from dataclasses import dataclass, field
import enum
import functools
import math
from typing import Optional, Protocol

import numpy as np
from scipy import special

__all__ = ['TreadProfile', 'TreadStatus', 'ProfileResult', 'ShearMaterial', 'validate_profile',
           'analyse_profile', 'MIN_SLIDING_SAMPLES']

# A sliding zone needs enough samples to tell the parabola of mu p from the adhesion line.
MIN_SLIDING_SAMPLES = 3
# Nominal rate at which a profile without a sliding zone (pure noise) is reported as sliding:
# the significance level of the adhesion-versus-sliding test, Bonferroni-corrected over the
# candidate breakpoints (see _critical_value).
FALSE_ALARM_RATE = 1e-3
# A sliding zone's mu must also exceed this many of its standard deviations.
MU_SIGNIFICANCE = 3.0


class ShearMaterial(Protocol):
    """What the tread inversion needs from a hyperelastic law (LopezPamies satisfies it)."""

    def energy_derivative(self, i1: np.ndarray) -> np.ndarray:
        """Return W'(I1) [Pa]."""

    def shear_tangent(self, g: np.ndarray) -> np.ndarray:
        """Return d tau / d g [Pa]."""


class TreadStatus(enum.IntEnum):
    """Outcome of one profile; values match FrictionEstimate's STATUS_ constants."""

    OK = 0
    INVALID_INPUT = 3
    LOW_EXCITATION = 4


@dataclass(frozen=True)
class TreadProfile:
    """
    One contact-patch pass (the fields of TreadDeformation, SI units).

    ``contact_length`` [m] (0 = unknown), ``x_start`` [m from the leading edge],
    ``x_increment`` [m], ``longitudinal`` and ``lateral`` deformation [m] (lateral empty for a
    one-axis sensor), ``variance`` [m^2] of each sample (0 = unknown).
    """

    contact_length: float
    x_start: float
    x_increment: float
    longitudinal: np.ndarray
    lateral: np.ndarray = field(default_factory=lambda: np.zeros(0))
    variance: float = 0.0


@dataclass(frozen=True)
class ProfileResult:
    """
    Result of one profile.

    ``fx``, ``fy`` [N], ``mz`` [N m] are None when the profile is invalid; ``mu`` and
    ``mu_variance`` are NaN unless ``status`` is OK. ``breakaway`` [m] is the start of the sliding
    zone (NaN when none), ``sliding_samples`` its number of samples, ``contact_length`` [m] the
    patch length used, ``reason`` explains an INVALID_INPUT or LOW_EXCITATION status.
    """

    status: TreadStatus
    fx: Optional[float]
    fy: Optional[float]
    mz: Optional[float]
    mu: float
    mu_variance: float
    breakaway: float
    sliding_samples: int
    contact_length: float
    reason: str = ''


def validate_profile(profile: TreadProfile, default_length: float) -> Optional[str]:
    """Return why ``profile`` cannot be used (None when it can); lengths in [m]."""
    lon = np.asarray(profile.longitudinal, dtype=float)
    lat = np.asarray(profile.lateral, dtype=float)
    scalars = {'contact_length': profile.contact_length, 'x_start': profile.x_start,
               'x_increment': profile.x_increment, 'variance': profile.variance}
    for name, value in scalars.items():
        if not math.isfinite(value):
            return f'{name} is not finite ({value!r})'
    if lon.ndim != 1 or lon.size < 2:
        return f'longitudinal needs at least 2 samples, got {lon.size}'
    if lat.size not in (0, lon.size):
        return f'lateral has {lat.size} samples, longitudinal {lon.size} (must match or be empty)'
    if not np.all(np.isfinite(lon)) or not np.all(np.isfinite(lat)):
        return 'deformation samples are not all finite'
    if profile.x_increment <= 0.0:
        return f'x_increment must be > 0 m, got {profile.x_increment!r}'
    if profile.x_start < 0.0:
        return f'x_start must be >= 0 m, got {profile.x_start!r}'
    if profile.contact_length < 0.0:
        return f'contact_length must be >= 0 m (0 = unknown), got {profile.contact_length!r}'
    if profile.variance < 0.0:
        return f'variance must be >= 0 m^2 (0 = unknown), got {profile.variance!r}'
    length = profile.contact_length if profile.contact_length > 0.0 else default_length
    last = profile.x_start + (lon.size - 1) * profile.x_increment
    # Samples past the trailing edge (beyond rounding) mean the length or spacing is wrong.
    if last > length * (1.0 + 1e-6) + 1e-9:
        return f'profile reaches {last:g} m, beyond the contact length {length:g} m'
    return None


def _trapezoid(y: np.ndarray, dx: float) -> float:
    return float(dx * (np.sum(y) - 0.5 * (y[0] + y[-1])))


def analyse_profile(material: ShearMaterial, profile: TreadProfile, tread_thickness: float,
                    width: float, normal_load: float, default_length: float) -> ProfileResult:
    """
    Return the forces and friction estimate of one profile.

    ``tread_thickness`` L0 [m], ``width`` w [m], ``normal_load`` Fz [N]; ``default_length`` [m]
    is the patch length used when the profile's ``contact_length`` is 0 (unknown).
    """
    reason = validate_profile(profile, default_length)
    length = profile.contact_length if profile.contact_length > 0.0 else default_length
    if reason is not None:
        return ProfileResult(TreadStatus.INVALID_INPUT, None, None, None, math.nan, math.nan,
                             math.nan, 0, float(length), reason)
    lon = np.asarray(profile.longitudinal, dtype=float)
    lat = np.asarray(profile.lateral, dtype=float)
    if lat.size == 0:
        lat = np.zeros_like(lon)
    xi = profile.x_start + profile.x_increment * np.arange(lon.size)
    gx = lon / tread_thickness
    gy = lat / tread_thickness
    secant = 2.0 * material.energy_derivative(3.0 + gx ** 2 + gy ** 2)
    tau_x = secant * gx
    tau_y = secant * gy
    dx = profile.x_increment
    fx = width * _trapezoid(tau_x, dx)
    fy = width * _trapezoid(tau_y, dx)
    mz = width * _trapezoid((0.5 * length - xi) * tau_y, dx)
    if not (math.isfinite(fx) and math.isfinite(fy) and math.isfinite(mz)):
        # Finite samples so large that the stresses overflow (the float limit, not a tread).
        return ProfileResult(TreadStatus.INVALID_INPUT, None, None, None, math.nan, math.nan,
                             math.nan, 0, float(length),
                             'deformation too large: the shear stresses overflow')
    p_m = 1.5 * normal_load / (width * length)
    u = xi / length
    pressure = 4.0 * p_m * u * (1.0 - u)
    g = np.hypot(gx, gy)
    # A lateral axis that is absent (or exactly zero: no sensor) carries no noise.
    axes = 2 if np.any(lat != 0.0) else 1
    mu, var, start, count, why = _sliding_fit(material, xi, gx, gy, g, tau_x, tau_y, pressure,
                                              profile.variance / tread_thickness ** 2, axes)
    if count and not (math.isfinite(mu) and math.isfinite(var)):
        mu, var, start, count, why = math.nan, math.nan, math.nan, 0, 'sliding fit not finite'
    status = TreadStatus.OK if count else TreadStatus.LOW_EXCITATION
    return ProfileResult(status, fx, fy, mz, mu, var, start, count, float(length), why)


def _sliding_fit(material: ShearMaterial, xi: np.ndarray, gx: np.ndarray, gy: np.ndarray,
                 g: np.ndarray, tau_x: np.ndarray, tau_y: np.ndarray, pressure: np.ndarray,
                 strain_variance: float,
                 axes: int) -> tuple[float, float, float, int, str]:
    """
    Split the profile into adhesion and sliding; return (mu, var, xi_b, count, reason).

    ``axes`` is the number of measured (noisy) components, 1 or 2. Both regimes are fitted to
    the components, in units of the strain noise, so noise enters both fits alike: adhesion
    ``g_c = a_c xi`` on the prefix ``[0, k)``, sliding ``tau_c = m_c p`` on the suffix
    ``[k, n)`` (``mu = |m|``, the direction of ``m`` the slip direction, from the data).
    """
    n = xi.size
    known_noise = strain_variance > 0.0
    sigma_g2 = strain_variance if known_noise else 1.0
    # Stress noise from the strain noise through the tangent of the shear law (at small
    # strains, where noise alone lives, tangent = secant = mu0: both fits see the same noise).
    tangent = material.shear_tangent(g)
    w_tau = 1.0 / (tangent ** 2 * sigma_g2)
    # Samples on the patch edges (p = 0) fit either regime (the stress is 0 at the trailing
    # edge whatever mu is): they carry no evidence and are left out of both fits.
    inside = pressure > 0.0
    m_in = inside.astype(float)
    # Adhesion on the prefix [0, k): g = a xi per component, least squares through the origin.
    sxx = np.concatenate(([0.0], np.cumsum(m_in * xi ** 2)))
    sgx = np.concatenate(([0.0], np.cumsum(m_in * gx * xi)))
    sgy = np.concatenate(([0.0], np.cumsum(m_in * gy * xi)))
    sgg = np.concatenate(([0.0], np.cumsum(m_in * (gx ** 2 + gy ** 2))))
    with np.errstate(divide='ignore', invalid='ignore'):
        chi_adh = (sgg - np.where(sxx > 0.0, (sgx ** 2 + sgy ** 2) / sxx, 0.0)) / sigma_g2
    chi_adh = np.maximum(chi_adh, 0.0)
    # Sliding on the suffix [k, n): tau_c = m_c p per component, weighted least squares.
    wp = np.where(inside, w_tau, 0.0)

    def suffix(values):
        return np.concatenate((np.cumsum(values[::-1])[::-1], [0.0]))
    spp = suffix(wp * pressure ** 2)
    sxp = suffix(wp * tau_x * pressure)
    syp = suffix(wp * tau_y * pressure)
    stt = suffix(wp * (tau_x ** 2 + tau_y ** 2))
    counts = np.concatenate((np.cumsum(inside[::-1])[::-1], [0]))
    with np.errstate(divide='ignore', invalid='ignore'):
        chi_sl = np.maximum(np.where(spp > 0.0, stt - (sxp ** 2 + syp ** 2) / spp, 0.0), 0.0)
    chi = chi_adh + chi_sl
    # Every breakpoint with a sample inside the patch behind it is a candidate, so a short true
    # sliding zone is found where it is rather than widened (and its mu biased) to the minimum.
    candidates = np.flatnonzero(counts[:n] >= 1)
    inside_count = int(counts[0])
    dof = axes * (inside_count - 2)
    if inside_count < MIN_SLIDING_SAMPLES or dof < 1:
        return math.nan, math.nan, math.nan, 0, 'too few samples inside the patch to slide'
    k = int(candidates[np.argmin(chi[candidates])])
    best = float(chi[k])
    improvement = float(chi_adh[n]) - best
    # Floor for noiseless data: round-off must not count as evidence of sliding.
    floor = 1e-10 * float(sgg[n]) / sigma_g2 + 1e-300
    threshold, scale = _sliding_threshold(known_noise, axes, candidates.size, dof, best)
    if not improvement > threshold + floor:
        return math.nan, math.nan, math.nan, 0, 'no significant sliding part in the profile'
    if int(counts[k]) < MIN_SLIDING_SAMPLES:
        return (math.nan, math.nan, math.nan, 0,
                f'sliding zone of {int(counts[k])} samples, fewer than {MIN_SLIDING_SAMPLES}')
    if not float(spp[k]) > 0.0:
        # Pressures that underflow (an absurd contact length): nothing to divide by.
        return math.nan, math.nan, math.nan, 0, 'no pressure to compare the stress with'
    mu = float(math.hypot(float(sxp[k]), float(syp[k])) / spp[k])
    if known_noise:
        var = 1.0 / float(spp[k])
    else:
        m = int(counts[k])
        # Residual variance of the sliding fit: m samples per axis, one parameter each.
        var = float(chi_sl[k]) / max(axes * (m - 1), 1) / float(spp[k])
    # mu must be significantly above 0 (on the noise scale of the test, known or estimated).
    if not mu > MU_SIGNIFICANCE * math.sqrt(scale / float(spp[k])):
        return math.nan, math.nan, math.nan, 0, 'sliding part with mu not significantly > 0'
    return mu, var, float(xi[k]), int(counts[k]), ''


@functools.lru_cache(maxsize=256)
def _critical_value(axes: int, candidates: int, dof: int) -> float:
    """
    Return the critical chi^2 (``dof`` = 0: known noise) or F value of the sliding test.

    For a fixed breakpoint and a profile of pure noise the chi^2 improvement is at most the
    noise projected on the ``2 axes`` columns of the two-regime fit (``a_c xi`` on the prefix,
    ``m_c p`` on the suffix): chi^2 with ``2 axes`` degrees of freedom, or over the residual
    variance an F(2 axes, dof) variable. Bonferroni over the ``candidates`` breakpoints keeps
    the rate of false sliding zones below :data:`FALSE_ALARM_RATE` per profile.
    """
    alpha = FALSE_ALARM_RATE / max(candidates, 1)
    if dof <= 0:
        return float(special.chdtri(2 * axes, alpha))
    return float(special.fdtri(2 * axes, dof, 1.0 - alpha))


def _sliding_threshold(known_noise: bool, axes: int, candidates: int, dof: int,
                       best: float) -> tuple[float, float]:
    """Return (chi^2 improvement a sliding zone needs, noise scale) in noise variances."""
    if known_noise:
        return _critical_value(axes, candidates, 0), 1.0
    scale = best / dof
    return 2 * axes * scale * _critical_value(axes, candidates, dof), scale
