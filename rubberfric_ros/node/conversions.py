"""
Messages to core inputs and core results to messages; no physics here.

Every reader returns the core value and, for a message that cannot be used, a short stable
reason key (counted in /diagnostics) with a readable text.
"""

from __future__ import annotations

import math
from typing import Optional

from builtin_interfaces.msg import Time
from geometry_msgs.msg import TwistStamped, WrenchStamped
import numpy as np
from rubberfric_msgs.msg import FrictionEstimate, TreadDeformation

from rubberfric_ros.core.estimator import FRICTION_FIELD_NAMES, FrictionFields, \
    SteeringSample, TreadProfile, VelocitySample, Wrench
from sensor_msgs.msg import JointState

__all__ = ['Rejection', 'stamp_seconds', 'joint_value', 'read_velocity', 'read_steering',
           'read_wheel_speed', 'read_tread', 'wrench_message', 'friction_message']


class Rejection:
    """Why a message was not usable: a stable ``key`` for counting and a readable ``text``."""

    __slots__ = ('key', 'text')

    def __init__(self, key: str, text: str) -> None:
        """Create a rejection with its counter key and text."""
        self.key = key
        self.text = text

    def __repr__(self) -> str:
        """Return a readable form for logs."""
        return f'Rejection({self.key!r}, {self.text!r})'


def stamp_seconds(stamp: Time) -> float:
    """Return a builtin_interfaces/Time as seconds [s]."""
    return stamp.sec + 1e-9 * stamp.nanosec


def joint_value(msg: JointState, joint: str, field: str,
                topic: str) -> tuple[float, Optional[Rejection]]:
    """Return ``msg.<field>[i]`` of joint ``joint`` in a JointState, or a rejection."""
    names = list(msg.name)
    values = getattr(msg, field)
    if not names:
        return math.nan, Rejection(f'{topic}: empty', f'{topic} has no joint names')
    if len(values) != len(names):
        return math.nan, Rejection(
            f'{topic}: {field} length mismatch',
            f'{topic} has {len(names)} names but {len(values)} {field} values')
    if joint not in names:
        return math.nan, Rejection(
            f'{topic}: joint missing',
            f'joint {joint!r} is not in {topic} names {names[:8]!r}')
    if names.count(joint) > 1:
        return math.nan, Rejection(
            f'{topic}: duplicate joint',
            f'joint {joint!r} appears {names.count(joint)} times in {topic} names')
    value = float(values[names.index(joint)])
    if not math.isfinite(value):
        return value, Rejection(f'{topic}: not finite',
                                f'{topic} {field} of {joint!r} is {value!r}')
    return value, None


def read_wheel_speed(msg: JointState, joint: str) -> tuple[float, Optional[Rejection]]:
    """Return the wheel spin rate [rad/s] of ``joint``, or a rejection."""
    return joint_value(msg, joint, 'velocity', 'wheel_speed')


def read_steering(msg: JointState, joint: str) -> tuple[SteeringSample, Optional[Rejection]]:
    """Return the steering sample (road-wheel angle [rad]) of ``joint``; flagged if unusable."""
    angle, rejection = joint_value(msg, joint, 'position', 'steering')
    stamp = stamp_seconds(msg.header.stamp)
    reason = rejection.text if rejection is not None else ''
    return SteeringSample(stamp, angle, reason), rejection


def read_velocity(msg: TwistStamped) -> tuple[VelocitySample, Optional[Rejection]]:
    """Return the body-velocity sample; flagged if any used field is not finite."""
    twist = msg.twist
    sample = VelocitySample(stamp_seconds(msg.header.stamp), float(twist.linear.x),
                            float(twist.linear.y), float(twist.angular.z))
    if not all(math.isfinite(v) for v in (sample.vx, sample.vy, sample.yaw_rate)):
        text = (f'vehicle_velocity is not finite (linear.x={sample.vx!r}, '
                f'linear.y={sample.vy!r}, angular.z={sample.yaw_rate!r})')
        return VelocitySample(sample.stamp, sample.vx, sample.vy, sample.yaw_rate, text), \
            Rejection('vehicle_velocity: not finite', text)
    return sample, None


def read_tread(msg: TreadDeformation) -> TreadProfile:
    """Return the core profile of a TreadDeformation message (validated by the core)."""
    return TreadProfile(float(msg.contact_length), float(msg.x_start), float(msg.x_increment),
                        np.asarray(msg.longitudinal, dtype=float),
                        np.asarray(msg.lateral, dtype=float), float(msg.variance))


def wrench_message(stamp: Time, frame_id: str, wrench: Wrench,
                   msg: Optional[WrenchStamped] = None) -> WrenchStamped:
    """
    Return a WrenchStamped with forces [N] and moment [N m] in the tire frame.

    ``msg`` is filled in place when given: publish() serialises at once, so the node reuses one
    message per topic instead of constructing one per cycle at 1 kHz.
    """
    msg = WrenchStamped() if msg is None else msg
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.wrench.force.x = wrench.fx
    msg.wrench.force.y = wrench.fy
    msg.wrench.force.z = wrench.fz
    msg.wrench.torque.z = wrench.mz
    return msg


def friction_message(stamp: Time, frame_id: str, status: int, friction: FrictionFields,
                     msg: Optional[FrictionEstimate] = None) -> FrictionEstimate:
    """Return a FrictionEstimate filled from the core's fields (in ``msg`` when given)."""
    msg = FrictionEstimate() if msg is None else msg
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.status = int(status)
    for name in FRICTION_FIELD_NAMES:
        setattr(msg, name, float(getattr(friction, name)))
    return msg
