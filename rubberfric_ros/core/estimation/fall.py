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
How the sliding friction falls with sliding speed: the basis of the learned fall (tag I12).

The friction level the estimator fuses is the static friction ``mu_s`` (the road's friction at
zero sliding speed, which is what a friction level means to a user and to the ground truth);
a tread pass measures the sliding friction at its sliding speed ``v``, read as

    mu(v) = mu_s (1 - f h(v)) = mu_s - d h(v),   d = f mu_s

with ``h`` a fixed basis (``h(0) = 0``) and the fall ``f`` [-] a learned state. Written with
``d`` the model is linear in the state (mu_s, d), so the filter stays an ordinary Kalman filter
(:class:`~.filters.FallingLevelFilter`). Bases (:class:`FallShape`):

- ``none``: ``h = 0``, no fall (the friction level is the sliding friction, as before 0.3);
- ``generic``: ``h(v) = v / (v + v_f)``, a rational fall saturating at ``mu_s (1 - f)``; for
  ``f = 1`` it is the slip-speed degradation ``mu_s / (1 + v / v_f)`` of Pacejka's Magic Formula
  (Tire and Vehicle Dynamics, 3rd ed., ch. 4, the friction's dependence on the slip speed), and
  a smaller ``f`` floors it. Prior ``f = 0`` (no fall known);
- ``heinrich_kluppel``: ``h(v) = 1 - s(v)`` with ``s`` the normalised Heinrich-Klueppel sliding
  friction of the configured compound (:func:`~rubberfric_ros.core.friction.speed_shape.
  sliding_speed_shape`, adhesion part included, normalised at ``STATIC_SPEED``). Prior ``f = 1``:
  the compound's own fall; ``f`` scales it.

``TireEstimator.friction_at_speed`` is the one function the per-cycle path calls: the friction
at arrays of sliding speed (the brush model saturates at it).
"""

from __future__ import annotations

import math
from typing import Optional

import numpy as np
from numpy.typing import ArrayLike

__all__ = ['FALL_SHAPES', 'STATIC_SPEED', 'FallShape']

FALL_SHAPES = ('none', 'generic', 'heinrich_kluppel')
# The sliding speed that stands for "static" in the Heinrich-Klueppel basis [m/s]: the model
# has no v = 0 (its excitation frequency v / lambda vanishes), and 1 mm/s is far below the
# sliding speeds of a rolling tire's sliding zone.
STATIC_SPEED = 1.0e-3
# Sliding speeds of the tabulated Heinrich-Klueppel basis [m/s] (log-spaced; beyond the ends
# the basis is held at the end values).
_HK_SPEEDS = np.logspace(math.log10(STATIC_SPEED), math.log10(50.0), 96)


class FallShape:
    """
    The basis ``h(v)`` of the fall [-] at sliding speed ``v`` [m/s], and the prior fall ``f``.

    Build with :meth:`none`, :meth:`generic` or :meth:`heinrich_kluppel`. ``prior_fall`` is the
    prior mean of ``f`` the basis comes with (0 generic, 1 Heinrich-Klueppel).
    """

    def __init__(self, kind: str, prior_fall: float, fall_speed: float = math.nan,
                 speeds: Optional[np.ndarray] = None,
                 basis: Optional[np.ndarray] = None) -> None:
        """Create a basis; use the class methods."""
        if kind not in FALL_SHAPES:
            raise ValueError(f'fall shape must be one of {", ".join(FALL_SHAPES)}, got {kind!r}')
        self.kind = kind
        self.prior_fall = float(prior_fall)
        self.fall_speed = float(fall_speed)
        self._ln_speeds = None if speeds is None else np.log(np.asarray(speeds, dtype=float))
        self._basis = None if basis is None else np.asarray(basis, dtype=float)

    @classmethod
    def none(cls) -> 'FallShape':
        """Return the basis of no fall (h = 0)."""
        return cls('none', 0.0)

    @classmethod
    def generic(cls, fall_speed: float) -> 'FallShape':
        """Return ``h(v) = v / (v + v_f)``, ``fall_speed`` v_f [m/s] > 0; prior f = 0."""
        if not (math.isfinite(fall_speed) and fall_speed > 0.0):
            raise ValueError(f'fall_speed must be finite and > 0 m/s, got {fall_speed!r}')
        return cls('generic', 0.0, fall_speed)

    @classmethod
    def heinrich_kluppel(cls, shape_of) -> 'FallShape':
        """
        Return ``h = 1 - s`` of a Heinrich-Klueppel shape; prior f = 1.

        ``shape_of(speeds)`` returns ``s`` at ``speeds`` [m/s], normalised at ``STATIC_SPEED``
        (a :class:`~rubberfric_ros.core.friction.speed_shape.SpeedShape`'s ``shape``).
        """
        s = np.asarray(shape_of(_HK_SPEEDS), dtype=float)
        if s.shape != _HK_SPEEDS.shape or not np.all(np.isfinite(s)):
            raise ValueError('the Heinrich-Klueppel shape is not finite on the speed axis')
        return cls('heinrich_kluppel', 1.0, speeds=_HK_SPEEDS, basis=1.0 - s)

    @property
    def active(self) -> bool:
        """Return whether the basis is not zero (a fall can be learned)."""
        return self.kind != 'none'

    def basis(self, speeds: ArrayLike) -> np.ndarray | float:
        """Return ``h`` [-] at sliding ``speeds`` [m/s] (a float for a float); ``h(0) = 0``."""
        scalar = isinstance(speeds, (float, int))
        if scalar and self.kind != 'heinrich_kluppel':
            # The 1 kHz path: plain floats.
            v = abs(float(speeds))
            return 0.0 if self.kind == 'none' else v / (v + self.fall_speed)
        v = np.abs(np.asarray(speeds, dtype=float))
        if self.kind == 'none':
            h = np.zeros(v.shape)
        elif self.kind == 'generic':
            h = v / (v + self.fall_speed)
        else:
            with np.errstate(divide='ignore'):
                lv = np.log(v)
            h = np.interp(lv, self._ln_speeds, self._basis)
            # Below the static speed the friction is the static one (h = 0 at v = 0).
            h = np.where(v < STATIC_SPEED, h * v / STATIC_SPEED, h)
        return float(h) if scalar else h
