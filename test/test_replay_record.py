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
The ``replay`` and ``record`` executables as subprocesses (localhost discovery, own domain id).

Bad bags are one stderr line and a non-zero exit; ``record`` closes its bag on SIGINT and
SIGTERM with every message it received; ``replay`` into ``record`` round-trips the bytes, with
``/clock`` carrying the bag time.
"""

import os
from pathlib import Path
import signal
import subprocess
import sys
import threading
import time

from conftest import REPO_ROOT
import pytest
import rclpy
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rubberfric_ros.bag import messages as m
from rubberfric_ros.bag.reader import bag_info, iter_raw, read_messages
from rubberfric_ros.bag.writer import write_bag
from sensor_msgs.msg import JointState

pytestmark = pytest.mark.ros

QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)


def _command(name: str) -> list:
    # The checkout's modules (cwd first on sys.path), with the environment conftest set up.
    return [sys.executable, '-m', f'rubberfric_ros.bag.{name}']


def _run(name: str, *args, timeout=300):
    return subprocess.run(_command(name) + [str(a) for a in args], capture_output=True,
                          text=True, timeout=timeout, cwd=REPO_ROOT, env=dict(os.environ))


def _one_line_error(out, code=1):
    assert out.returncode == code, (out.returncode, out.stderr)
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and 'Traceback' not in out.stderr, out.stderr
    return lines[0]


def _small_bag(path: Path, count: int = 50) -> Path:
    topics = {'/wheel_speed': m.JOINT_STATE}
    start = 1_767_225_600 * 10 ** 9
    write_bag(path, topics, [
        ('/wheel_speed', start + k * 2_000_000,
         m.joint_state(start + k * 2_000_000, ['wheel_fl'], velocity=[float(k)]))
        for k in range(count)])
    return path


def test_replay_missing_bag(tmp_path):
    """A missing bag: one line naming it, exit 1."""
    line = _one_line_error(_run('replay', tmp_path / 'nothing-here'))
    assert 'does not exist' in line and 'nothing-here' in line


def test_replay_folder_without_bag(tmp_path):
    """An empty folder is not a bag: one line, exit 1."""
    (tmp_path / 'empty').mkdir()
    assert 'not a rosbag2 bag' in _one_line_error(_run('replay', tmp_path / 'empty'))


def test_replay_bag_without_messages(tmp_path):
    """A bag with topics but no messages is empty: one line, exit 1."""
    write_bag(tmp_path / 'bag', {'/wheel_speed': m.JOINT_STATE}, [])
    assert 'empty' in _one_line_error(_run('replay', tmp_path / 'bag'))


@pytest.mark.parametrize('damage', ['truncate', 'garble', 'metadata'])
def test_replay_corrupt_bag(tmp_path, damage):
    """A truncated or garbled MCAP, or broken metadata: one line, exit 1, nothing replayed."""
    bag = _small_bag(tmp_path / 'bag')
    mcap = bag / 'bag.mcap'
    if damage == 'truncate':
        mcap.write_bytes(mcap.read_bytes()[:300])
    elif damage == 'garble':
        data = bytearray(mcap.read_bytes())
        data[100:900] = b'\x00' * 800
        mcap.write_bytes(bytes(data))
    else:
        (bag / 'metadata.yaml').write_text('rosbag2_bagfile_information: [unclosed\n')
    line = _one_line_error(_run('replay', bag))
    assert str(bag) in line


def test_replay_unknown_topic_and_bad_rate(tmp_path):
    """--topics with a topic the bag lacks is one line (exit 1); --rate 0 is exit 2."""
    bag = _small_bag(tmp_path / 'bag')
    assert '/nope' in _one_line_error(_run('replay', bag, '--topics', '/nope'))
    assert 'rate' in _one_line_error(_run('replay', bag, '--rate', '0'), code=2)


def test_record_needs_a_new_folder(tmp_path):
    """Recording into an existing bag folder is refused: one line, exit 1."""
    bag = _small_bag(tmp_path / 'bag')
    line = _one_line_error(_run('record', bag, '/x', '--type', '/x=sensor_msgs/msg/JointState'))
    assert 'exists' in line


class _Record:
    """A ``record`` subprocess that has printed ``record: ready``."""

    def __init__(self, out: Path, *args):
        self.proc = subprocess.Popen(_command('record') + [str(out), *args],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                     cwd=REPO_ROOT, env=dict(os.environ))
        ready = threading.Event()

        def watch():
            for line in self.proc.stdout:
                if line.strip() == 'record: ready':
                    ready.set()
        threading.Thread(target=watch, daemon=True).start()
        if not ready.wait(120):
            self.proc.kill()
            raise AssertionError(f'record did not get ready: {self.proc.stderr.read()}')

    def stop(self, signum) -> tuple:
        """Send ``signum`` and return (exit code, stderr)."""
        self.proc.send_signal(signum)
        try:
            code = self.proc.wait(20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            raise
        return code, self.proc.stderr.read()


@pytest.mark.parametrize('signum, typed', [(signal.SIGINT, True), (signal.SIGTERM, False)])
def test_record_keeps_every_message_on_signal(tmp_path, signum, typed):
    """
    Every message delivered before SIGINT / SIGTERM is in the closed bag, in order.

    With ``--type`` the subscription exists at once; without, the type comes from the graph
    once the publisher appears (and ``record: ready`` waits for it).
    """
    out = tmp_path / 'rec'
    topic = f'/record_test_{int(signum)}'
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        node = rclpy.create_node('record_feeder', context=context)
        publisher = node.create_publisher(JointState, topic, QOS)
        recorder = _Record(out, topic, *(['--type', f'{topic}=sensor_msgs/msg/JointState']
                                         if typed else []))
        deadline = time.monotonic() + 120
        while publisher.get_subscription_count() < 1:
            assert time.monotonic() < deadline, 'record never subscribed'
            time.sleep(0.02)
        count = 300
        for k in range(count):
            msg = JointState()
            msg.header.stamp.sec = k
            msg.name = ['j']
            msg.velocity = [float(k)]
            publisher.publish(msg)
        assert publisher.wait_for_all_acked(rclpy.duration.Duration(seconds=10))
        node.destroy_node()
    finally:
        rclpy.shutdown(context=context)
    code, err = recorder.stop(signum)
    assert code == 0, err
    assert 'Traceback' not in err
    info = bag_info(out)
    assert info.counts == {topic: count}
    values = [msg.velocity[0] for _, _, msg in read_messages(out)]
    assert values == [float(k) for k in range(count)]


def test_recorder_is_stopped_only_once_it_holds_what_was_seen(tmp_path):
    """
    SIGUSR1 reports the counts so far; the kit's Recorder stops once it holds the reference's.

    The reference is what another subscriber saw (here: what was published, acknowledged); a
    reference the recorder cannot reach is an AssertionError naming the topic, not a bag
    silently short of messages.
    """
    from rubberfric_ros.testing.live import start_recorder
    from rubberfric_ros.testing.processes import Children, child_environment
    topic = '/record_counts'
    children = Children(child_environment(int(os.environ['ROS_DOMAIN_ID']), tmp_path),
                        tmp_path)
    context = rclpy.Context()
    rclpy.init(context=context)
    want = {topic: 0}
    try:
        node = rclpy.create_node('record_counter', context=context)
        publisher = node.create_publisher(JointState, topic, QOS)
        recorder = start_recorder(children, tmp_path / 'rec',
                                  {topic: 'sensor_msgs/msg/JointState'}, timeout=120)
        recorder.reference = lambda: dict(want)
        assert recorder.received() == {topic: 0}
        for k in range(120):
            msg = JointState()
            msg.name = ['j']
            msg.velocity = [float(k)]
            publisher.publish(msg)
        assert publisher.wait_for_all_acked(rclpy.duration.Duration(seconds=30))
        want[topic] = 120
        recorder.wait_complete(timeout=120)
        assert recorder.received()[topic] == 120
        want[topic] = 125
        with pytest.raises(AssertionError, match=r'/record_counts.*\(120, 125\)'):
            recorder.wait_complete(timeout=1.0)
        want[topic] = 120
        assert recorder.stop() == tmp_path / 'rec'
        node.destroy_node()
    finally:
        children.stop_all()
        rclpy.shutdown(context=context)
    assert bag_info(tmp_path / 'rec').counts == {topic: 120}


def test_replay_into_record_round_trips_bytes_and_clock(tmp_path):
    """Replay -> record: the same CDR bytes in the same order; /clock carries the bag time."""
    from rubberfric_ros.cli import build_parser
    from rubberfric_ros.cli.synth import run as synth_run
    bag = tmp_path / 'cornering'
    assert synth_run(build_parser().parse_args(
        ['synth', 'cornering', str(bag), '--duration', '2', '--wheel-rate', '100'])) == 0
    topics = ['/wheel_speed', '/steering', '/fl/tread_deformation']
    types = ['--type', '/wheel_speed=sensor_msgs/msg/JointState',
             '--type', '/steering=sensor_msgs/msg/JointState',
             '--type', '/fl/tread_deformation=rubberfric_msgs/msg/TreadDeformation',
             '--type', '/clock=rosgraph_msgs/msg/Clock']
    out = tmp_path / 'rec'
    recorder = _Record(out, *topics, '/clock', *types)
    replay = _run('replay', bag, '--clock', '--rate', '2', '--topics', *topics,
                  '--wait-for', '/clock=1')
    assert replay.returncode == 0, replay.stderr
    assert 'published' in replay.stdout
    # Replay exits once the recorder acknowledged every message, so nothing is in flight.
    code, err = recorder.stop(signal.SIGINT)
    assert code == 0, err
    for topic in topics:
        sent = [data for _, _, _, data in iter_raw(bag, [topic])]
        got = [data for _, _, _, data in iter_raw(out, [topic])]
        assert got == sent, topic
    clock = [msg.clock.sec * 10 ** 9 + msg.clock.nanosec
             for _, _, msg in read_messages(out, ['/clock'])]
    stamps = sorted({stamp for _, _, stamp, _ in iter_raw(bag, topics)})
    assert clock == stamps


def test_replay_loop_stops_on_sigint(tmp_path):
    """--loop replays until SIGINT, then exits 130 with one line."""
    bag = _small_bag(tmp_path / 'bag', count=20)
    context = rclpy.Context()
    rclpy.init(context=context)
    received = threading.Semaphore(0)
    node = rclpy.create_node('loop_probe', context=context)
    node.create_subscription(JointState, '/wheel_speed', lambda msg: received.release(), QOS)
    executor = rclpy.executors.SingleThreadedExecutor(context=context)
    executor.add_node(node)
    # Spun until told to stop, and joined before the executor goes: shutting an executor down
    # while another thread waits in it can crash the process.
    stop = threading.Event()

    def spin() -> None:
        while not stop.is_set():
            executor.spin_once(timeout_sec=0.05)
    spinner = threading.Thread(target=spin, daemon=True)
    spinner.start()
    proc = subprocess.Popen(_command('replay') + [str(bag), '--loop', '--wait-timeout', '60'],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            cwd=REPO_ROOT, env=dict(os.environ))
    try:
        # A second pass has begun once more messages arrived than the bag holds.
        for _ in range(25):
            assert received.acquire(timeout=120), 'the looping replay stopped publishing'
        assert proc.poll() is None, proc.stderr.read()
        proc.send_signal(signal.SIGINT)
        code = proc.wait(120)
        err = proc.stderr.read()
    finally:
        if proc.poll() is None:     # never leave a looping replay behind
            proc.kill()
            proc.wait(10)
        stop.set()
        spinner.join(60)
        executor.shutdown()
        node.destroy_node()
        rclpy.shutdown(context=context)
    assert code == 130, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and 'interrupted' in lines[0]
    count = int(lines[0].split('after ')[1].split()[0])
    assert count > 20


def test_installed_executables_resolve_like_ros2_run():
    """lib/rubberfric_ros/replay and record exist under the package prefix."""
    from ament_index_python.packages import get_package_prefix
    prefix = Path(get_package_prefix('rubberfric_ros'))
    for name in ('replay', 'record'):
        assert os.access(prefix / 'lib' / 'rubberfric_ros' / name, os.X_OK), name


@pytest.mark.parametrize('name', ['replay', 'record'])
def test_help_works(name):
    """--help prints the usage and exits 0."""
    out = _run(name, '--help')
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith(f'usage: {name}')


@pytest.mark.parametrize('name', ['replay', 'record'])
def test_bad_ros_args_are_one_line(tmp_path, name):
    """Malformed --ros-args give one stderr line and exit 2, not a traceback."""
    bag = _small_bag(tmp_path / 'bag')
    target = bag if name == 'replay' else tmp_path / 'out'
    extra = [] if name == 'replay' else ['/a']
    line = _one_line_error(_run(name, target, *extra, '--ros-args', '--bogus'), code=2)
    assert 'ros-args' in line
    assert not (tmp_path / 'out').exists()


def test_replay_starts_when_the_subscriptions_are_stable(tmp_path):
    """Without --wait-for, one listener on one of two topics starts the replay, no timeout."""
    start = 1_767_225_600 * 10 ** 9
    bag = tmp_path / 'bag'
    write_bag(bag, {'/a': m.JOINT_STATE, '/b': m.JOINT_STATE},
              [(t, start + k, m.joint_state(start + k, ['j'])) for k in range(5)
               for t in ('/a', '/b')])
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        node = rclpy.create_node('half_listener', context=context)
        node.create_subscription(JointState, '/a', lambda msg: None, QOS)
        # Waiting for the timeout instead of the stable graph would take 10 minutes; _run's
        # own limit (5 minutes) then fails the test, whatever the machine's load.
        out = _run('replay', bag, '--wait-timeout', '600')
        node.destroy_node()
    finally:
        rclpy.shutdown(context=context)
    assert out.returncode == 0, out.stderr
    assert 'warning' not in out.stderr
