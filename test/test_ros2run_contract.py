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
The ``ros2 run rubberfric_ros estimator`` contract, checked the way ros2run resolves it.

ros2cli is not installable here, so this resolves the executable exactly as ros2run does
(``get_package_prefix(pkg)`` + ``lib/<pkg>/<exe>``, executable bit), starts it as a subprocess,
waits for it to publish and stops it with SIGTERM (ros2 run forwards no SIGINT). It uses the
INSTALLED package: ``make setup`` reinstalls it from the tree.
"""

import os
import select
import signal
import subprocess
import time

from builtin_interfaces.msg import Time
from geometry_msgs.msg import TwistStamped
import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rubberfric_msgs.msg import FrictionEstimate
from sensor_msgs.msg import JointState

PACKAGE = 'rubberfric_ros'


def resolve(executable):
    """Return the executable path as ros2run's get_executable_path computes it."""
    packages = pytest.importorskip('ament_index_python.packages',
                                   reason='ament_index_python is installed by make setup')
    try:
        prefix = packages.get_package_prefix(PACKAGE)
    except packages.PackageNotFoundError:
        pytest.fail(f'{PACKAGE} is not in the ament index: run make setup')
    path = os.path.join(prefix, 'lib', PACKAGE, executable)
    assert os.path.isfile(path) and os.access(path, os.X_OK), f'{path} is not executable'
    return path


def child_env():
    env = dict(os.environ)
    # Never let a child's DDS discovery leave this machine.
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    return env


def test_estimator_resolves_publishes_and_stops_on_sigterm():
    path = resolve('estimator')
    proc = subprocess.Popen([path, '--ros-args', '-r', '__ns:=/contract'], env=child_env(),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    context = rclpy.Context()
    rclpy.init(context=context)
    node = rclpy.create_node('contract_driver', context=context, namespace='/contract')
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
    received = []
    node.create_subscription(FrictionEstimate, 'friction', received.append, qos)
    wheel = node.create_publisher(JointState, 'wheel_speed', qos)
    velocity = node.create_publisher(TwistStamped, 'vehicle_velocity', qos)
    try:
        deadline = time.monotonic() + 60.0
        k = 0
        while not received:
            assert proc.poll() is None, proc.communicate()[1].decode()
            assert time.monotonic() < deadline, 'the estimator did not publish within 60 s'
            k += 1
            stamp = Time(sec=100 + k)
            twist = TwistStamped()
            twist.header.stamp = stamp
            twist.twist.linear.x = 20.0
            velocity.publish(twist)
            executor.spin_once(timeout_sec=0.02)
            msg = JointState(name=['wheel'], velocity=[66.0])
            msg.header.stamp = stamp
            wheel.publish(msg)
            executor.spin_once(timeout_sec=0.05)
        assert received[0].header.frame_id == 'tire'
        proc.send_signal(signal.SIGTERM)
        # It stops on SIGTERM, cleanly: the wait is generous, so a busy machine does not fail
        # the test (the node wakes at once; how long exiting takes is not a contract here).
        try:
            code = proc.wait(timeout=60.0)
        except subprocess.TimeoutExpired:
            proc.kill()
            pytest.fail('the estimator did not stop within 60 s of SIGTERM')
        err = proc.communicate()[1].decode()
        assert code == 0, err
        assert 'Traceback' not in err
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        executor.shutdown()
        node.destroy_node()
        rclpy.shutdown(context=context)


def test_sigint_stops_it_too():
    """SIGINT (Ctrl-C in a terminal) stops the node as cleanly as SIGTERM."""
    path = resolve('estimator')
    proc = subprocess.Popen([path, '--ros-args', '-r', '__ns:=/contract_int'],
                            env=child_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 30.0
        # Started: it logs when it is active (the lifecycle's autostart).
        seen = b''
        while b'estimator active' not in seen:
            assert proc.poll() is None, proc.communicate()[1].decode()
            assert time.monotonic() < deadline, 'the estimator did not become active'
            if select.select([proc.stderr], [], [], 0.1)[0]:
                seen += os.read(proc.stderr.fileno(), 4096)
        proc.send_signal(signal.SIGINT)
        code = proc.wait(timeout=60.0)
        err = proc.communicate()[1].decode()
        assert code == 0, err
        assert 'Traceback' not in err
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def test_a_shutdown_a_signal_did_first_is_a_clean_stop(monkeypatch):
    """
    The signal handler of rclpy shuts the context down from a thread of its own.

    It once did so between the check and the call of main()'s try_shutdown, and the node
    ended a SIGINT with a traceback ("rcl_shutdown already called"). The race itself is too
    narrow to provoke; here both sides of it are played in order.
    """
    from rubberfric_ros.node import estimator_node

    class RCLError(RuntimeError):
        """Stands in for rclpy's RCLError, which rclpy does not export."""

    def raced() -> None:
        raise RCLError('failed to shutdown: rcl_shutdown already called on the given context')
    monkeypatch.setattr(estimator_node.rclpy, 'try_shutdown', raced)
    monkeypatch.setattr(estimator_node.rclpy, 'ok', lambda: False)
    estimator_node._shutdown()
    # A shutdown that fails while the context is still up is a real error and goes on.
    monkeypatch.setattr(estimator_node.rclpy, 'ok', lambda: True)
    with pytest.raises(RCLError):
        estimator_node._shutdown()


def test_out_of_range_parameter_exits_non_zero_with_the_reason():
    path = resolve('estimator')
    done = subprocess.run([path, '--ros-args', '-p', 'min_speed:=-1.0'], env=child_env(),
                          capture_output=True, timeout=30)
    assert done.returncode != 0
    text = done.stderr.decode() + done.stdout.decode()
    assert 'min_speed' in text and 'range' in text
    assert 'Traceback' not in text


@pytest.mark.parametrize('ros_args', [['--bogus'], ['--params-file', '/nonexistent/p.yaml']],
                         ids=['unknown ROS argument', 'missing params file'])
def test_bad_ros_arguments_are_one_error_line_and_exit_2(ros_args):
    """A mistake in --ros-args is a user mistake: our one line, exit code 2, no traceback."""
    path = resolve('estimator')
    done = subprocess.run([path, '--ros-args', *ros_args], env=child_env(),
                          capture_output=True, timeout=30)
    assert done.returncode == 2
    ours = [line for line in done.stderr.decode().splitlines()
            if line.startswith('estimator: error:')]
    assert len(ours) == 1
    assert 'Traceback' not in done.stderr.decode() + done.stdout.decode()
