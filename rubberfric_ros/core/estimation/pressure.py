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
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
import math
from typing import Optional

import numpy as np

from rubberfric_ros.core.estimation.filters import Verdict
from rubberfric_ros.core.tire.gim import pressure_shape

__all__ = ['TILT_LIMIT', 'TiltMoments', 'tilt_moments', 'pass_tilt', 'TiltFilter']

# The tilt stays inside (-1, 1) with room to spare: at |k| = 1 one edge carries no pressure.
TILT_LIMIT = 0.9
# Step of the numerical derivatives of a pass's chi^2 in k [-] (chi^2 is a smooth rational
# function of k: central differences of this step are exact to some 1e-7 relative).
_STEP = 1e-3
_HISTORY = 16
# Points of the scan that brackets a pass's minimum of chi^2 in k.
_GRID = 37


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
                 tangent: np.ndarray, breakaway: float) -> Optional[TiltMoments]:
    """
    Return the moments of a pass's sliding zone (samples at or behind ``breakaway``), or None.

    ``xi`` [m] the sample positions from the leading edge, ``length`` [m] the patch length the
    pass was inverted with, ``exponent`` n of the family, ``tau`` (2, N) [Pa] the shear stress
    components, ``tangent`` [Pa] the shear law's tangent at each sample. The pressure scale
    ``p0`` is left out (it cancels with mu). None with fewer than 3 sliding samples inside.
    """
    u = np.asarray(xi, dtype=float) / length
    shape = pressure_shape(u, exponent)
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


class TiltFilter:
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
        """Return whether the tilt is learned (k0's prior variance above 0)."""
        return self.prior_variance[0] > 0.0

    def at(self, stamp: float) -> tuple[np.ndarray, np.ndarray]:
        """Return ((k0, k1), their 2 x 2 covariance) of the latest update at or before stamp."""
        for kept, x, p in reversed(self._history):
            if kept <= stamp:
                return x, self._grown(p, stamp - kept if math.isfinite(kept) else 0.0)
        return self._history[0][1], self._history[0][2]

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

    def _grown(self, p: np.ndarray, dt: float) -> np.ndarray:
        if not (math.isfinite(dt) and dt > 0.0):
            return p
        out = p.copy()
        for i in range(2):
            out[i, i] = min(out[i, i] + self.walk_variance[i] * dt, self.prior_variance[i])
        return out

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
