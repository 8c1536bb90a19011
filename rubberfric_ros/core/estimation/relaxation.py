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
The relaxation length learned from the lag of the measured slip behind the kinematic one (I14).

A tread pass's adhesion zone grows at the slip its bristles' bases see (Pacejka, *Tire and
Vehicle Dynamics*, 3rd ed., sec. 3.2); that slip lags the kinematic slip of the wheel's
velocity by the carcass's share of the relaxation length, and the pass reports it at the time
the element crossed the middle of the samples the slope is fitted to. So the lateral slope of a
pass is predicted from the cycles' kinematic slip by the first-order recurrence of I3 run at
the lag ``sigma - l / 3`` (the brush's own build-up over the first rolled contact length, the
area ``l / 3`` above its force's ``2 s/l - (s/l)^2``, is in ``sigma`` but not in the slope),
evaluated that far behind the pass's stamp:

    z = g s'(t_m; sigma - l/3) + b + noise,   t_m = t_pass - (l - x_m) / V_c

``s'`` and its derivative ``ds'/dsigma`` (carried through the recurrence,
:func:`relaxed_slip`) linearise the measurement in sigma; ``g`` is what is left of the
sensor's gain after the learned one of I13 and ``b`` a slip-angle offset (a lateral velocity
or yaw-rate bias of the wheel): both are states here too, since either would otherwise read as
a lag. :class:`RelaxationFilter` is the extended Kalman filter of ``(sigma, g, b)``, random
walks on each, a gate on the innovation, and an excitation test: a pass whose slip does not
change enough to tell sigma (its ``ds'/dsigma`` small against the noise) updates g and b only
(sigma's gain set to zero, the covariance by Joseph's form, so sigma is not moved through its
correlation either).
"""

from __future__ import annotations

from collections import deque
import math
from typing import Optional, Sequence

from rubberfric_ros.core.estimation.filters import Verdict

__all__ = ['RelaxationFilter', 'relaxed_slip']

# Snapshots kept (a cycle waits a few ms for its inputs; passes come every ~0.1 s).
_HISTORY = 16


def relaxed_slip(rows: Sequence[tuple], sigma: float, until: float,
                 max_gap: float) -> Optional[tuple[float, float]]:
    """
    Return (s', ds'/dsigma) of the first-order recurrence at stamp ``until`` [s], or None.

    ``rows`` are the cycles (stamp [s], speed [m/s], kinematic slip [-]) in rising stamp order;
    the recurrence starts at the steady state of the first row (s' = s, derivative 0) and takes
    each cycle's slip as held over the interval before it (I3): ``s' += (s - s') k``,
    ``k = 1 - exp(-V dt / sigma)``, and ``d s'/d sigma`` through the same steps,
    ``d' = d (1 - k) - (s - s') (1 - k) V dt / sigma^2``. The last step ends at ``until`` with
    the slip of the first cycle after it. None when a gap between cycles exceeds ``max_gap``
    [s], when ``until`` lies outside the rows, or ``sigma`` is not positive.
    """
    if not sigma > 0.0 or len(rows) < 2 or not rows[0][0] <= until <= rows[-1][0]:
        return None
    previous = rows[0][0]
    value, derivative = rows[0][2], 0.0
    inv = 1.0 / sigma
    for stamp, speed, slip in rows[1:]:
        dt = min(stamp, until) - previous
        if stamp - previous > max_gap:
            return None
        if dt > 0.0:
            a = abs(speed) * dt * inv
            keep = math.exp(-a)
            error = slip - value
            derivative = derivative * keep - error * keep * a * inv
            value += error * (1.0 - keep)
        if stamp >= until:
            return value, derivative
        previous = stamp
    return value, derivative


class RelaxationFilter:
    """
    Extended Kalman filter of ``x = (sigma [m], g [-], b [-])``, seen as ``z = g s'(sigma) + b``.

    ``prior`` sigma at start and ``prior_std`` its standard deviation (0: nothing is learned),
    ``walk`` [m/sqrt(s)] lets sigma follow a change (a load, a warmer tread); ``gain_std`` and
    ``offset_std`` the prior standard deviations of g (around 1) and b (around 0), with walks
    ``gain_walk`` [1/sqrt(s)], ``offset_walk`` [1/sqrt(s)]. Each variance grows by its walk and
    never beyond its prior. An innovation beyond ``gate`` standard deviations is rejected;
    sigma is kept within ``bounds`` [m].
    """

    def __init__(self, prior: float, prior_std: float, walk: float, gain_std: float,
                 offset_std: float, gain_walk: float, offset_walk: float, gate: float = 4.0,
                 bounds: tuple = (1e-3, 10.0)) -> None:
        """Create the filter at the prior; raise ValueError on a non-finite or negative input."""
        for name, value in (('prior', prior), ('prior_std', prior_std), ('walk', walk),
                            ('gain_std', gain_std), ('offset_std', offset_std),
                            ('gain_walk', gain_walk), ('offset_walk', offset_walk),
                            ('gate', gate)):
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f'{name} must be finite and >= 0, got {value!r}')
        self.prior = (float(prior), 1.0, 0.0)
        self.prior_variance = (float(prior_std) ** 2, float(gain_std) ** 2,
                               float(offset_std) ** 2)
        self.walk_variance = (float(walk) ** 2, float(gain_walk) ** 2, float(offset_walk) ** 2)
        self.gate = float(gate)
        self.bounds = (float(bounds[0]), float(bounds[1]))
        self.reset()

    def reset(self) -> None:
        """Return to the prior."""
        self.x = list(self.prior)
        self.p = [[self.prior_variance[i] if i == j else 0.0 for j in range(3)]
                  for i in range(3)]
        self.stamp = -math.inf
        self.updates = 0
        self.excited = 0
        self.rejected = 0
        self.last_innovation = math.nan
        self.last_innovation_variance = math.nan
        self.last_gated = False
        self._history: deque = deque([(-math.inf, self.prior[0], self.prior_variance[0])],
                                     maxlen=_HISTORY)

    @property
    def enabled(self) -> bool:
        """Return whether sigma is learned (a prior variance above 0)."""
        return self.prior_variance[0] > 0.0

    def at(self, stamp: float) -> tuple[float, float]:
        """Return (sigma [m], its variance [m^2]) of the latest update at or before ``stamp``."""
        for kept, value, variance in reversed(self._history):
            if kept <= stamp:
                grown = variance + self.walk_variance[0] * (stamp - kept) \
                    if math.isfinite(kept) and math.isfinite(stamp) else variance
                return value, min(grown, self.prior_variance[0])
        return self._history[0][1], self._history[0][2]

    def _predicted(self, stamp: float) -> list:
        p = [row[:] for row in self.p]
        if math.isfinite(self.stamp):
            dt = max(0.0, stamp - self.stamp)
            for i in range(3):
                p[i][i] = min(p[i][i] + self.walk_variance[i] * dt, self.prior_variance[i])
        return p

    def update(self, stamp: float, z: float, relaxed: float, derivative: float,
               variance: float, excitation: float) -> Verdict:
        """
        Take one pass's slope and its prediction; return what was done.

        ``z`` [-] the slope, ``relaxed`` s' [-] and ``derivative`` ds'/dsigma [1/m] at the
        current sigma, ``variance`` the measurement's noise. sigma is updated only when the
        pass alone would take at least the share ``excitation`` off its prior variance,
        ``h^2 P0 / (h^2 P0 + R) >= excitation`` with ``h = g ds'/dsigma``; otherwise g and b
        only. A non-finite input changes nothing.
        """
        if not (self.enabled and math.isfinite(z) and math.isfinite(relaxed)
                and math.isfinite(derivative) and math.isfinite(variance) and variance >= 0.0):
            return Verdict.REJECTED
        p = self._predicted(stamp)
        sigma, g, b = self.x
        h = (g * derivative, relaxed, 1.0)
        ph = [sum(p[i][j] * h[j] for j in range(3)) for i in range(3)]
        s = sum(h[i] * ph[i] for i in range(3)) + variance
        innovation = z - (g * relaxed + b)
        self.last_innovation, self.last_innovation_variance = innovation, s
        self.stamp = max(self.stamp, stamp)
        self.last_gated = innovation * innovation > self.gate * self.gate * s
        if self.last_gated:
            self.p = p
            self.rejected += 1
            self._history.append((self.stamp, sigma, p[0][0]))
            return Verdict.REJECTED
        k = [ph[i] / s for i in range(3)]
        informative = h[0] * h[0] * self.prior_variance[0]
        if informative < excitation * (informative + variance):
            # Not excited: sigma keeps its value and, through Joseph's form, its covariance.
            k[0] = 0.0
        else:
            self.excited += 1
        # Joseph's form: the covariance of the estimate for any gain, the optimal one included.
        a = [[(1.0 if i == j else 0.0) - k[i] * h[j] for j in range(3)] for i in range(3)]
        ap = [[sum(a[i][m] * p[m][j] for m in range(3)) for j in range(3)] for i in range(3)]
        self.p = [[sum(ap[i][m] * a[j][m] for m in range(3)) + k[i] * k[j] * variance
                   for j in range(3)] for i in range(3)]
        self.x = [x + ki * innovation for x, ki in zip(self.x, k)]
        self.x[0] = min(max(self.x[0], self.bounds[0]), self.bounds[1])
        self.updates += 1
        self._history.append((self.stamp, self.x[0], self.p[0][0]))
        return Verdict.ACCEPTED
