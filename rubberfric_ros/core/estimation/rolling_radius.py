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
The rolling radius learned per load from the adhesion zone's longitudinal slope (I13).

A tire's effective rolling radius R_e falls with load, by a share of the vertical deflection
(Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., sec. 2.2 and the Magic Formula's loaded and
effective radius: for a radial tire far less than the deflection itself). Over the loads of a
drive it is taken linear in the deflection the load gives through the vertical stiffness:

    R_e(Fz) = R_ref - eta (Fz - F_ref) / k_z

with ``R_ref`` the radius at the reference load F_ref (``normal_load``), ``eta`` [-] the share
of the deflection the rolling radius loses and ``k_z`` the configured vertical stiffness (only
a scale: eta absorbs its error). :class:`RadiusFilter` is the Kalman filter of
``(R_ref, eta)`` with a random walk on each; a pass near free rolling measures the theoretical
slip ``1 - V_x / (omega R_e(Fz))``, linearised at the current estimate, at the load of its
cycle: the row ``h (1, d)`` with ``h = V_x / (omega R_e^2)`` and ``d = -(Fz - F_ref) / k_z``.
With eta's prior standard deviation 0 it is the scalar filter of R_e alone.
"""

from __future__ import annotations

from collections import deque
import math

from rubberfric_ros.core.estimation.filters import run_mean, Verdict

__all__ = ['RadiusFilter']

# Snapshots kept: a cycle waits a few ms for its inputs, passes come every ~0.1 s.
_HISTORY = 16


class RadiusFilter:
    """
    Kalman filter of the rolling radius at the reference load and its fall with load.

    ``radius`` [m] and ``radius_std`` [m] the prior of R_ref (std 0: nothing is learned, the
    filter holds the prior), ``walk`` [m/sqrt(s)] its random walk; ``share`` [-] and
    ``share_std`` [-] the prior of eta (std 0: eta stays ``share``), ``share_walk``
    [1/sqrt(s)]; ``reference_load`` F_ref [N] and ``stiffness`` k_z [N/m]. Variances grow by
    the walks, never beyond the priors'. An innovation beyond ``gate`` standard deviations is
    rejected; ``reinit_count`` consecutive rejected ones that agree with each other restart
    R_ref at their mean (eta kept) with the prior variances. R_ref is kept within
    ``bounds`` [m], eta within ``share_bounds``.
    """

    def __init__(self, radius: float, radius_std: float, walk: float, share: float,
                 share_std: float, share_walk: float, reference_load: float, stiffness: float,
                 bounds: tuple, share_bounds: tuple = (-1.0, 1.0), gate: float = 3.0,
                 reinit_count: int = 5) -> None:
        """Create the filter at the prior; raise ValueError on a non-finite input."""
        for name, value in (('radius_std', radius_std), ('walk', walk),
                            ('share_std', share_std), ('share_walk', share_walk),
                            ('gate', gate), ('reference_load', reference_load)):
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f'{name} must be finite and >= 0, got {value!r}')
        if not (math.isfinite(stiffness) and stiffness > 0.0):
            raise ValueError(f'stiffness must be finite and > 0, got {stiffness!r}')
        if not (bounds[0] <= radius <= bounds[1] and share_bounds[0] <= share
                <= share_bounds[1]):
            raise ValueError(f'prior ({radius!r}, {share!r}) outside its bounds')
        self.prior = (float(radius), float(share))
        self.prior_variance = (float(radius_std) ** 2, float(share_std) ** 2)
        self.walk_variance = (float(walk) ** 2, float(share_walk) ** 2)
        self.reference_load = float(reference_load)
        self.stiffness = float(stiffness)
        self.bounds = (float(bounds[0]), float(bounds[1]))
        self.share_bounds = (float(share_bounds[0]), float(share_bounds[1]))
        self.gate = float(gate)
        self.reinit_count = int(reinit_count)
        self.reset()

    def reset(self) -> None:
        """Return to the prior."""
        self.value = self.prior
        self.covariance = (self.prior_variance[0], 0.0, self.prior_variance[1])
        self.stamp = -math.inf
        self.updates = 0
        self.rejected = 0
        self.last_innovation = math.nan
        self.last_innovation_variance = math.nan
        self.last_gated = False
        self._pending: list = []
        self._history: deque = deque([(-math.inf, self.value, self.covariance)],
                                     maxlen=_HISTORY)

    @property
    def enabled(self) -> bool:
        """Return whether anything is learned (R_ref's prior variance above 0)."""
        return self.prior_variance[0] > 0.0

    def deflection(self, load: float) -> float:
        """Return d = -(Fz - F_ref) / k_z [m], the factor of eta in R_e(Fz)."""
        return (self.reference_load - load) / self.stiffness

    def _grown(self, covariance: tuple, dt: float) -> tuple:
        p00, p01, p11 = covariance
        q0, q1 = self.walk_variance
        v0, v1 = self.prior_variance
        return min(p00 + q0 * dt, v0), p01, min(p11 + q1 * dt, v1)

    def at(self, stamp: float) -> tuple:
        """
        Return ((R_ref [m], eta [-]), (P_RR, P_Re, P_ee)) of the latest update at ``stamp``.

        The variances have grown by the walks since that update (``stamp`` inf: the latest
        update's own).
        """
        history = self._history
        for kept, value, covariance in reversed(history):
            if kept <= stamp:
                if math.isfinite(kept) and math.isfinite(stamp):
                    return value, self._grown(covariance, stamp - kept)
                return value, covariance
        return history[0][1], history[0][2]

    def radius_at(self, stamp: float, load: float) -> tuple[float, float]:
        """Return R_e [m] at ``load`` [N] and ``stamp`` [s], and its variance [m^2]."""
        (radius, share), (p00, p01, p11) = self.at(stamp)
        d = (self.reference_load - load) / self.stiffness
        return radius + share * d, p00 + 2.0 * d * p01 + d * d * p11

    def update(self, stamp: float, z: float, h: float, load: float,
               variance: float) -> Verdict:
        """
        Take one measurement ``z = h (R_ref + eta d(load))`` with noise ``variance``.

        ``h`` [1/m] the slip's derivative in the radius, ``load`` [N] the cycle's. Returns what
        was done; ``h = 0``, a non-finite input or nothing learned change nothing.
        """
        if not (self.enabled and math.isfinite(z) and math.isfinite(h) and h != 0.0
                and math.isfinite(load) and math.isfinite(variance) and variance >= 0.0):
            return Verdict.REJECTED
        d = self.deflection(load)
        p00, p01, p11 = self.covariance
        if math.isfinite(self.stamp):
            p00, p01, p11 = self._grown(self.covariance, max(0.0, stamp - self.stamp))
        radius, share = self.value
        # The row H = h (1, d); P H^T and the innovation's variance.
        a0, a1 = h * (p00 + d * p01), h * (p01 + d * p11)
        innovation = z - h * (radius + d * share)
        s = h * (a0 + d * a1) + variance
        self.last_innovation, self.last_innovation_variance = innovation, s
        self.stamp = max(self.stamp, stamp)
        self.last_gated = innovation * innovation > self.gate * self.gate * s
        if self.last_gated:
            self.covariance = (p00, p01, p11)
            self.rejected += 1
            # A run of rejected measurements: a real change if they agree with each other.
            self._pending, mean = run_mean(self._pending, (z / h - d * share, variance / (h * h)),
                                           self.reinit_count, self.gate, self.bounds)
            if mean is None:
                self._history.append((self.stamp, self.value, self.covariance))
                return Verdict.REJECTED
            self.value = (mean, share)
            self.covariance = (self.prior_variance[0], 0.0, self.prior_variance[1])
            self.updates += 1
            self._history.append((self.stamp, self.value, self.covariance))
            return Verdict.REINITIALISED
        self._pending = []
        k0, k1 = a0 / s, a1 / s
        self.value = (min(max(radius + k0 * innovation, self.bounds[0]), self.bounds[1]),
                      min(max(share + k1 * innovation, self.share_bounds[0]),
                          self.share_bounds[1]))
        # P - K S K^T (K = P H^T / s), symmetric by construction.
        self.covariance = (p00 - k0 * a0, p01 - k0 * a1, p11 - k1 * a1)
        self.updates += 1
        self._history.append((self.stamp, self.value, self.covariance))
        return Verdict.ACCEPTED
