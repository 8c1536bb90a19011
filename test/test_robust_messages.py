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
Adversarial messages into the estimator node: it never dies and never publishes a bad force.

Messages: the node never dies, never publishes a non-finite force, and counts every
rejected message by reason in /diagnostics.

How the volume is reached: each of the four input types gets its own hypothesis test with
``max_examples=N_EXAMPLES``, one generated *episode* per example, driven in-process: the
node is a real ``EstimatorNode`` built with rclpy, its subscription callbacks are called
directly with the generated message objects and what it publishes is captured by wrapping
``Publisher.publish`` (``robust_helpers.NodeHarness``). Each test counts the messages of its
type it actually sent and asserts the count. A smaller number goes through real DDS topics at
the end (``test_dds_wiring_*``), to show that the same holds with the middleware in between.

An episode is: optionally a ``vehicle_velocity`` and a ``steering`` message (either order), then
one ``wheel_speed`` message that runs a cycle; or one ``tread_deformation`` message. One input
is adversarial per test (NaN, inf, huge, negative, zero, unknown / duplicated / empty joint names,
mismatched arrays, stamps backwards, forwards, in the future, nanoseconds past 1e9); the others
are well-formed, so the adversarial one decides the outcome. Episode k sits on its own second of
a "timeline" (``shift + k`` s); the shift changes between episodes, so the clock jumps forward
and backwards by up to 1e7 s, goes negative, and comes near the int32 limit of ``sec``. Offsets
were chosen so that no sample of an earlier episode is ever fresh for a later one, which keeps
the expected status a function of the episode alone.

The expected outcome comes from the contract (docs/node.md, the cycle and its statuses), not
from the node's code: a rejected wheel speed gives INVALID_INPUT; no velocity or steering within
``max_input_age`` (or ahead of the wheel stamp by more than that) gives STALE_INPUT; a fresh but
rejected velocity or steering gives INVALID_INPUT; otherwise OK or LOW_SPEED. A wrench is
published exactly when the status is OK, and it is finite.
"""

from __future__ import annotations

import array
from collections import Counter, defaultdict
import math
import os
import random

from geometry_msgs.msg import TwistStamped
from hypothesis import given, HealthCheck, settings, strategies as st
from node_helpers import NodeHarness
import numpy as np
import pytest
import rclpy
from robust_helpers import rejected_counts
from rubberfric_msgs.msg import FrictionEstimate, TreadDeformation
from sensor_msgs.msg import JointState

pytestmark = pytest.mark.ros

# 2 000 episodes per input type in `make test` (derandomised: the same episodes every run, which
# reach every status and refusal reason); `make fuzz` runs 10 000, the volume first run.
N_EXAMPLES = int(os.environ.get('RUBBERFRIC_FUZZ_EXAMPLES', '2000'))
WHEEL = 'wheel_fl'
STEER = 'steer_fl'
MAX_AGE = 0.05
PARAMS = {'wheel_joint': WHEEL, 'steering_joint': STEER, 'max_input_age': MAX_AGE,
          'tire_frame': 'tire_fl'}
OK, LOW_SPEED, STALE, INVALID, LOW_EXCITATION = (
    FrictionEstimate.STATUS_OK, FrictionEstimate.STATUS_LOW_SPEED,
    FrictionEstimate.STATUS_STALE_INPUT, FrictionEstimate.STATUS_INVALID_INPUT,
    FrictionEstimate.STATUS_LOW_EXCITATION)
# FrictionEstimate fields that must be finite whenever a cycle's status is OK.
OK_FINITE = ('slip_ratio', 'slip_angle', 'normal_load', 'adhesion_fraction', 'mu_utilized',
             'mu_peak', 'mu_hysteresis', 'sliding_velocity', 'strain_amplitude')

SETTINGS = settings(max_examples=N_EXAMPLES, deadline=None, database=None,
                    derandomize=True, print_blob=True,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.filter_too_much,
                                           HealthCheck.function_scoped_fixture])

# --- timelines and stamps ----------------------------------------------------------------

# Bases of the timeline: the epoch of a real clock, zero, negative seconds, a jump of 1e7 s
# ahead, and close to the int32 limit of builtin_interfaces/Time.sec.
SHIFTS = (1.7e9, 0.0, -1.0e6, 1.7e9 + 1.0e7, 2_147_400_000.0)
# Wheel stamp inside its second: on it, or 0.43 s early (a small backward step).
WHEEL_STEPS = (0.0, -0.43)
# Velocity / steering stamp relative to the wheel stamp [s]: fresh ones, and stale ones (old,
# or ahead of the wheel). None of them lands in another episode's fresh window (see the
# module docstring): fresh windows are [-0.05, +0.005] s around each wheel stamp.
# 0.002: ahead of the wheel stamp but inside the symmetric max_input_age window, and the only
# fresh sample (the one current at the stamp is a second old): it must be used.
FRESH_OFFSETS = (0.0, -0.01, -0.025, 0.002)
STALE_OFFSETS = (-0.2, -0.9, 0.3, 2.37)


def to_time(seconds: float, denormal: bool = False):
    """Return a builtin_interfaces/Time for ``seconds``; ``denormal``: nanosec >= 1e9."""
    from builtin_interfaces.msg import Time
    sec = math.floor(seconds)
    nanosec = int(round((seconds - sec) * 1e9))
    if nanosec >= 1_000_000_000:
        sec, nanosec = sec + 1, nanosec - 1_000_000_000
    if denormal and nanosec + 3_000_000_000 < 2 ** 32:
        # The same instant written with 3 s moved into nanosec (a sensor driver bug).
        sec, nanosec = sec - 3, nanosec + 3_000_000_000
    return Time(sec=int(sec), nanosec=int(nanosec))


class Timeline:
    """Hands out the base second of each episode (advancing by 1 s per episode)."""

    def __init__(self) -> None:
        """Start at episode 0."""
        self.k = 0

    def base(self, shift: float) -> float:
        """Return the base stamp [s] of the next episode on timeline ``shift``."""
        self.k += 1
        return shift + float(self.k)


# --- number strategies -------------------------------------------------------------------

SPECIALS = (math.nan, math.inf, -math.inf, 0.0, -0.0, 1e308, -1e308, 1.7976931348623157e308,
            5e-324, -5e-324, 1e-300, 1e15, -1e15, -math.nan)
SPECIAL = st.sampled_from(SPECIALS)
ANY_FLOAT = st.floats(allow_nan=True, allow_infinity=True)


def numbers(low: float, high: float):
    """Return sane values in [low, high] mixed with specials and any float at all."""
    return st.one_of(st.floats(low, high), st.floats(low, high), SPECIAL, ANY_FLOAT)


def junk_float(rng: random.Random) -> float:
    """Return a float for a field the node must ignore: anything, NaN included."""
    return rng.choice(SPECIALS) if rng.random() < 0.5 else rng.uniform(-1e6, 1e6)


# Hypothesis draws the choices that decide the outcome (the kind of fault, the value that is
# bad, the stamps); the filler around them (other joints, unused fields) comes from a
# random.Random seeded by one hypothesis draw. That keeps each example to about ten draws, which
# is what makes 10 000 examples per input type fit in CI time.
SEEDS = st.integers(0, 2 ** 32 - 1)

# --- joint states ------------------------------------------------------------------------

OTHER_NAMES = ['wheel_fr', 'wheel_rl', 'wheel_rr', 'steer_fr', '', ' wheel_fl', 'WHEEL_FL',
               'wheel_fl\x00', 'r\u00e4d', 'x' * 300]
JOINT_KIND = st.sampled_from(('good', 'good', 'good', 'others', 'unknown', 'duplicate',
                              'duplicate_same', 'empty_names', 'empty_all', 'mismatch',
                              'random'))


@st.composite
def joint_state(draw, joint: str, values, adversarial: bool = True):
    """
    Return ``(names, values of the used field, expected reason)`` for ``joint``.

    The reason ('' when usable) follows the JointState convention: names and the used array
    have equal length; the joint appears exactly once; its value is finite.
    """
    kind = draw(JOINT_KIND) if adversarial else 'good'
    value = draw(values)
    rng = random.Random(draw(SEEDS))
    others = rng.sample(OTHER_NAMES, rng.randint(0, 4))
    other_values = [junk_float(rng) for _ in others]
    if kind in ('good', 'others'):
        at = rng.randint(0, len(others)) if kind == 'others' else 0
        others = others if kind == 'others' else []
        names = others[:at] + [joint] + others[at:]
        used = other_values[:at] + [value] + other_values[at:len(others)]
    elif kind == 'unknown':
        names, used = others, other_values
    elif kind in ('duplicate', 'duplicate_same'):
        second = value if kind == 'duplicate_same' else junk_float(rng)
        names = [joint] + others + [joint]
        used = [value] + other_values + [second]
    elif kind == 'empty_names':
        names, used = [], [value]
    elif kind == 'empty_all':
        names, used = [], []
    elif kind == 'mismatch':
        names = [joint] + others
        used = [value] + other_values
        used = used + [0.0] * rng.randint(1, 3) if rng.random() < 0.5 else used[:-1]
    else:
        names = [rng.choice(OTHER_NAMES + [joint]) for _ in range(rng.randint(0, 5))]
        used = [value if rng.random() < 0.5 else junk_float(rng)
                for _ in range(rng.randint(0, 6))]
    return names, used, joint_reason(names, used, joint)


def joint_reason(names: list, used: list, joint: str) -> str:
    """Return why a JointState cannot give ``joint``'s value ('' when it can)."""
    if not names:
        return 'empty'
    if joint not in names:
        # Not a message for this node (a shared /joint_states): ignored, counted apart.
        return 'ignored'
    if len(used) != len(names):
        return 'mismatch'
    if names.count(joint) > 1:
        return 'duplicate'
    if not math.isfinite(used[names.index(joint)]):
        return 'nonfinite'
    return ''


def make_joint_state(stamp, names, used, field: str, rest_len: int,
                     frame: str = '') -> JointState:
    """Build a JointState with ``used`` in ``field`` and NaN junk of ``rest_len`` elsewhere."""
    msg = JointState()
    msg.header.stamp = stamp
    msg.header.frame_id = frame
    msg.name = list(names)
    junk = [math.nan] * rest_len
    for name in ('position', 'velocity', 'effort'):
        setattr(msg, name, array.array('d', used if name == field else junk))
    return msg


# --- cycle episodes ----------------------------------------------------------------------

# Which part of the episode's timing is played with: (shift, wheel step, denormal nanosec,
# velocity before steering). One draw over the product keeps the example small.
TIMINGS = [(shift, step, denormal, first) for shift in SHIFTS for step in WHEEL_STEPS
           for denormal in (False, True) for first in (False, True)]
OFFSET_CHOICES = [(o, True) for o in FRESH_OFFSETS] * 2 + [(o, False) for o in STALE_OFFSETS]
VELOCITY_FIELDS = ('linear.x', 'linear.y', 'linear.z', 'angular.x', 'angular.y', 'angular.z')
USED_VELOCITY_FIELDS = ('linear.x', 'linear.y', 'angular.z')
VELOCITY_FIELD = st.sampled_from(VELOCITY_FIELDS + ('all', 'all'))
EXTREME = 1e300   # [m/s]: speeds from here up are 'finite but absurd'
VELOCITY_VALUE = numbers(-60.0, 60.0)


@st.composite
def velocity_fields(draw, adversarial: bool):
    """
    Return ``({field: value}, reason, extreme)`` of a TwistStamped.

    Adversarial: one chosen field (used or not) gets the drawn value, or every field gets a
    drawn value; the used fields linear.x, linear.y and angular.z decide the reason.
    """
    if adversarial:
        kind = draw(VELOCITY_FIELD)
        value = draw(VELOCITY_VALUE)
    else:
        kind, value = None, 0.0
    rng = random.Random(draw(SEEDS))
    fields = {'linear.x': rng.uniform(-40.0, 40.0), 'linear.y': rng.uniform(-3.0, 3.0),
              'linear.z': 0.0, 'angular.x': 0.0, 'angular.y': 0.0,
              'angular.z': rng.uniform(-1.0, 1.0)}
    if kind == 'all':
        for name in VELOCITY_FIELDS:
            fields[name] = value if rng.random() < 0.3 else junk_float(rng)
    elif kind is not None:
        fields[kind] = value
    reason = '' if all(math.isfinite(fields[n]) for n in USED_VELOCITY_FIELDS) else 'nonfinite'
    # Finite but near the float limit: the kinematics may overflow, which the contract allows
    # to end as INVALID_INPUT for the cycle (the message itself was well-formed).
    extreme = any(abs(fields[n]) >= EXTREME for n in USED_VELOCITY_FIELDS)
    return fields, reason, extreme


# Strategies are built once: hypothesis validates every new strategy object, which would
# otherwise cost more than the node itself at 10 000 examples.
WHEEL_BAD = joint_state(WHEEL, numbers(-400.0, 400.0), True)
WHEEL_GOOD = joint_state(WHEEL, st.floats(-300.0, 300.0), False)
STEER_BAD = joint_state(STEER, numbers(-2.0, 2.0), True)
STEER_GOOD = joint_state(STEER, st.floats(-0.6, 0.6), False)
VELOCITY_BAD = velocity_fields(True)
VELOCITY_GOOD = velocity_fields(False)
TIMING = st.sampled_from(TIMINGS)
OFFSET = st.sampled_from(OFFSET_CHOICES)
# Wheel speed with no velocity at all, or a stale one, belongs to the wheel-speed case.
WHEEL_CASE_VELOCITY_OFFSET = st.sampled_from([(0.0, True)] * 4 + [None] + OFFSET_CHOICES[-2:])


@st.composite
def cycle_episode(draw, adversarial: str):
    """Return one episode driven by a wheel-speed message; ``adversarial`` names the input."""
    shift, step, denormal, first = draw(TIMING)
    episode = {'shift': shift, 'step': step, 'denormal': denormal, 'velocity_first': first}
    episode['wheel'] = draw(WHEEL_BAD if adversarial == 'wheel_speed' else WHEEL_GOOD)
    rng = random.Random(draw(SEEDS))
    episode['rest'] = (rng.randint(0, 3), rng.randint(0, 3))
    # The adversarial input is also the one whose stamp is played with (stale, ahead); the
    # others are fresh, so that they never hide it.
    for name in ('vehicle_velocity', 'steering'):
        if name == adversarial:
            episode[f'{name}_offset'] = draw(OFFSET)
        else:
            episode[f'{name}_offset'] = (rng.choice(FRESH_OFFSETS), True)
    if adversarial == 'wheel_speed':
        episode['vehicle_velocity_offset'] = draw(WHEEL_CASE_VELOCITY_OFFSET)
    episode['velocity'] = draw(VELOCITY_BAD if adversarial == 'vehicle_velocity'
                               else VELOCITY_GOOD)
    episode['steering'] = draw(STEER_BAD if adversarial == 'steering' else STEER_GOOD)
    return episode


CYCLE_EPISODES = {name: cycle_episode(name)
                  for name in ('wheel_speed', 'steering', 'vehicle_velocity')}


def expected_statuses(episode) -> set:
    """Return the statuses the contract allows for this episode's cycle."""
    if episode['steering'][2] == 'ignored':
        # The ignored steering message changes nothing: the cycle pairs with whatever steering
        # sample earlier episodes left, fresh or not.
        return {OK, LOW_SPEED, STALE, INVALID}
    if episode['wheel'][2]:
        return {INVALID}
    problems = set()
    for name, reason in (('vehicle_velocity', episode['velocity'][1]),
                         ('steering', episode['steering'][2])):
        offset = episode[f'{name}_offset']
        if offset is None or not offset[1]:
            problems.add(STALE)
        elif reason:
            problems.add(INVALID)
    if not problems:
        return {OK, LOW_SPEED, INVALID} if episode['velocity'][2] else {OK, LOW_SPEED}
    return problems if len(problems) == 1 else {STALE, INVALID}


def velocity_message(stamp, fields: dict) -> TwistStamped:
    """Build a TwistStamped from ``{'linear.x': ...}`` values."""
    msg = TwistStamped()
    msg.header.stamp = stamp
    msg.header.frame_id = 'base_link'
    for name, value in fields.items():
        part, axis = name.split('.')
        setattr(getattr(msg.twist, part), axis, value)
    return msg


def run_cycle_episode(harness: NodeHarness, timeline: Timeline, episode) -> None:
    """Send one episode and check what the wheel-speed cycle published."""
    wheel_stamp = timeline.base(episode['shift']) + episode['step']
    inputs = []
    offset = episode['vehicle_velocity_offset']
    if offset is not None:
        inputs.append(('vehicle_velocity', velocity_message(
            to_time(wheel_stamp + offset[0]), episode['velocity'][0])))
    offset = episode['steering_offset']
    if offset is not None:
        names, used, _ = episode['steering']
        inputs.append(('steering', make_joint_state(
            to_time(wheel_stamp + offset[0]), names, used, 'position', episode['rest'][0])))
    if not episode['velocity_first']:
        inputs.reverse()
    for topic, msg in inputs:
        out = harness.send(topic, msg)
        # Velocity and steering only update the latest samples: no output of their own.
        assert out == [], (topic, out)
    names, used, _ = episode['wheel']
    wheel = make_joint_state(to_time(wheel_stamp, episode['denormal']), names, used, 'velocity',
                             episode['rest'][1])
    out = harness.send('wheel_speed', wheel)
    if episode['wheel'][2] == 'ignored':
        assert out == [], ('an ignored wheel speed gave a cycle', out)
        return
    check_cycle_outputs(out, wheel, expected_statuses(episode), episode)


def finite_wrench(msg) -> bool:
    """Return True when every force and torque component of a WrenchStamped is finite."""
    w = msg.wrench
    return all(math.isfinite(v) for v in (w.force.x, w.force.y, w.force.z,
                                          w.torque.x, w.torque.y, w.torque.z))


def check_cycle_outputs(out, wheel: JointState, allowed: set, episode) -> None:
    """One friction estimate per cycle; a finite wrench exactly when OK; stamps carried."""
    frictions = [m for t, m in out if t.endswith('/friction')]
    wrenches = [m for t, m in out if t.endswith('/contact_wrench')]
    covariances = [m for t, m in out if t.endswith('/contact_wrench_covariance')]
    assert len(frictions) == 1 and \
        len(out) == len(frictions) + len(wrenches) + len(covariances), out
    assert len(covariances) == len(wrenches), out
    friction = frictions[0]
    assert friction.status in allowed, (friction.status, allowed, episode)
    assert friction.header.stamp == wheel.header.stamp
    assert friction.header.frame_id == PARAMS['tire_frame']
    if friction.status == OK:
        assert len(wrenches) == 1, episode
        assert finite_wrench(wrenches[0]), (wrenches[0], episode)
        assert wrenches[0].header.stamp == wheel.header.stamp
        for name in OK_FINITE:
            assert math.isfinite(getattr(friction, name)), (name, friction, episode)
        assert 0.0 <= friction.adhesion_fraction <= 1.0
        assert friction.sliding_velocity >= 0.0
    else:
        assert wrenches == [], (friction.status, episode)


def counts_of(values: dict[str, str]) -> dict[str, int]:
    """Return the rejected and the ignored counters (``ignored.`` dropped from the key)."""
    counts = rejected_counts(values)
    counts.update({k[len('ignored.'):]: int(v) for k, v in values.items()
                   if k.startswith('ignored.')})
    return counts


class ReasonBook:
    """
    Collects which diagnostics keys grew for each expected rejection reason.

    "Counted by reason": each reason of the contract must map to one key of its own, and no
    message the contract accepts may grow any key.
    """

    def __init__(self, harness: NodeHarness) -> None:
        """Start from the node's current counters."""
        self.harness = harness
        self.before = counts_of(harness.diagnostics())
        self.keys: dict[str, set] = defaultdict(set)
        self.expected = Counter()
        self.skipped = 0

    def after(self, reason: str, prefix: str) -> None:
        """
        Account for one message whose expected rejection reason is ``reason`` ('' none).

        The key that grew must name the input (start with ``prefix``).
        """
        now = counts_of(self.harness.diagnostics())
        grown = {k: now[k] - self.before.get(k, 0) for k in now
                 if now[k] != self.before.get(k, 0)}
        self.before = now
        if reason:
            assert sum(grown.values()) == 1 and len(grown) == 1, (reason, grown)
            (key,) = grown
            assert key.startswith(prefix), (key, prefix)
            self.keys[reason].add(key)
            self.expected[reason] += 1
        else:
            assert not grown, f'an acceptable message was counted as rejected: {grown}'

    def skip(self) -> None:
        """Take the current counters as the new baseline (no expectation for a message)."""
        self.before = counts_of(self.harness.diagnostics())
        self.skipped += 1

    def check(self, reasons: set) -> None:
        """Each reason seen maps to exactly one key; distinct reasons to distinct keys."""
        assert set(self.keys) == reasons, (set(self.keys), reasons)
        for reason, keys in self.keys.items():
            assert len(keys) == 1, f'reason {reason!r} counted under several keys: {keys}'
        flat = [next(iter(keys)) for keys in self.keys.values()]
        assert len(set(flat)) == len(flat), f'reasons share a key: {dict(self.keys)}'
        # The published /diagnostics message carries the same totals.
        totals = counts_of(self.harness.diagnostics())
        for reason, keys in self.keys.items():
            counted = totals[next(iter(keys))]
            assert self.expected[reason] <= counted <= self.expected[reason] + self.skipped, \
                (reason, totals)


@pytest.fixture
def harness():
    """Return a fresh in-process estimator node (closed afterwards)."""
    h = NodeHarness(PARAMS)
    yield h
    h.close()


JOINT_REASONS = {'empty', 'mismatch', 'ignored', 'duplicate', 'nonfinite'}
# What each adversarial input is called in the episode, and the prefix of its counter keys.
EPISODE_PART = {'wheel_speed': ('wheel', 2), 'steering': ('steering', 2),
                'vehicle_velocity': ('velocity', 1)}


def _cycle_input_test(harness, adversarial: str, reasons: set) -> Counter:
    timeline = Timeline()
    book = ReasonBook(harness)
    counts = Counter()
    part, at = EPISODE_PART[adversarial]

    @SETTINGS
    @given(episode=CYCLE_EPISODES[adversarial])
    def run(episode):
        run_cycle_episode(harness, timeline, episode)
        reason = episode[part][at]
        counts['sent'] += 1
        counts[reason or 'accepted'] += 1
        if adversarial == 'vehicle_velocity' and not reason and episode['velocity'][2]:
            # Well-formed, refused (or not) per cycle: the rejection counters are not asked.
            book.skip()
        else:
            book.after(reason, adversarial)

    run()
    # hypothesis ran (at least) N_EXAMPLES examples, one message of this type each.
    assert counts['sent'] >= N_EXAMPLES, counts
    # Every kind of bad input was generated, and each was counted under its own reason;
    # enough good ones went through to exercise the physics too.
    book.check(reasons)
    assert counts['accepted'] > N_EXAMPLES // 10, counts
    return counts


def test_wheel_speed_adversarial(harness):
    """Thousands of wheel-speed JointStates: bad ones INVALID and counted; forces finite."""
    _cycle_input_test(harness, 'wheel_speed', JOINT_REASONS)


def test_steering_adversarial(harness):
    """Thousands of steering JointStates: bad fresh ones INVALID, stale ones STALE, all counted."""
    _cycle_input_test(harness, 'steering', JOINT_REASONS)


def test_vehicle_velocity_adversarial(harness):
    """Thousands of TwistStamped: NaN/inf in any field, huge and stale; used ones counted."""
    _cycle_input_test(harness, 'vehicle_velocity', {'nonfinite'})


# --- tread deformation -------------------------------------------------------------------

CONTACT_LENGTH = 0.10   # the node's default contact_length [m]
DIAMETER = 2 * 0.4064   # twice the node's default unloaded_radius [m]: no patch is this long
LENGTHS = (0, 1, 2, 3, 5, 10, 40, 100, 100, 100, 250, 1000)
HUGE_LENGTH = 100_000
SCALES = (1e-5, 1e-4, 1e-4, 1e-3, 1e-3, 0.01, 0.1, 1.0, 1e10, 1e100, 1e300)
T_LENGTH = st.sampled_from(LENGTHS)
T_CONTACT = st.sampled_from((0.0, CONTACT_LENGTH, CONTACT_LENGTH, 0.25, 1e-200, -0.1,
                             DIAMETER, 1e308, math.nan, math.inf))
T_SPACING = st.sampled_from(('fit', 'fit', 'fit', 'zero', 'negative', 'tiny', 'huge', 'nan',
                             'inf', 'past_edge'))
T_START = st.sampled_from((0.0, 0.0, 0.0, 1e-9, -1e-3, math.nan, 1e300))
T_VARIANCE = st.sampled_from((0.0, 1e-12, 1e-10, -1e-10, math.nan, math.inf, 1e308))
T_SCALE = st.sampled_from(SCALES)
T_SHAPE = st.sampled_from(('brush', 'brush', 'linear', 'zeros', 'noise'))
T_LATERAL = st.sampled_from(('empty', 'empty', 'same', 'short', 'long'))
T_INJECT = st.one_of(st.none(), st.none(), SPECIAL, ANY_FLOAT)


@st.composite
def tread_episode(draw):
    """
    Return ``(message fields, verdict)`` of one adversarial TreadDeformation.

    ``verdict`` is 'reject' (the contract makes the profile unusable: fewer than 2 samples,
    anything non-finite, spacing <= 0, a negative start, length or variance, a length of the
    tire's diameter or more, a lateral array of another length), 'accept' (a nominal profile
    of realistic size on the patch, its length given) or 'either' (legal but extreme: huge
    deformations, lengths, samples past the trailing edge; or the length left unknown).
    """
    rng = random.Random(draw(SEEDS))
    # 1 in 200 profiles is 100 000 samples long (each costs some ms in the inversion).
    n = HUGE_LENGTH if rng.random() < 0.005 else draw(T_LENGTH)
    length = draw(T_CONTACT)
    patch = length if length > 0.0 and math.isfinite(length) else CONTACT_LENGTH
    spacing_kind = draw(T_SPACING)
    fit = patch / max(n - 1, 1) * (1.0 - 1e-9)
    spacing = {'fit': fit, 'zero': 0.0, 'negative': -fit, 'tiny': 5e-324, 'huge': 1e300,
               'nan': math.nan, 'inf': math.inf, 'past_edge': fit * 1.5}[spacing_kind]
    x_start = draw(T_START)
    variance = draw(T_VARIANCE)
    scale = draw(T_SCALE)
    shape = draw(T_SHAPE)
    lateral_kind = draw(T_LATERAL)
    inject = draw(T_INJECT)
    xi = np.arange(n) / max(n - 1, 1)
    if shape == 'brush':
        # Adhesion line up to a breakaway point, then the parabola of mu p: a sliding profile.
        lon = np.minimum(xi, 3.0 * xi * (1.0 - xi) * rng.uniform(0.2, 0.9))
    elif shape == 'linear':
        lon = xi.copy()
    elif shape == 'zeros':
        lon = np.zeros(n)
    else:
        lon = np.asarray([rng.gauss(0.0, 1.0) for _ in range(min(n, 1000))] * (n // 1000 + 1))
        lon = lon[:n]
    lon = lon * scale * rng.choice((1.0, -1.0))
    lat_n = {'empty': 0, 'same': n, 'short': max(n - 1, 0), 'long': n + 1}[lateral_kind]
    lat = 0.3 * lon[:lat_n] if lat_n <= n else np.concatenate((0.3 * lon, [0.0]))
    if inject is not None and n:
        target = lon if rng.random() < 0.7 or lat.size == 0 else lat
        target[rng.randrange(target.size)] = inject
    fields = {'contact_length': length, 'x_start': x_start, 'x_increment': spacing,
              'longitudinal': lon, 'lateral': lat, 'variance': variance}
    return fields, tread_verdict(fields, spacing_kind, scale)


TREAD_EPISODE = tread_episode()


def tread_verdict(fields: dict, spacing_kind: str, scale: float) -> str:
    """Return 'reject', 'accept' or 'either' for a profile (see tread_episode)."""
    lon, lat = fields['longitudinal'], fields['lateral']
    scalars = [fields[k] for k in ('contact_length', 'x_start', 'x_increment', 'variance')]
    if lon.size < 2 or lat.size not in (0, lon.size):
        return 'reject'
    if not all(math.isfinite(v) for v in scalars) or not np.all(np.isfinite(lon)) or \
            not np.all(np.isfinite(lat)):
        return 'reject'
    if fields['x_increment'] <= 0.0 or fields['x_start'] < 0.0 or \
            fields['contact_length'] < 0.0 or fields['variance'] < 0.0 or \
            fields['contact_length'] >= DIAMETER:
        return 'reject'
    # An unknown length (0) is the load filter's, which two agreeing corrupt lengths earlier
    # in the stream re-initialise as they would for a real change: such a profile is 'either'
    # here (test_estimator covers it after a single corrupt length).
    nominal = (spacing_kind == 'fit' and fields['x_start'] == 0.0 and scale <= 1e-3
               and fields['contact_length'] == CONTACT_LENGTH
               and np.max(np.abs(lon)) <= 1e-3 and np.max(np.abs(lat), initial=0.0) <= 1e-3)
    return 'accept' if nominal else 'either'


def tread_message(stamp, fields: dict) -> TreadDeformation:
    """Build a TreadDeformation from the episode's fields."""
    msg = TreadDeformation()
    msg.header.stamp = stamp
    msg.header.frame_id = 'tire_fl'
    for name in ('contact_length', 'x_start', 'x_increment', 'variance'):
        setattr(msg, name, float(fields[name]))
    for name in ('longitudinal', 'lateral'):
        values = array.array('d')
        values.frombytes(np.ascontiguousarray(fields[name], dtype=np.float64).tobytes())
        setattr(msg, name, values)
    return msg


def check_tread_outputs(out, msg: TreadDeformation, verdict: str, fields) -> int:
    """Check one tread pass's outputs; return its friction status."""
    # A tread pass publishes on tread_friction; friction is one message per wheel-speed cycle.
    frictions = [m for t, m in out if t.endswith('/tread_friction')]
    wrenches = [m for t, m in out if t.endswith('/tread_wrench')]
    assert len(frictions) == 1 and len(out) == len(frictions) + len(wrenches), out
    friction = frictions[0]
    assert friction.header.stamp == msg.header.stamp
    assert friction.status in (OK, LOW_EXCITATION, INVALID), friction.status
    if verdict == 'reject':
        assert friction.status == INVALID, (friction, fields)
    if verdict == 'accept':
        assert friction.status in (OK, LOW_EXCITATION), (friction, fields)
    if friction.status == INVALID:
        assert wrenches == [], (wrenches, fields)
    else:
        assert len(wrenches) == 1, fields
        assert finite_wrench(wrenches[0]), (wrenches[0], fields)
    if friction.status == OK:
        assert math.isfinite(friction.mu_tread) and friction.mu_tread_variance >= 0.0, friction
    if friction.status == LOW_EXCITATION:
        assert math.isnan(friction.mu_tread), friction
    return friction.status


def test_tread_deformation_adversarial(harness):
    """Thousands of TreadDeformations: length 0/1/100 000, bad spacing, NaN; refusals counted."""
    book = ReasonBook(harness)
    counts = Counter()
    stamp = to_time(1.7e9)

    @SETTINGS
    @given(episode=TREAD_EPISODE)
    def run(episode):
        fields, verdict = episode
        msg = tread_message(stamp, fields)
        status = check_tread_outputs(harness.send('tread_deformation', msg), msg, verdict,
                                     fields)
        counts['sent'] += 1
        counts[verdict] += 1
        counts[f'n={fields["longitudinal"].size}'] += 1
        book.after('invalid' if status == INVALID else '', 'tread_deformation')

    run()
    assert counts['sent'] >= N_EXAMPLES, counts
    assert counts['reject'] > 0 and counts['accept'] > 0 and counts['either'] > 0, counts
    for n in (0, 1, HUGE_LENGTH):
        assert counts[f'n={n}'] > 0, counts
    book.check({'invalid'})


@pytest.mark.parametrize('n', [0, 1, 2, HUGE_LENGTH])
def test_tread_profile_lengths(harness, n):
    """Lengths 0, 1, 2 and 100 000 with a nominal profile: 0 and 1 rejected, others used."""
    xi = np.linspace(0.0, 1.0, n) if n else np.zeros(0)
    fields = {'contact_length': CONTACT_LENGTH, 'x_start': 0.0,
              'x_increment': CONTACT_LENGTH / max(n - 1, 1) * (1.0 - 1e-9),
              'longitudinal': 1e-3 * np.minimum(xi, 2.0 * xi * (1.0 - xi)),
              'lateral': np.zeros(0), 'variance': 1e-12}
    msg = tread_message(to_time(1.7e9), fields)
    before = sum(rejected_counts(harness.diagnostics()).values())
    status = check_tread_outputs(harness.send('tread_deformation', msg), msg,
                                 'reject' if n < 2 else 'accept', fields)
    after = sum(rejected_counts(harness.diagnostics()).values())
    assert after - before == (1 if status == INVALID else 0)


# --- through real DDS topics -------------------------------------------------------------

# Episodes per adversarial type through the middleware, each a round trip: 100 in make test,
# 250 (the volume first run) with make fuzz.
N_DDS = 250 if N_EXAMPLES >= 10_000 else 100
N_GARBAGE = 40       # random byte strings per input topic (not valid CDR)


def _collect(strategy, count: int) -> list:
    """Return ``count`` examples of ``strategy`` drawn by hypothesis (same settings)."""
    drawn = []

    @settings(SETTINGS, max_examples=count)
    @given(example=strategy)
    def collect(example):
        drawn.append(example)

    collect()
    return drawn[:count]


class DdsRig:
    """The estimator spinning in a thread; a driver node publishing and listening over DDS."""

    def __init__(self) -> None:
        """Start the node (reliable inputs, fast diagnostics) and the driver."""
        import threading
        from diagnostic_msgs.msg import DiagnosticArray
        from geometry_msgs.msg import WrenchStamped
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.parameter import Parameter
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        from rubberfric_ros.node.estimator_node import EstimatorNode

        # A cycle whose velocity sample after its stamp never comes is completed once the
        # inputs pause for flush_timeout (wall clock): with the default 0.1 s every lock-step
        # episode waited that long, 30 s of the test. The flush path is the same at 10 ms.
        params = dict(PARAMS, input_qos='reliable', diagnostics_period=0.1, flush_timeout=0.01)
        self.node_context = rclpy.Context()
        rclpy.init(context=self.node_context)
        self.node = EstimatorNode(
            'estimator', context=self.node_context, namespace='dds',
            parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])
        self.node_executor = SingleThreadedExecutor(context=self.node_context)
        self.node_executor.add_node(self.node)
        self.node_errors: list = []
        self.node_stop = threading.Event()
        self.node_thread = threading.Thread(target=self._spin_node, daemon=True)
        self.node_thread.start()

        self.context = rclpy.Context()
        rclpy.init(context=self.context)
        self.driver = rclpy.create_node('driver', context=self.context, namespace='dds')
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
        self.pubs = {name: self.driver.create_publisher(kind, name, qos) for name, kind in (
            ('wheel_speed', JointState), ('vehicle_velocity', TwistStamped),
            ('steering', JointState), ('tread_deformation', TreadDeformation))}
        self.frictions: list = []
        self.tread_frictions: list = []
        self.contact: list = []
        self.tread: list = []
        self.diagnostics: list = []
        self.driver.create_subscription(FrictionEstimate, 'friction', self.frictions.append, qos)
        self.driver.create_subscription(FrictionEstimate, 'tread_friction',
                                        self.tread_frictions.append, qos)
        self.driver.create_subscription(WrenchStamped, 'contact_wrench', self.contact.append, qos)
        self.driver.create_subscription(WrenchStamped, 'tread_wrench', self.tread.append, qos)
        self.driver.create_subscription(DiagnosticArray, '/diagnostics', self.diagnostics.append,
                                        qos)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.driver)
        self.wait(lambda: all(p.get_subscription_count() >= 1 for p in self.pubs.values())
                  and self.diagnostics, 'discovery')

    def _spin_node(self) -> None:
        while not self.node_stop.is_set():
            try:
                self.node_executor.spin_once(timeout_sec=0.05)
            except Exception as error:  # noqa: B902 (any exception means the node died)
                self.node_errors.append(repr(error))
                return

    def wait(self, condition, what: str, timeout: float = 20.0) -> None:
        """Spin the driver until ``condition()`` holds; fail after ``timeout`` s."""
        import time
        deadline = time.monotonic() + timeout
        while not condition():
            assert not self.node_errors, self.node_errors
            assert time.monotonic() < deadline, f'timed out waiting for {what}'
            self.executor.spin_once(timeout_sec=0.01)

    def last_diagnostics(self) -> dict:
        """Return the key/values of the newest /diagnostics status of our node."""
        for array_msg in reversed(self.diagnostics):
            for status in array_msg.status:
                if '/dds/estimator' in status.name:
                    return {kv.key: kv.value for kv in status.values}
        raise AssertionError('no /diagnostics from /dds/estimator')

    def close(self) -> None:
        """Stop both sides: the spin first, then the nodes, then their contexts."""
        # Shutting a context down under a thread that waits in it can crash the interpreter.
        self.node_stop.set()
        self.node_thread.join(timeout=60)
        self.node_executor.shutdown()
        self.executor.shutdown()
        self.driver.destroy_node()
        self.node.destroy_node()
        self.context.try_shutdown()
        self.node_context.try_shutdown()


def wire_reason(names: list, used: list, joint: str) -> str:
    """
    Return the reason of a JointState as it arrives over DDS.

    Strings travel as C strings: a name is cut at its first NUL character (a name of
    'wheel_fl' plus NUL arrives as 'wheel_fl'), so the subscriber sees another message than
    the one built in Python.
    """
    return joint_reason([name.split('\x00')[0] for name in names], used, joint)


def test_dds_wiring_adversarial_inputs():
    """
    N_DDS episodes per input type and N_GARBAGE random byte strings per topic, over DDS.

    Order between topics is not guaranteed through the middleware, so this checks what does
    not depend on it: one friction estimate per wheel-speed message; every wrench finite; a
    contact wrench exactly for the OK cycles; rejected counts in the published /diagnostics
    equal the number of bad messages sent; the node alive after the garbage (undecodable bytes
    are dropped by the middleware before any callback, so they cannot be counted).
    """
    episodes = {name: _collect(CYCLE_EPISODES[name], N_DDS) for name in CYCLE_EPISODES}
    treads = _collect(TREAD_EPISODE, N_DDS)
    rig = DdsRig()
    rng = random.Random(6)
    try:
        timeline = Timeline()
        expected = Counter()
        extreme = 0
        wheels = 0
        ok_stamps = set()
        for name, batch in episodes.items():
            assert len(batch) == N_DDS
            for episode in batch:
                stamp = timeline.base(episode['shift']) + episode['step']
                vel = episode['vehicle_velocity_offset']
                if vel is not None:
                    rig.pubs['vehicle_velocity'].publish(velocity_message(
                        to_time(stamp + vel[0]), episode['velocity'][0]))
                    expected['vehicle_velocity'] += bool(episode['velocity'][1])
                    extreme += episode['velocity'][2] and not episode['velocity'][1]
                names, used, _ = episode['steering']
                reason = wire_reason(names, used, STEER)
                rig.pubs['steering'].publish(make_joint_state(
                    to_time(stamp + episode['steering_offset'][0]), names, used, 'position',
                    1))
                # Ignored messages (none of the node's joints) are not rejections.
                expected['steering'] += bool(reason) and reason != 'ignored'
                names, used, _ = episode['wheel']
                reason = wire_reason(names, used, WHEEL)
                rig.pubs['wheel_speed'].publish(make_joint_state(
                    to_time(stamp, episode['denormal']), names, used, 'velocity', 0))
                expected['wheel_speed'] += bool(reason) and reason != 'ignored'
                wheels += reason != 'ignored'
                if rng.random() < 0.15:
                    topic = rng.choice(sorted(rig.pubs))
                    rig.pubs[topic].publish(bytes(rng.randrange(256)
                                                  for _ in range(rng.randint(0, 80))))
                # Pace on the outputs: the node's reliable inputs keep the last 10 only.
                rig.wait(lambda: len(rig.frictions) >= wheels, 'cycle outputs')
        for topic in sorted(rig.pubs):
            for _ in range(N_GARBAGE):
                rig.pubs[topic].publish(bytes(rng.randrange(256)
                                              for _ in range(rng.randint(0, 200))))
        tread_stamp = to_time(5.0e8)
        for k, (fields, _) in enumerate(treads):
            rig.pubs['tread_deformation'].publish(tread_message(tread_stamp, fields))
            rig.wait(lambda: len(rig.tread_frictions) >= k + 1, 'tread output')
        cycles, passes = rig.frictions, rig.tread_frictions
        assert len(cycles) == wheels and len(passes) == N_DDS
        assert all(f.header.stamp == tread_stamp for f in passes)
        for friction in cycles:
            assert friction.status in (OK, LOW_SPEED, STALE, INVALID)
            if friction.status == OK:
                ok_stamps.add((friction.header.stamp.sec, friction.header.stamp.nanosec))
        rig.wait(lambda: len(rig.contact) >= len(ok_stamps), 'contact wrenches')
        assert {(w.header.stamp.sec, w.header.stamp.nanosec) for w in rig.contact} == ok_stamps
        assert len(rig.contact) == len(ok_stamps)
        assert all(finite_wrench(w) for w in rig.contact + rig.tread)
        invalid_passes = sum(f.status == INVALID for f in passes)
        assert len(rig.tread) == N_DDS - invalid_passes
        # The published diagnostics, after everything, carries the counts.
        seen = len(rig.diagnostics)
        rig.wait(lambda: len(rig.diagnostics) > seen + 1, 'fresh diagnostics')
        counts = rejected_counts(rig.last_diagnostics())
        for topic in ('wheel_speed', 'vehicle_velocity', 'steering'):
            got = sum(v for k, v in counts.items() if k.startswith(topic))
            # Absurd but finite speeds may be counted once per cycle that refuses them.
            slack = extreme if topic != 'steering' else 0
            assert expected[topic] <= got <= expected[topic] + slack, \
                (topic, got, expected[topic], counts)
        got = sum(v for k, v in counts.items() if k.startswith('tread_deformation'))
        assert got == invalid_passes
        assert int(rig.last_diagnostics()['cycles']) == wheels
    finally:
        rig.close()
