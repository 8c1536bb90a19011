"""
A synthetic smart-tire bag: :class:`core.synth.SynthData` as rosbag2 topics, and back.

Topic layout (design.md, Bags): shared ``/wheel_speed`` (joints ``wheel_fl`` ... ``wheel_rr``),
``/steering`` (``steer_fl``, ``steer_fr``) and ``/vehicle_velocity`` (``base_link``); per tire
``/<tire>/tread_deformation``, ``/<tire>/ground_truth/contact_wrench`` and
``/<tire>/ground_truth/friction``. Beside the bag, ``params.yaml`` holds the parameters of the
four estimators (namespaces ``/fl`` ... ``/rr``) that match it.
"""

from dataclasses import dataclass
import json
import math
from pathlib import Path

import numpy as np

from rubberfric_ros.bag import messages as m
from rubberfric_ros.bag.writer import write_bag
from rubberfric_ros.core.synth import SynthData, TIRES, Vehicle

# The estimator node's name: the parameter file addresses /<tire>/<NODE_NAME>.
NODE_NAME = 'estimator'
PARAMS_FILE = 'params.yaml'
WHEEL_JOINTS = tuple(f'wheel_{t}' for t in TIRES)
STEERING_JOINTS = ('steer_fl', 'steer_fr')
# Shared inputs first, so that at equal stamps velocity and steering precede the wheel speed
# that starts an estimator cycle.
SHARED_TOPICS = {
    '/vehicle_velocity': m.TWIST_STAMPED,
    '/steering': m.JOINT_STATE,
    '/wheel_speed': m.JOINT_STATE,
}


def tire_frame(tire: str) -> str:
    """Return the frame id of ``tire``'s outputs and ground truth (``tire_fl`` ...)."""
    return f'tire_{tire}'


def tire_topics(tire: str) -> dict:
    """Return the per-tire topics of ``tire`` and their types, in bag order."""
    return {
        f'/{tire}/tread_deformation': m.TREAD_DEFORMATION,
        f'/{tire}/ground_truth/contact_wrench': m.WRENCH_STAMPED,
        f'/{tire}/ground_truth/friction': m.FRICTION_ESTIMATE,
    }


def bag_topics() -> dict:
    """Return every topic of a synthetic bag and its type, in bag order."""
    topics = dict(SHARED_TOPICS)
    for tire in TIRES:
        topics.update(tire_topics(tire))
    return topics


def _messages(data: SynthData):
    for stamp, row in zip(data.velocity.stamps, data.velocity.values):
        yield '/vehicle_velocity', stamp, m.twist_stamped(
            stamp, (row[0], row[1], 0.0), (0.0, 0.0, row[2]))
    for stamp, row in zip(data.steering.stamps, data.steering.values):
        yield '/steering', stamp, m.joint_state(stamp, STEERING_JOINTS, position=row)
    for stamp, row in zip(data.wheel_speed.stamps, data.wheel_speed.values):
        yield '/wheel_speed', stamp, m.joint_state(stamp, WHEEL_JOINTS, velocity=row)
    for tire in TIRES:
        frame = tire_frame(tire)
        tread = data.tread[tire]
        for k, stamp in enumerate(tread.stamps):
            yield f'/{tire}/tread_deformation', stamp, m.tread_deformation(
                stamp, tread.contact_length, tread.x_start, tread.x_increment,
                tread.longitudinal[k], tread.lateral[k], tread.variance, frame)
        truth = data.truth[tire]
        for k, stamp in enumerate(truth.stamps):
            yield f'/{tire}/ground_truth/contact_wrench', stamp, m.wrench_stamped(
                stamp, (truth.fx[k], truth.fy[k], truth.fz[k]), (0.0, 0.0, truth.mz[k]), frame)
            # Round-off slip (1e-16) is no sliding.
            sliding = truth.adhesion_fraction[k] < 1.0 - 1e-9
            yield f'/{tire}/ground_truth/friction', stamp, m.friction_estimate(
                stamp, 0, frame, slip_ratio=truth.slip_ratio[k], slip_angle=truth.slip_angle[k],
                normal_load=truth.fz[k], adhesion_fraction=truth.adhesion_fraction[k],
                mu_utilized=truth.mu_utilized[k], mu_peak=truth.mu[k],
                sliding_velocity=truth.sliding_velocity[k],
                mu_tread=truth.mu[k] if sliding else math.nan,
                mu_tread_variance=0.0 if sliding else math.nan)


def _yaml_value(value) -> str:
    if isinstance(value, str):
        return "''" if value == '' else value
    if isinstance(value, bool):
        return 'true' if value else 'false'
    # repr keeps every digit and always has a '.' or an exponent, so ROS reads a double.
    text = repr(float(value))
    return text if ('.' in text or 'e' in text) else text + '.0'


def estimator_parameters(data: SynthData, tire: str) -> dict:
    """Return the estimator parameters of ``tire`` that match ``data`` (ROS names, SI units)."""
    p = data.parameters
    tire_p, material = p['tire'], p['material']
    vehicle = Vehicle(**p['vehicle'])
    x, y = vehicle.position(tire)
    radius = tire_p['effective_radius'] or tire_p['radius']
    return {
        'wheel_joint': f'wheel_{tire}',
        'steering_joint': f'steer_{tire}' if vehicle.steers(tire) else '',
        'tire_frame': tire_frame(tire),
        'wheel_x': x,
        'wheel_y': y,
        'effective_radius': radius,
        'normal_load': tire_p['normal_load'],
        'contact_length': tire_p['length'],
        'contact_width': tire_p['width'],
        'tread_thickness': tire_p['tread_thickness'],
        'camber': 0.0,
        'sliding_friction': 'constant',
        'mu': tire_p['mu'],
        'lopez_pamies.mu1': material['mu1'],
        'lopez_pamies.mu2': material['mu2'],
        'lopez_pamies.alpha1': material['alpha1'],
        'lopez_pamies.alpha2': material['alpha2'],
    }


def params_yaml(data: SynthData) -> str:
    """Return ``params.yaml``: the four estimators' parameters matching the bag."""
    lines = [f'# Estimator parameters matching the bag beside this file (scenario '
             f'{data.scenario}, seed {data.seed}).',
             '# Written by rubberfric synth; use with --params-file, one node per tire in '
             'namespaces /fl, /fr, /rl, /rr.']
    for tire in TIRES:
        lines.append(f'/{tire}/{NODE_NAME}:')
        lines.append('  ros__parameters:')
        groups: dict = {}
        for name, value in estimator_parameters(data, tire).items():
            group, _, leaf = name.rpartition('.')
            groups.setdefault(group, []).append((leaf, value))
        for leaf, value in groups.pop(''):
            lines.append(f'    {leaf}: {_yaml_value(value)}')
        for group, items in groups.items():
            lines.append(f'    {group}:')
            lines.extend(f'      {leaf}: {_yaml_value(value)}' for leaf, value in items)
    return '\n'.join(lines) + '\n'


def custom_data(data: SynthData, command: str) -> dict:
    """Return the bag metadata: scenario, seed, command and every parameter (JSON)."""
    return {
        'rubberfric.scenario': data.scenario,
        'rubberfric.seed': str(data.seed),
        'rubberfric.command': command,
        'rubberfric.parameters': json.dumps(data.parameters, sort_keys=True,
                                            separators=(',', ':')),
    }


def write_synth_bag(data: SynthData, outdir, command: str, overwrite: bool = False) -> Path:
    """Write ``data`` as a bag at ``outdir`` with ``params.yaml`` inside it; return the path."""
    return write_bag(outdir, bag_topics(), _messages(data), custom_data(data, command),
                     {PARAMS_FILE: params_yaml(data)}, overwrite=overwrite)


@dataclass(frozen=True)
class TruthSeries:
    """Ground truth of one tire read back from a bag (stamps [ns], SI units)."""

    stamps: np.ndarray
    fx: np.ndarray
    fy: np.ndarray
    fz: np.ndarray
    mz: np.ndarray
    mu: np.ndarray
    adhesion_fraction: np.ndarray
    slip_ratio: np.ndarray
    slip_angle: np.ndarray


def read_truth(bag) -> dict:
    """Return ``{tire: TruthSeries}`` from a synthetic bag's ground-truth topics."""
    from rubberfric_ros.bag.reader import read_messages
    wrench: dict = {t: [] for t in TIRES}
    friction: dict = {t: [] for t in TIRES}
    kinds = ('contact_wrench', 'friction')
    topics = [f'/{t}/ground_truth/{kind}' for t in TIRES for kind in kinds]
    for topic, _, msg in read_messages(bag, topics):
        tire, kind = topic.split('/')[1], topic.split('/')[3]
        stamp = m.stamp_ns(msg.header)
        if kind == 'contact_wrench':
            w = msg.wrench
            wrench[tire].append((stamp, w.force.x, w.force.y, w.force.z, w.torque.z))
        else:
            friction[tire].append((stamp, msg.mu_peak, msg.adhesion_fraction, msg.slip_ratio,
                                   msg.slip_angle))
    out = {}
    for tire in TIRES:
        w = np.array(wrench[tire], dtype=float).reshape(-1, 5)
        f = np.array(friction[tire], dtype=float).reshape(-1, 5)
        stamps = np.array([row[0] for row in wrench[tire]], dtype=np.int64)
        out[tire] = TruthSeries(stamps, w[:, 1], w[:, 2], w[:, 3], w[:, 4], f[:, 1], f[:, 2],
                                f[:, 3], f[:, 4])
    return out
