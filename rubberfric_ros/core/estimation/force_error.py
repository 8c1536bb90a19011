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
"""

from __future__ import annotations

import math

__all__ = ['ForceError']


class ForceError:
    """Running relative variance of the model force's error per axis (x, y) [-]."""

    def __init__(self, prior: float, prior_passes: float, memory: float) -> None:
        """Start from ``prior`` [-] (a relative standard deviation) worth ``prior_passes``."""
        self.prior = float(prior)
        self.prior_passes = float(prior_passes)
        self.memory = max(float(memory), self.prior_passes + 1.0)
        self.reset()

    def reset(self) -> None:
        """Return to the prior."""
        v = self.prior * self.prior
        self.variance = (v, v)
        self.passes = 0

    def update(self, error_x: float, error_y: float) -> bool:
        """
        Take one pass's relative force error (tread minus model over Fz) [-]; True if used.

        A pass whose error is not finite changes nothing.
        """
        if not (math.isfinite(error_x) and math.isfinite(error_y)):
            return False
        self.passes += 1
        weight = 1.0 / min(self.prior_passes + self.passes, self.memory)
        vx, vy = self.variance
        self.variance = (vx + weight * (error_x * error_x - vx),
                         vy + weight * (error_y * error_y - vy))
        return True

    @property
    def std(self) -> tuple[float, float]:
        """Return the relative standard deviations (x, y) [-]."""
        return math.sqrt(self.variance[0]), math.sqrt(self.variance[1])
