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

With ``rate_scale`` above 0 the floor also grows with the rate of the model's force,
``e^2 ~ a + b r^2`` with ``r = (dF/dt) / Fz`` [1/s]: a model whose force runs an uncertain
time ``tau`` ahead of or behind the tire's (the relaxation length's error over the speed, the
inputs' latency) errs by ``tau dF/dt``, so ``b`` is the lag's mean square [s^2]. ``a`` and
``b`` are fitted per axis by running least squares with the same weights as the mean; the
prior is ``a = force_model_error^2`` and ``b = 0``, each worth ``prior_passes`` passes (``b``'s
at the rate ``rate_scale``).
"""

from __future__ import annotations

import math

__all__ = ['ForceError']


class ForceError:
    """Running relative variance of the model force's error per axis (x, y) [-]."""

    def __init__(self, prior: float, prior_passes: float, memory: float,
                 rate_scale: float = 0.0) -> None:
        """
        Start from ``prior`` [-] (a relative standard deviation) worth ``prior_passes``.

        ``rate_scale`` [1/s] above 0: the floor grows with the force's rate (module doc).
        """
        self.prior = float(prior)
        self.prior_passes = float(prior_passes)
        self.memory = max(float(memory), self.prior_passes + 1.0)
        self.rate_scale = float(rate_scale)
        self.reset()

    def reset(self) -> None:
        """Return to the prior."""
        v = self.prior * self.prior
        self.variance = (v, v)
        self.passes = 0
        # Per axis the running means of (phi phi^T, phi e^2), phi = (1, r^2); from the prior
        # (a, b) = (p^2, 0), their weight that of one pass each at r = 0 and r = rate_scale,
        # scaled by prior_passes through the running mean's weights.
        s4 = self.rate_scale ** 4
        self._moments = [[1.0, 0.0, s4, v, 0.0], [1.0, 0.0, s4, v, 0.0]]
        self.lag = (0.0, 0.0)

    def update(self, error_x: float, error_y: float, rate_x: float = 0.0,
               rate_y: float = 0.0) -> bool:
        """
        Take one pass's relative force error (tread minus model over Fz) [-]; True if used.

        ``rate_x``, ``rate_y`` [1/s]: the model force's rate over Fz at the pass's cycle (used
        with ``rate_scale`` above 0). A pass whose error or rate is not finite changes nothing.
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
        Return the relative variances (x, y) [-] at the force rates [1/s] (floats or arrays).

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
