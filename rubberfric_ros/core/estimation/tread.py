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
from rubberfric_ros.core.estimation.pressure import edge_integral, edge_shape
from rubberfric_ros.core.tire.gim import PARABOLA, pressure_shape
from scipy import special

__all__ = ['TreadProfile', 'TreadStatus', 'ProfileResult', 'ShearMaterial', 'CorrelationMoments',
           'validate_profile', 'analyse_profile', 'estimate_noise_correlation', 'adhesion_slopes',
           'adhesion_centre',
           'scaled_profile',
           'MIN_SLIDING_SAMPLES', 'RHO_MIN', 'RHO_MAX']

# A sliding zone needs enough samples to tell the parabola of mu p from the adhesion line.
MIN_SLIDING_SAMPLES = 3
# Nominal rate at which a profile without a sliding zone (pure noise) is reported as sliding:
# the significance level of the adhesion-versus-sliding test, Bonferroni-corrected over the
# candidate breakpoints (see _critical_value).
FALSE_ALARM_RATE = 1e-3
# A sliding zone's mu must also exceed this many of its standard deviations.
MU_SIGNIFICANCE = 3.0
# Range of the estimated AR(1) coefficient of the sample noise (I7): above 0.95 the whitened
# problem is near-singular, and negative correlation is not expected from a piezo element.
RHO_MIN = -0.5
RHO_MAX = 0.95
# Profiles longer than this get the moments of the noise instead of the exact residual moments
# (O(n^2) work): a sensor has a few dozen samples, a pathological message 1e5.
_EXACT_MOMENTS_MAX = 512
# The noise correlation's root is found to this width of its bracket (what bisection reached in
# 50 halvings of [RHO_MIN, RHO_MAX]).
_RHO_RESOLUTION = (RHO_MAX - RHO_MIN) * 2.0 ** -50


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
    patch length used, ``reason`` explains an INVALID_INPUT or LOW_EXCITATION status;
    ``noise_correlation`` [-] is the AR(1) coefficient the fit was whitened with and
    ``moments`` what this profile's residuals say about it (None when invalid), for pooling
    over passes (I7); ``pressure_leverage`` [-] is ``p0 sum p / sum p^2`` over the sliding
    samples: the relative error of ``mu`` per unit error of the pressure model, as a fraction
    of the peak pressure p0 (about 1 for a patch that slides everywhere, larger for a short
    zone at the trailing edge where the pressure is small; NaN without a sliding part).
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
    noise_correlation: float = 0.0
    moments: Optional['CorrelationMoments'] = None
    pressure_leverage: float = math.nan


def validate_profile(profile: TreadProfile, default_length: float,
                     longest: float = math.inf) -> Optional[str]:
    """
    Return why ``profile`` cannot be used (None when it can); lengths in [m].

    ``longest`` [m] bounds the reported ``contact_length`` from above: a patch is a chord of
    the tire, so a length of its diameter or more is a corrupt measurement, not a patch.
    """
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
    if profile.contact_length >= longest:
        return (f"contact_length {profile.contact_length:g} m is not shorter than the tire's "
                f'diameter {longest:g} m')
    length = profile.contact_length if profile.contact_length > 0.0 else default_length
    last = profile.x_start + (lon.size - 1) * profile.x_increment
    # Samples past the trailing edge (beyond rounding) mean the length or spacing is wrong.
    if last > length * (1.0 + 1e-6) + 1e-9:
        return f'profile reaches {last:g} m, beyond the contact length {length:g} m'
    return None


def scaled_profile(profile: TreadProfile, gain: float) -> TreadProfile:
    """
    Return ``profile`` with its deformation divided by the sensor's gain ``gain`` [-].

    The gain is reported / true deformation; the sample variance scales with its square. A
    gain of exactly 1 returns ``profile`` itself (the same object, bit for bit).
    """
    if gain == 1.0:
        return profile
    return TreadProfile(profile.contact_length, profile.x_start, profile.x_increment,
                        np.asarray(profile.longitudinal, dtype=float) / gain,
                        np.asarray(profile.lateral, dtype=float) / gain,
                        profile.variance / (gain * gain))


def _adhesion_samples(profile: TreadProfile, length: float,
                      breakaway: float) -> tuple[np.ndarray, np.ndarray]:
    """Return the samples' positions xi [m] and which lie in the adhesion zone."""
    xi = profile.x_start + profile.x_increment * np.arange(len(profile.longitudinal))
    end = breakaway if math.isfinite(breakaway) else length
    return xi, (xi > 0.0) & (xi < min(end, length))


def adhesion_centre(profile: TreadProfile, length: float, breakaway: float) -> float:
    """
    Return the mean position [m from the leading edge] of the adhesion slopes' samples.

    Those :func:`adhesion_slopes` fits; NaN when it fits none. A least-squares slope of a
    deformation whose slope changes steadily along the patch is the slope at the samples' mean
    position: for a tread element travelling through the patch, the slip at the time it passed
    there (I14).
    """
    xi, keep = _adhesion_samples(profile, length, breakaway)
    if np.count_nonzero(keep) < 4:
        return math.nan
    return float(np.mean(xi[keep]))


def adhesion_slopes(profile: TreadProfile, length: float, breakaway: float,
                    noise_correlation: float = 0.0) -> Optional[tuple]:
    """
    Return the deformation slopes (s_x, s_y) [-] of the adhesion zone and their variances.

    In the adhesion zone a bristle's tip sticks to the road from the leading edge on, so its
    deformation grows as ``d_c = s_c xi`` with ``s_c`` the theoretical slip (Pacejka, *Tire and
    Vehicle Dynamics*, sec. 3.2; the brush model's B5): the slope times the sensor's gain is
    what a sensor reports. Fitted by least squares with an intercept (an edge detected a little
    off shifts xi, not the slope) on the samples strictly inside the patch and before
    ``breakaway`` [m] (NaN: all adhesion). The variances come from the sample ``variance``
    (from the residuals when it is 0), inflated by ``(1 + rho) / (1 - rho)`` for AR(1) noise of
    lag-1 correlation ``noise_correlation``. None when fewer than 4 samples are in adhesion or
    the profile is invalid. ``length`` [m] is the patch length the pass was analysed with.
    """
    lon = np.asarray(profile.longitudinal, dtype=float)
    lat = np.asarray(profile.lateral, dtype=float)
    if lat.size == 0:
        lat = np.zeros_like(lon)
    xi, keep = _adhesion_samples(profile, length, breakaway)
    n = int(np.count_nonzero(keep))
    if n < 4:
        return None
    x = xi[keep]
    xc = x - np.mean(x)
    sxx = float(np.dot(xc, xc))
    if not sxx > 0.0:
        return None
    rho = min(max(float(noise_correlation), RHO_MIN), RHO_MAX)
    inflation = (1.0 + rho) / (1.0 - rho)
    out = []
    for d in (lon[keep], lat[keep]):
        slope = float(np.dot(xc, d) / sxx)
        if profile.variance > 0.0:
            noise = profile.variance
        else:
            residual = d - np.mean(d) - slope * xc
            noise = float(np.dot(residual, residual)) / (n - 2)
        out.append((slope, noise * inflation / sxx))
    (sx, vx), (sy, vy) = out
    if not all(math.isfinite(v) for v in (sx, vx, sy, vy)):
        return None
    return sx, sy, vx, vy


def _trapezoid(y: np.ndarray, dx: float) -> float:
    return float(dx * (np.sum(y) - 0.5 * (y[0] + y[-1])))


def analyse_profile(material: ShearMaterial, profile: TreadProfile, tread_thickness: float,
                    width: float, normal_load: float, default_length: float,
                    pressure_exponent: float = PARABOLA,
                    noise_correlation: Optional[float] = None,
                    longest: float = math.inf, pressure_tilt: float = 0.0,
                    pressure_edge: float = 0.0) -> ProfileResult:
    """
    Return the forces and friction estimate of one profile.

    ``tread_thickness`` L0 [m], ``width`` w [m], ``normal_load`` Fz [N]; ``default_length`` [m]
    is the patch length used when the profile's ``contact_length`` is 0 (unknown);
    ``pressure_exponent`` n [-] of the pressure p = p0 (1 - |2u - 1|^n) (I1);
    ``noise_correlation`` the lag-1 correlation rho [-] of the sample noise along the profile
    (AR(1)), or None to estimate it from this profile's residuals (I7); ``longest`` [m] the
    tire's diameter, which a reported contact length must stay below; ``pressure_tilt`` k [-]
    (|k| < 1) leans the pressure forward by the factor ``1 + k (1 - 2u)`` (I15; p0 is
    unchanged, the factor integrates to 1); ``pressure_edge`` q [-] above 0 replaces the family
    by the sine family ``sin(pi u)^q`` of free edge exponent (I15, ``pressure.edge_shape``;
    the exponent n is then not used).
    """
    reason = validate_profile(profile, default_length, longest)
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
    u = xi / length
    if pressure_edge > 0.0:
        # The lean is part of edge_shape: the tilt below is not applied twice.
        pressure = normal_load / (width * length * edge_integral(pressure_edge)) \
            * edge_shape(u, pressure_edge, pressure_tilt)
        pressure_tilt = 0.0
    elif pressure_exponent == PARABOLA:
        p_m = 1.5 * normal_load / (width * length)
        pressure = 4.0 * p_m * u * (1.0 - u)
    else:
        n = pressure_exponent
        pressure = normal_load * (n + 1.0) / (n * width * length) * pressure_shape(u, n)
    if pressure_tilt != 0.0:
        # The lean of I15 on the samples inside the patch (those outside are 0 already).
        pressure = pressure * (1.0 + pressure_tilt * (1.0 - 2.0 * np.clip(u, 0.0, 1.0)))
    g = np.hypot(gx, gy)
    # A lateral axis that is absent (or exactly zero: no sensor) carries no noise.
    axes = 2 if np.any(lat != 0.0) else 1
    mu, var, start, count, why, rho, moments = _sliding_fit(
        material, xi, gx, gy, g, tau_x, tau_y, pressure,
        profile.variance / tread_thickness ** 2, axes, noise_correlation)
    status = TreadStatus.OK if count else TreadStatus.LOW_EXCITATION
    leverage = math.nan
    if count:
        behind = pressure[(xi >= start) & (pressure > 0.0)]
        leverage = float(np.max(pressure) * np.sum(behind) / np.sum(behind * behind))
    return ProfileResult(status, fx, fy, mz, mu, var, start, count, float(length), why, rho,
                         moments, leverage)


@dataclass(frozen=True)
class CorrelationMoments:
    """
    What one profile's residuals say about the lag-1 correlation of the sample noise (I7).

    ``lag1`` and ``energy`` are the observed sums ``sum r_i r_(i+1)`` and ``sum r_i^2`` [-] of
    the fit's residuals (strain units, all measured axes); ``lag1_poly[d]`` and
    ``energy_poly[d]`` are their expectations per unit noise variance for AR(1) noise of
    coefficient rho, as polynomials in rho (``E[lag1] = sigma^2 sum_d lag1_poly[d] rho^d``),
    from the fit's own residual-maker matrix, so the bias of residuals (they are shorter than
    the noise, and less correlated) is accounted for. Several profiles pool by adding them.
    """

    lag1: float
    energy: float
    lag1_poly: np.ndarray
    energy_poly: np.ndarray

    def __add__(self, other: 'CorrelationMoments') -> 'CorrelationMoments':
        """Return the pooled moments of two sets of profiles."""
        size = max(self.lag1_poly.size, other.lag1_poly.size)
        return CorrelationMoments(self.lag1 + other.lag1, self.energy + other.energy,
                                  _padded(self.lag1_poly, size) + _padded(other.lag1_poly, size),
                                  _padded(self.energy_poly, size)
                                  + _padded(other.energy_poly, size))

    def scaled(self, factor: float) -> 'CorrelationMoments':
        """Return the moments times ``factor`` (exponential forgetting when pooling)."""
        return CorrelationMoments(factor * self.lag1, factor * self.energy,
                                  factor * self.lag1_poly, factor * self.energy_poly)

    def finite(self) -> bool:
        """Return True when every sum and coefficient is a number (a pool can take them)."""
        return math.isfinite(self.lag1) and math.isfinite(self.energy) and \
            bool(np.all(np.isfinite(self.lag1_poly)) and np.all(np.isfinite(self.energy_poly)))

    def estimate(self) -> float:
        """
        Return rho [-] solving lag1 / energy = E[lag1] / E[energy] (method of moments), clipped.

        The expected ratio rises with rho; the root is bracketed on [RHO_MIN, RHO_MAX] and
        found by Newton's method kept inside the bracket (a step that leaves it, or does not
        halve it, is a bisection), the polynomial and its slope evaluated by Horner's rule on
        floats: some 6 evaluations where bisection to the same resolution took 52. No
        residual energy (a noiseless profile) gives 0.
        """
        if not self.energy > 0.0 or not np.all(np.isfinite(self.lag1_poly)):
            return 0.0
        observed = self.lag1 / self.energy
        size = max(self.lag1_poly.size, self.energy_poly.size)
        coefficients = (_padded(self.lag1_poly, size)
                        - observed * _padded(self.energy_poly, size))[::-1].tolist()

        def excess(rho):
            value = slope = 0.0
            for c in coefficients:
                slope = slope * rho + value
                value = value * rho + c
            return value, slope
        lo, hi = RHO_MIN, RHO_MAX
        if excess(lo)[0] >= 0.0:
            return lo
        if excess(hi)[0] <= 0.0:
            return hi
        rho = 0.5 * (lo + hi)
        for _ in range(100):
            value, slope = excess(rho)
            if value < 0.0:
                lo = rho
            else:
                hi = rho
            if value == 0.0 or hi - lo <= _RHO_RESOLUTION:
                break
            width = hi - lo
            step = rho - value / slope if slope > 0.0 else math.nan
            # Newton inside the bracket while it converges; a bisection otherwise.
            rho = step if lo < step < hi and abs(step - rho) < 0.5 * width \
                else 0.5 * (lo + hi)
            if rho in (lo, hi):
                break
        return rho


def _padded(values: np.ndarray, size: int) -> np.ndarray:
    return np.concatenate((values, np.zeros(size - values.size)))


def estimate_noise_correlation(moments: Optional[CorrelationMoments]) -> float:
    """Return the AR(1) coefficient [-] that ``moments`` give (0 for None)."""
    return 0.0 if moments is None else moments.estimate()


def _whiten(values: np.ndarray, rho: float, s: float) -> np.ndarray:
    """
    Return the Prais-Winsten transform: v_0, s (v_i - rho v_(i-1)), s = 1/sqrt(1 - rho^2).

    Along the last axis: the rows of a 2-D ``values`` are whitened together.
    """
    out = np.empty_like(values)
    out[..., :1] = values[..., :1]
    out[..., 1:] = s * (values[..., 1:] - rho * values[..., :-1])
    return out


def _prefix(values: np.ndarray) -> np.ndarray:
    """Return sums over i < k for k = 0 .. n (along the last axis)."""
    out = np.zeros(values.shape[:-1] + (values.shape[-1] + 1,))
    np.cumsum(values, axis=-1, out=out[..., 1:])
    return out


def _after(values: np.ndarray) -> np.ndarray:
    """Return sums over i > k for k = 0 .. n - 1 (along the last axis)."""
    out = np.zeros(values.shape)
    out[..., :-1] = np.cumsum(values[..., :0:-1], axis=-1)[..., ::-1]
    return out


@dataclass(frozen=True)
class _Fit:
    """The two-regime fit for every breakpoint k of the samples inside the patch."""

    chi: np.ndarray          # chi^2 at k = 0 .. n-1 (first sliding sample k), noise units
    chi_adhesion: float      # chi^2 of adhesion everywhere
    m: np.ndarray            # sliding slope per component (2, n)
    a: np.ndarray            # adhesion slope per component (2, n)
    var_unit: np.ndarray     # variance of each m component per unit noise variance (n,)
    a_all: np.ndarray        # adhesion slopes of the adhesion-only fit (2,)


def _two_regime_fit(xs, ya, ys, pp, rho, sigma_g2) -> _Fit:
    """
    Least squares of both regimes for every breakpoint, on AR(1)-whitened residuals (I7).

    Residuals in strain units: ``ya_c - a_c xi`` ahead of the breakpoint k, ``ys_c - m_c pp``
    from k on (``ys = tau / tangent``, ``pp = p / tangent``; ``ya``, ``ys`` of shape (2, n),
    one row per component). Whitening makes the rows white: rows before k involve adhesion
    only, rows after k sliding only, and row k mixes the sliding sample k with the adhesion
    sample k - 1, so each k is a 2 x 2 normal system (the same for both components) built
    from prefix and suffix sums. Both components go through each step at once: a profile
    is some 32 samples, where numpy's cost is its calls, not their size.
    """
    s = 1.0 / math.sqrt(1.0 - rho * rho)
    n = xs.size
    xa = _whiten(xs, rho, s)
    xb = _whiten(pp, rho, s)
    wa = _whiten(ya, rho, s)
    wb = _whiten(ys, rho, s)
    ahead = _prefix(np.stack((xa * xa, wa[0] ** 2 + wa[1] ** 2, xa * wa[0], xa * wa[1])))
    behind = _after(np.stack((xb * xb, wb[0] ** 2 + wb[1] ** 2, xb * wb[0], xb * wb[1])))
    saxx, sayy, saxy = ahead[0], ahead[1], ahead[2:]
    sbxx, sbyy, sbxy = behind[0], behind[1], behind[2:]
    # The mixed row k: its data, its sliding regressor and (minus) its adhesion regressor.
    cross = np.empty_like(ys)
    cross[:, :1] = ys[:, :1]
    cross[:, 1:] = s * (ys[:, 1:] - rho * ya[:, :-1])
    d = np.concatenate((pp[:1], s * pp[1:]))
    e = np.concatenate(([0.0], s * rho * xs[:-1]))
    m11 = saxx[:n] + e * e
    m12 = -e * d
    m22 = sbxx + d * d
    det = m11 * m22 - m12 * m12
    none_ahead = m11 <= 0.0
    with np.errstate(divide='ignore', invalid='ignore'):
        rhs_a = saxy[:, :n] - e * cross
        rhs_m = sbxy + d * cross
        # k = 0: the whole patch slides and there is no adhesion slope to fit.
        a = np.where(none_ahead, 0.0, (m22 * rhs_a - m12 * rhs_m) / det)
        m = np.where(none_ahead, rhs_m / m22, (m11 * rhs_m - m12 * rhs_a) / det)
        parts = a * rhs_a + m * rhs_m
        var_unit = np.where(none_ahead, 1.0 / m22, m11 / det)
    total = sayy[:n] + sbyy + cross[0] ** 2 + cross[1] ** 2
    chi = np.maximum(total - (parts[0] + parts[1]), 0.0) / sigma_g2
    a_all = saxy[:, n] / saxx[n] if saxx[n] > 0 else np.zeros(2)
    chi_adhesion = max(float(sayy[n] - a_all @ saxy[:, n]), 0.0) / sigma_g2
    return _Fit(chi, chi_adhesion, m, a, var_unit, a_all)


def _band(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Return the sums of the outer product ``u v'`` along its diagonals ``|i - j|`` = 0 .. n-1."""
    n = u.size
    c = np.correlate(u, v, 'full')        # c[n - 1 + k] = sum_i u_(i+k) v_i
    out = c[n - 1:] + c[n - 1::-1]
    out[0] = c[n - 1]
    return out


def _residual_moments(xs, ya, ys, pp, rho, k, a, m, axes) -> CorrelationMoments:
    """
    Return the residual lag-1 moments of the fit with breakpoint ``k`` (k = n: adhesion only).

    The residual-maker of the whitened fit, M = I - X (X' W X)^-1 X' W with W the inverse AR(1)
    correlation at the ``rho`` used, gives E[r' A r] = sigma^2 tr(M' A M C(rho_true)): summing
    M' A M along its diagonals gives the polynomial coefficients in rho_true.
    """
    n = xs.size
    ahead = np.arange(n) < k
    columns = [c for c in (np.where(ahead, xs, 0.0), np.where(ahead, 0.0, pp))
               if np.any(c != 0.0)]
    design = np.stack(columns, axis=1)
    s = 1.0 / math.sqrt(1.0 - rho * rho)
    fit = np.where(ahead, a[:axes, None] * xs, m[:axes, None] * pp)
    r = np.where(ahead, ya[:axes], ys[:axes]) - fit
    lag1 = float(np.sum(r[:, :-1] * r[:, 1:]))
    energy = float(np.sum(r * r))
    if n > _EXACT_MOMENTS_MAX:
        # Long profiles: the residual bias is O(1/n), not worth O(n^2) work per pass, so the
        # moments of the noise itself: E[lag1] = (n - 1) rho sigma^2, E[energy] = n sigma^2.
        return CorrelationMoments(lag1, energy, np.array([0.0, axes * (n - 1.0)]),
                                  np.array([axes * float(n), 0.0]))
    # W = L' L with L the whitening matrix: X' W = (L X)' L, and L is bidiagonal
    # (L_00 = 1, L_ii = s, L_i,i-1 = -s rho), so (L X)' L needs no n x n product.
    white = _whiten(design.T, rho, s)
    weighted = white.copy()
    weighted[:, 1:] *= s
    weighted[:, :-1] -= (s * rho) * white[:, 1:]
    gram = white @ white.T
    if gram.shape[0] == 1:
        solved = weighted / gram[0, 0]
    else:
        # The 2 x 2 normal matrix by its adjugate: np.linalg.solve costs 20 us a call here.
        det = gram[0, 0] * gram[1, 1] - gram[0, 1] * gram[1, 0]
        solved = np.array([[gram[1, 1], -gram[0, 1]], [-gram[1, 0], gram[0, 0]]]) \
            @ weighted / det
    # M = I - D B is I less p <= 2 outer products d_k b_k', so M' M and M' S M (S the shift,
    # ones above the diagonal) are sums of outer products, and their sums along each diagonal
    # are correlations of the vectors: O(n^2) work and no n x n matrix. (As matrix products
    # they were O(n^3), and OpenBLAS's threads made a 128-sample pass on a busy 2-core
    # machine cost 50 ms of CPU instead of 2.)
    d_rows, b_rows = design.T, solved
    p = d_rows.shape[0]
    gram_d = d_rows @ d_rows.T
    shifted = d_rows[:, :-1] @ d_rows[:, 1:].T      # d_k[:-1] . d_l[1:]
    ahead_d = np.zeros((p, n))                       # S' d_l: d_l moved one sample back
    ahead_d[:, :-1] = d_rows[:, 1:]
    behind_d = np.zeros((p, n))                      # S d_k: one sample forward
    behind_d[:, 1:] = d_rows[:, :-1]
    energy_poly = np.zeros(n)
    lag1_poly = np.zeros(n)
    energy_poly[0] = n
    if n > 1:
        lag1_poly[1] = n - 1
    for k in range(p):
        energy_poly -= 2.0 * _band(d_rows[k], b_rows[k])
        lag1_poly -= _band(ahead_d[k], b_rows[k]) + _band(b_rows[k], behind_d[k])
        for j in range(k, p):
            both = _band(b_rows[k], b_rows[j])
            if j == k:
                energy_poly += gram_d[k, k] * both
                lag1_poly += shifted[k, k] * both
            else:
                energy_poly += (gram_d[k, j] + gram_d[j, k]) * both
                lag1_poly += (shifted[k, j] + shifted[j, k]) * both
    lag1_poly *= axes
    energy_poly *= axes
    return CorrelationMoments(lag1, energy, lag1_poly, energy_poly)


def _sliding_fit(material: ShearMaterial, xi: np.ndarray, gx: np.ndarray, gy: np.ndarray,
                 g: np.ndarray, tau_x: np.ndarray, tau_y: np.ndarray, pressure: np.ndarray,
                 strain_variance: float, axes: int,
                 noise_correlation: Optional[float]) -> tuple:
    """
    Split the profile into adhesion and sliding; return (mu, var, xi_b, count, reason, rho, mom).

    ``axes`` is the number of measured (noisy) components, 1 or 2. Both regimes are fitted to
    the components, in units of the strain noise, so noise enters both fits alike: adhesion
    ``g_c = a_c xi`` on the samples before the breakpoint, sliding ``tau_c = m_c p`` from it on
    (``mu = |m|``, the direction of ``m`` the slip direction, from the data). The residuals
    are whitened for AR(1) noise along the profile with ``noise_correlation`` rho, or, when it
    is None, with rho estimated from this profile's own residuals (one refit, I7).
    """
    known_noise = strain_variance > 0.0
    sigma_g2 = strain_variance if known_noise else 1.0
    # Samples on the patch edges (p = 0) fit either regime (the stress is 0 at the trailing
    # edge whatever mu is): they carry no evidence and are left out of both fits.
    idx = np.flatnonzero(pressure > 0.0)
    n = idx.size
    dof = axes * (n - 2)
    if n < MIN_SLIDING_SAMPLES or dof < 1:
        return (math.nan, math.nan, math.nan, 0, 'too few samples inside the patch to slide',
                0.0, None)
    xs, pp0 = xi[idx], pressure[idx]
    # Stress noise from the strain noise through the tangent of the shear law (at small
    # strains, where noise alone lives, tangent = secant = mu0: both fits see the same noise).
    tangent = material.shear_tangent(g[idx])
    ya = np.stack((gx[idx], gy[idx]))
    ys = np.stack((tau_x[idx], tau_y[idx])) / tangent
    pp = pp0 / tangent
    rho = 0.0 if noise_correlation is None else float(noise_correlation)
    # The fits see positions in units of the last one: the slopes of sliding (mu) and the
    # residuals do not depend on that unit, and a patch reported in, say, 1e-200 m no longer
    # underflows the normal equations into a singular system.
    at = xs
    xs = at / at[-1]
    fit = _two_regime_fit(xs, ya, ys, pp, rho, sigma_g2)
    k, significant, why = _choose_breakpoint(fit, known_noise, axes, n, dof, ya, sigma_g2)
    if noise_correlation is None:
        moments = _residual_moments(xs, ya, ys, pp, rho, k if significant else n,
                                    fit.a[:, k] if significant else fit.a_all,
                                    fit.m[:, k] if significant else np.zeros(2), axes)
        rho = moments.estimate()
        if not known_noise:
            # One profile's rho scatters by about sqrt((1 - rho^2) / N). With the noise scale
            # estimated as well, whitening with too little rho leaves correlated residuals
            # (false sliding zones) while too much only costs power, so err upwards by one
            # standard error. (With known noise the scale guard of _sliding_threshold covers
            # both directions.)
            rho = min(RHO_MAX, rho + math.sqrt(max(1.0 - rho * rho, 0.0) / (axes * n)))
        if rho != 0.0:
            fit = _two_regime_fit(xs, ya, ys, pp, rho, sigma_g2)
            k, significant, why = _choose_breakpoint(fit, known_noise, axes, n, dof, ya,
                                                     sigma_g2)
    moments = _residual_moments(xs, ya, ys, pp, rho, k if significant else n,
                                fit.a[:, k] if significant else fit.a_all,
                                fit.m[:, k] if significant else np.zeros(2), axes)
    if not significant:
        return math.nan, math.nan, math.nan, 0, why, rho, moments
    count = n - k
    mu = float(math.hypot(float(fit.m[0, k]), float(fit.m[1, k])))
    unit = float(fit.var_unit[k])
    _, scale = _sliding_threshold(known_noise, axes, n, dof, float(fit.chi[k]))
    var = unit * sigma_g2 * scale
    # mu must be significantly above 0 (on the noise scale of the test, known or estimated).
    if not mu > MU_SIGNIFICANCE * math.sqrt(scale * unit * sigma_g2):
        return (math.nan, math.nan, math.nan, 0, 'sliding part with mu not significantly > 0',
                rho, moments)
    if not (math.isfinite(mu) and math.isfinite(var)):
        return math.nan, math.nan, math.nan, 0, 'sliding fit not finite', rho, moments
    return mu, var, float(at[k]), count, '', rho, moments


def _choose_breakpoint(fit: _Fit, known_noise: bool, axes: int, n: int, dof: int,
                       ya, sigma_g2: float) -> tuple[int, bool, str]:
    """Return (k, whether the sliding part is significant, reason if not)."""
    # Every breakpoint with a sample behind it is a candidate, so a short true sliding zone
    # is found where it is rather than widened (and its mu biased) to the minimum.
    k = int(np.argmin(fit.chi))
    best = float(fit.chi[k])
    improvement = fit.chi_adhesion - best
    # Floor for noiseless data: round-off must not count as evidence of sliding.
    energy = float(np.sum(ya[0] ** 2 + ya[1] ** 2)) / sigma_g2
    floor = 1e-10 * energy + 1e-300
    threshold, scale = _sliding_threshold(known_noise, axes, n, dof, best)
    if not improvement > threshold + floor:
        return k, False, 'no significant sliding part in the profile'
    if n - k < MIN_SLIDING_SAMPLES:
        return k, False, f'sliding zone of {n - k} samples, fewer than {MIN_SLIDING_SAMPLES}'
    if not 0.0 < float(fit.var_unit[k]) < math.inf:
        # Pressures that underflow (an absurd contact length): nothing to divide by.
        return k, False, 'no pressure to compare the stress with'
    return k, True, ''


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
    """
    Return (chi^2 improvement a sliding zone needs, noise scale) in noise variances.

    Known noise is taken as a lower bound of the residual scale: when the whitened residuals
    scatter more than it says (a correlation estimated too high inflates them, and so does
    model error), the threshold and the variance grow with them. Under the null hypothesis
    this only raises the threshold, so the false-alarm rate stays below its nominal value.
    """
    if known_noise:
        scale = max(1.0, best / dof)
        return scale * _critical_value(axes, candidates, 0), scale
    scale = best / dof
    return 2 * axes * scale * _critical_value(axes, candidates, dof), scale
