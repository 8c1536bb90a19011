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
Offline re-estimation against the live node: the same bag gives the same outputs, field by field.

Four EstimatorNode instances (namespaces /fl ... /rr, the bag's params.yaml as their
``--params-file``, shared inputs remapped as the bag's README describes) run in-process with a
driver node on localhost. The driver publishes the bag's input messages in bag order in lock
step: after each message it waits until every node subscribed to that topic has run its
callback, and then until every output the nodes published (counted in-process at each
publisher) has arrived over DDS. Nothing is timed, so the result does not depend on machine
speed. Every output is then compared with the rows ``rubberfric evaluate`` wrote for the same
bag: stamp, frame, status and every float field to 1e-9.

Also here: the parameters-file reader against rclpy's own parsing of the same file.
"""

import io
import math
import time

from conftest import REPO_ROOT
from geometry_msgs.msg import TwistStamped, WrenchStamped
import pyarrow.parquet as pq
import pytest
import rclpy
from rclpy.experimental import EventsExecutor
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rubberfric_msgs.msg import FrictionEstimate, TreadDeformation
from rubberfric_ros.analysis import offline
from rubberfric_ros.analysis.paramfile import load_parameter_file, vehicle_setup
from rubberfric_ros.bag.reader import iter_raw
from rubberfric_ros.node.estimator_node import EstimatorNode
from sensor_msgs.msg import JointState

pytestmark = pytest.mark.ros

BAG = REPO_ROOT / 'bags' / 'braking_in_turn'
TIRES = ('fl', 'fr', 'rl', 'rr')
QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
INPUTS = {'/wheel_speed': JointState, '/steering': JointState,
          '/vehicle_velocity': TwistStamped}
REMAPS = ['-r', 'wheel_speed:=/wheel_speed', '-r', 'steering:=/steering',
          '-r', 'vehicle_velocity:=/vehicle_velocity']
# Output topics of a tire and their types; tread passes go to tread_friction once the node has
# it (version 0.2) and to friction before.
OUTPUTS = {'friction': FrictionEstimate, 'tread_friction': FrictionEstimate,
           'contact_wrench': WrenchStamped, 'tread_wrench': WrenchStamped}
TIMEOUT = 60.0


@pytest.fixture(scope='module')
def context():
    """Yield an rclpy context for this module (conftest: localhost discovery, own domain)."""
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.shutdown(context=ctx)


class LockStep:
    """Live nodes and a driver; publishes a bag's inputs one at a time."""

    def __init__(self, context, nodes):
        self.nodes = nodes
        self.handled = {}
        self.published = {}
        self.causes = {}
        self.cause = None
        for tire, node in nodes.items():
            for sub in node.subscriptions:
                self.handled[(tire, sub.topic_name)] = 0
                sub.callback = self._counting(sub.callback, (tire, sub.topic_name))
            for pub in node.publishers:
                key = pub.topic_name
                if key.rsplit('/', 1)[-1] in OUTPUTS and key.count('/') == 2:
                    self.published[key] = 0
                    self.causes[key] = []
                    pub.publish = self._recording(pub.publish, key)
        self.driver = rclpy.create_node('evaluate_parity_driver', context=context)
        # The events executor honours the counting callbacks and is several times faster
        # than the single-threaded one for thousands of small messages.
        self.executor = EventsExecutor(context=context)
        for node in (*nodes.values(), self.driver):
            self.executor.add_node(node)
        kinds = dict(INPUTS, **{f'/{t}/tread_deformation': TreadDeformation for t in TIRES})
        self.pubs = {topic: self.driver.create_publisher(kind, topic, QOS)
                     for topic, kind in kinds.items()}
        self.received = {key: [] for key in self.published}
        self.subs = [self.driver.create_subscription(
            OUTPUTS[key.rsplit('/', 1)[-1]], key, self.received[key].append, QOS)
            for key in self.published]
        self.spin_until(lambda: all(p.get_subscription_count() > 0 for p in self.pubs.values())
                        and all(s.get_publisher_count() > 0 for s in self.subs))

    def _counting(self, callback, key):
        def counted(msg):
            self.handled[key] += 1
            return callback(msg)
        return counted

    def _recording(self, publish, key):
        def recorded(msg):
            self.published[key] += 1
            self.causes[key].append(self.cause)
            return publish(msg)
        return recorded

    def spin_until(self, condition):
        """Spin until ``condition()``; fail after a generous timeout (something was lost)."""
        deadline = time.monotonic() + TIMEOUT
        while not condition():
            assert time.monotonic() < deadline, 'timed out: a message or its output was lost'
            self.executor.spin_once(timeout_sec=0.05)

    def replay(self, topics):
        """Publish each input message, wait until it was handled and its outputs arrived."""
        count = 0
        for topic, _, _, data in iter_raw(BAG, topics):
            targets = [key for key in self.handled if key[1] == topic]
            assert targets, f'no node subscribes to {topic}'
            want = {key: self.handled[key] + 1 for key in targets}
            self.cause = 'tread' if topic.endswith('/tread_deformation') else 'cycle'
            self.pubs[topic].publish(data)
            self.spin_until(lambda: all(self.handled[k] >= v for k, v in want.items()))
            self.spin_until(lambda: all(len(self.received[k]) >= self.published[k]
                                        for k in self.received))
            count += 1
        return count

    def close(self):
        """Destroy the nodes."""
        self.executor.shutdown()
        for node in (*self.nodes.values(), self.driver):
            node.destroy_node()


# Reliable inputs, so lock step loses nothing; and a node that completes waiting cycles after a
# wall-clock pause in its inputs (flush_timeout) must not do so between two lock-step messages
# (a node without these parameters ignores the override).
OVERRIDES = [Parameter('input_qos', value='reliable'), Parameter('flush_timeout', value=60.0)]


def _replay(context, nodes):
    rig = LockStep(context, nodes)
    try:
        count = rig.replay(input_topics())
    finally:
        rig.close()
    return rig, count


@pytest.fixture(scope='module')
def live(context):
    """Return the four per-tire nodes' outputs for the bundled bag, and the input count."""
    params = str(BAG / 'params.yaml')
    nodes = {t: EstimatorNode(context=context, namespace='/' + t,
                              cli_args=['--ros-args', '--params-file', params, *REMAPS],
                              parameter_overrides=OVERRIDES)
             for t in TIRES}
    return _replay(context, nodes)


def vehicle_yaml(out):
    """Write the one-node vehicle.yaml equivalent of the bag's params.yaml; return its path."""
    pfile = load_parameter_file(BAG / 'params.yaml')
    lines = ['/estimator:', '  ros__parameters:', f'    tires: [{", ".join(TIRES)}]']
    for tire in TIRES:
        lines.append(f'    {tire}:')
        lines += [f'      {k}: {v!r}' for k, v in
                  pfile.node_parameters(f'/{tire}/estimator').items()]
    out.write_text('\n'.join(lines) + '\n')
    return out


def input_topics():
    """Return the input topics of the bag (everything but the ground truth)."""
    seen = []
    for topic, _, _, _ in iter_raw(BAG):
        if '/ground_truth/' not in topic and topic not in seen:
            seen.append(topic)
    return seen


@pytest.fixture(scope='module')
def rows(bundled_offline):
    """Return the offline rows of the same bag, per tire: (cycles, passes) as dicts."""
    result = bundled_offline(BAG.name, 'params.yaml')
    out = {}
    for name in ('cycles', 'passes'):
        table = pq.read_table(io.BytesIO(result[name])).to_pylist()
        for tire in TIRES:
            out.setdefault(tire, {})[name] = [r for r in table if r['tire'] == tire]
    frames = {t: vehicle_setup(BAG / 'params.yaml').estimator().channels[t].config.tire_frame
              for t in TIRES}
    return out, frames


def _close(a, b):
    if math.isnan(b):
        return math.isnan(a)
    return abs(a - b) <= 1e-9 * max(1.0, abs(b))


def _check_stamp(msg, row, frame, where):
    sec, nanosec = divmod(row['stamp_ns'], 1_000_000_000)
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (sec, nanosec), where
    assert msg.header.frame_id == frame, where


def _check_friction(msg, row, frame, where):
    _check_stamp(msg, row, frame, where)
    assert msg.status == row['status'], where
    for field, column, _ in offline.FRICTION_COLUMNS:
        assert _close(getattr(msg, field), row[column]), (where, field, getattr(msg, field),
                                                          row[column])


def _check_wrench(msg, row, frame, where):
    _check_stamp(msg, row, frame, where)
    w = msg.wrench
    for value, column in ((w.force.x, 'fx_n'), (w.force.y, 'fy_n'), (w.force.z, 'fz_n'),
                          (w.torque.z, 'mz_nm')):
        assert _close(value, row[column]), (where, column, value, row[column])
    assert w.torque.x == 0.0 and w.torque.y == 0.0, where


def _outputs(rig, tire, name, cause=None):
    key = f'/{tire}/{name}'
    msgs = rig.received.get(key, [])
    causes = rig.causes.get(key, [])
    assert len(msgs) == len(causes)
    return [m for m, c in zip(msgs, causes) if cause is None or c == cause]


def test_every_live_output_equals_the_offline_row(live, rows):
    _compare(*live, *rows)


def _per_tire(tables):
    """Return {tire: {'cycles': rows, 'passes': rows}} of Parquet bytes by table name."""
    out = {}
    for name, data in tables.items():
        for row in pq.read_table(io.BytesIO(data)).to_pylist():
            out.setdefault(row['tire'], {'cycles': [], 'passes': []})[name].append(row)
    return out


def test_one_node_serving_four_tires_gives_the_same_outputs(
        context, rows, tmp_path, bundled_offline):
    # The bag's own vehicle.yaml, as a user runs it: with vehicle_mass, so the vehicle's load
    # law learns across the four tires (rounds set by stamps), live as offline.
    node = EstimatorNode(context=context,
                         cli_args=['--ros-args', '--params-file', str(BAG / 'vehicle.yaml')],
                         parameter_overrides=OVERRIDES)
    if not node.has_parameter('tires'):
        node.destroy_node()
        pytest.skip('this node serves one tire (no tires parameter)')
    assert node.get_parameter('vehicle_mass').value > 0.0
    table, frames = rows
    # The vehicle layout of the per-tire parameters gives the per-tire layout's rows.
    path = vehicle_yaml(tmp_path / 'vehicle.yaml')
    cycles, passes = io.BytesIO(), io.BytesIO()
    offline.evaluate_bag(BAG, vehicle_setup(path), cycles, passes)
    same_layout = _per_tire({'cycles': cycles.getvalue(), 'passes': passes.getvalue()})
    for tire in TIRES:
        for name in ('cycles', 'passes'):
            assert _same_rows(same_layout[tire][name], table[tire][name]), (tire, name)
    result = bundled_offline(BAG.name)           # the bag's vehicle.yaml
    learned = _per_tire({'cycles': result['cycles'], 'passes': result['passes']})
    # The mass must matter here, or this would only repeat the per-tire comparison.
    assert not all(_same_rows(learned[t]['cycles'], table[t]['cycles']) for t in TIRES)
    _compare(*_replay(context, {'': node}), learned, frames)


def _same_rows(a, b):
    """Return whether two lists of rows are equal, NaN equal to NaN."""
    def same(x, y):
        return x == y or (isinstance(x, float) and isinstance(y, float)
                          and math.isnan(x) and math.isnan(y))
    return len(a) == len(b) and all(r.keys() == q.keys() and all(same(r[k], q[k]) for k in r)
                                    for r, q in zip(a, b))


def _compare(rig, count, table, frames):
    assert count > 4000
    for tire in TIRES:
        cycles, passes = table[tire]['cycles'], table[tire]['passes']
        frame = frames[tire]
        friction = _outputs(rig, tire, 'friction', 'cycle')
        assert len(friction) == len(cycles) == 3001, tire
        for k, (msg, row) in enumerate(zip(friction, cycles)):
            _check_friction(msg, row, frame, f'{tire} cycle {k}')
        ok = [r for r in cycles if r['status'] == 0]
        wrenches = _outputs(rig, tire, 'contact_wrench')
        assert len(wrenches) == len(ok) > 0, tire
        for k, (msg, row) in enumerate(zip(wrenches, ok)):
            _check_wrench(msg, row, frame, f'{tire} wrench {k}')
        tread = _outputs(rig, tire, 'tread_friction') + _outputs(rig, tire, 'friction', 'tread')
        assert len(tread) == len(passes) > 0, tire
        for k, (msg, row) in enumerate(zip(tread, passes)):
            _check_friction(msg, row, frame, f'{tire} pass {k}')
        valid = [r for r in passes if not math.isnan(r['fx_n'])]
        tread_wrenches = _outputs(rig, tire, 'tread_wrench')
        assert len(tread_wrenches) == len(valid) > 0, tire
        for k, (msg, row) in enumerate(zip(tread_wrenches, valid)):
            _check_wrench(msg, row, frame, f'{tire} tread wrench {k}')


TRICKY = """\
/fl/estimator:
  ros__parameters:
    a: fqn
    c: fqn
    grp:
      x: 1
/**:
  ros__parameters:
    a: star
    b: star
    e1: 1e5
    e2: 2e-05
    e3: 1962
    e4: .inf
    e5: yes
    e6: '1.0'
    e7: 0x10
    e8: 010
    e9: 1_000
    e10: y
    e11: [1, 2]
    e12: [a, 'b']
    e13: 08
    e14: 12345678901234567890
    e15: Off
    e16: ~
/fl/estimator:
  ros__parameters:
    c: again
    grp:
      y: 2
/fl/*:
  ros__parameters:
    b: fl_any
    grp.z: 3
"""


def test_the_parameters_file_reads_as_rclpy_reads_it(context, tmp_path):
    path = tmp_path / 'tricky.yaml'
    path.write_text(TRICKY)
    pfile = load_parameter_file(path)
    ctx = rclpy.Context()
    rclpy.init(context=ctx, args=['--ros-args', '--params-file', str(path)])
    try:
        for namespace in ('/fl', '/', '/fr'):
            node = rclpy.create_node('estimator', namespace=namespace, context=ctx,
                                     allow_undeclared_parameters=True,
                                     automatically_declare_parameters_from_overrides=True)
            try:
                got = {name: p.value for name, p in node.get_parameters_by_prefix('').items()
                       if name not in ('use_sim_time', 'start_type_description_service')}
            finally:
                node.destroy_node()
            fqn = namespace.rstrip('/') + '/estimator'
            ours = pfile.node_parameters(fqn)
            assert set(got) == set(ours), fqn
            for name, value in got.items():
                if isinstance(value, float) and math.isnan(value):
                    assert math.isnan(ours[name])
                    continue
                assert ours[name] == value and type(ours[name]) is type(value), (fqn, name)
    finally:
        rclpy.shutdown(context=ctx)
