"""
End-to-end benchmark through DDS: the estimator against a pass-through relay, same run.

One publisher sends ``sensor_msgs/JointState`` wheel speeds at 1000 msg/s (and vehicle velocity
at 100 msg/s) for 30 s; the estimator node and a relay node (rclpy, no physics: it copies the
stamp into a FrictionEstimate) both subscribe to the same wheel-speed topic with the same QoS
(sensor_data), each in its own process. A collector process receives both outputs and records,
per message, the latency from the input stamp (wall clock at publication) to its arrival.
Printed: messages sent and lost, achieved rates, median / p99 / max latency of each, and the
ratio of the estimator's p99 to the relay's (goal <= 1.5 with 1 kHz held).

Discovery stays on this machine (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST) in a domain of its own
(``RUBBERFRIC_BENCH_DOMAIN``, default 61). Run from the repository root:
``python bench/bench_e2e.py [--seconds 30] [--rate 1000]``.
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path
import signal
import subprocess
import sys
import tempfile
import time

os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
os.environ['ROS_DOMAIN_ID'] = os.environ.get('RUBBERFRIC_BENCH_DOMAIN', '61')
os.environ.setdefault('ROS_LOG_DIR', tempfile.mkdtemp(prefix='rubberfric-bench-log-'))
ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
import rclpy  # noqa: E402
from rclpy.qos import qos_profile_sensor_data, QoSProfile, ReliabilityPolicy  # noqa: E402

WHEEL_TOPIC = '/bench/wheel_speed'
VELOCITY_TOPIC = '/bench/vehicle_velocity'
OUTPUTS = {'estimator': '/bench_est/friction', 'relay': '/bench_relay/friction'}
COLLECT_QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)


def stamp_ns(stamp) -> int:
    """Return a builtin_interfaces/Time in nanoseconds."""
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def to_stamp(ns: int):
    """Return nanoseconds as builtin_interfaces/Time."""
    from builtin_interfaces.msg import Time
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def run_relay() -> int:
    """Run the pass-through relay: wheel speed in, FrictionEstimate with the same stamp out."""
    from rclpy.executors import ExternalShutdownException
    from rubberfric_msgs.msg import FrictionEstimate
    from sensor_msgs.msg import JointState
    rclpy.init()
    node = rclpy.create_node('relay', namespace='/bench_relay')
    pub = node.create_publisher(FrictionEstimate, 'friction',
                                QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))

    def relay(msg):
        out = FrictionEstimate()
        out.header = msg.header
        pub.publish(out)

    node.create_subscription(JointState, WHEEL_TOPIC, relay, qos_profile_sensor_data)
    # rclpy.spin, as the estimator's main(): the comparison isolates the node's own work.
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


def run_collector(out: str, stop: str, ready: str) -> int:
    """Record (stamp, arrival) of both outputs until the ``stop`` file appears."""
    from rclpy.executors import SingleThreadedExecutor
    from rubberfric_msgs.msg import FrictionEstimate
    rclpy.init()
    node = rclpy.create_node('collector', namespace='/bench')
    records: dict[str, list] = {name: [] for name in OUTPUTS}
    subs = []
    for name, topic in OUTPUTS.items():
        def callback(msg, name=name):
            records[name].append((stamp_ns(msg.header.stamp), time.time_ns(), msg.status))
        subs.append(node.create_subscription(FrictionEstimate, topic, callback, COLLECT_QOS))
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    announced = False
    next_check = time.monotonic()
    while True:
        executor.spin_once(timeout_sec=0.05)
        if not announced and all(s.get_publisher_count() > 0 for s in subs):
            Path(ready).touch()
            announced = True
        # Look for the stop file a few times a second, not per message (1 kHz of stat calls).
        if time.monotonic() >= next_check:
            if os.path.exists(stop):
                break
            next_check = time.monotonic() + 0.2
    # Drain what is still queued.
    for _ in range(2000):
        executor.spin_once(timeout_sec=0.001)
    Path(out).write_text(json.dumps(records))
    executor.shutdown()
    node.destroy_node()
    rclpy.shutdown()
    return 0


def cpu_seconds(pid: int) -> float:
    """Return the user + system CPU time [s] a process has used (Linux /proc)."""
    fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def latency_row(name: str, sent: list[int], rows: list, duration: float) -> tuple[str, float]:
    """Return a markdown row for one output and its p99 latency [ms]."""
    sent_set = set(sent)
    got = {}
    for stamp, arrival, _status in rows:
        if stamp in sent_set and stamp not in got:
            got[stamp] = arrival - stamp
    lost = len(sent_set) - len(got)
    lat = np.asarray(list(got.values()), dtype=float) * 1e-6
    if lat.size == 0:
        return f'| {name} | {len(sent)} | {lost} | 0 | - | - | - |', float('inf')
    p99 = float(np.percentile(lat, 99))
    return (f'| {name} | {len(sent)} | {lost} | {len(got) / duration:.0f} | '
            f'{np.median(lat):.3f} | {p99:.3f} | {lat.max():.3f} |'), p99


def main() -> int:
    """Run the benchmark and print the result table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--seconds', type=float, default=30.0)
    parser.add_argument('--rate', type=float, default=1000.0, help='wheel-speed rate [msg/s]')
    parser.add_argument('--role', choices=('main', 'relay', 'collector'), default='main',
                        help=argparse.SUPPRESS)
    parser.add_argument('--out', help=argparse.SUPPRESS)
    parser.add_argument('--stop', help=argparse.SUPPRESS)
    parser.add_argument('--ready', help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.role == 'relay':
        return run_relay()
    if args.role == 'collector':
        return run_collector(args.out, args.stop, args.ready)

    from geometry_msgs.msg import TwistStamped
    from sensor_msgs.msg import JointState
    work = Path(tempfile.mkdtemp(prefix='rubberfric-bench-'))
    out, stop, ready = work / 'records.json', work / 'stop', work / 'ready'
    env = dict(os.environ)
    env['PYTHONPATH'] = str(ROOT) + os.pathsep + env.get('PYTHONPATH', '')
    me = [sys.executable, str(Path(__file__).resolve())]
    procs = {
        'estimator': subprocess.Popen(
            [sys.executable, '-m', 'rubberfric_ros.node.estimator_node', '--ros-args',
             '-r', '__ns:=/bench_est', '-r', f'wheel_speed:={WHEEL_TOPIC}',
             '-r', f'vehicle_velocity:={VELOCITY_TOPIC}', '--log-level', 'warn'],
            env=env, cwd=ROOT),
        'relay': subprocess.Popen(me + ['--role', 'relay'], env=env),
        'collector': subprocess.Popen(me + ['--role', 'collector', '--out', str(out),
                                            '--stop', str(stop), '--ready', str(ready)],
                                      env=env),
    }
    rclpy.init()
    node = rclpy.create_node('bench_driver', namespace='/bench')
    wheel = node.create_publisher(JointState, WHEEL_TOPIC, qos_profile_sensor_data)
    velocity = node.create_publisher(TwistStamped, VELOCITY_TOPIC, qos_profile_sensor_data)
    try:
        deadline = time.monotonic() + 30.0
        while not (wheel.get_subscription_count() >= 2 and velocity.get_subscription_count() >= 1
                   and ready.exists()):
            if time.monotonic() > deadline:
                raise RuntimeError('discovery did not complete within 30 s')
            time.sleep(0.05)
        time.sleep(1.0)   # let every reader match every writer
        period = 1.0 / args.rate
        count = int(round(args.seconds * args.rate))
        sent: list[int] = []
        msg = JointState(name=['wheel_rl', 'wheel'], velocity=[60.0, 62.0])
        twist = TwistStamped()
        twist.twist.linear.x = 19.0
        twist.twist.angular.z = 0.05
        cpu_start = {name: cpu_seconds(procs[name].pid) for name in ('estimator', 'relay')}
        start = time.perf_counter()
        for k in range(count):
            target = start + k * period
            delay = target - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
            now = time.time_ns()
            if k % 10 == 0:
                twist.header.stamp = to_stamp(now)
                velocity.publish(twist)
                now = time.time_ns()
            msg.header.stamp = to_stamp(now)
            wheel.publish(msg)
            sent.append(now)
        duration = time.perf_counter() - start
        time.sleep(1.0)
        cpu = {name: cpu_seconds(procs[name].pid) - cpu_start[name] for name in cpu_start}
        stop.touch()
        procs['collector'].wait(timeout=60)
        records = json.loads(out.read_text())
    finally:
        for name in ('estimator', 'relay', 'collector'):
            proc = procs[name]
            if proc.poll() is None:
                proc.send_signal(signal.SIGTERM)
        for proc in procs.values():
            try:
                proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                proc.kill()
        node.destroy_node()
        rclpy.shutdown()
    print(f'{len(sent)} wheel-speed messages in {duration:.2f} s '
          f'({len(sent) / duration:.0f} msg/s sent; target {args.rate:.0f}); '
          'latency = arrival at the collector - input stamp')
    print()
    print('| node | sent | lost | received [msg/s] | median [ms] | p99 [ms] | max [ms] '
          '| CPU per message [us] |')
    print('|---|---|---|---|---|---|---|---|')
    p99 = {}
    for name in ('estimator', 'relay'):
        line, p99[name] = latency_row(name, sent, records[name], duration)
        print(f'{line} {cpu[name] / len(sent) * 1e6:.0f} |')
    statuses = {}
    for _stamp, _arrival, status in records['estimator']:
        statuses[status] = statuses.get(status, 0) + 1
    ratio = p99['estimator'] / p99['relay']
    print()
    print(f'estimator statuses: {statuses} (0 = OK)')
    print(f'p99 ratio estimator / relay: {ratio:.2f} (goal <= 1.5)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
