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
The brush model's force error measured from the tread passes, the floor of the force bands (I16).

A pass's stress profile integrates to the tire's force directly; the model's force at the
pass's cycle differs from it by the model's own error (pressure shape, friction against
sliding speed, carcass transients, slip), which no other term of the cycle's covariance holds.
Its relative variance per axis, ``e = (F_tread - F_model) / Fz``, is kept as a running mean of
e^2 over the passes with the parameter ``force_model_error`` as its prior, worth
``prior_passes`` passes, and a memory of ``memory`` passes (the weight of a new pass is
``1 / (prior_passes + n)`` for its n-th pass, and ``1 / memory`` once that is reached), so a
change of the road or the tire is followed. The tread force's own noise is inside e (a few
tens of newtons on the bundled sensors, a few tenths of a per cent of Fz): the measured floor
errs on the wide side by that much.

With ``rate_scale`` above 0 the floor also grows with the force the tire's relaxation holds
back, ``e^2 ~ a + b r^2`` with ``r = (sigma / V) (dF/dt) / Fz`` [-] (about the model force at
the kinematic slip minus that at the relaxed slip, over Fz): a relaxation length off by a share
``d`` of itself makes the model's force run ``d sigma / V`` ahead of or behind the tire's, an
error ``d r``, so ``b`` is ``d``'s mean square. ``a`` and ``b`` are fitted per axis by running
least squares with the same weights as the mean, from the prior ``a = force_model_error^2``
and ``b = lag_prior``, worth ``prior_passes`` passes: half at a steady force, half at
``r = rate_scale``.
"""

from __future__ import annotations

import math

__all__ = ['ForceError']


class ForceError:
    """Running relative variance of the model force's error per axis (x, y) [-]."""

    def __init__(self, prior: float, prior_passes: float, memory: float,
                 rate_scale: float = 0.0, lag_prior: float = 0.0) -> None:
        """
        Start from ``prior`` [-] (a relative standard deviation) worth ``prior_passes``.

        ``rate_scale`` [-] above 0: the floor grows with the relaxation's held-back force, from
        the prior ``lag_prior`` [-] for its coefficient (module doc).
        """
        self.prior = float(prior)
        self.prior_passes = float(prior_passes)
        self.memory = max(float(memory), self.prior_passes + 1.0)
        self.rate_scale = float(rate_scale)
        self.lag_prior = float(lag_prior)
        self.reset()

    def reset(self) -> None:
        """Return to the prior."""
        v = self.prior * self.prior
        self.variance = (v, v)
        self.passes = 0
        # Per axis the running means of (phi phi^T, phi e^2), phi = (1, r^2), start as the
        # prior's: half of its passes at r = 0 with e^2 = p^2, half at r = rate_scale with
        # e^2 = p^2 + b0 rate_scale^2, whose fit is (p^2, b0); prior_passes weigh it through
        # the running mean's weights.
        q = self.rate_scale ** 2
        b0 = self.lag_prior if q > 0.0 else 0.0
        start = [1.0, 0.5 * q, 0.5 * q * q, v + 0.5 * b0 * q, 0.5 * q * (v + b0 * q)]
        self._moments = [list(start), list(start)]
        self.lag = (b0, b0)

    def update(self, error_x: float, error_y: float, rate_x: float = 0.0,
               rate_y: float = 0.0) -> bool:
        """
        Take one pass's relative force error (tread minus model over Fz) [-]; True if used.

        ``rate_x``, ``rate_y`` [-]: the relaxation's held-back force over Fz at the pass's
        cycle (used with ``rate_scale`` above 0). A pass whose error or rate is not finite
        changes nothing.
        """
        if not (math.isfinite(error_x) and math.isfinite(error_y)
                and math.isfinite(rate_x) and math.isfinite(rate_y)):
            return False
        self.passes += 1
        weight = 1.0 / min(self.prior_passes + self.passes, self.memory)
        if self.rate_scale <= 0.0:
            vx, vy = self.variance
            self.variance = (vx + weight * (error_x * error_x - vx),
                             vy + weight * (error_y * error_y - vy))
            return True
        fitted = []
        for m, e, r in zip(self._moments, (error_x, error_y), (rate_x, rate_y)):
            q, ee = r * r, e * e
            for k, value in enumerate((1.0, q, q * q, ee, q * ee)):
                m[k] += weight * (value - m[k])
            fitted.append(_solved(m))
        self.variance = (fitted[0][0], fitted[1][0])
        self.lag = (fitted[0][1], fitted[1][1])
        return True

    def variance_at(self, rate_x, rate_y):
        """
        Return the relative variances (x, y) [-] at the held-back forces [-] (floats, arrays).

        ``a + b r^2``; without ``rate_scale`` the mean, whatever the rate.
        """
        vx, vy = self.variance
        if self.rate_scale <= 0.0:
            return vx, vy
        bx, by = self.lag
        return vx + bx * rate_x * rate_x, vy + by * rate_y * rate_y

    @property
    def std(self) -> tuple[float, float]:
        """Return the relative standard deviations (x, y) at a steady force [-]."""
        return math.sqrt(self.variance[0]), math.sqrt(self.variance[1])


def _solved(m: list) -> tuple[float, float]:
    """
    Return (a, b) of the 2x2 normal equations in the running moments ``m`` (see reset).

    Both at least 0 (a variance and a lag's mean square); a fit outside that is replaced by
    the plain mean of e^2 (b = 0), which never leaves a steady force without its band.
    """
    s0, s1, s2, r0, r1 = m
    det = s0 * s2 - s1 * s1
    if det > 0.0:
        a = (s2 * r0 - s1 * r1) / det
        b = (s0 * r1 - s1 * r0) / det
        if a >= 0.0 and b >= 0.0:
            return a, b
    return max(r0 / s0, 0.0), 0.0
