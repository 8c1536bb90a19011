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
``record OUTDIR TOPIC...``: write live topics into a rosbag2 MCAP bag (rosbags, version 9).

Each message is stored as the serialised bytes received (no decoding), at its receive time on the
node's clock (bag time under ``use_sim_time``). A topic's type is taken from ``--type
TOPIC=pkg/msg/Name`` or, if not given, from the ROS graph once a publisher appears. SIGINT and
SIGTERM stop the recording and close the bag properly (MCAP summary and ``metadata.yaml``), so
every message already received is kept. When every topic is subscribed (and, with
``--wait-publishers``, matched to a publisher) one line ``record: ready`` goes to stdout: a
script can start its replay after reading it. SIGUSR1 asks for the counts so far: one line
``record: received TOPIC=N ...`` on stdout (every recorded topic), so a script can stop the
recording once it holds what another subscriber has seen, rather than after some idle time.

Exit codes: 0 closed cleanly (also after SIGINT / SIGTERM), 1 the bag cannot be written or a type
is unknown, 2 bad command line.
"""

import argparse
import signal
import sys
import time

from rubberfric_ros.bag import BagError
from rubberfric_ros.bag.command import run_command
from rubberfric_ros.support.args import non_negative, OneLineArgumentParser

PROG = 'record'


def _type_spec(text: str) -> tuple[str, str]:
    topic, sep, msgtype = text.partition('=')
    if not sep or not topic or '/msg/' not in msgtype:
        raise argparse.ArgumentTypeError(
            f'expected TOPIC=pkg/msg/Type (e.g. /fl/friction=rubberfric_msgs/msg/'
            f'FrictionEstimate), got {text!r}')
    return topic, msgtype


def build_parser() -> argparse.ArgumentParser:
    """Return the command-line parser of ``record``."""
    parser = OneLineArgumentParser(
        prog=PROG, description='Record live topics into a rosbag2 MCAP bag; SIGINT / SIGTERM '
                               'close it with everything received.')
    parser.add_argument('outdir', help='bag folder to create (must not exist)')
    parser.add_argument('topics', nargs='+', metavar='TOPIC', help='topics to record')
    parser.add_argument('--type', dest='types', type=_type_spec, action='append', default=[],
                        metavar='TOPIC=TYPE', help='type of a topic (else found in the graph)')
    parser.add_argument('--qos', choices=('reliable', 'sensor_data'), default='reliable',
                        help='subscription QoS (default reliable)')
    parser.add_argument('--depth', type=int, default=1000,
                        help='subscription queue depth (default 1000)')
    parser.add_argument('--duration', type=non_negative, default=0.0, metavar='S',
                        help='stop after S seconds (default 0: until SIGINT / SIGTERM)')
    parser.add_argument('--idle-timeout', type=non_negative, default=0.0, metavar='S',
                        help='stop S seconds after the last message, once one arrived '
                             '(default 0: never)')
    parser.add_argument('--wait-publishers', action='store_true',
                        help='print "record: ready" only once every topic has a publisher')
    parser.add_argument('--quiet', action='store_true', help='no summary line at the end')
    return parser


class _Stop:
    """Set by SIGINT / SIGTERM; the spin loop checks it."""

    def __init__(self) -> None:
        self.signum = 0

    def __call__(self, signum, frame) -> None:
        self.signum = signum


class _Report:
    """Set by SIGUSR1: the spin loop prints the counts so far (signal-safe: only a flag here)."""

    def __init__(self) -> None:
        self.asked = False

    def __call__(self, signum, frame) -> None:
        self.asked = True


def _counts_line(topics: list, received: dict) -> str:
    return f'{PROG}: received ' + ' '.join(f'{t}={received.get(t, 0)}' for t in topics)


def run(args) -> int:
    """Record as asked by the parsed ``args``; return the exit code."""
    from rubberfric_ros.bag.msgdefs import typestore
    from rubberfric_ros.bag.writer import BagWriter

    topics = [t if t.startswith('/') else '/' + t for t in args.topics]
    if len(set(topics)) != len(topics):
        raise BagError('a topic is named twice')
    types = {(t if t.startswith('/') else '/' + t): m for t, m in args.types}
    known = typestore().types
    for topic, msgtype in types.items():
        if topic not in topics:
            raise BagError(f'--type {topic}: not a recorded topic')
        if msgtype not in known:
            raise BagError(f'--type {topic}: unknown message type {msgtype}')

    import rclpy
    from rclpy.experimental import EventsExecutor
    from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
    from rclpy.signals import SignalHandlerOptions
    from rubberfric_ros.bag.replay import message_class

    writer = BagWriter(args.outdir, {'rubberfric.recorded_by': PROG})
    writer.open()
    stop = _Stop()
    report = _Report()
    previous = {s: signal.signal(s, stop) for s in (signal.SIGINT, signal.SIGTERM)}
    previous[signal.SIGUSR1] = signal.signal(signal.SIGUSR1, report)
    count = 0
    received: dict = {}
    last_message = [0.0]
    try:
        rclpy.init(args=args.ros_args, signal_handler_options=SignalHandlerOptions.NO)
        node = rclpy.create_node('record')
        # The events executor costs far less per message than SingleThreadedExecutor, which
        # matters when a dozen topics arrive at 500 Hz each.
        executor = EventsExecutor()
        if args.qos == 'reliable':
            qos = QoSProfile(depth=args.depth, reliability=ReliabilityPolicy.RELIABLE)
        else:
            qos = qos_profile_sensor_data
        subscriptions = {}
        clock = node.get_clock()

        def make_callback(topic):
            def callback(data: bytes) -> None:
                nonlocal count
                writer.write_raw(topic, clock.now().nanoseconds, data)
                count += 1
                received[topic] = received.get(topic, 0) + 1
                last_message[0] = time.monotonic()
            return callback

        def subscribe(topic: str, msgtype: str) -> None:
            if msgtype not in known:
                raise BagError(f'{topic}: message type {msgtype} unknown to the bag writer')
            writer.add_topic(topic, msgtype)
            subscriptions[topic] = node.create_subscription(
                message_class(msgtype), topic, make_callback(topic), qos, raw=True)

        for topic in topics:
            if topic in types:
                subscribe(topic, types[topic])
        # The events executor registers a node's entities when the node is added: add it
        # again whenever a subscription was created later.
        executor.add_node(node)
        started = time.monotonic()
        ready = False
        while not stop.signum:
            if len(subscriptions) < len(topics):
                graph = dict(node.get_topic_names_and_types())
                late = [t for t in topics if t not in subscriptions and graph.get(t)]
                for topic in late:
                    subscribe(topic, graph[topic][0])
                if late:
                    executor.remove_node(node)
                    executor.add_node(node)
            if not ready and len(subscriptions) == len(topics) and (
                    not args.wait_publishers
                    or all(s.get_publisher_count() > 0 for s in subscriptions.values())):
                ready = True
                print(f'{PROG}: ready', flush=True)
            executor.spin_once(timeout_sec=0.02)
            if report.asked:
                report.asked = False
                print(_counts_line(topics, received), flush=True)
            now = time.monotonic()
            if args.duration and now - started >= args.duration:
                break
            if args.idle_timeout and count and now - last_message[0] >= args.idle_timeout:
                break
        # Take what is already queued in the middleware before closing: one callback per
        # spin, until a short wait brings nothing more (at most 10 s).
        drain_until = time.monotonic() + 10.0
        while time.monotonic() < drain_until:
            before = count
            executor.spin_once(timeout_sec=0.05)
            if count == before:
                break
        node.destroy_node()
    except BaseException:
        writer.close()
        raise
    finally:
        if rclpy.ok():
            rclpy.shutdown()
        for signum, handler in previous.items():
            signal.signal(signum, handler)
    writer.close()
    if not args.quiet:
        sys.stderr.write(f'{PROG}: wrote {count} messages on {len(writer.topics)} topics to '
                         f'{args.outdir}\n')
    return 0


def main(argv=None) -> int:
    """Console entry point ``record``."""
    return run_command(PROG, build_parser, run, argv)


if __name__ == '__main__':
    sys.exit(main())
