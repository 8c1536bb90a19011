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
Slip kinematics of one wheel: contact-point velocity, slip ratio, slip angle (tag A1).

Frames (docs/models.md, symbols and frames): body velocity in ``base_link`` (x forward,
y left, z up); the wheel frame is ``base_link`` rotated about z by the road-wheel steering angle
(+ left). The slip ratio is signed, + traction, with the magnitude of A1:
``S_s = |V_x - V_c| / max(V_x, V_c)``; the slip angle is ``alpha = atan2(-v_y, |v_x|)`` (project
convention), so steering left while rolling forward gives ``alpha > 0``.

Every function broadcasts over numpy arrays and returns numpy arrays (0-d for scalar input), so
the synthetic-data generator can compute ground truth for a whole trajectory in one call.
"""

from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np
from numpy.typing import ArrayLike

__all__ = ['SlipState', 'wheel_frame_velocity', 'slip_state', 'slip_ratio', 'slip_angle',
           'sliding_velocity', 'wheel_frame_velocity_floats', 'slip_state_floats']


@dataclass(frozen=True)
class SlipState:
    """
    Slip of one wheel (arrays broadcast from the inputs).

    Attributes
    ----------
    slip_ratio : signed longitudinal slip [-], + traction, - braking, in [-1, 1]
    slip_angle : ``atan2(-v_lat, |v_long|)`` [rad]
    sliding_velocity : speed of the sliding tread over the road, ``|(V_c - V_x, -v_lat)|`` [m/s]
    low_speed : True where the wheel-centre speed ``|(v_long, v_lat)|`` is below ``min_speed``
        (slip undefined there: no brush-model force is computed, status LOW_SPEED)
    wheel_centre_speed : ``|(v_long, v_lat)|`` [m/s]
    circumferential_speed : ``V_c = wheel_speed * effective_radius`` [m/s]

    """

    slip_ratio: np.ndarray
    slip_angle: np.ndarray
    sliding_velocity: np.ndarray
    low_speed: np.ndarray
    wheel_centre_speed: np.ndarray
    circumferential_speed: np.ndarray


def wheel_frame_velocity(vx: ArrayLike, vy: ArrayLike, yaw_rate: ArrayLike, wheel_x: ArrayLike,
                         wheel_y: ArrayLike,
                         steering: ArrayLike = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """
    Return the wheel-centre velocity ``(v_long, v_lat)`` [m/s] in the wheel frame.

    ``vx``, ``vy`` [m/s] and ``yaw_rate`` [rad/s] are the body velocity of ``base_link``;
    ``wheel_x``, ``wheel_y`` [m] the wheel centre in ``base_link``; ``steering`` [rad, + left] the
    road-wheel angle. Rigid body: ``v = v_body + omega_z x r``, then rotated by ``-steering``.
    """
    if _all_scalars(vx, vy, yaw_rate, wheel_x, wheel_y, steering):
        # The node calls this once per message: plain floats are ~10x faster than 0-d arrays.
        v_long, v_lat = _wheel_frame_scalar(vx, vy, yaw_rate, wheel_x, wheel_y, steering)
        return np.float64(v_long), np.float64(v_lat)
    vx = np.asarray(vx, dtype=float)
    vy = np.asarray(vy, dtype=float)
    yaw_rate = np.asarray(yaw_rate, dtype=float)
    steering = np.asarray(steering, dtype=float)
    # omega_z x r = (-omega_z r_y, omega_z r_x): the point's velocity from the yaw rate.
    u = vx - yaw_rate * np.asarray(wheel_y, dtype=float)
    v = vy + yaw_rate * np.asarray(wheel_x, dtype=float)
    cos_d = np.cos(steering)
    sin_d = np.sin(steering)
    return cos_d * u + sin_d * v, -sin_d * u + cos_d * v


def _wheel_frame_scalar(vx, vy, yaw_rate, wheel_x, wheel_y, steering):
    u = vx - yaw_rate * wheel_y
    v = vy + yaw_rate * wheel_x
    c, s = math.cos(steering), math.sin(steering)
    return c * u + s * v, -s * u + c * v


def wheel_frame_velocity_floats(vx: float, vy: float, yaw_rate: float, wheel_x: float,
                                wheel_y: float, steering: float = 0.0) -> tuple[float, float]:
    """Return :func:`wheel_frame_velocity` as two floats [m/s] (the per-cycle caller's form)."""
    if _all_scalars(vx, vy, yaw_rate, wheel_x, wheel_y, steering):
        v_long, v_lat = _wheel_frame_scalar(vx, vy, yaw_rate, wheel_x, wheel_y, steering)
        return float(v_long), float(v_lat)
    v_long, v_lat = wheel_frame_velocity(vx, vy, yaw_rate, wheel_x, wheel_y, steering)
    return float(v_long), float(v_lat)


def slip_ratio(v_long: ArrayLike, circumferential_speed: ArrayLike) -> np.ndarray:
    """
    Return the signed slip ratio ``(V_c - V_x) / max(|V_x|, |V_c|)`` [-], clipped to [-1, 1].

    For forward rolling this is A1 with the sign of Fx (+ traction). Both speeds zero gives 0;
    a wheel spinning against the travel direction saturates at +-1 (full sliding).
    """
    vx = np.asarray(v_long, dtype=float)
    vc = np.asarray(circumferential_speed, dtype=float)
    denominator = np.maximum(np.abs(vx), np.abs(vc))
    safe = np.where(denominator > 0.0, denominator, 1.0)
    ratio = np.where(denominator > 0.0, (vc - vx) / safe, 0.0)
    # min(max()) rather than np.clip: the same values at a tenth of the call's cost.
    return np.minimum(np.maximum(ratio, -1.0), 1.0)


def slip_angle(v_long: ArrayLike, v_lat: ArrayLike) -> np.ndarray:
    """Return the slip angle ``atan2(-v_lat, |v_long|)`` [rad] (project convention)."""
    return np.arctan2(-np.asarray(v_lat, dtype=float), np.abs(np.asarray(v_long, dtype=float)))


def sliding_velocity(v_long: ArrayLike, v_lat: ArrayLike,
                     circumferential_speed: ArrayLike) -> np.ndarray:
    """
    Return the sliding speed of the tread over the road [m/s], ``|(V_c - V_x, -v_lat)|``.

    In the sliding zone of a brush model with a rigid carcass the tread moves over the road at the
    slip velocity of the wheel, so this is the speed the hysteresis friction is evaluated at.
    """
    vx = np.asarray(v_long, dtype=float)
    vc = np.asarray(circumferential_speed, dtype=float)
    return np.hypot(vc - vx, np.asarray(v_lat, dtype=float))


def slip_state(v_long: ArrayLike, v_lat: ArrayLike, wheel_speed: ArrayLike,
               effective_radius: ArrayLike, min_speed: ArrayLike = 0.5) -> SlipState:
    """
    Return the :class:`SlipState` of a wheel.

    ``v_long``, ``v_lat`` [m/s] wheel-centre velocity in the wheel frame (see
    :func:`wheel_frame_velocity`), ``wheel_speed`` [rad/s] the spin rate (+ rolling forward),
    ``effective_radius`` [m] the rolling radius ``R_e``, ``min_speed`` [m/s] the low-speed guard.
    Values are finite for finite inputs, also where ``low_speed`` is True.
    """
    if _all_scalars(v_long, v_lat, wheel_speed, effective_radius, min_speed):
        return _slip_state_scalar(float(v_long), float(v_lat), float(wheel_speed),
                                  float(effective_radius), float(min_speed))
    v_long = np.asarray(v_long, dtype=float)
    v_lat = np.asarray(v_lat, dtype=float)
    vc = np.asarray(wheel_speed, dtype=float) * np.asarray(effective_radius, dtype=float)
    centre_speed = np.hypot(v_long, v_lat)
    return SlipState(
        slip_ratio=slip_ratio(v_long, vc),
        slip_angle=slip_angle(v_long, v_lat),
        sliding_velocity=sliding_velocity(v_long, v_lat, vc),
        low_speed=np.asarray(centre_speed < np.asarray(min_speed, dtype=float)),
        wheel_centre_speed=centre_speed,
        circumferential_speed=vc,
    )


def _all_scalars(*values: object) -> bool:
    # A set test of the types: the per-cycle caller's check, half the cost of all() over them.
    return _SCALAR_TYPES.issuperset(map(type, values))


_SCALAR_TYPES = frozenset((float, int, np.float64))


def slip_state_floats(v_long: float, v_lat: float, wheel_speed: float,
                      effective_radius: float, min_speed: float = 0.5) -> tuple:
    """
    Return :func:`slip_state` of one wheel as plain numbers, in SlipState's field order.

    (slip ratio [-], slip angle [rad], sliding speed [m/s], low speed (bool), wheel-centre
    speed [m/s], circumferential speed [m/s]): what a per-cycle caller needs, without building
    six numpy scalars it would convert straight back.
    """
    if _all_scalars(v_long, v_lat, wheel_speed, effective_radius, min_speed):
        return _slip_floats(float(v_long), float(v_lat), float(wheel_speed),
                            float(effective_radius), float(min_speed))
    state = slip_state(v_long, v_lat, wheel_speed, effective_radius, min_speed)
    return (float(state.slip_ratio), float(state.slip_angle), float(state.sliding_velocity),
            bool(state.low_speed), float(state.wheel_centre_speed),
            float(state.circumferential_speed))


def _slip_floats(v_long: float, v_lat: float, wheel_speed: float, effective_radius: float,
                 min_speed: float) -> tuple:
    vc = wheel_speed * effective_radius
    denominator = max(abs(v_long), abs(vc))
    ratio = (vc - v_long) / denominator if denominator > 0.0 else 0.0
    ratio = min(1.0, max(-1.0, ratio))
    centre_speed = math.hypot(v_long, v_lat)
    return (ratio, math.atan2(-v_lat, abs(v_long)), math.hypot(vc - v_long, v_lat),
            centre_speed < min_speed, centre_speed, vc)


def _slip_state_scalar(v_long: float, v_lat: float, wheel_speed: float,
                       effective_radius: float, min_speed: float) -> SlipState:
    """Return :func:`slip_state` for plain floats (same formulas, math instead of numpy)."""
    ratio, angle, sliding, low, centre_speed, vc = _slip_floats(
        v_long, v_lat, wheel_speed, effective_radius, min_speed)
    return SlipState(
        slip_ratio=np.float64(ratio),
        slip_angle=np.float64(angle),
        sliding_velocity=np.float64(sliding),
        low_speed=np.bool_(low),
        wheel_centre_speed=np.float64(centre_speed),
        circumferential_speed=np.float64(vc),
    )
