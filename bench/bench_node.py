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
In-process benchmark of the node's wheel-speed callback, against the core alone, same run.

The estimator node (one tire, and four tires in one node) is built in-process and its
callbacks are called with JointState wheel speeds (a velocity and a steering message before
every tenth one); each step (the callbacks of one wheel-speed message and of the inputs that
came with it) is timed, since a cycle may be completed by the velocity sample after it. Nothing
subscribes to the outputs, so a publish is the middleware's unmatched write. The baseline is the
core alone: a ``VehicleEstimator`` with the same configs fed the same inputs. The difference is
what the node adds per wheel-speed message (reading the messages, the publishes, the
counters), without the executor and without DDS delivery, which ``bench_e2e.py`` measures. A
third row per case publishes message objects instead of packed CDR (the node's fallback), to
show what the packing saves. A last row runs the four-tire node with the optional markers on
(``display.markers``): what they add to a cycle, and what one display tick (the four tires'
MarkerArrays, built and published) costs, as a share of a core at ``display.rate`` (10 Hz).

A second table (issue 21) is the node's own latency, without the executor and DDS, for four
tires in one node against a pass-through relay's callback timed the same way in the same run
(it copies the stamp into a FrictionEstimate and publishes it): with the default ``sync_wait``
a cycle's inputs are complete when the velocity sample after its stamp arrives, and the step
that brings it publishes every cycle it completes (about ten per tire), so the time of those
steps is the latency from the complete inputs to the last of them going out (p99, goal 2 ms);
with ``sync_wait: 0`` every step publishes its own four cycles, so the time of every step is
the latency from the wheel-speed message (p99, goal 2 x the relay's). End to end through DDS:
``bench_e2e.py``, which on a loaded machine mostly measures the middleware's and the
collector's backlog.

Discovery stays on this machine (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST) in a domain of its own
(``RUBBERFRIC_BENCH_DOMAIN``, default 61). Run from the repository root:
``python bench/bench_node.py [--calls N]``. The cycles still waiting at the end are completed
(``node.flush()``) outside the timing.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
import sys
import tempfile
import time

os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
os.environ['ROS_DOMAIN_ID'] = os.environ.get('RUBBERFRIC_BENCH_DOMAIN', '61')
os.environ.setdefault('ROS_LOG_DIR', tempfile.mkdtemp(prefix='rubberfric-bench-log-'))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

import numpy as np  # noqa: E402

TIRES = ('fl', 'fr', 'rl', 'rr')
R = 0.3


def four_tire_parameters() -> dict:
    """Return the parameters of one node for four tires (front wheels steer)."""
    values = {'tires': list(TIRES)}
    for tire in TIRES:
        front = tire.startswith('f')
        values.update({f'{tire}.wheel_joint': f'wheel_{tire}',
                       f'{tire}.steering_joint': f'steer_{tire}' if front else '',
                       f'{tire}.wheel_x': 1.3 if front else -1.3,
                       f'{tire}.wheel_y': 0.8 if tire.endswith('l') else -0.8})
    return values


def messages(count: int):
    """Return (velocity or None, steering or None, wheel) messages over a slip sweep."""
    from builtin_interfaces.msg import Time
    from geometry_msgs.msg import TwistStamped
    from sensor_msgs.msg import JointState
    rng = np.random.default_rng(7)
    out = []
    for i in range(count):
        t = 1000.0 + i * 1e-3
        stamp = Time(sec=int(t), nanosec=int(round((t % 1.0) * 1e9)))
        speed = 20.0 + 5.0 * np.sin(i / 500.0)
        velocity = steering = None
        if i % 10 == 0:
            velocity = TwistStamped()
            velocity.header.stamp = stamp
            velocity.header.frame_id = 'base_link'
            velocity.twist.linear.x = speed
            velocity.twist.angular.z = 0.05
            steering = JointState(name=['steer_fl', 'steer_fr'], position=[0.02, 0.019])
            steering.header.stamp = stamp
        omegas = [speed * (1.0 + rng.uniform(-0.1, 0.1)) / R for _ in range(4)]
        wheel = JointState(name=[f'wheel_{t}' for t in TIRES] + ['wheel'],
                           velocity=omegas + [omegas[0]])
        wheel.header.stamp = stamp
        out.append((velocity, steering, wheel))
    return out


def time_node(parameters: dict, inputs, pack: bool, ticks: list | None = None,
              cpu: list | None = None) -> np.ndarray:
    """
    Return the time [s] of each wheel-speed callback of a fresh node (display ticks too).

    ``cpu`` collects each step's CPU time of this thread [s] (what the step costs without the
    time other processes take the core away: the latency on a core of its own).
    """
    import rclpy
    from rclpy.parameter import Parameter
    from rubberfric_ros.node import conversions, estimator_node
    context = rclpy.Context()
    rclpy.init(context=context)
    create = conversions.CycleSerializer.create
    if not pack:
        estimator_node.CycleSerializer.create = classmethod(lambda cls, frame: None)
    try:
        node = estimator_node.EstimatorNode(
            context=context, namespace='/bench_node',
            parameter_overrides=[Parameter(k, value=v) for k, v in parameters.items()])
    finally:
        estimator_node.CycleSerializer.create = create
    callbacks = {s.topic_name.rsplit('/', 1)[-1]: s.callback for s in node.subscriptions}
    timer, own = time.perf_counter, time.thread_time
    times = np.empty(len(inputs))
    try:
        for k, (velocity, steering, wheel) in enumerate(inputs):
            start, start_cpu = timer(), own()
            if velocity is not None:
                callbacks['vehicle_velocity'](velocity)
                if 'steering' in callbacks:
                    callbacks['steering'](steering)
            callbacks['wheel_speed'](wheel)
            times[k] = timer() - start
            if cpu is not None:
                cpu.append(own() - start_cpu)
            if ticks is not None and k % 100 == 99:
                begin = timer()
                node.publish_display()
                ticks.append(timer() - begin)
        node.flush()
    finally:
        node.destroy_node()
        context.try_shutdown()
    return times


def time_relay(inputs, cpu: list | None = None) -> np.ndarray:
    """Return the time [s] of a pass-through relay's callback per message (``cpu``: as above)."""
    import rclpy
    from rubberfric_msgs.msg import FrictionEstimate
    context = rclpy.Context()
    rclpy.init(context=context)
    node = rclpy.create_node('relay', namespace='/bench_node_relay', context=context)
    publisher = node.create_publisher(FrictionEstimate, 'friction', 1000)
    out = FrictionEstimate()

    def relay(msg):
        out.header = msg.header
        publisher.publish(out)
    timer, own = time.perf_counter, time.thread_time
    times = np.empty(len(inputs))
    try:
        for k, (_, _, wheel) in enumerate(inputs):
            start, start_cpu = timer(), own()
            relay(wheel)
            times[k] = timer() - start
            if cpu is not None:
                cpu.append(own() - start_cpu)
    finally:
        node.destroy_node()
        context.try_shutdown()
    return times


def latency_table(inputs) -> None:
    """Print the node's own latency against the relay's callback (module docstring)."""
    four = four_tire_parameters()
    with_velocity = np.array([velocity is not None for velocity, _, _ in inputs])
    time_relay(inputs[:300])                             # warm-up
    time_node(four, inputs[:300], True)
    cpu: dict = {'relay': [], 'waiting': [], 'at_once': []}
    wall = {'relay': time_relay(inputs, cpu['relay']),
            'waiting': time_node(four, inputs, True, cpu=cpu['waiting']),
            'at_once': time_node(dict(four, sync_wait=0.0), inputs, True, cpu=cpu['at_once'])}
    wall = {k: v * 1e3 for k, v in wall.items()}
    cpu = {k: np.array(v) * 1e3 for k, v in cpu.items()}
    for key in ('waiting',):
        wall[key], cpu[key] = wall[key][with_velocity], cpu[key][with_velocity]
    print('| four tires, one node | steps timed | median [ms] | p99 [ms] | max [ms] '
          '| CPU time: median / p99 [ms] | goal |')
    print('|---|---|---|---|---|---|---|')
    rows = (('waiting', 'default sync_wait: from the complete inputs (the velocity sample) to '
                        'the last cycle it completes', 'p99 <= 2 ms'),
            ('at_once', 'sync_wait 0: from the wheel-speed message to its four cycles',
             "p99 <= 2 x the relay's"),
            ('relay', 'pass-through relay callback (baseline)', ''))
    p99 = {}
    for key, label, goal in rows:
        w, c = wall[key], cpu[key]
        p99[key] = (float(np.percentile(w, 99)), float(np.percentile(c, 99)))
        print(f'| {label} | {w.size} | {np.median(w):.3f} | {p99[key][0]:.3f} | {w.max():.3f} '
              f'| {np.median(c):.3f} / {p99[key][1]:.3f} | {goal} |')
    print()
    print(f'p99 from the complete inputs {p99["waiting"][0]:.3f} ms ({p99["waiting"][1]:.3f} ms '
          f'of CPU; goal 2 ms); with sync_wait 0 p99 {p99["at_once"][0]:.3f} ms '
          f'({p99["at_once"][1]:.3f} ms of CPU), the relay callback\'s {p99["relay"][0]:.3f} ms; '
          f'load average {os.getloadavg()[0]:.2f}')


def time_core(parameters: dict, inputs) -> np.ndarray:
    """Return the time [s] of the core's cycles for each wheel-speed message (the baseline)."""
    from rubberfric_ros.core.estimation.estimator import SteeringSample, VelocitySample
    from rubberfric_ros.core.estimation.vehicle import VehicleEstimator
    tires = parameters.get('tires', ())
    vehicle = VehicleEstimator.from_parameters(parameters, tires)
    names = vehicle.tires
    joints = [vehicle.channels[n].config.wheel_joint for n in names]
    timer = time.perf_counter
    times = np.empty(len(inputs))
    for k, (velocity, steering, wheel) in enumerate(inputs):
        stamp = wheel.header.stamp.sec + 1e-9 * wheel.header.stamp.nanosec
        index = {n: i for i, n in enumerate(wheel.name)}
        start = timer()
        if velocity is not None:
            vehicle.velocity(VelocitySample(stamp, velocity.twist.linear.x, 0.0, 0.05))
            for name in names:
                if vehicle.channels[name].config.steering_joint:
                    vehicle.steering(name, SteeringSample(stamp, 0.02))
        for name, joint in zip(names, joints):
            vehicle.wheel_speed(name, wheel.header.stamp, stamp,
                                float(wheel.velocity[index[joint]]))
        times[k] = timer() - start
    return times


def main() -> int:
    """Print the table: per case, core alone, the node, the node without packed CDR."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--calls', type=int, default=5000)
    parser.add_argument('--latency-only', action='store_true',
                        help='print only the latency table (issue 21)')
    args = parser.parse_args()
    inputs = messages(args.calls)
    if args.latency_only:
        latency_table(inputs)
        return 0
    print(f'{args.calls} wheel-speed messages per row (velocity and steering before every tenth), '
          f'speeds 15-25 m/s, slip -0.1..0.1; times of single steps, one by one')
    print()
    print('| case | path | mean per message [us] | longest step [us] | mean - core [us] |')
    print('|---|---|---|---|---|')
    for label, parameters in (('one tire', {}), ('four tires, one node',
                                                 four_tire_parameters())):
        time_core(parameters, inputs[:300])                  # warm-up
        # The mean: with cycles that wait for the next velocity sample, most of the work is
        # done in every tenth step, so a median of steps would hide it.
        times = time_core(parameters, inputs) * 1e6
        core = float(times.mean())
        print(f'| {label} | core cycles alone (baseline) | {core:.1f} | {times.max():.0f} | - |')
        for pack, name in ((True, 'node callbacks (packed CDR)'),
                           (False, 'node callbacks (message objects)')):
            times = time_node(parameters, inputs, pack) * 1e6
            mean = float(times.mean())
            print(f'| {label} | {name} | {mean:.1f} | {times.max():.0f} | {mean - core:.1f} |')
    ticks: list = []
    parameters = dict(four_tire_parameters(), **{'display.markers': True})
    times = time_node(parameters, inputs, True, ticks) * 1e6
    mean = float(times.mean())
    print(f'| four tires, one node | node callbacks, display.markers on | {mean:.1f} | '
          f'{times.max():.0f} | {mean - core:.1f} |')
    tick = 1e6 * float(np.median(ticks))
    print()
    print(f'display tick (four MarkerArrays built and published): median {tick:.0f} us over '
          f'{len(ticks)} ticks = {tick * 10.0 / 1e4:.2f} % of a core at 10 Hz')
    print()
    latency_table(inputs)
    return 0


if __name__ == '__main__':
    sys.exit(main())
