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
End-to-end benchmark through DDS: the estimator against a pass-through relay, same run.

A driver publishes ``sensor_msgs/JointState`` wheel speeds at ``--rate`` (1000 msg/s) with the
joints of four wheels, body velocity (``TwistStamped``) and steering at 100 msg/s. The estimator
(the node's own ``main()``, as ``ros2 run`` starts it) and a relay (rclpy, ``rclpy.spin`` on the
default executor, no physics: it copies the stamp of each wheel-speed message into a
FrictionEstimate) both subscribe to the wheel speeds with the same QoS, each in its own process.
A collector process receives every ``friction`` output (raw CDR, so that its own CPU stays low)
and records, per message, the latency from the input stamp (wall clock at publication) to its
arrival, and the latency from the moment the cycle's inputs were complete: the estimator
evaluates a cycle at its stamp, between the velocity samples on either side of it (waiting up
to ``sync_wait`` for the later one), so it cannot answer before the first velocity sample at or
after the stamp is published; that latency is the node's own, comparable to the relay's, which
needs nothing but the wheel speed. Printed per phase: messages sent and lost, achieved rate,
median / p99 / max latency, CPU per wheel-speed message of each process (``/proc/<pid>/stat``,
all threads), and the ratios estimator / relay that the goals are stated in.

Phases (``--phase``, default both, one after the other, each with a relay of its own):

- ``one``: one tire (joint ``wheel``, no steering), ``sensor_data`` inputs, ``--seconds`` (30);
  goal CPU per message <= 1.3 x the relay's;
- ``four``: one node with ``tires: [fl, fr, rl, rr]`` (front wheels steer), reliable inputs
  (depth 200), ``--four-seconds`` (60); goals CPU per message <= 2 x the relay's, 0 lost, p99
  latency (the worst tire's) <= 2 x the relay's, end to end and from the complete inputs, and
  (issue 21) p99 from the complete inputs <= 2 ms while the node waits for the velocity sample
  after the stamp (the default ``sync_wait``); with ``--estimator-param sync_wait:=0.0`` a
  cycle's inputs are complete when its wheel speed is, and the goal is the p99 from the
  wheel-speed message <= 2 x the relay's.

Discovery stays on this machine (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST) in a domain of its own
(``RUBBERFRIC_BENCH_DOMAIN``, default 61). Run from the repository root:
``python bench/bench_e2e.py [--phase one|four|both] [--seconds 30] [--four-seconds 60]``.
"""

from __future__ import annotations

import argparse
import array
import json
import os
from pathlib import Path
import signal
import struct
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

NS = 1_000_000_000
WHEEL_TOPIC = '/bench/wheel_speed'
VELOCITY_TOPIC = '/bench/vehicle_velocity'
STEERING_TOPIC = '/bench/steering'
RELAY_TOPIC = '/bench_relay/friction'
TIRES = ('fl', 'fr', 'rl', 'rr')
COLLECT_QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
RELIABLE_INPUT_QOS = QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE)
GOALS = {'one': {'cpu': 1.3}, 'four': {'cpu': 2.0, 'p99': 2.0, 'p99_ready': 2.0, 'lost': 0}}
# Issue 21: the p99 latency [ms] from the moment a cycle's inputs are complete, while it waits
# for the velocity sample after its stamp (an absolute figure, as the issue states it).
READY_P99_MS = 2.0


def input_qos(name: str) -> QoSProfile:
    """Return the input QoS the estimator uses for ``input_qos`` = ``name``."""
    return qos_profile_sensor_data if name == 'sensor_data' else RELIABLE_INPUT_QOS


def cpu_seconds(pid: int) -> float:
    """Return the user + system CPU time [s] a process has used (Linux /proc, all threads)."""
    fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def run_relay(qos_name: str, executor_name: str) -> int:
    """Run the pass-through relay: wheel speed in, FrictionEstimate with the same stamp out."""
    from rclpy.executors import ExternalShutdownException
    from rubberfric_msgs.msg import FrictionEstimate
    from sensor_msgs.msg import JointState
    rclpy.init()
    node = rclpy.create_node('relay', namespace='/bench_relay')
    pub = node.create_publisher(FrictionEstimate, 'friction',
                                QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
    out = FrictionEstimate()

    def relay(msg):
        out.header = msg.header
        pub.publish(out)

    node.create_subscription(JointState, WHEEL_TOPIC, relay, input_qos(qos_name))
    try:
        if executor_name == 'default':
            # rclpy.spin, the default executor: the baseline the goals are stated against.
            rclpy.spin(node)
        else:
            from rubberfric_ros.node.estimator_node import spin
            spin(node, executor_name)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


def run_collector(topics: list[str], out: str, stop: str, ready: str) -> int:
    """Record (stamp, arrival, status) of each output topic until the ``stop`` file appears."""
    from rclpy.experimental import EventsExecutor
    from rubberfric_msgs.msg import FrictionEstimate
    rclpy.init()
    node = rclpy.create_node('collector', namespace='/bench')
    # Flat int64 arrays, not lists of tuples: a million tracked tuples would make the
    # collector's own garbage collections (tens of ms late in a run) show up as latency.
    records = {topic: array.array('q') for topic in topics}
    subs = []
    unpack = struct.Struct('<iII').unpack_from
    for topic in topics:
        def callback(data: bytes, rows=records[topic].extend) -> None:
            # Raw CDR: 4 bytes encapsulation, header.stamp (int32, uint32), frame_id (uint32
            # length with its NUL, then the bytes), then the uint8 status.
            sec, nanosec, length = unpack(data, 4)
            rows((sec * NS + nanosec, time.time_ns(), data[16 + length]))
        subs.append(node.create_subscription(FrictionEstimate, topic, callback, COLLECT_QOS,
                                             raw=True))
    # The collector is not under test: the events executor keeps its CPU off the nodes'.
    executor = EventsExecutor()
    executor.add_node(node)
    announced = False
    next_check = time.monotonic()
    while True:
        executor.spin_once(timeout_sec=0.05)
        if not announced and all(s.get_publisher_count() > 0 for s in subs):
            Path(ready).touch()
            announced = True
        # Look for the stop file a few times a second, not per message.
        if time.monotonic() >= next_check:
            if os.path.exists(stop):
                break
            next_check = time.monotonic() + 0.2
    end = time.monotonic() + 1.0
    while time.monotonic() < end:
        executor.spin_once(timeout_sec=0.01)
    Path(out).write_text(json.dumps({topic: [rows[k:k + 3].tolist()
                                             for k in range(0, len(rows), 3)]
                                     for topic, rows in records.items()}))
    executor.shutdown()
    node.destroy_node()
    rclpy.shutdown()
    return 0


def four_tire_parameters(path: Path) -> None:
    """Write the estimator's parameters for the four-tire phase (vehicle.yaml form)."""
    lines = ['/bench_est/estimator:', '  ros__parameters:', '    tires: [fl, fr, rl, rr]',
             "    input_qos: 'reliable'"]
    for tire in TIRES:
        front = tire.startswith('f')
        lines += [f'    {tire}:', f"      wheel_joint: 'wheel_{tire}'",
                  f"      steering_joint: '{'steer_' + tire if front else ''}'",
                  f"      tire_frame: 'tire_{tire}'",
                  f'      wheel_x: {1.3 if front else -1.3}',
                  f'      wheel_y: {0.8 if tire.endswith("l") else -0.8}']
    path.write_text('\n'.join(lines) + '\n')


def ready_times(sent: list[int], velocity_sent: list[int]) -> dict:
    """
    Return, per wheel-speed stamp [ns], when the inputs of its cycle were complete [ns].

    That is the later of the wheel-speed publication and that of the first velocity sample
    stamped at or after it (steering goes out with the velocity); a cycle after the last
    velocity sample is left out (the flush timer completes it).
    """
    velocity = np.asarray(sorted(velocity_sent), dtype=np.int64)
    stamps = np.asarray(sent, dtype=np.int64)
    at = np.searchsorted(velocity, stamps, side='left')
    inside = at < velocity.size
    ready = np.maximum(stamps[inside], velocity[at[inside]])
    return dict(zip(stamps[inside].tolist(), ready.tolist()))


def steal_seconds() -> float:
    """Return the CPU time [s] the hypervisor took from this machine since boot (/proc/stat)."""
    with open('/proc/stat') as stat:
        fields = stat.readline().split()
    # cpu user nice system idle iowait irq softirq steal ...: clock ticks of all CPUs.
    return int(fields[8]) / os.sysconf('SC_CLK_TCK') if len(fields) > 8 else 0.0


def latency(sent: list[int], rows: list, ready: dict | None = None) -> dict:
    """
    Return lost count and latency statistics [ms] of one output against the sent stamps.

    ``p99_ready``: the p99 latency from ``ready`` (when the cycle's inputs were complete), or
    from the stamp where ``ready`` is None.
    """
    sent_set = set(sent)
    got = {}
    from_ready = []
    statuses: dict[int, int] = {}
    for stamp, arrival, status in rows:
        if stamp in sent_set and stamp not in got:
            got[stamp] = arrival - stamp
            if ready is None:
                from_ready.append(arrival - stamp)
            elif stamp in ready:
                from_ready.append(arrival - ready[stamp])
            statuses[status] = statuses.get(status, 0) + 1
    lat = np.asarray(list(got.values()), dtype=float) * 1e-6
    if lat.size == 0:
        return {'lost': len(sent_set), 'received': 0, 'median': np.inf, 'p99': np.inf,
                'max': np.inf, 'median_ready': np.inf, 'p99_ready': np.inf,
                'statuses': statuses}
    lat_ready = np.asarray(from_ready, dtype=float) * 1e-6
    return {'lost': len(sent_set) - len(got), 'received': len(got),
            'median': float(np.median(lat)), 'p99': float(np.percentile(lat, 99)),
            'max': float(lat.max()), 'median_ready': float(np.median(lat_ready)),
            'p99_ready': float(np.percentile(lat_ready, 99)), 'statuses': statuses}


def run_phase(phase: str, seconds: float, rate: float, executor: str,
              relay_executor: str, extra: list[str]) -> dict:
    """Run one phase (processes, driver, collection); return its figures."""
    from geometry_msgs.msg import TwistStamped
    from sensor_msgs.msg import JointState
    four = phase == 'four'
    qos_name = 'reliable' if four else 'sensor_data'
    work = Path(tempfile.mkdtemp(prefix=f'rubberfric-bench-{phase}-'))
    out, stop, ready = work / 'records.json', work / 'stop', work / 'ready'
    env = dict(os.environ)
    env['PYTHONPATH'] = str(ROOT) + os.pathsep + env.get('PYTHONPATH', '')
    me = [sys.executable, str(Path(__file__).resolve())]
    est_args = ['-r', '__ns:=/bench_est', '-r', f'wheel_speed:={WHEEL_TOPIC}',
                '-r', f'vehicle_velocity:={VELOCITY_TOPIC}', '-r', f'steering:={STEERING_TOPIC}',
                '-p', f'executor:={executor}', '--log-level', 'warn']
    if four:
        params = work / 'vehicle.yaml'
        four_tire_parameters(params)
        est_args += ['--params-file', str(params)]
        outputs = {tire: f'/bench_est/{tire}/friction' for tire in TIRES}
    else:
        est_args += ['-p', f'input_qos:={qos_name}']
        outputs = {'': '/bench_est/friction'}
    for assignment in extra:
        est_args += ['-p', assignment]
    topics = list(outputs.values()) + [RELAY_TOPIC]
    procs = {
        'estimator': subprocess.Popen(
            [sys.executable, '-m', 'rubberfric_ros.node.estimator_node', '--ros-args',
             *est_args], env=env, cwd=ROOT),
        'relay': subprocess.Popen(me + ['--role', 'relay', '--qos', qos_name,
                                        '--relay-executor', relay_executor], env=env),
        'collector': subprocess.Popen(me + ['--role', 'collector', '--out', str(out),
                                            '--stop', str(stop), '--ready', str(ready),
                                            '--topics', *topics], env=env),
    }
    rclpy.init()
    node = rclpy.create_node('bench_driver', namespace='/bench')
    qos = input_qos(qos_name)
    wheel = node.create_publisher(JointState, WHEEL_TOPIC, qos)
    velocity = node.create_publisher(TwistStamped, VELOCITY_TOPIC, qos)
    steering = node.create_publisher(JointState, STEERING_TOPIC, qos)
    try:
        deadline = time.monotonic() + 60.0
        while not (wheel.get_subscription_count() >= 2 and velocity.get_subscription_count() >= 1
                   and (steering.get_subscription_count() >= 1 or not four)
                   and ready.exists()):
            if time.monotonic() > deadline:
                raise RuntimeError('discovery did not complete within 60 s')
            if any(p.poll() is not None for p in procs.values()):
                raise RuntimeError('a benchmark process exited early')
            time.sleep(0.05)
        time.sleep(1.0)   # let every reader match every writer
        period = 1.0 / rate
        count = int(round(seconds * rate))
        sent: list[int] = []
        velocity_sent: list[int] = []
        names = ['wheel_fl', 'wheel_fr', 'wheel_rl', 'wheel_rr', 'wheel']
        msg = JointState(name=names, velocity=[62.0, 62.5, 63.0, 63.5, 62.0])
        twist = TwistStamped()
        twist.header.frame_id = 'base_link'
        twist.twist.linear.x = 19.0
        twist.twist.angular.z = 0.05
        steer = JointState(name=['steer_fl', 'steer_fr'], position=[0.02, 0.019])
        stamps = (msg.header.stamp, twist.header.stamp, steer.header.stamp)
        cpu_start = {name: cpu_seconds(procs[name].pid) for name in procs}
        cpu_start['driver'] = cpu_seconds(os.getpid())
        load_start = os.getloadavg()
        steal_start = steal_seconds()

        def send_velocity() -> None:
            """Stamp the velocity and steering samples now and publish them."""
            now = time.time_ns()
            for stamp in stamps[1:]:
                stamp.sec, stamp.nanosec = divmod(now, NS)
            velocity.publish(twist)
            velocity_sent.append(now)
            if four:
                steering.publish(steer)
        start = time.perf_counter()
        for k in range(count):
            target = start + k * period
            delay = target - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
            if k % 10 == 0:
                send_velocity()
            now = time.time_ns()
            stamps[0].sec, stamps[0].nanosec = divmod(now, NS)
            wheel.publish(msg)
            sent.append(now)
        duration = time.perf_counter() - start
        # One sample after the last wheel speed, so that the last cycles are complete too
        # instead of waiting for the node's flush timer.
        send_velocity()
        time.sleep(1.0)
        cpu = {name: cpu_seconds(procs[name].pid) - cpu_start[name] for name in procs}
        cpu['driver'] = cpu_seconds(os.getpid()) - cpu_start['driver']
        load_end = os.getloadavg()
        steal = steal_seconds() - steal_start
        stop.touch()
        procs['collector'].wait(timeout=120)
        records = json.loads(out.read_text())
    finally:
        for name in ('estimator', 'relay', 'collector'):
            proc = procs[name]
            if proc.poll() is None:
                proc.send_signal(signal.SIGTERM)
        for proc in procs.values():
            try:
                proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
        node.destroy_node()
        rclpy.shutdown()
    # Without the wait a cycle goes out with what has arrived: it is complete at its stamp.
    waits = not any(e.replace(' ', '') in ('sync_wait:=0', 'sync_wait:=0.0') for e in extra)
    ready = ready_times(sent, velocity_sent) if waits else None
    # The wait for the velocity sample alone: a floor of the latency at the stamp that no
    # speed of the node changes.
    wait_p99 = float(np.percentile([ready[t] - t for t in ready], 99)) * 1e-6 if ready else 0.0
    result = {'phase': phase, 'sent': len(sent), 'duration': duration, 'qos': qos_name,
              'wait_p99': wait_p99, 'steal': steal,
              'cores': sum(cpu.values()) / duration / os.cpu_count(),
              'executor': executor, 'relay_executor': relay_executor, 'extra': extra,
              'load_start': load_start, 'load_end': load_end,
              'cpu_us': {name: cpu[name] / len(sent) * 1e6 for name in cpu},
              'relay': latency(sent, records[RELAY_TOPIC]),
              'tires': {tire: latency(sent, records[topic], ready)
                        for tire, topic in outputs.items()}}
    return result


def report(result: dict) -> bool:
    """Print one phase's table and ratios; return whether its goals were met."""
    phase, sent, duration = result['phase'], result['sent'], result['duration']
    print(f'== phase {phase}: {sent} wheel-speed messages in {duration:.2f} s '
          f'({sent / duration:.0f} msg/s), {result["qos"]} inputs, estimator executor '
          f'{result["executor"]}{"".join(", " + e for e in result["extra"])}, relay '
          f'{result["relay_executor"]}; load average '
          f'{result["load_start"][0]:.2f} -> {result["load_end"][0]:.2f}')
    print('| output | sent | lost | received [msg/s] | median [ms] | p99 [ms] | max [ms] | '
          'from complete inputs: median / p99 [ms] |')
    print('|---|---|---|---|---|---|---|---|')
    rows = [(f'estimator {tire}'.strip(), stats) for tire, stats in result['tires'].items()]
    rows.append(('relay', result['relay']))
    for name, s in rows:
        print(f'| {name} | {sent} | {s["lost"]} | {s["received"] / duration:.0f} | '
              f'{s["median"]:.3f} | {s["p99"]:.3f} | {s["max"]:.3f} | '
              f'{s["median_ready"]:.3f} / {s["p99_ready"]:.3f} |')
    cpu = result['cpu_us']
    worst_p99 = max(s['p99'] for s in result['tires'].values())
    lost = sum(s['lost'] for s in result['tires'].values())
    ratios = {'cpu': cpu['estimator'] / cpu['relay'],
              'p99': worst_p99 / result['relay']['p99'],
              'p99_ready': max(s['p99_ready'] for s in result['tires'].values())
              / result['relay']['p99'], 'lost': lost}
    statuses: dict = {}
    for s in result['tires'].values():
        for key, n in s['statuses'].items():
            statuses[key] = statuses.get(key, 0) + n
    print(f'CPU per wheel-speed message: estimator {cpu["estimator"]:.0f} us, relay '
          f'{cpu["relay"]:.0f} us: ratio {ratios["cpu"]:.2f}; p99 latency ratio (worst tire) '
          f'{ratios["p99"]:.2f} (from complete inputs {ratios["p99_ready"]:.2f}); lost by the '
          f'estimator {lost}, by the relay '
          f'{result["relay"]["lost"]}; estimator statuses {statuses} (0 = OK)')
    delivered = min((sent - st['lost']) / sent for st in result['tires'].values()) if sent \
        else float('nan')
    # The figure issue 19 asks for: the share of cycles a reliable subscriber got, worst tire.
    print(f'delivered to the reliable collector: {100.0 * delivered:.2f} % of the cycles on the '
          f'worst tire (target >= 99.9 %)')
    print(f'(the benchmark\'s own processes: collector {cpu["collector"]:.0f} us, driver '
          f'{cpu["driver"]:.0f} us per wheel-speed message)')
    print(f'machine: the four processes used {100 * result["cores"]:.0f} % of the '
          f'{os.cpu_count()} CPUs; the hypervisor took {result["steal"]:.2f} s of CPU during '
          f'the run')
    if result['wait_p99'] > 0.0:
        print(f'wait for the velocity sample after the stamp alone: p99 '
              f'{result["wait_p99"]:.3f} ms, {result["wait_p99"] / result["relay"]["p99"]:.2f}'
              ' x the p99 of the relay, before any processing')
    met = True
    for key, goal in GOALS[phase].items():
        ok = ratios[key] <= goal
        met &= ok
        print(f'  goal {key} <= {goal:g}: {ratios[key]:.2f} {"met" if ok else "NOT met"}')
    if phase == 'four' and result['wait_p99'] > 0.0:
        worst = max(s['p99_ready'] for s in result['tires'].values())
        ok = worst <= READY_P99_MS
        met &= ok
        print(f'  goal p99 from complete inputs <= {READY_P99_MS:g} ms: {worst:.2f} ms '
              f'{"met" if ok else "NOT met"}')
    print()
    return met


def main() -> int:
    """Run the benchmark and print the result tables."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--phase', choices=('one', 'four', 'both'), default='both')
    parser.add_argument('--seconds', type=float, default=30.0, help='phase one [s]')
    parser.add_argument('--four-seconds', type=float, default=60.0, help='phase four [s]')
    parser.add_argument('--rate', type=float, default=1000.0, help='wheel-speed rate [msg/s]')
    parser.add_argument('--executor', choices=('events', 'single_threaded'), default='events',
                        help="the estimator's executor parameter (default events)")
    parser.add_argument('--relay-executor', choices=('default', 'events', 'single_threaded'),
                        default='default',
                        help="the relay: rclpy.spin (default) or the node's spin() with that "
                             'executor')
    parser.add_argument('--estimator-param', action='append', default=[], metavar='NAME:=VALUE',
                        help='an estimator parameter for both phases (repeatable), e.g. '
                             'sync_wait:=0.0')
    parser.add_argument('--json', help='also write the figures to this file')
    parser.add_argument('--role', choices=('main', 'relay', 'collector'), default='main',
                        help=argparse.SUPPRESS)
    parser.add_argument('--qos', default='sensor_data', help=argparse.SUPPRESS)
    parser.add_argument('--topics', nargs='*', help=argparse.SUPPRESS)
    parser.add_argument('--out', help=argparse.SUPPRESS)
    parser.add_argument('--stop', help=argparse.SUPPRESS)
    parser.add_argument('--ready', help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.role == 'relay':
        return run_relay(args.qos, args.relay_executor)
    if args.role == 'collector':
        return run_collector(args.topics, args.out, args.stop, args.ready)
    phases = ('one', 'four') if args.phase == 'both' else (args.phase,)
    results = []
    met = True
    for phase in phases:
        seconds = args.seconds if phase == 'one' else args.four_seconds
        results.append(run_phase(phase, seconds, args.rate, args.executor,
                                 args.relay_executor, args.estimator_param))
        met &= report(results[-1])
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=1))
    print('all goals met' if met else 'some goals NOT met (see above)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
