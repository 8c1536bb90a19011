"""
Bundled bags replayed into the live estimator node (four tires, reliable QoS, localhost only).

In-process: four EstimatorNode instances (namespaces /fl ... /rr, parameters from the bag's
params.yaml, input_qos reliable) and a driver node in one executor. The driver publishes the
bag's messages in bag order, each one only after the previous one was handled (the velocity or
steering stamp taken, or the friction output of the cycle or tread pass received), so the replay
is as fast as the node keeps up, nothing can be dropped and the outputs are deterministic. One
more test replays a bag through the ``replay`` executable as a subprocess.
"""

import math
import os
from pathlib import Path
import subprocess
import threading
import time

from conftest import REPO_ROOT
from geometry_msgs.msg import TwistStamped, WrenchStamped
import numpy as np
import pytest
import rclpy
from rclpy.experimental import EventsExecutor
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rclpy.serialization import serialize_message
from rubberfric_msgs.msg import FrictionEstimate, TreadDeformation
from rubberfric_ros.bag.evaluate import match_forces, match_mu, outputs_from_messages, \
    read_phases, read_tread_stamps, SUBSTANTIAL_SLIDING
from rubberfric_ros.bag.reader import bag_info, iter_raw
from rubberfric_ros.bag.synthbag import read_truth
from rubberfric_ros.core.synth import Phase, TIRES
from rubberfric_ros.node.estimator_node import EstimatorNode
from sensor_msgs.msg import JointState
import yaml

pytestmark = pytest.mark.ros

BAGS_DIR = REPO_ROOT / 'bags'
BAGS = sorted(p.name for p in BAGS_DIR.iterdir() if (p / 'metadata.yaml').is_file()) \
    if BAGS_DIR.is_dir() else []
QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
REMAPS = ['--ros-args', '-r', 'wheel_speed:=/wheel_speed', '-r', 'steering:=/steering',
          '-r', 'vehicle_velocity:=/vehicle_velocity']
INPUT_TYPES = {'/wheel_speed': JointState, '/steering': JointState,
               '/vehicle_velocity': TwistStamped}
FORCE_TOLERANCE = 0.02     # of Fz, RMS, in steady phases
MU_TOLERANCE = 0.05


def flat_parameters(tree: dict, prefix: str = '') -> dict:
    """Flatten a ros__parameters mapping into dotted names."""
    out = {}
    for key, value in tree.items():
        if isinstance(value, dict):
            out.update(flat_parameters(value, prefix + key + '.'))
        else:
            out[prefix + key] = value
    return out


def bag_parameters(bag: Path) -> dict:
    """Return ``{tire: parameters}`` from the bag's params.yaml."""
    data = yaml.safe_load((bag / 'params.yaml').read_text())
    return {t: flat_parameters(data[f'/{t}/estimator']['ros__parameters']) for t in TIRES}


def _seconds(stamp_ns: int) -> float:
    sec, nsec = divmod(stamp_ns, 1_000_000_000)
    return sec + 1e-9 * nsec


class Rig:
    """Four estimators and a driver in one executor."""

    def __init__(self, context, bag: Path, extra=None):
        self.context = context
        self.params = bag_parameters(bag)
        self.nodes = {}
        for tire in TIRES:
            values = dict(self.params[tire], input_qos='reliable', **(extra or {}))
            self.nodes[tire] = EstimatorNode(
                context=context, namespace='/' + tire,
                parameter_overrides=[Parameter(k, value=v) for k, v in values.items()],
                cli_args=REMAPS)
        self.driver = rclpy.create_node('bag_driver', context=context)
        # The events executor dispatches without rebuilding a wait set per callback: about
        # four times faster than SingleThreadedExecutor for these thousands of small messages.
        self.executor = EventsExecutor(context=context)
        for node in (*self.nodes.values(), self.driver):
            self.executor.add_node(node)
        d = self.driver
        self.pubs = {topic: d.create_publisher(kind, topic, QOS)
                     for topic, kind in INPUT_TYPES.items()}
        for tire in TIRES:
            self.pubs[f'/{tire}/tread_deformation'] = d.create_publisher(
                TreadDeformation, f'/{tire}/tread_deformation', QOS)
        self.received = []
        self.friction_counts = {t: 0 for t in TIRES}
        self.subs = []
        for tire in TIRES:
            for name, kind in (('friction', FrictionEstimate), ('contact_wrench', WrenchStamped),
                               ('tread_wrench', WrenchStamped)):
                topic = f'/{tire}/{name}'
                self.subs.append(d.create_subscription(
                    kind, topic, self._collector(topic, tire, name == 'friction'), QOS))
        self.spin_until(lambda: all(p.get_subscription_count() > 0 for p in self.pubs.values())
                        and all(s.get_publisher_count() > 0 for s in self.subs), 10.0)

    def _collector(self, topic, tire, is_friction):
        def callback(msg):
            self.received.append((topic, msg))
            if is_friction:
                self.friction_counts[tire] += 1
        return callback

    def spin_until(self, condition, timeout=5.0):
        """Spin until ``condition()``; fail after ``timeout`` [s] (something was lost)."""
        deadline = time.monotonic() + timeout
        while not condition():
            assert time.monotonic() < deadline, 'timed out: a message or its output was lost'
            self.executor.spin_once(timeout_sec=0.01)

    def replay(self, bag: Path) -> list:
        """
        Publish the bag's inputs in order and wait until each batch was handled.

        A batch is a run of wheel-speed messages: velocity and steering are waited for before
        the wheel speed of their stamp, and each tread pass between the cycles around it,
        because a cycle uses the latest velocity and a tread pass's output the latest cycle.
        """
        expected = dict(self.friction_counts)
        front = [self.nodes[t] for t in TIRES if self.params[t]['steering_joint']]
        nodes = list(self.nodes.values())
        pending = False

        def flush():
            self.spin_until(lambda: all(self.friction_counts[t] >= expected[t] for t in TIRES))
        for topic, _, stamp, data in iter_raw(bag):
            if '/ground_truth/' in topic:
                continue
            if topic != '/wheel_speed' and pending:
                flush()
                pending = False
            self.pubs[topic].publish(data)
            seconds = _seconds(stamp)
            if topic == '/vehicle_velocity':
                self.spin_until(lambda: all(
                    abs(n.input_stamp('vehicle_velocity') - seconds) < 1e-7 for n in nodes))
            elif topic == '/steering':
                self.spin_until(lambda: all(
                    abs(n.input_stamp('steering') - seconds) < 1e-7 for n in front))
            elif topic == '/wheel_speed':
                for tire in TIRES:
                    expected[tire] += 1
                pending = True
            else:
                expected[topic.split('/')[1]] += 1
                flush()
        flush()
        # The last cycles' wrenches may still be on their way.
        self.spin_until(lambda: sum(1 for t, _ in self.received if t.endswith('contact_wrench'))
                        >= sum(n._statuses[0] for n in self.nodes.values()), 5.0)
        return list(self.received)

    def close(self):
        """Destroy the nodes."""
        self.executor.shutdown()
        for node in (*self.nodes.values(), self.driver):
            node.destroy_node()


@pytest.fixture(scope='module')
def context():
    """Yield an rclpy context for this module (conftest: localhost discovery, own domain)."""
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.shutdown(context=ctx)


@pytest.fixture(scope='module')
def runs(context):
    """Return a function replaying a bundled bag once in-process (cached per bag)."""
    results = {}

    def run(name):
        if name not in results:
            bag = BAGS_DIR / name
            rig = Rig(context, bag)
            try:
                received = rig.replay(bag)
            finally:
                rig.close()
            info = bag_info(bag)
            phases, start = read_phases(info)
            wheel = np.array([s for t, _, s, _ in iter_raw(bag, ['/wheel_speed'])],
                             dtype=np.int64)
            results[name] = {
                'received': received, 'outputs': outputs_from_messages(received),
                'truth': read_truth(bag), 'tread': read_tread_stamps(bag), 'phases': phases,
                'start': start, 'wheel': wheel, 'params': bag_parameters(bag)}
        return results[name]
    return run


def test_bundled_bags_exist():
    """At least the braking and cornering bags are bundled, each at most 2 MB."""
    assert {'braking', 'cornering'} <= set(BAGS)
    for name in BAGS:
        size = sum(f.stat().st_size for f in (BAGS_DIR / name).iterdir())
        assert size <= 2 * 1024 * 1024, f'{name}: {size} bytes'


@pytest.mark.parametrize('name', BAGS)
def test_one_output_per_wheel_speed_message(runs, name):
    """Every wheel-speed message gives one friction output per tire and (all OK) one wrench."""
    run = runs(name)
    wheel = run['wheel']
    for tire in TIRES:
        out = run['outputs'][tire]
        cycle = np.isin(out.friction_stamps, wheel)
        assert np.array_equal(np.sort(out.friction_stamps[cycle]), wheel), tire
        assert np.all(out.status[cycle] == FrictionEstimate.STATUS_OK), tire
        assert np.array_equal(np.sort(out.wrench_stamps), wheel), tire
        tread = run['tread'][tire]
        assert np.array_equal(np.sort(out.friction_stamps[~cycle]), tread), tire


def _steady_mask(phases, start, stamps):
    t = (stamps - start) * 1e-9
    mask = np.zeros(stamps.shape, dtype=bool)
    for phase in phases:
        if phase.steady:
            mask |= (t >= phase.start) & (t < phase.end)
    return mask


@pytest.mark.parametrize('name', BAGS)
def test_forces_match_ground_truth_in_steady_phases(runs, name):
    """Fx, Fy RMS error below 2 % of Fz in steady phases (where the true mu is the node's)."""
    run = runs(name)
    for tire in TIRES:
        fz = run['params'][tire]['normal_load']
        forces = match_forces(run['truth'][tire], run['outputs'][tire])
        mask = _steady_mask(run['phases'], run['start'], forces.stamps)
        mask &= forces.true_mu == run['params'][tire]['mu']
        assert mask.sum() > 100, tire
        err = forces.estimated[mask] - forces.true[mask]
        rms = np.sqrt(np.mean(err ** 2, axis=0))
        assert rms[0] < FORCE_TOLERANCE * fz and rms[1] < FORCE_TOLERANCE * fz, (tire, rms)
        # Mz: the same 2 % of Fz, times the patch length as its lever.
        length = run['params'][tire]['contact_length']
        assert rms[2] < FORCE_TOLERANCE * fz * length, (tire, rms)


@pytest.mark.parametrize('name', BAGS)
def test_tread_friction_within_005_where_the_patch_slides(runs, name):
    """mu_tread is within 0.05 of the true mu on every pass with a substantial sliding zone."""
    run = runs(name)
    checked = 0
    for tire in TIRES:
        mus = match_mu(run['truth'][tire], run['outputs'][tire], run['tread'][tire])
        sliding = mus.adhesion_fraction < SUBSTANTIAL_SLIDING
        assert np.all(mus.status[sliding] == FrictionEstimate.STATUS_OK), tire
        err = np.abs(mus.estimated[sliding] - mus.true[sliding])
        assert np.all(err < MU_TOLERANCE), (tire, float(np.max(err)))
        checked += int(sliding.sum())
    assert checked > 20


@pytest.mark.parametrize('name', BAGS)
def test_low_excitation_where_the_patch_does_not_slide(runs, name):
    """Passes with no sliding at all (free rolling) are LOW_EXCITATION, mu_tread NaN."""
    run = runs(name)
    for tire in TIRES:
        mus = match_mu(run['truth'][tire], run['outputs'][tire], run['tread'][tire])
        rolling = mus.adhesion_fraction > 1.0 - 1e-9
        if not rolling.any():
            continue
        assert np.all(mus.status[rolling] == FrictionEstimate.STATUS_LOW_EXCITATION), tire
        assert np.all(np.isnan(mus.estimated[rolling])), tire


@pytest.mark.parametrize('name', BAGS)
def test_tread_wrench_matches_ground_truth(runs, name):
    """Forces integrated from the tread profiles are within 2 % of Fz RMS of the truth."""
    run = runs(name)
    for tire in TIRES:
        out = run['outputs'][tire]
        truth = run['truth'][tire]
        assert np.array_equal(out.tread_wrench_stamps, run['tread'][tire]), tire
        # Truth at the pass stamps: forces are smooth between the 100 Hz samples, except where
        # the wet stretch starts or ends (mu steps), which is left out.
        t = (out.tread_wrench_stamps - truth.stamps[0]).astype(float)
        t_true = (truth.stamps - truth.stamps[0]).astype(float)
        index = np.clip(np.searchsorted(truth.stamps, out.tread_wrench_stamps), 1,
                        truth.stamps.size - 1)
        smooth = truth.mu[index] == truth.mu[index - 1]
        fz = run['params'][tire]['normal_load']
        for est, true in ((out.tread_fx, truth.fx), (out.tread_fy, truth.fy)):
            err = est[smooth] - np.interp(t[smooth], t_true, true)
            assert np.sqrt(np.mean(err ** 2)) < FORCE_TOLERANCE * fz, tire


def _serialized(received):
    return [(topic, serialize_message(msg)) for topic, msg in received]


def test_two_replays_give_identical_outputs(context, runs):
    """Replaying one bag again into fresh nodes gives byte-identical outputs, in order."""
    name = 'braking' if 'braking' in BAGS else BAGS[0]
    first = runs(name)['received']
    rig = Rig(context, BAGS_DIR / name)
    try:
        second = rig.replay(BAGS_DIR / name)
    finally:
        rig.close()
    assert len(first) == len(second)
    assert _serialized(first) == _serialized(second)


def _executable(name: str) -> str:
    from ament_index_python.packages import get_package_prefix
    path = Path(get_package_prefix('rubberfric_ros')) / 'lib' / 'rubberfric_ros' / name
    if not path.exists():
        pytest.skip(f'{path} not installed (run make setup)')
    return str(path)


def test_replay_executable_into_the_live_node(context, tmp_path):
    """
    The ``replay`` executable feeds a live node: every wheel speed gives one output.

    A short cornering bag at a 100 Hz wheel rate keeps this real-time replay light, so a busy
    machine cannot make the node fall behind its input queue (reliable, depth 200).
    """
    from rubberfric_ros.cli import build_parser
    from rubberfric_ros.cli.synth import run as synth_run
    bag = tmp_path / 'cornering'
    args = build_parser().parse_args(['synth', 'cornering', str(bag), '--duration', '3',
                                      '--wheel-rate', '100'])
    assert synth_run(args) == 0
    params = bag_parameters(bag)
    tire = 'fl'
    node = EstimatorNode(
        context=context, namespace='/' + tire,
        parameter_overrides=[Parameter(k, value=v) for k, v in
                             dict(params[tire], input_qos='reliable').items()],
        cli_args=REMAPS)
    listener = rclpy.create_node('listener', context=context)
    received = []
    listener.create_subscription(FrictionEstimate, f'/{tire}/friction',
                                 lambda m: received.append((f'/{tire}/friction', m)), QOS)
    listener.create_subscription(WrenchStamped, f'/{tire}/contact_wrench',
                                 lambda m: received.append((f'/{tire}/contact_wrench', m)),
                                 QOS)
    executor = EventsExecutor(context=context)
    executor.add_node(node)
    executor.add_node(listener)
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            executor.spin_once(timeout_sec=0.01)
    thread = threading.Thread(target=spin, daemon=True)
    thread.start()
    try:
        topics = ['/wheel_speed', '/vehicle_velocity', '/steering', f'/{tire}/tread_deformation']
        out = subprocess.run(
            [_executable('replay'), str(bag), '--topics', *topics,
             '--wait-timeout', '20', '--quiet'],
            capture_output=True, text=True, timeout=60, env=dict(os.environ))
        assert out.returncode == 0, out.stderr
        assert 'warning' not in out.stderr, out.stderr
        wheel = np.array([s for t, _, s, _ in iter_raw(bag, ['/wheel_speed'])], dtype=np.int64)
        # Every wheel speed and tread pass gives one friction message; poll a count only (the
        # node shares this process: heavy polling would slow it down).
        expected = wheel.size + bag_info(bag).counts[f'/{tire}/tread_deformation']
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline and \
                sum(1 for t, _ in received if t.endswith('friction')) < expected:
            time.sleep(0.1)
    finally:
        stop.set()
        thread.join(5.0)
        executor.shutdown()
        node.destroy_node()
        listener.destroy_node()
    outputs = outputs_from_messages(received)[tire]
    cycle = outputs.friction_stamps[np.isin(outputs.friction_stamps, wheel)]
    assert np.array_equal(np.sort(cycle), wheel)
    # Ordering between topics over DDS is not guaranteed, so only a loose force check here.
    truth = read_truth(bag)[tire]
    forces = match_forces(truth, outputs)
    phases, start = read_phases(bag_info(bag))
    mask = _steady_mask(phases, start, forces.stamps)
    err = forces.estimated[mask] - forces.true[mask]
    assert np.sqrt(np.mean(err[:, 1] ** 2)) < 0.05 * params[tire]['normal_load']
    assert isinstance(phases[0], Phase) and math.isfinite(float(start))
