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
Faults around the estimator node: an input stops, a bag loops, a live parameter is bad.

Faults: an input that stops and resumes, a looped bag under use_sim_time, bad live
parameters.

Ages are measured against the message stamps, as the node measures them, so the in-process
tests feed stamped messages straight into the node's callbacks (``NodeHarness``) with no wall
clock involved. Two tests run the real executables: the looped bag with ``use_sim_time`` (the
``estimator`` and ``replay --clock --loop`` console scripts) and the parameter services over
DDS.
"""

from __future__ import annotations

import array
import math
import re
import signal
import subprocess
import threading
import time

from builtin_interfaces.msg import Time
from geometry_msgs.msg import TwistStamped
from node_helpers import answered, NodeHarness
import pytest
import rclpy
import rclpy.executors
from rclpy.parameter import Parameter
from robust_helpers import child_env, console_script, wheel_bag
from rubberfric_msgs.msg import FrictionEstimate
from sensor_msgs.msg import JointState

pytestmark = pytest.mark.ros

OK, LOW_SPEED, STALE, INVALID = (FrictionEstimate.STATUS_OK, FrictionEstimate.STATUS_LOW_SPEED,
                                 FrictionEstimate.STATUS_STALE_INPUT,
                                 FrictionEstimate.STATUS_INVALID_INPUT)
MAX_AGE = 0.05
PARAMS = {'wheel_joint': 'wheel_fl', 'steering_joint': 'steer_fl', 'max_input_age': MAX_AGE}
SPEED = 20.0                  # [m/s]
OMEGA = SPEED / 0.3 * 1.01    # [rad/s]: 1 % traction slip at the default radius
# A regex for the node's log line about a backward time jump (wording left to the node).
JUMP_LINE = re.compile(r'(?i)(jump|jumped|went back|backward|rewound|restart)')


def stamp(seconds: float) -> Time:
    """Return a builtin_interfaces/Time of ``seconds`` (>= 0)."""
    sec = math.floor(seconds)
    nanosec = min(int(round((seconds - sec) * 1e9)), 999_999_999)
    return Time(sec=int(sec), nanosec=nanosec)


def wheel(t: float, omega: float = OMEGA) -> JointState:
    """Return a wheel-speed message at ``t`` [s]."""
    msg = JointState()
    msg.header.stamp = stamp(t)
    msg.name = ['wheel_fl']
    msg.velocity = array.array('d', [omega])
    return msg


def velocity(t: float, vx: float = SPEED) -> TwistStamped:
    """Return a body-velocity message at ``t`` [s]."""
    msg = TwistStamped()
    msg.header.stamp = stamp(t)
    msg.twist.linear.x = vx
    return msg


def steering(t: float, angle: float = 0.01) -> JointState:
    """Return a steering message at ``t`` [s]."""
    msg = JointState()
    msg.header.stamp = stamp(t)
    msg.name = ['steer_fl']
    msg.position = array.array('d', [angle])
    return msg


def cycle(harness: NodeHarness, t: float, omega: float = OMEGA) -> FrictionEstimate:
    """Run one wheel-speed cycle at ``t``; return its friction estimate."""
    out = harness.send('wheel_speed', wheel(t, omega))
    frictions = [m for topic, m in out if topic.endswith('/friction')]
    assert len(frictions) == 1, out
    return frictions[0]


@pytest.fixture
def harness():
    """Return an in-process estimator node."""
    h = NodeHarness(PARAMS)
    yield h
    h.close()


# --- an input topic stops and resumes -----------------------------------------------------

@pytest.mark.parametrize('stopping', ['vehicle_velocity', 'steering'])
def test_input_that_stops_goes_stale_within_max_input_age_and_recovers(harness, stopping):
    """
    Wheel speed at 1 kHz, velocity and steering at 100 Hz; one of them stops for 0.3 s.

    Every cycle whose stamp is within ``max_input_age`` of the last sample stays OK; the first
    later one is STALE_INPUT (so STALE comes at most one wheel period after max_input_age,
    counted in stamps); /diagnostics shows the age; the first cycle after the input resumes is
    OK again.
    """
    t0 = 1000.0
    senders = {'vehicle_velocity': velocity, 'steering': steering}
    last = {name: -math.inf for name in senders}
    stop, resume = t0 + 0.5, t0 + 0.8
    first_stale = None
    statuses = []
    # Stamps on a 1 ms grid offset by 0.25 ms from the 10 ms grid of velocity and steering, so
    # that no age lies exactly on max_input_age.
    for i in range(1000):
        t = t0 + i * 1e-3 + 2.5e-4
        for name, make in senders.items():
            if i % 10 == 0 and not (name == stopping and stop <= t < resume):
                assert harness.send(name, make(t - 2.5e-4)) == []
                last[name] = t - 2.5e-4
        status = cycle(harness, t).status
        statuses.append((t, status))
        age = t - last[stopping]
        if age <= MAX_AGE:
            assert status == OK, (t, age, status)
        else:
            assert status == STALE, (t, age, status)
            if first_stale is None:
                first_stale = t
                values = harness.diagnostics()
                shown = float(values[f'input_age.{stopping} [s]'])
                assert shown == pytest.approx(age, abs=1e-6)
    assert first_stale is not None
    last_before_stop = max(t for t, _ in statuses if t < stop) - 2.5e-4
    # STALE within max_input_age of the last sample (plus the one wheel period that elapses).
    assert first_stale - last_before_stop <= MAX_AGE + 1e-3 + 1e-9
    after = [s for t, s in statuses if t >= resume]
    assert after and all(s == OK for s in after)
    # The stale stretch lasts until the input resumes, and not a cycle longer.
    stale = [t for t, s in statuses if s == STALE]
    assert min(stale) == first_stale and max(stale) < resume


def test_wheel_speed_that_stops_is_reported_in_diagnostics(harness):
    """
    No input for ``stale_timeout`` (wall clock): /diagnostics is STALE; it clears on resume.

    The test waits for the event, not for a fixed time: with ``stale_timeout`` at 60 s the
    level is OK right after a cycle however slow the machine; set to 0.3 s it must turn STALE
    (polled, generous deadline) and name wheel_speed; back at 60 s, resumed inputs give OK.
    """
    from diagnostic_msgs.msg import DiagnosticStatus
    node = harness.node
    # No tread sensor here: the load is the parameter (with load_source contact_length every
    # cycle would take the normal_load fallback, which the diagnostics rightly WARN about).
    assert node.set_parameters([Parameter('load_source', value='parameter')])[0].successful
    assert node.set_parameters([Parameter('stale_timeout', value=60.0)])[0].successful
    harness.send('vehicle_velocity', velocity(50.0))
    harness.send('steering', steering(50.0))
    assert cycle(harness, 50.0).status == OK
    assert harness.diagnostic_status().level == DiagnosticStatus.OK
    assert node.set_parameters([Parameter('stale_timeout', value=0.3)])[0].successful
    deadline = time.monotonic() + 30.0
    while (quiet := harness.diagnostic_status()).level != DiagnosticStatus.STALE:
        assert time.monotonic() < deadline, 'never STALE after the inputs stopped'
        time.sleep(0.05)
    assert 'wheel_speed' in quiet.message, quiet.message
    values = {kv.key: kv.value for kv in quiet.values}
    assert float(values['input_age.wheel_speed (wall clock) [s]']) >= 0.3
    assert node.set_parameters([Parameter('stale_timeout', value=60.0)])[0].successful
    harness.send('vehicle_velocity', velocity(50.001))
    harness.send('steering', steering(50.001))
    assert cycle(harness, 50.001).status == OK
    assert harness.diagnostic_status().level == DiagnosticStatus.OK


# --- time jumps back (a looped bag) -------------------------------------------------------

def test_backward_jump_resets_state_and_is_logged_once(harness, capfd):
    """
    A loop of a bag: the stamps fall back by 5 s; the state is reset and it is logged once.

    No sample of the old timeline is used on the new one, the node keeps running, and the
    jump is logged once (not once per message).

    The velocity stops 5 s before the end of the first pass, so its last sample (t = 20.0)
    would look fresh for the first cycle of the second pass (t = 20.01) if it were kept.
    """
    harness.send('vehicle_velocity', velocity(20.0))
    harness.send('steering', steering(20.0))
    assert cycle(harness, 20.0).status == OK
    for i in range(1, 51):
        assert cycle(harness, 20.0 + 0.1 * i).status == STALE     # velocity stopped
    capfd.readouterr()
    # Second pass of the "bag": it starts again at 20.01 s.
    assert cycle(harness, 20.01).status == STALE, 'a sample of the old timeline was used'
    for i in range(100):
        t = 20.02 + 1e-3 * i
        harness.send('vehicle_velocity', velocity(t))
        harness.send('steering', steering(t))
        assert cycle(harness, t).status == OK
    first = [line for line in capfd.readouterr().err.splitlines() if JUMP_LINE.search(line)]
    assert len(first) == 1, first
    # A third pass: one more line, again only one.
    for i in range(20):
        t = 20.02 + 1e-3 * i
        harness.send('vehicle_velocity', velocity(t))
        cycle(harness, t)
    second = [line for line in capfd.readouterr().err.splitlines() if JUMP_LINE.search(line)]
    assert len(second) == 1, second


def _friction_listener(context, stamps: list, diagnostics: list):
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    node = rclpy.create_node('jump_listener', context=context)
    qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
    node.create_subscription(FrictionEstimate, '/friction',
                             lambda m: stamps.append((m.header.stamp.sec * 10 ** 9
                                                      + m.header.stamp.nanosec, m.status)), qos)
    node.create_subscription(DiagnosticArray, '/diagnostics',
                             lambda m: diagnostics.append(time.monotonic()), qos)
    return node


def test_looped_bag_with_sim_time(tmp_path):
    """
    ``estimator`` with use_sim_time and ``replay --clock --loop`` of a 1 s bag, two restarts.

    The node survives (exit 0 on SIGTERM, no traceback), keeps publishing on every pass with
    OK cycles on each, logs each restart once, and its diagnostics go on after the jumps.
    """
    bag = wheel_bag(tmp_path / 'loop', count=100, rate=100.0)
    env = child_env()
    node = subprocess.Popen(
        [console_script('estimator'), '--ros-args', '-p', 'use_sim_time:=true',
         '-p', 'wheel_joint:=wheel_fl', '-p', 'steering_joint:=steer_fl',
         '-p', 'input_qos:=reliable', '-p', 'diagnostics_period:=0.2'],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
        stdin=subprocess.DEVNULL)
    context = rclpy.Context()
    rclpy.init(context=context)
    stamps: list = []
    diagnostics: list = []
    listener = _friction_listener(context, stamps, diagnostics)
    executor = rclpy.executors.SingleThreadedExecutor(context=context)
    executor.add_node(listener)
    replayer = None
    try:
        deadline = time.monotonic() + 60
        while listener.count_publishers('/friction') < 1:
            assert node.poll() is None, node.communicate()
            assert time.monotonic() < deadline, 'estimator never advertised /friction'
            executor.spin_once(timeout_sec=0.05)
        replayer = subprocess.Popen(
            [console_script('replay'), str(bag), '--clock', '--loop', '--wait-timeout', '20'],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
            stdin=subprocess.DEVNULL)

        def restarts() -> list:
            return [i for i in range(1, len(stamps)) if stamps[i][0] < stamps[i - 1][0]]

        deadline = time.monotonic() + 30
        while len(restarts()) < 2 or len(stamps) < restarts()[-1] + 50:
            assert node.poll() is None, node.communicate()
            assert time.monotonic() < deadline, f'{len(stamps)} outputs, {restarts()} restarts'
            executor.spin_once(timeout_sec=0.05)
        jumps_seen_at = time.monotonic()
        # Diagnostics keep coming after the jumps (they run on the steady clock): wait for one.
        seen, wait_until = len(diagnostics), time.monotonic() + 20
        while not any(t > jumps_seen_at for t in diagnostics[seen:]):
            assert node.poll() is None, node.communicate()
            assert time.monotonic() < wait_until, 'no diagnostics after the time jumps'
            executor.spin_once(timeout_sec=0.05)
        replayer.send_signal(signal.SIGINT)
        replayer.communicate(timeout=60)
        # Every jump the estimator logs must show in the outputs compared below: take outputs
        # until none has come for 2 s (a cycle waits at most a flush period), within 60 s.
        count, quiet_since, deadline = len(stamps), time.monotonic(), time.monotonic() + 60
        while time.monotonic() - quiet_since < 2.0:
            assert time.monotonic() < deadline, 'the estimator kept publishing after the replay'
            executor.spin_once(timeout_sec=0.05)
            if len(stamps) != count:
                count, quiet_since = len(stamps), time.monotonic()
        assert node.poll() is None, 'the estimator died'
        node.send_signal(signal.SIGTERM)
        _, err = node.communicate(timeout=60)
    finally:
        for proc in (replayer, node):
            if proc is not None and proc.poll() is None:
                proc.kill()
                proc.communicate()
        context.try_shutdown()
    assert node.returncode == 0, err
    assert 'Traceback' not in err, err
    cuts = restarts()
    passes = [stamps[a:b] for a, b in zip([0] + cuts, cuts + [len(stamps)])]
    assert len(passes) >= 3
    for one in passes[:-1]:
        assert sum(status == OK for _, status in one) >= 0.9 * len(one), one[:5]
    jump_lines = [line for line in err.splitlines() if JUMP_LINE.search(line)]
    assert len(jump_lines) == len(cuts), jump_lines


# --- bad live parameters ------------------------------------------------------------------

def _bad_values():
    """Yield (name, bad value) for every parameter: out of range, non-finite, wrong type."""
    from rubberfric_ros.core.estimation.params import PARAMETERS
    for spec in PARAMETERS:
        if spec.kind is float:
            yield spec.name, spec.minimum - 1.0 - abs(spec.minimum)
            yield spec.name, spec.maximum + 1.0 + abs(spec.maximum)
            yield spec.name, math.nan
            yield spec.name, math.inf
            yield spec.name, -math.inf
            yield spec.name, 'fast'
            yield spec.name, True
        elif spec.choices:
            yield spec.name, 'no_such_mode'
            yield spec.name, 3.0
        else:
            yield spec.name, 1.5


BAD_VALUES = list(_bad_values())


def _outputs(harness, t: float) -> tuple:
    harness.send('vehicle_velocity', velocity(t, SPEED))
    harness.send('steering', steering(t, 0.02))
    out = harness.send('wheel_speed', wheel(t))
    return tuple((topic, str(msg)) for topic, msg in out)


def test_bad_live_parameters_are_refused_and_change_nothing(harness):
    """Every parameter, every kind of bad value: refused with a reason; outputs unchanged."""
    node = harness.node
    from rubberfric_ros.core.estimation.params import PARAMETERS
    names = [spec.name for spec in PARAMETERS]
    before = [p.value for p in node.get_parameters(names)]
    reference = _outputs(harness, 100.0)
    assert any(topic.endswith('/contact_wrench') for topic, _ in reference)
    refused = 0
    for name, value in BAD_VALUES:
        try:
            result = node.set_parameters([Parameter(name, value=value)])[0]
        except Exception as error:  # rclpy raises for some type mismatches itself
            result = None
            assert type(error).__name__ in ('InvalidParameterTypeException',
                                            'InvalidParameterValueException'), error
        if result is not None:
            assert not result.successful, (name, value)
            assert result.reason.strip(), (name, value)
        refused += 1
        # Same inputs (stamps aside) give the same outputs: the last good state is kept.
        assert _outputs(harness, 100.0) == reference, (name, value)
    assert refused == len(BAD_VALUES) >= 5 * 30
    after = [p.value for p in node.get_parameters(names)]
    # NaN != NaN, and no parameter holds NaN by default, so plain equality is the check.
    assert after == before


def test_atomic_set_with_one_bad_value_applies_nothing(harness):
    """``set_parameters_atomically([good, bad])``: refused as a whole; the good one not applied."""
    node = harness.node
    reference = _outputs(harness, 100.0)
    result = node.set_parameters_atomically([Parameter('mu', value=0.5),
                                             Parameter('normal_load', value=-5.0)])
    assert not result.successful
    assert node.get_parameter('mu').value == pytest.approx(1.241)
    assert _outputs(harness, 100.0) == reference


def test_inconsistent_combination_is_refused(harness):
    """Each value in range, the pair not (T0 below the WLF singular temperature T_ref - C2)."""
    node = harness.node
    reference = _outputs(harness, 100.0)
    assert node.set_parameters([Parameter('temperature', value=160.0)])[0].successful
    changed = _outputs(harness, 100.0)
    result = node.set_parameters([Parameter('wlf.c2', value=100.0)])[0]
    assert not result.successful and result.reason
    assert _outputs(harness, 100.0) == changed
    assert node.set_parameters([Parameter('temperature', value=293.15)])[0].successful
    assert _outputs(harness, 100.0) == reference


def test_good_value_after_bad_ones_takes_effect(harness):
    """The node is not left stuck by refused changes: a good one changes the next cycle."""
    node = harness.node
    before = _outputs(harness, 100.0)
    for value in (math.nan, -1.0, 1e9):
        assert not node.set_parameters([Parameter('normal_load', value=value)])[0].successful
    assert node.set_parameters([Parameter('normal_load', value=3000.0)])[0].successful
    after = _outputs(harness, 100.0)
    assert after != before
    assert 'z=3000.0' in dict(after)[next(t for t, _ in after if t.endswith('/contact_wrench'))]


def test_bad_parameters_over_the_parameter_service():
    """The same refusal through the node's set_parameters service over DDS (a second node)."""
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.parameter_client import AsyncParameterClient
    h = NodeHarness(PARAMS, name='param_target')
    context = rclpy.Context()
    rclpy.init(context=context)
    client_node = rclpy.create_node('param_client', context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(client_node)
    node_executor = SingleThreadedExecutor(context=h.context)
    node_executor.add_node(h.node)
    stop = threading.Event()

    def spin_node():
        while not stop.is_set():
            node_executor.spin_once(timeout_sec=0.02)

    thread = threading.Thread(target=spin_node, daemon=True)
    thread.start()
    try:
        client = AsyncParameterClient(client_node, 'param_target')
        assert client.wait_for_services(timeout_sec=20.0)
        cases = [('normal_load', -1.0), ('mu', math.nan), ('sliding_friction', 'magic'),
                 ('max_input_age', 99.0), ('input_qos', 'reliable')]
        for name, value in cases:
            response = answered(executor,
                                lambda: client.set_parameters([Parameter(name, value=value)]),
                                'set_parameters')
            (result,) = response.results
            assert not result.successful and result.reason, (name, value)
        response = answered(
            executor, lambda: client.get_parameters(['normal_load', 'mu', 'sliding_friction']),
            'get_parameters')
        values = [v.double_value or v.string_value for v in response.values]
        assert values == [1962.0, 1.241, 'constant']
    finally:
        stop.set()
        thread.join(timeout=60)
        # Everything destroyed here, not left to the garbage collector: rclpy handles collected
        # later, in a forked worker of another test, crashed that worker.
        executor.shutdown()
        node_executor.shutdown()
        client_node.destroy_node()
        context.try_shutdown()
        h.close()


def test_sample_just_ahead_is_used_when_the_one_before_is_stale(harness):
    """
    Velocity at 10 Hz (0.0 s, 0.1 s), max_input_age 0.05 s, a wheel-speed cycle at 0.098 s.

    The sample at 0.1 s is 2 ms ahead, inside the symmetric window; the one at 0.0 s is 98 ms
    old. The cycle must use the fresh one (OK), not report STALE because an older sample
    exists.
    """
    t0 = 300.0
    for t in (t0, t0 + 0.1):
        harness.send('vehicle_velocity', velocity(t))
        harness.send('steering', steering(t))
    assert cycle(harness, t0 + 0.098).status == OK
