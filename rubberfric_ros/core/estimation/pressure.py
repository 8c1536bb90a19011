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
The pressure's forward lean learned from the sliding zones of the tread passes (I15).

The pressure family of I1 leaned forward by a tilt, ``p = p0 (1 - |2u - 1|^n)(1 + k (1 - 2u))``
(u = 0 the leading edge, ``|k| < 1``), whose tilt follows the rolling speed,
``k = k0 + k1 |V|``. In a pass's sliding zone the stress is ``mu p``, whatever mu, so the shape
of the stress over u is the pressure's: with ``a_i = p_sym(u_i) / t_i`` and
``b_i = a_i (1 - 2u_i)`` (``t_i`` the shear law's tangent, which puts the residuals in units of
the strain noise as the tread inversion does) and ``y_ci = tau_ci / t_i``, the best ``m_c``
(mu along component c) of ``y_c = m_c (a + k b)`` leaves, per unit noise variance,

    chi^2(k) = sum_c y_c.y_c - sum_c (y_c.a + k y_c.b)^2 / (a.a + 2 k a.b + k^2 b.b)

mu profiled out. :class:`TiltMoments` keeps those sums of one pass; :class:`TiltFilter` is a
Kalman filter of ``(k0, k1)`` that takes each pass's own estimate of k (the minimum of its
chi^2, variance its inverse curvature) as a measurement ``z = k0 + k1 |V|``,
with random walks, a gate and the prior as the bound of its variance. The noise is AR(1) along
the profile; the curvature is divided by ``(1 + rho) / (1 - rho)`` for it.

What the sliding zone cannot tell: the mean pressure over the whole patch is ``Fz / (w l)``
whatever the shape, so mu follows from the sliding zone only through the family's extrapolation
to the part of the patch that does not slide. docs/models.md I15 and docs/accuracy.md report
what that does on the realistic world.

**A free edge exponent** (``pressure_edge`` above 0): the family of I1 falls to the trailing
edge like ``1 - u`` for every n, and a zone that slides only behind u = 0.6 is dominated by that
fall, so a tilt fitted to it mimics a steeper fall by leaning the pressure backwards. The sine
family ``p = p0 sin(pi u)^q (1 + k (1 - 2u))`` falls like ``(1 - u)^q``: q takes the edge's
fall, k the lean. ``int_0^1 sin(pi u)^q du = Gamma((q + 1)/2) / (sqrt(pi) Gamma(q/2 + 1))``
(:func:`edge_integral`) and the tilt is odd about u = 1/2 while the sine is even, so
``p0 = Fz / (w l I(q))`` whatever k. :class:`SlidingZone` keeps a pass's zone and gives its
chi^2(q, k) with mu profiled out (for each q the best k is the larger root of a 2 x 2
generalised eigenproblem), :func:`pass_shape` the pass's own (q, k) and their covariance, and
:class:`ShapeFilter` learns ``(q, k0, k1)`` from them (``pressure_edge_std`` above 0).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
import math
from typing import Optional

import numpy as np
from rubberfric_ros.core.estimation.filters import Verdict
from rubberfric_ros.core.tire.gim import pressure_shape
from scipy import optimize, special

__all__ = ['TILT_LIMIT', 'EDGE_LIMITS', 'TiltMoments', 'tilt_moments', 'pass_tilt',
           'TiltFilter', 'edge_integral', 'edge_shape', 'SlidingZone', 'sliding_zone',
           'pass_shape', 'ShapeFilter']

# The tilt stays inside (-1, 1) with room to spare: at |k| = 1 one edge carries no pressure.
TILT_LIMIT = 0.9
# Step of the numerical derivatives of a pass's chi^2 in k [-] (chi^2 is a smooth rational
# function of k: central differences of this step are exact to some 1e-7 relative).
_STEP = 1e-3
_HISTORY = 16
# Points of the scan that brackets a pass's minimum of chi^2 in k.
_GRID = 37
# The edge exponent q of the sine family stays within these [-]: below 0.2 the pressure is a
# plateau with vertical edges, above 6 a peak narrower than a fifth of the patch.
EDGE_LIMITS = (0.2, 6.0)


@dataclass(frozen=True)
class TiltMoments:
    """The sums of one sliding zone that give its chi^2(k) (see the module docstring)."""

    aa: float
    ab: float
    bb: float
    ya: np.ndarray        # y_c . a, per component
    yb: np.ndarray        # y_c . b
    yy: float             # sum_c y_c . y_c
    samples: int

    def chi2(self, k: float) -> float:
        """Return the residual sum of squares [strain^2] with mu profiled out, at tilt k."""
        qq = self.aa + 2.0 * k * self.ab + k * k * self.bb
        if not qq > 0.0:
            return math.inf
        yq = self.ya + k * self.yb
        return float(self.yy - np.dot(yq, yq) / qq)


def tilt_moments(xi: np.ndarray, length: float, exponent: float, tau: np.ndarray,
                 tangent: np.ndarray, breakaway: float,
                 edge: float = 0.0) -> Optional[TiltMoments]:
    """
    Return the moments of a pass's sliding zone (samples at or behind ``breakaway``), or None.

    ``xi`` [m] the sample positions from the leading edge, ``length`` [m] the patch length the
    pass was inverted with, ``exponent`` n of the family, ``tau`` (2, N) [Pa] the shear stress
    components, ``tangent`` [Pa] the shear law's tangent at each sample. The pressure scale
    ``p0`` is left out (it cancels with mu). None with fewer than 3 sliding samples inside.
    ``edge`` q above 0: the sine family's symmetric shape ``sin(pi u)^q`` instead of n's.
    """
    u = np.asarray(xi, dtype=float) / length
    shape = edge_shape(u, edge) if edge > 0.0 else pressure_shape(u, exponent)
    keep = (np.asarray(xi) >= breakaway) & (shape > 0.0)
    if np.count_nonzero(keep) < 3:
        return None
    t = np.asarray(tangent, dtype=float)[keep]
    a = shape[keep] / t
    b = a * (1.0 - 2.0 * u[keep])
    y = np.asarray(tau, dtype=float)[:, keep] / t
    out = TiltMoments(float(a @ a), float(a @ b), float(b @ b), y @ a, y @ b,
                      float(np.sum(y * y)), int(np.count_nonzero(keep)))
    if not all(math.isfinite(v) for v in (out.aa, out.ab, out.bb, out.yy)):
        return None
    return out


def pass_tilt(moments: TiltMoments, noise: float,
              correlation: float = 0.0) -> Optional[tuple[float, float]]:
    """
    Return (one pass's own estimate of k, its variance), or None.

    The minimum of the pass's chi^2(k) on ``[-TILT_LIMIT, TILT_LIMIT]``: a scan of
    :data:`_GRID` points brackets it (chi^2 is not quadratic far from it), Newton's method
    polishes it. ``noise`` [strain^2] the sample variance (strain units), ``correlation`` rho
    of its AR(1) along the profile: the curvature of ``chi^2 / (2 noise)`` at the minimum is the
    information about k for white noise, divided by ``(1 + rho) / (1 - rho)`` for correlated
    noise. None where the minimum lies on a bound or the curvature is not positive (the zone
    does not tell k).
    """
    if not (noise > 0.0 and math.isfinite(noise)):
        return None
    grid = np.linspace(-TILT_LIMIT, TILT_LIMIT, _GRID)
    values = [moments.chi2(float(k)) for k in grid]
    best = int(np.argmin(values))
    if best in (0, _GRID - 1) or not math.isfinite(values[best]):
        return None
    k = float(grid[best])
    lo_bound, hi_bound = float(grid[best - 1]), float(grid[best + 1])
    curvature = math.nan
    for _ in range(20):
        lo, mid, hi = (moments.chi2(k - _STEP), moments.chi2(k), moments.chi2(k + _STEP))
        gradient = (hi - lo) / (2.0 * _STEP)
        curvature = (hi - 2.0 * mid + lo) / (_STEP * _STEP)
        if not curvature > 0.0:
            return None
        step = -gradient / curvature
        k = min(max(k + step, lo_bound), hi_bound)
        if abs(step) < 1e-9:
            break
    rho = min(max(float(correlation), -0.5), 0.95)
    # The noise is a floor of the residual scale: where the zone's shape is not the family's
    # (model error), the residuals say so and k is known that much less.
    scale = max(1.0, moments.chi2(k) / (max(moments.samples - 2, 1) * noise))
    information = curvature / (2.0 * scale * noise * (1.0 + rho) / (1.0 - rho))
    if not (information > 0.0 and math.isfinite(information)):
        return None
    return k, 1.0 / information


class _RandomWalkStates:
    """
    What the tilt's and the shape's filters share: a state that random-walks per component.

    Subclasses set ``prior``, ``prior_variance`` and ``walk_variance`` (arrays of one length)
    and call :meth:`reset`; each component's variance grows by its walk and never beyond its
    prior's, and :meth:`at` answers for any stamp with the latest update at or before it.
    """

    def reset(self) -> None:
        """Return to the prior."""
        self.x = self.prior.copy()
        self.p = np.diag(self.prior_variance)
        self.stamp = -math.inf
        self.updates = 0
        self.rejected = 0
        self._history: deque = deque([(-math.inf, self.x.copy(), self.p.copy())],
                                     maxlen=_HISTORY)

    @property
    def enabled(self) -> bool:
        """Return whether the state is learned (its first component's prior variance > 0)."""
        return self.prior_variance[0] > 0.0

    def at(self, stamp: float) -> tuple[np.ndarray, np.ndarray]:
        """Return (the state, its covariance) of the latest update at or before ``stamp``."""
        for kept, x, p in reversed(self._history):
            if kept <= stamp:
                return x, self._grown(p, stamp - kept if math.isfinite(kept) else 0.0)
        return self._history[0][1], self._history[0][2]

    def _grown(self, p: np.ndarray, dt: float) -> np.ndarray:
        if not (math.isfinite(dt) and dt > 0.0):
            return p
        out = p.copy()
        for i in range(len(self.prior_variance)):
            out[i, i] = min(out[i, i] + self.walk_variance[i] * dt, self.prior_variance[i])
        return out


class TiltFilter(_RandomWalkStates):
    """
    Kalman filter of the tilt ``(k0, k1 [s/m])`` of ``k = k0 + k1 |V|`` (I15).

    ``prior`` (k0, k1) at start, ``prior_std`` their standard deviations (k0's 0: nothing is
    learned), ``walk`` [1/sqrt(s)] the random walk of k0 (a tread that warms up, a tire
    pressure that changes); k1's is ``walk`` per ``speed_scale`` [m/s]. Variances never grow
    beyond the prior's. A pass further than ``gate`` standard deviations is rejected.
    """

    def __init__(self, prior: tuple, prior_std: tuple, walk: float, gate: float = 4.0,
                 speed_scale: float = 20.0) -> None:
        """Create the filter at the prior; raise ValueError on a negative or non-finite input."""
        for name, value in (('prior_std', prior_std[0]), ('prior_speed_std', prior_std[1]),
                            ('walk', walk), ('gate', gate)):
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f'{name} must be finite and >= 0, got {value!r}')
        self.prior = np.array([float(prior[0]), float(prior[1])])
        self.prior_variance = np.array([float(prior_std[0]) ** 2, float(prior_std[1]) ** 2])
        self.walk_variance = np.array([walk * walk, (walk / speed_scale) ** 2])
        self.gate = float(gate)
        self.reset()

    def tilt(self, stamp: float, speed: float) -> tuple[float, float]:
        """Return (k, its variance) at ``stamp`` and rolling speed ``speed`` [m/s]."""
        x, p = self.at(stamp)
        h = np.array([1.0, abs(speed)])
        k = float(h @ x)
        return min(max(k, -TILT_LIMIT), TILT_LIMIT), float(h @ p @ h)

    def remaining(self, stamp: float, speed: float) -> float:
        """
        Return the share of k's prior standard deviation left at ``stamp`` and ``speed`` [-].

        1 when nothing is learned; what the pressure-shape consider term of the friction
        filter is scaled by where the lean is a state (a bias that is a state is not also a
        consider parameter at its full prior width).
        """
        if not self.enabled:
            return 1.0
        h = np.array([1.0, abs(speed)])
        prior = float(h @ (self.prior_variance * h))
        _, variance = self.tilt(stamp, speed)
        return math.sqrt(min(1.0, max(variance, 0.0) / prior)) if prior > 0.0 else 1.0

    def update(self, stamp: float, speed: float, z: float, variance: float) -> Verdict:
        """Take one pass's estimate ``z`` of k (``variance``) at rolling ``speed`` [m/s]."""
        if not (self.enabled and math.isfinite(z) and math.isfinite(variance)
                and variance > 0.0 and math.isfinite(speed)):
            return Verdict.REJECTED
        p = self._grown(self.p, stamp - self.stamp if math.isfinite(self.stamp) else 0.0)
        h = np.array([1.0, abs(speed)])
        ph = p @ h
        s = float(h @ ph) + variance
        innovation = z - float(h @ self.x)
        self.stamp = max(self.stamp, stamp)
        if innovation * innovation > self.gate * self.gate * s:
            self.p = p
            self.rejected += 1
            self._history.append((self.stamp, self.x.copy(), p.copy()))
            return Verdict.REJECTED
        gain = ph / s
        a = np.eye(2) - np.outer(gain, h)
        # Joseph's form keeps the covariance symmetric and positive.
        self.p = a @ p @ a.T + variance * np.outer(gain, gain)
        self.x = self.x + gain * innovation
        # A tilt outside the family's range is not a pressure: held at the bound.
        k_now = float(h @ self.x)
        if abs(k_now) > TILT_LIMIT:
            self.x[0] += math.copysign(TILT_LIMIT, k_now) - k_now
        self.updates += 1
        self._history.append((self.stamp, self.x.copy(), self.p.copy()))
        return Verdict.ACCEPTED


def edge_integral(q: float) -> float:
    """Return ``int_0^1 sin(pi u)^q du = Gamma((q + 1)/2) / (sqrt(pi) Gamma(q/2 + 1))`` [-]."""
    return float(math.exp(special.gammaln(0.5 * (q + 1.0)) - special.gammaln(0.5 * q + 1.0))
                 / math.sqrt(math.pi))


def edge_shape(u, q: float, tilt: float = 0.0) -> np.ndarray:
    """
    Return ``sin(pi u)^q (1 + k (1 - 2u))`` [-] at ``u = xi / l`` (0 outside [0, 1]).

    The sine family with a free edge exponent q > 0 (the pressure falls like ``(1 - u)^q`` at
    the trailing edge, like ``u^q`` at the leading one) and the lean k of I15; divided by
    :func:`edge_integral` it integrates to 1 over the patch for every ``|k| < 1``.
    """
    u = np.asarray(u, dtype=float)
    inside = (u > 0.0) & (u < 1.0)
    c = np.clip(u, 0.0, 1.0)
    # sin(pi u) = sin(pi (1 - u)): the nearer edge's form keeps its digits at both edges.
    base = np.sin(np.pi * np.minimum(c, 1.0 - c))
    with np.errstate(divide='ignore'):
        shape = np.exp(q * np.log(base))
    if tilt != 0.0:
        shape = shape * (1.0 + tilt * (1.0 - 2.0 * c))
    return np.where(inside, shape, 0.0)


@dataclass(frozen=True)
class SlidingZone:
    """
    One pass's sliding zone for the joint fit of (q, k): positions and the stress in noise units.

    ``u`` (N,) [-] the samples' positions over the patch, ``tangent`` (N,) [Pa] the shear law's
    tangent there (``a_i = s(u_i) / t_i`` puts the fit in strain-noise units), ``y`` (2, N) the
    stress components over the tangent [-].
    """

    u: np.ndarray
    tangent: np.ndarray
    y: np.ndarray

    @property
    def samples(self) -> int:
        """Return the number of sliding samples."""
        return int(self.u.size)

    @property
    def start(self) -> float:
        """Return the zone's first position [-] (the breakaway over the patch length)."""
        return float(self.u[0]) if self.u.size else math.nan

    def profile(self, q: float) -> tuple[float, float]:
        """
        Return (chi^2 [strain^2], k) at edge exponent q with mu and k profiled out.

        ``chi^2(k) = yy - R(v)``, ``R = v' M v / v' G v`` with ``v = (1, k)``,
        ``M = sum_c (y_c.a, y_c.b)'(y_c.a, y_c.b)``, ``G`` the Gram matrix of (a, b): R's
        maximum over v is the larger root of ``det(M - lambda G) = 0``. Where that k lies
        beyond ``TILT_LIMIT`` the better bound is taken (R has one maximum along the line).
        """
        a = edge_shape(self.u, q) / self.tangent
        b = a * (1.0 - 2.0 * self.u)
        ya, yb = self.y @ a, self.y @ b
        aa, ab, bb = float(a @ a), float(a @ b), float(b @ b)
        m11, m12, m22 = float(ya @ ya), float(ya @ yb), float(yb @ yb)
        yy = float(np.sum(self.y * self.y))
        # det(M - lambda G) = A lambda^2 + B lambda + C.
        big_a = aa * bb - ab * ab
        big_b = -(m11 * bb + m22 * aa - 2.0 * m12 * ab)
        big_c = m11 * m22 - m12 * m12
        k = math.nan
        if big_a > 0.0:
            disc = max(big_b * big_b - 4.0 * big_a * big_c, 0.0)
            lam = (-big_b + math.sqrt(disc)) / (2.0 * big_a)
            # (M - lambda G) v = 0, first row: (m11 - lam aa) + k (m12 - lam ab) = 0.
            d1, d2 = m12 - lam * ab, m22 - lam * bb
            if abs(d1) >= abs(d2) and d1 != 0.0:
                k = -(m11 - lam * aa) / d1
            elif d2 != 0.0:
                k = -(m12 - lam * ab) / d2
        candidates = [k] if math.isfinite(k) and abs(k) <= TILT_LIMIT \
            else [-TILT_LIMIT, TILT_LIMIT]
        best = (math.inf, math.nan)
        for kk in candidates:
            value = self.chi2(q, kk, (aa, ab, bb, ya, yb, yy))
            if value < best[0]:
                best = (value, kk)
        return best

    def chi2(self, q: float, k: float, sums: Optional[tuple] = None) -> float:
        """Return the residual sum of squares [strain^2] at (q, k) with mu profiled out."""
        if sums is None:
            a = edge_shape(self.u, q) / self.tangent
            b = a * (1.0 - 2.0 * self.u)
            sums = (float(a @ a), float(a @ b), float(b @ b), self.y @ a, self.y @ b,
                    float(np.sum(self.y * self.y)))
        aa, ab, bb, ya, yb, yy = sums
        qq = aa + 2.0 * k * ab + k * k * bb
        if not qq > 0.0:
            return math.inf
        yq = ya + k * yb
        return float(yy - np.dot(yq, yq) / qq)


def sliding_zone(xi: np.ndarray, length: float, tau: np.ndarray, tangent: np.ndarray,
                 breakaway: float) -> Optional[SlidingZone]:
    """
    Return a pass's sliding zone (samples at or behind ``breakaway`` inside the patch), or None.

    Arguments as :func:`tilt_moments` (no exponent: q is what the zone is fitted for). None
    with fewer than 4 sliding samples inside, or a stress that is not finite.
    """
    u = np.asarray(xi, dtype=float) / length
    keep = (np.asarray(xi) >= breakaway) & (u > 0.0) & (u < 1.0)
    if np.count_nonzero(keep) < 4:
        return None
    t = np.asarray(tangent, dtype=float)[keep]
    y = np.asarray(tau, dtype=float)[:, keep] / t
    if not (np.all(np.isfinite(y)) and np.all(t > 0.0)):
        return None
    return SlidingZone(u[keep], t, y)


def pass_shape(zone: SlidingZone, noise: float,
               correlation: float = 0.0) -> Optional[tuple[np.ndarray, np.ndarray]]:
    """
    Return (one pass's own (q, k), their 2 x 2 covariance), or None.

    The minimum of the zone's chi^2 over q in :data:`EDGE_LIMITS` (k and mu profiled out,
    Brent's method on a bracket from a 12-point scan of log q); the covariance is the inverse
    of the Hessian of ``chi^2 / (2 s noise)`` there (central differences), ``s`` as in
    :func:`pass_tilt` (the AR(1) noise, and the residual scale where it is larger than the
    noise). None where the minimum lies on a bound of q or k, or the Hessian is not positive
    definite (the zone does not tell the shape).
    """
    if not (noise > 0.0 and math.isfinite(noise)):
        return None
    grid = np.geomspace(EDGE_LIMITS[0], EDGE_LIMITS[1], 12)
    values = [zone.profile(float(q))[0] for q in grid]
    best = int(np.argmin(values))
    if best in (0, grid.size - 1) or not math.isfinite(values[best]):
        return None
    found = optimize.minimize_scalar(lambda lq: zone.profile(math.exp(lq))[0],
                                     bracket=(math.log(grid[best - 1]), math.log(grid[best]),
                                              math.log(grid[best + 1])),
                                     method='brent', options={'xtol': 1e-6})
    q = math.exp(float(found.x))
    chi, k = zone.profile(q)
    if not (EDGE_LIMITS[0] < q < EDGE_LIMITS[1]) or not abs(k) < TILT_LIMIT - _STEP:
        return None
    hq, hk = 1e-3 * q, _STEP
    f = zone.chi2
    fqq = (f(q + hq, k) - 2.0 * chi + f(q - hq, k)) / (hq * hq)
    fkk = (f(q, k + hk) - 2.0 * chi + f(q, k - hk)) / (hk * hk)
    fqk = (f(q + hq, k + hk) - f(q + hq, k - hk) - f(q - hq, k + hk)
           + f(q - hq, k - hk)) / (4.0 * hq * hk)
    hessian = np.array([[fqq, fqk], [fqk, fkk]])
    rho = min(max(float(correlation), -0.5), 0.95)
    dof = max(zone.samples * (2 if np.any(zone.y[1] != 0.0) else 1) - 4, 1)
    scale = max(1.0, chi / (dof * noise))
    information = hessian / (2.0 * scale * noise * (1.0 + rho) / (1.0 - rho))
    if not (np.all(np.isfinite(information)) and information[0, 0] > 0.0
            and np.linalg.det(information) > 0.0):
        return None
    return np.array([q, k]), np.linalg.inv(information)


class ShapeFilter(_RandomWalkStates):
    """
    Kalman filter of the sine family's shape ``(q, k0, k1 [s/m])``, ``k = k0 + k1 |V|``.

    Each pass's own (q, k) of :func:`pass_shape` is a measurement ``z = H x`` with
    ``H = [[1, 0, 0], [0, 1, |V|]]``. ``prior`` (q, k0, k1), ``prior_std`` their standard
    deviations (a state with 0 is not learned), ``walk`` [1/sqrt(s)] the random walk of q and
    k0 (k1's is ``walk`` per ``speed_scale`` [m/s]); variances never grow beyond the prior's;
    a pass whose Mahalanobis distance exceeds ``gate`` (on two degrees of freedom) is rejected.
    """

    def __init__(self, prior: tuple, prior_std: tuple, walk: float, gate: float = 4.0,
                 speed_scale: float = 20.0) -> None:
        """Create the filter at the prior; raise ValueError on a negative or non-finite input."""
        for name, value in zip(('prior_edge_std', 'prior_std', 'prior_speed_std'),
                               prior_std):
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f'{name} must be finite and >= 0, got {value!r}')
        for name, value in (('walk', walk), ('gate', gate)):
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f'{name} must be finite and >= 0, got {value!r}')
        if not EDGE_LIMITS[0] <= prior[0] <= EDGE_LIMITS[1]:
            raise ValueError(f'the edge exponent must lie in {EDGE_LIMITS}, got {prior[0]!r}')
        self.prior = np.array([float(v) for v in prior])
        self.prior_variance = np.array([float(v) ** 2 for v in prior_std])
        self.walk_variance = np.array([walk * walk, walk * walk, (walk / speed_scale) ** 2])
        self.gate = float(gate)
        self.reset()

    def edge(self, stamp: float) -> tuple[float, float]:
        """Return (q, its variance) at ``stamp``."""
        x, p = self.at(stamp)
        return float(x[0]), float(p[0, 0])

    def tilt(self, stamp: float, speed: float) -> tuple[float, float]:
        """Return (k, its variance) at ``stamp`` and rolling speed ``speed`` [m/s]."""
        x, p = self.at(stamp)
        h = np.array([0.0, 1.0, abs(speed)])
        return min(max(float(h @ x), -TILT_LIMIT), TILT_LIMIT), float(h @ p @ h)

    def remaining(self, stamp: float, speed: float) -> float:
        """
        Return the share of the shape's prior standard deviation left [-] (1: nothing learned).

        The larger of q's and k's shares: the consider term of the friction filter stays as
        wide as the less known of the two leaves it.
        """
        if not self.enabled:
            return 1.0
        x, p = self.at(stamp)
        share = 0.0
        for h in (np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, abs(speed)])):
            prior = float(h @ (self.prior_variance * h))
            if prior > 0.0:
                share = max(share, min(1.0, max(float(h @ p @ h), 0.0) / prior))
        return math.sqrt(share)

    def update(self, stamp: float, speed: float, z: np.ndarray,
               covariance: np.ndarray) -> Verdict:
        """Take one pass's (q, k) ``z`` (2 x 2 ``covariance``) at rolling ``speed`` [m/s]."""
        z = np.asarray(z, dtype=float)
        covariance = np.asarray(covariance, dtype=float)
        if not (self.enabled and np.all(np.isfinite(z)) and np.all(np.isfinite(covariance))
                and math.isfinite(speed)):
            return Verdict.REJECTED
        p = self._grown(self.p, stamp - self.stamp if math.isfinite(self.stamp) else 0.0)
        # A state with no prior width is not learned: its row of H is left out.
        h = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, abs(speed)]])
        if self.prior_variance[1] == 0.0 and self.prior_variance[2] == 0.0:
            h, z, covariance = h[:1], z[:1], covariance[:1, :1]
        s = h @ p @ h.T + covariance
        innovation = z - h @ self.x
        self.stamp = max(self.stamp, stamp)
        try:
            s_inv = np.linalg.inv(s)
        except np.linalg.LinAlgError:
            return Verdict.REJECTED
        distance = float(innovation @ s_inv @ innovation)
        if not (distance <= self.gate * self.gate):
            self.p = p
            self.rejected += 1
            self._history.append((self.stamp, self.x.copy(), p.copy()))
            return Verdict.REJECTED
        gain = p @ h.T @ s_inv
        a = np.eye(3) - gain @ h
        # Joseph's form keeps the covariance symmetric and positive.
        self.p = a @ p @ a.T + gain @ covariance @ gain.T
        self.x = self.x + gain @ innovation
        self.x[0] = min(max(self.x[0], EDGE_LIMITS[0]), EDGE_LIMITS[1])
        k_now = float(self.x[1] + self.x[2] * abs(speed))
        if abs(k_now) > TILT_LIMIT:
            self.x[1] += math.copysign(TILT_LIMIT, k_now) - k_now
        self.updates += 1
        self._history.append((self.stamp, self.x.copy(), self.p.copy()))
        return Verdict.ACCEPTED
