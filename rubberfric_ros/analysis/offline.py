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
Offline re-estimation: a recorded bag through the estimator the node runs, without DDS.

ROS-free. The messages of a bag are read in the order the bag stores them (log time; at equal
stamps a synthetic bag stores velocity and steering before the wheel speed), each is converted
by the node's own readers (:mod:`rubberfric_ros.node.readers`) and handed to a
:class:`~rubberfric_ros.core.estimation.vehicle.VehicleEstimator` built by
``VehicleEstimator.from_parameters`` with the tires of a parameters file, exactly as the node
makes those calls from its callbacks. Every cycle and tread pass the estimator returns becomes
one row of a Parquet table, with the ground truth of the bag at the same stamp where it has one.

Topics (the bag layout of ``rubberfric synth`` and of the node without remapping): shared
``/wheel_speed`` and ``/steering`` (sensor_msgs/JointState), ``/vehicle_velocity``
(geometry_msgs/TwistStamped); per tire ``/<tire>/tread_deformation`` and, when present, the
ground truth ``/<tire>/ground_truth/contact_wrench`` and ``/<tire>/ground_truth/friction``.

Two tables per bag, written in row groups as the bag is read, so memory stays bounded for long
bags: :data:`CYCLE_COLUMNS` (one row per tire and wheel-speed cycle) and :data:`PASS_COLUMNS`
(one row per tire and tread pass). Units are in the column names and in each field's
``unit`` metadata.
"""

from __future__ import annotations

from array import array
import bisect
from dataclasses import dataclass, field
import functools
import inspect
import io
from itertools import chain
import math
from operator import attrgetter, itemgetter
from pathlib import Path
import time
from typing import Any, BinaryIO, Callable, Optional

import numpy as np

from rubberfric_ros import __version__
from rubberfric_ros.analysis.compare import SUBSTANTIAL_SLIDING
from rubberfric_ros.analysis.paramfile import VehicleSetup
from rubberfric_ros.analysis.rawcdr import CdrError, decoder_for
from rubberfric_ros.bag import BagError
from rubberfric_ros.core.estimation.calibration import learned_calibration
from rubberfric_ros.core.estimation.estimator import FRICTION_FIELD_NAMES, Status
from rubberfric_ros.core.estimation.health import calibration_values, TireHealth
from rubberfric_ros.node import readers
from rubberfric_ros.node.readers import read_steering, read_tread, stamp_seconds

__all__ = ['EvaluateError', 'CYCLE_COLUMNS', 'PASS_COLUMNS', 'FRICTION_COLUMNS', 'TRUTH_COLUMNS',
           'ERROR_METRICS', 'BagRun', 'evaluate_bag', 'evaluate_to_bytes', 'input_topics']

WHEEL_SPEED = '/wheel_speed'
STEERING = '/steering'
VELOCITY = '/vehicle_velocity'
ODOMETRY = '/odometry'
ODOMETRY_TYPE = 'nav_msgs/msg/Odometry'
JOINT_STATE = 'sensor_msgs/msg/JointState'
TWIST_STAMPED = 'geometry_msgs/msg/TwistStamped'
WRENCH_STAMPED = 'geometry_msgs/msg/WrenchStamped'
TREAD_DEFORMATION = 'rubberfric_msgs/msg/TreadDeformation'
FRICTION_ESTIMATE = 'rubberfric_msgs/msg/FrictionEstimate'

# Rows are written in groups of this many; a group waits for the ground truth of its stamps
# (truth is matched by equal stamp) unless the bag holds this many times more rows unmatched.
ROW_GROUP = 32768
_MAX_PENDING = 8
# Ground truth is kept this long [ns] before the oldest row not yet written.
_TRUTH_MARGIN = 60_000_000_000
_PROGRESS_EVERY = 2048

# FrictionEstimate field -> (column, unit). Dimensionless fields keep their name.
_FRICTION_UNITS = {
    'slip_ratio': ('slip_ratio', '1'),
    'slip_angle': ('slip_angle_rad', 'rad'),
    'normal_load': ('normal_load_n', 'N'),
    'adhesion_fraction': ('adhesion_fraction', '1'),
    'mu_utilized': ('mu_utilized', '1'),
    'mu_peak': ('mu_peak', '1'),
    'mu_hysteresis': ('mu_hysteresis', '1'),
    'sliding_velocity': ('sliding_velocity_mps', 'm/s'),
    'strain_amplitude': ('strain_amplitude', '1'),
    'flash_temperature': ('flash_temperature_k', 'K'),
    'mu_tread': ('mu_tread', '1'),
    'mu_tread_variance': ('mu_tread_variance', '1'),
    'mu_estimate': ('mu_estimate', '1'),
    'mu_estimate_variance': ('mu_estimate_variance', '1'),
    'normal_load_variance': ('normal_load_variance_n2', 'N^2'),
    'force_x_std': ('force_x_std_n', 'N'),
    'force_y_std': ('force_y_std_n', 'N'),
    'torque_z_std': ('torque_z_std_nm', 'N m'),
    'slip_ratio_corrected': ('slip_ratio_corrected', '1'),
    'slip_angle_corrected': ('slip_angle_corrected_rad', 'rad'),
}
# A field the core adds later still gets a column (its own name, unit in docs/evaluate).
FRICTION_COLUMNS = tuple((name, *_FRICTION_UNITS.get(name, (name, '')))
                         for name in FRICTION_FIELD_NAMES)
_WRENCH_COLUMNS = (('fx_n', 'N'), ('fy_n', 'N'), ('fz_n', 'N'), ('mz_nm', 'N m'))
# Ground truth: (column, unit, topic kind, message field).
TRUTH_COLUMNS = (
    ('true_fx_n', 'N', 'contact_wrench', 'force.x'),
    ('true_fy_n', 'N', 'contact_wrench', 'force.y'),
    ('true_fz_n', 'N', 'contact_wrench', 'force.z'),
    ('true_mz_nm', 'N m', 'contact_wrench', 'torque.z'),
    ('true_slip_ratio', '1', 'friction', 'slip_ratio'),
    ('true_slip_angle_rad', 'rad', 'friction', 'slip_angle'),
    ('true_mu', '1', 'friction', 'mu_peak'),
    ('true_adhesion_fraction', '1', 'friction', 'adhesion_fraction'),
    ('true_mu_utilized', '1', 'friction', 'mu_utilized'),
    ('true_sliding_velocity_mps', 'm/s', 'friction', 'sliding_velocity'),
    ('true_mu_sliding', '1', 'friction', 'mu_tread'),
)
_KEYS = (('bag', ''), ('tire', ''), ('stamp_ns', 'ns'), ('time_s', 's'), ('status', ''),
         ('reason', ''))
CYCLE_COLUMNS = (*_KEYS, *_WRENCH_COLUMNS, *((c, u) for _, c, u in FRICTION_COLUMNS),
                 ('table_clamped', ''), ('truth', ''), *((c, u) for c, u, _, _ in TRUTH_COLUMNS))
_PASS_TRUTH = (('true_mu', '1'), ('true_mu_sliding', '1'), ('true_adhesion_fraction', '1'))
PASS_COLUMNS = (*_KEYS, *_WRENCH_COLUMNS, *((c, u) for _, c, u in FRICTION_COLUMNS),
                ('truth', ''), *_PASS_TRUTH)

# RMS errors per tire: name -> (estimate column, truth column, unit, rows used).
ERROR_METRICS = {
    'fx_n': ('fx_n', 'true_fx_n', 'N', 'status OK, truth at the stamp'),
    'fy_n': ('fy_n', 'true_fy_n', 'N', 'status OK, truth at the stamp'),
    'mz_nm': ('mz_nm', 'true_mz_nm', 'N m', 'status OK, truth at the stamp'),
    'fz_n': ('normal_load_n', 'true_fz_n', 'N', 'truth at the stamp, both finite'),
    'slip_ratio': ('slip_ratio', 'true_slip_ratio', '1', 'truth at the stamp, both finite'),
    'slip_angle_rad': ('slip_angle_rad', 'true_slip_angle_rad', 'rad',
                       'truth at the stamp, both finite'),
    'mu_estimate': ('mu_estimate', 'true_mu', '1', 'truth at the stamp, both finite'),
    'mu_tread': ('mu_tread', 'true_mu', '1',
                 f'tread passes, true adhesion fraction < {SUBSTANTIAL_SLIDING}, both finite'),
}
_OK_ONLY = ('fx_n', 'fy_n', 'mz_nm')


class EvaluateError(Exception):
    """A bag that cannot be evaluated; the message is one line naming the bag and why."""


def input_topics(tires: tuple[str, ...], velocity: str = VELOCITY) -> dict:
    """Return ``{topic: (kind, tire)}`` of the inputs and ground truth read for ``tires``."""
    topics = {WHEEL_SPEED: ('wheel', ''), STEERING: ('steering', ''),
              velocity: ('velocity', '')}
    for tire in tires:
        prefix = f'/{tire}' if tire else ''
        topics[f'{prefix}/tread_deformation'] = ('tread', tire)
        topics[f'{prefix}/ground_truth/contact_wrench'] = ('truth_wrench', tire)
        topics[f'{prefix}/ground_truth/friction'] = ('truth_friction', tire)
    return topics


_EXPECTED_TYPES = {'wheel': JOINT_STATE, 'steering': JOINT_STATE, 'velocity': TWIST_STAMPED,
                   'tread': TREAD_DEFORMATION, 'truth_wrench': WRENCH_STAMPED,
                   'truth_friction': FRICTION_ESTIMATE}


@dataclass(frozen=True)
class _VelocityInput:
    """The body-velocity input the node reads: topic, type and reader (its node parameters)."""

    topic: str
    msgtype: str
    read: Callable


def _node_default(name: str) -> Any:
    """Return the node's default of one of its own parameters (None: the node has none)."""
    try:
        from rubberfric_ros.node.node_params import NODE_PARAMETERS_BY_NAME
    except ImportError:
        return None
    spec = NODE_PARAMETERS_BY_NAME.get(name)
    return None if spec is None else spec.default


def _velocity_input(setup: VehicleSetup, label: str) -> _VelocityInput:
    """
    Return the velocity input as the node would read it with these node parameters.

    ``velocity_source`` picks TwistStamped on ``vehicle_velocity`` or Odometry on ``odometry``
    and ``body_frame`` the frame the readers accept, each with the node's default when the
    file does not set it (on a node without these parameters: TwistStamped, no frame check).
    """
    try:
        source = setup.node_value('velocity_source', _node_default('velocity_source') or 'twist')
        frame = setup.node_value('body_frame', _node_default('body_frame'))
    except ValueError as error:
        raise EvaluateError(f'{label}: {error}') from None
    if source == 'twist':
        topic, msgtype, read = VELOCITY, TWIST_STAMPED, readers.read_velocity
    elif source == 'odometry' and hasattr(readers, 'read_odometry'):
        topic, msgtype, read = ODOMETRY, ODOMETRY_TYPE, readers.read_odometry
    else:
        raise EvaluateError(f'{label}: velocity_source {source!r} is not one the node reads')
    if frame is not None and 'body_frame' in inspect.signature(read).parameters:
        return _VelocityInput(topic, msgtype, functools.partial(read, body_frame=frame))
    return _VelocityInput(topic, msgtype, read)


def _stamp_ns(header: Any) -> int:
    return header.stamp.sec * 1_000_000_000 + header.stamp.nanosec


class _Truth:
    """One ground-truth topic of one tire: stamps [ns] and the values of some fields."""

    def __init__(self, fields: list[str]) -> None:
        self.stamps = array('q')
        self.flat = array('d')
        self.width = len(fields)
        self.getter = attrgetter(*fields) if len(fields) > 1 else \
            (lambda msg, _get=attrgetter(fields[0]): (_get(msg),))
        self.sorted = True
        self.last = -(2 ** 63)

    def add(self, msg: Any) -> None:
        stamp = _stamp_ns(msg.header)
        if stamp < self.last:
            self.sorted = False
        else:
            self.last = stamp
        self.stamps.append(stamp)
        self.flat.extend(self.getter(msg))

    def drop_before(self, stamp: int) -> None:
        """Forget the samples before the last one at or before ``stamp`` [ns] (kept sorted)."""
        if not self.sorted:
            return
        keep = bisect.bisect_right(self.stamps, stamp) - 1
        if keep > 0:
            del self.stamps[:keep]
            del self.flat[:keep * self.width]

    def arrays(self) -> tuple[np.ndarray, list[np.ndarray]]:
        """Return the stamps and each field's values, sorted by stamp (copies)."""
        stamps = np.array(self.stamps, dtype=np.int64)
        table = np.array(self.flat, dtype=np.float64).reshape(-1, self.width)
        if not self.sorted:
            order = np.argsort(stamps, kind='stable')
            stamps, table = stamps[order], table[order]
        return stamps, [table[:, k] for k in range(self.width)]

    def at(self, stamps: np.ndarray) -> tuple[np.ndarray, list[np.ndarray]]:
        """Return (matched, values) at ``stamps`` [ns]: the last sample of equal stamp."""
        truth, values = self.arrays()
        if not truth.size:
            return np.zeros(stamps.size, bool), [np.full(stamps.size, math.nan) for _ in values]
        index = np.searchsorted(truth, stamps, side='right') - 1
        safe = np.clip(index, 0, truth.size - 1)
        matched = (index >= 0) & (truth[safe] == stamps)
        return matched, [np.where(matched, v[safe], math.nan) for v in values]


@dataclass
class _Accumulator:
    """Running sums for the RMS errors of one tire."""

    cycles: int = 0
    ok: int = 0
    truth: int = 0
    passes: int = 0
    sums: dict = field(default_factory=lambda: {k: 0.0 for k in ERROR_METRICS})
    counts: dict = field(default_factory=lambda: {k: 0 for k in ERROR_METRICS})

    def add(self, name: str, estimate: np.ndarray, truth: np.ndarray, use: np.ndarray) -> None:
        use = use & np.isfinite(estimate) & np.isfinite(truth)
        diff = estimate[use] - truth[use]
        self.sums[name] += float(np.dot(diff, diff))
        self.counts[name] += int(use.sum())

    def result(self) -> dict:
        rms = {k: math.sqrt(self.sums[k] / self.counts[k]) if self.counts[k] else None
               for k in ERROR_METRICS}
        return {'cycles': self.cycles, 'ok': self.ok, 'truth': self.truth,
                'passes': self.passes, 'rms': rms, 'samples': dict(self.counts)}


def _accumulate_cycles(acc: _Accumulator, c: dict) -> None:
    truth = c['truth']
    ok = c['status'] == int(Status.OK)
    acc.cycles += int(truth.size)
    acc.ok += int(ok.sum())
    acc.truth += int(truth.sum())
    for name, (estimate, true, _, _) in ERROR_METRICS.items():
        if name == 'mu_tread':
            continue
        use = truth & ok if name in _OK_ONLY else truth
        acc.add(name, c[estimate], c[true], use)


def _accumulate_passes(acc: _Accumulator, p: dict) -> None:
    acc.passes += int(p['truth'].size)
    use = p['truth'] & (p['true_adhesion_fraction'] < SUBSTANTIAL_SLIDING)
    acc.add('mu_tread', p['mu_tread'], p['true_mu'], use)


def _schema(columns: tuple, metadata: dict):
    import pyarrow as pa
    kinds = {'bag': pa.dictionary(pa.int32(), pa.string()),
             'tire': pa.dictionary(pa.int32(), pa.string()),
             'reason': pa.dictionary(pa.int32(), pa.string()),
             'stamp_ns': pa.int64(), 'status': pa.uint8(), 'table_clamped': pa.bool_(),
             'truth': pa.bool_()}
    fields = [pa.field(name, kinds.get(name, pa.float64()), nullable=False,
                       metadata={'unit': unit} if unit else None) for name, unit in columns]
    return pa.schema(fields, metadata={k: str(v) for k, v in metadata.items()})


class _Table:
    """Rows waiting for their ground truth, written to Parquet in row groups."""

    def __init__(self, sink: BinaryIO, columns: tuple, metadata: dict, stamp: Callable,
                 build: Callable[[list], dict]) -> None:
        import pyarrow as pa
        import pyarrow.parquet as pq
        self.stamp = stamp
        self.schema = _schema(columns, metadata)
        # Dictionary encoding only for the text columns: tried on 40 float columns it costs
        # more time than it saves space.
        text = [f.name for f in self.schema if pa.types.is_dictionary(f.type)]
        self.writer = pq.ParquetWriter(sink, self.schema, compression='zstd',
                                       compression_level=1, use_dictionary=text,
                                       write_statistics=True)
        self.build = build
        self.pending: list = []
        self.rows = 0

    def flush(self, upto: Optional[int], force: bool = False) -> None:
        """Write the pending rows stamped at or before ``upto`` [ns] (all when None)."""
        if not self.pending:
            return
        if upto is None or force:
            rows, self.pending = self.pending, []
        else:
            stamps = [self.stamp(r) for r in self.pending]
            cut = next((k for k, s in enumerate(stamps) if s > upto), len(stamps))
            if cut == 0:
                return
            rows, self.pending = self.pending[:cut], self.pending[cut:]
        self.write(self.build(rows))

    def write(self, columns: dict) -> None:
        import pyarrow as pa
        arrays = []
        for f in self.schema:
            values = columns[f.name]
            if pa.types.is_dictionary(f.type):
                arrays.append(pa.array(values, pa.string()).dictionary_encode()
                              .cast(f.type))
            else:
                arrays.append(pa.array(values, f.type))
        batch = pa.RecordBatch.from_arrays(arrays, schema=self.schema)
        self.rows += batch.num_rows
        self.writer.write_batch(batch, row_group_size=max(batch.num_rows, 1))

    def close(self) -> None:
        self.writer.close()


@dataclass
class BagRun:
    """What :func:`evaluate_bag` did: counts, errors per tire, time taken."""

    bag: str
    name: str
    params: str
    tires: tuple
    duration: float
    messages: int
    cycles: int
    passes: int
    seconds: float
    errors: dict
    rejected: dict
    notes: tuple = ()
    # Per tire, the filters' innovations of the run (analysis.health adds the tables' part).
    health: dict = field(default_factory=dict)

    def to_json(self) -> dict:
        """Return the summary as plain JSON types."""
        return {'bag': self.bag, 'name': self.name, 'params': self.params,
                'tires': list(self.tires), 'duration_s': self.duration,
                'messages': self.messages, 'cycles': self.cycles, 'passes': self.passes,
                'seconds': self.seconds,
                'real_time_factor': self.duration / self.seconds if self.seconds > 0 else None,
                'errors': self.errors, 'rejected': self.rejected, 'notes': list(self.notes)}


def _open(bag: Path):
    from rubberfric_ros.bag.reader import _reader
    return _reader(bag)


def _one_line(error: BaseException) -> str:
    text = str(error).strip().splitlines()
    return text[0] if text else type(error).__name__


@functools.lru_cache(maxsize=64)
def _decoder(msgtype: str, definition: str):
    """
    Return the decoder of ``msgtype`` as a bag defines it (its embedded schema text).

    The schema the project's own bag writer embeds is recognised without parsing; any other
    text is parsed with rosbags (cached, so the four tires' topics share one decoder).
    """
    from rosbags.typesys import get_types_from_msg

    from rubberfric_ros.bag.msgdefs import message_definition, typestore
    store = typestore()
    known = dict(store.fielddefs)
    if definition.strip() and definition != _own_definition(msgtype, message_definition):
        try:
            types = get_types_from_msg(definition, msgtype)
        except Exception:  # noqa: B902 -- rosbags raises its own parse errors
            types = {}
        if msgtype in types:
            known.update(types)
    return decoder_for(msgtype, known)


def _own_definition(msgtype: str, message_definition) -> str:
    try:
        return message_definition(msgtype)[0]
    except Exception:  # noqa: B902 -- a type the typestore does not know
        return ''


# Ready cycles run deferred, as blocks between tread passes (VehicleEstimator.deferred): the
# same rows as one cycle at a time, within 1e-12 relative (test_block). False gives the
# per-cycle path (the benchmark's baseline).
DEFERRED = True


def evaluate_bag(bag: Path | str, setup: VehicleSetup, cycles_sink: BinaryIO,
                 passes_sink: BinaryIO, name: Optional[str] = None,
                 progress: Optional[Callable[[float], None]] = None,
                 started: Optional[Callable[[float], None]] = None,
                 vehicle: Any = None) -> BagRun:
    """
    Re-estimate one bag; write its cycle and pass tables as Parquet into the two sinks.

    ``started(duration)`` is called once the bag is open and ``progress(seconds)`` as its
    messages are read, both in seconds of bag time. ``vehicle`` a VehicleEstimator to run
    (one that has learned from earlier bags: ``rubberfric calibrate``); None: a fresh one of
    ``setup``.

    Raises EvaluateError (one line naming the bag) when the bag cannot be read, lacks the
    input topics, or the parameters do not fit it (unknown joints, a bad value).
    """
    bag = Path(bag)
    label = str(bag)
    name = name or (bag.name if bag.is_dir() else bag.stem)
    start = time.perf_counter()
    try:
        vehicle = setup.estimator() if vehicle is None else vehicle
    except (TypeError, ValueError) as error:
        raise EvaluateError(f'{label}: parameters {setup.path}: {_one_line(error)}') from None
    velocity = _velocity_input(setup, label)
    channels = vehicle.channels
    tires = vehicle.tires
    configs = {t: channels[t].config for t in tires}
    try:
        reader = _open(bag)
        reader.open()
    except BagError as error:
        raise EvaluateError(str(error)) from None
    except Exception as error:  # noqa: B902 -- rosbags raises many types on a corrupt file
        raise EvaluateError(f'{label}: cannot read the bag: {_one_line(error)}') from None
    was_deferred = vehicle.deferred
    try:
        vehicle.deferred = DEFERRED
        return _run(reader, bag, label, name, setup, vehicle, tires, configs, velocity,
                    cycles_sink, passes_sink, progress, started, start)
    except (EvaluateError, KeyboardInterrupt):
        raise
    except CdrError as error:
        raise EvaluateError(f'{label}: {_one_line(error)}') from None
    except Exception as error:  # noqa: B902 -- one bag's failure must not stop a batch
        # Not the bag's fault (that is reported above): a defect, named as one.
        raise EvaluateError(f'{label}: internal error {type(error).__name__}: '
                            f'{_one_line(error)}') from None
    finally:
        vehicle.deferred = was_deferred
        try:
            reader.close()
        except Exception:  # noqa: B902 -- closing a reader of a corrupt file
            pass


def _messages(reader, connections, label: str):
    """Yield rosbags' ``(connection, log time, data)``; a corrupt file is EvaluateError."""
    iterator = iter(reader.messages(connections=connections))
    while True:
        try:
            item = next(iterator)
        except StopIteration:
            return
        except Exception as error:  # noqa: B902 -- rosbags raises many types on a corrupt file
            raise EvaluateError(f'{label}: cannot read the bag: {_one_line(error)}') from None
        yield item


def _run(reader, bag, label, name, setup, vehicle, tires, configs, velocity, cycles_sink,
         passes_sink, progress, started, start) -> BagRun:
    topics = input_topics(tires, velocity.topic)
    expected = dict(_EXPECTED_TYPES, velocity=velocity.msgtype)
    read_velocity = velocity.read
    found = {c.topic: c for c in reader.connections}
    steered = [t for t in tires if configs[t].steering_joint]
    needed = [WHEEL_SPEED, velocity.topic] + ([STEERING] if steered else [])
    missing = [t for t in needed if t not in found]
    if missing:
        raise EvaluateError(f'{label}: no {", ".join(missing)} topic (the estimator needs '
                            f'{", ".join(needed)}; the bag has '
                            f'{", ".join(sorted(found)) or "no topics"})')
    connections = []
    decoders = {}
    kinds = {}
    for topic, (kind, tire) in topics.items():
        connection = found.get(topic)
        if connection is None or (kind == 'steering' and not steered):
            continue
        if connection.msgtype != expected[kind]:
            raise EvaluateError(f'{label}: {topic} is {connection.msgtype}, expected '
                                f'{expected[kind]}')
        same = [c for c in reader.connections if c.topic == topic]
        for c in same:
            definition = getattr(getattr(c, 'msgdef', None), 'data', '') or ''
            decoders[c.id] = _decoder(c.msgtype, definition)
            kinds[c.id] = (kind, tire)
            connections.append(c)
    info_start = int(reader.start_time) if reader.message_count else 0
    info_end = int(reader.end_time) if reader.message_count else 0
    duration = max(0, info_end - info_start) * 1e-9
    if started is not None:
        started(duration)
    shown = info_start

    wrench_fields = ['wrench.' + p for _, _, k, p in TRUTH_COLUMNS if k == 'contact_wrench']
    friction_fields = [p for _, _, k, p in TRUTH_COLUMNS if k == 'friction']
    truth = {t: {'truth_wrench': _Truth(wrench_fields),
                 'truth_friction': _Truth(friction_fields)} for t in tires}
    has_truth = {(tire, kind): topic in found for topic, (kind, tire) in topics.items()
                 if kind.startswith('truth_')}
    # Topics a tire could have but this bag lacks: said in the report, not an error.
    notes = tuple(f'no {topic} in the bag (tire {tire or "-"}: '
                  f'{"no tread passes" if kind == "tread" else "no ground truth"})'
                  for topic, (kind, tire) in topics.items()
                  if kind in ('tread', 'truth_wrench', 'truth_friction') and topic not in found)
    t0 = [None]
    metadata = {'rubberfric.bag': label, 'rubberfric.name': name,
                'rubberfric.params': setup.path, 'rubberfric.layout': setup.layout,
                'rubberfric.tires': ','.join(tires), 'rubberfric.version': __version__}
    accumulators = {t: _Accumulator() for t in tires}
    health = {t: TireHealth() for t in tires}
    for t in tires:
        vehicle.channels[t].estimator.innovation_observer = health[t].innovation
    cycles_table = _Table(cycles_sink, CYCLE_COLUMNS, metadata, attrgetter('tag'),
                          lambda rows: _cycle_columns(rows, name, t0[0], truth, accumulators))
    passes_table = _Table(passes_sink, PASS_COLUMNS, metadata, itemgetter(1),
                          lambda rows: _pass_columns(rows, name, t0[0], truth, accumulators))
    rejected: dict = {t: {} for t in tires}

    def safe_stamp() -> Optional[int]:
        marks = [truth[t][k].last for t in tires for k in ('truth_wrench', 'truth_friction')
                 if has_truth[(t, k)]]
        return min(marks) if marks else None

    def flush(force: bool) -> None:
        # Rows whose ground truth has arrived are written; truth no pending or later row can
        # need (all but the last sample before the oldest pending row) is forgotten, so memory
        # stays bounded however long the bag.
        safe = safe_stamp()
        cycles_table.flush(safe, force)
        passes_table.flush(safe, force)
        stamps = [cycles_table.stamp(r) for r in cycles_table.pending] + \
            [passes_table.stamp(r) for r in passes_table.pending] + vehicle.held_tags()
        oldest = min(stamps) if stamps else safe
        if oldest is not None:
            # Cycles may still wait inside the estimator for later inputs: keep a margin.
            for streams in truth.values():
                for stream in streams.values():
                    stream.drop_before(oldest - _TRUTH_MARGIN)

    def reject(tire: str, rejection) -> None:
        counts = rejected[tire]
        counts[rejection.key] = counts.get(rejection.key, 0) + 1

    wheel = [(t, configs[t].wheel_joint) for t in tires]
    joints = [j for _, j in wheel]
    if hasattr(readers, 'read_wheel_speeds'):
        # One read of the JointState for every wheel, as the node serving several tires does
        # (each joint gets what read_wheel_speed would give it).
        def read_wheels(msg):
            return readers.read_wheel_speeds(msg, joints)
    else:
        def read_wheels(msg):
            return [readers.read_wheel_speed(msg, joint) for joint in joints]
    steering = [(t, configs[t].steering_joint) for t in steered]
    cycles: list = cycles_table.pending
    passes: list = passes_table.pending
    checked = {'wheel': False, 'steering': False}
    count = 0
    messages = 0
    for connection, logged, data in _messages(reader, connections, label):
        messages += 1
        count += 1
        if count >= _PROGRESS_EVERY:
            if progress is not None and logged > shown:
                progress((logged - shown) * 1e-9)
                shown = logged
            count = 0
        kind, tire = kinds[connection.id]
        msg = decoders[connection.id](data)
        if kind == 'wheel':
            if not checked['wheel']:
                _check_joints(label, msg, wheel, WHEEL_SPEED, 'wheel_joint')
                checked['wheel'] = True
                t0[0] = _stamp_ns(msg.header)
            tag = _stamp_ns(msg.header)
            stamp = stamp_seconds(msg.header.stamp)
            for (tire_name, _), (value, rejection) in zip(wheel, read_wheels(msg)):
                if rejection is not None:
                    reject(tire_name, rejection)
                    done = vehicle.wheel_speed(tire_name, tag, stamp, value, rejection.text)
                else:
                    done = vehicle.wheel_speed(tire_name, tag, stamp, value)
                if done:
                    cycles.extend(done)
            if len(cycles) >= ROW_GROUP:
                flush(len(cycles) >= _MAX_PENDING * ROW_GROUP)
                cycles, passes = cycles_table.pending, passes_table.pending
        elif kind == 'velocity':
            sample, rejection = read_velocity(msg)
            if rejection is not None:
                for tire_name in tires:
                    reject(tire_name, rejection)
            cycles.extend(vehicle.velocity(sample))
        elif kind == 'steering':
            if not checked['steering']:
                _check_joints(label, msg, steering, STEERING, 'steering_joint')
                checked['steering'] = True
            samples = []
            for tire_name, joint in steering:
                sample, rejection = read_steering(msg, joint)
                if rejection is not None:
                    reject(tire_name, rejection)
                samples.append((tire_name, sample))
            cycles.extend(vehicle.steering_message(samples))
        elif kind == 'tread':
            stamp_ns = _stamp_ns(msg.header)
            result = vehicle.tread(tire, stamp_seconds(msg.header.stamp), read_tread(msg))
            # The learned calibration as it stands after the pass: its drift over the drive.
            learned = learned_calibration(vehicle, (tire,))[tire]
            health[tire].calibration(calibration_values(learned))
            if result.result.status == Status.INVALID_INPUT:
                key = 'tread_deformation: invalid profile'
                rejected[tire][key] = rejected[tire].get(key, 0) + 1
            passes.append(_pass_row(result, stamp_ns))
            if len(passes) >= ROW_GROUP:
                flush(len(passes) >= _MAX_PENDING * ROW_GROUP)
                cycles, passes = cycles_table.pending, passes_table.pending
        else:
            truth[tire][kind].add(msg)
    cycles.extend(vehicle.flush())
    if progress is not None and info_end > shown:
        progress((info_end - shown) * 1e-9)
    if not checked['wheel']:
        raise EvaluateError(f'{label}: {WHEEL_SPEED} holds no messages')
    cycles_table.flush(None)
    passes_table.flush(None)
    cycles_table.close()
    passes_table.close()
    errors = {t: accumulators[t].result() for t in tires}
    return BagRun(label, name, setup.path, tires, duration, messages, cycles_table.rows,
                  passes_table.rows, time.perf_counter() - start, errors, rejected, notes,
                  health)


def _check_joints(label: str, msg: Any, joints: list, topic: str, parameter: str) -> None:
    names = list(msg.name)
    missing = [(t, j) for t, j in joints if j not in names]
    if missing:
        listed = ', '.join(f'{j!r} (tire {t})' if t else repr(j) for t, j in missing)
        raise EvaluateError(f'{label}: {parameter} {listed} not in {topic} '
                            f'(its joints: {", ".join(names) or "none"}); wrong parameters '
                            f'file for this bag?')


# Every FrictionEstimate field of a result in one call (a tuple, in message order).
_FRICTION = attrgetter(*FRICTION_FIELD_NAMES)
_WRENCH = attrgetter('fx', 'fy', 'fz', 'mz')
_NO_WRENCH = (math.nan,) * 4


def _pass_row(tire_pass, stamp_ns: int) -> tuple:
    result = tire_pass.result
    wrench = result.wrench
    forces = (wrench.fx, wrench.fy, wrench.fz, wrench.mz) if wrench is not None \
        else (math.nan,) * 4
    return (tire_pass.tire, stamp_ns, int(result.status), result.reason, forces,
            _FRICTION(result.friction))


def _time(stamps: np.ndarray, t0: Optional[int]) -> np.ndarray:
    if t0 is None:
        return np.full(stamps.size, math.nan)
    return (stamps - t0).astype(np.float64) * 1e-9


def _cycle_columns(rows: list, name: str, t0: Optional[int], truth: dict,
                   accumulators: dict) -> dict:
    n = len(rows)
    tire = [c.tire for c in rows]
    stamps = np.fromiter((c.tag for c in rows), np.int64, n)
    results = [c.result for c in rows]
    status = np.fromiter((r.status for r in results), np.uint8, n)
    forces = np.fromiter(chain.from_iterable(
        _NO_WRENCH if (w := r.wrench) is None else _WRENCH(w) for r in results),
        np.float64, 4 * n).reshape(n, 4)
    width = len(FRICTION_COLUMNS)
    friction = np.fromiter(chain.from_iterable(map(_FRICTION, [r.friction for r in results])),
                           np.float64, width * n).reshape(n, width)
    columns: dict = {'bag': [name] * n, 'tire': tire, 'stamp_ns': stamps,
                     'time_s': _time(stamps, t0), 'status': status,
                     'reason': [r.reason for r in results],
                     'table_clamped': np.fromiter((r.table_clamped for r in results), bool, n)}
    for k, (column, _) in enumerate(_WRENCH_COLUMNS):
        columns[column] = forces[:, k]
    for k, (_, column, _) in enumerate(FRICTION_COLUMNS):
        columns[column] = friction[:, k]
    _join_truth(columns, tire, stamps, truth, n)
    tires = np.array(tire, dtype=object)
    for t, acc in accumulators.items():
        mine = tires == t
        if mine.any():
            _accumulate_cycles(acc, {k: v[mine] for k, v in columns.items()
                                     if isinstance(v, np.ndarray)})
    return columns


def _join_truth(columns: dict, tire: list, stamps: np.ndarray, truth: dict, n: int) -> None:
    matched_any = np.zeros(n, bool)
    for column, _, _, _ in TRUTH_COLUMNS:
        columns[column] = np.full(n, math.nan)
    tires = np.array(tire, dtype=object)
    for t, streams in truth.items():
        mine = np.flatnonzero(tires == t)
        if not mine.size:
            continue
        for kind, topic in (('truth_wrench', 'contact_wrench'), ('truth_friction', 'friction')):
            matched, values = streams[kind].at(stamps[mine])
            matched_any[mine] |= matched
            names = [c for c, _, k, _ in TRUTH_COLUMNS if k == topic]
            for column, value in zip(names, values):
                columns[column][mine] = value
    columns['truth'] = matched_any


def _pass_columns(rows: list, name: str, t0: Optional[int], truth: dict,
                  accumulators: dict) -> dict:
    n = len(rows)
    tire = [r[0] for r in rows]
    stamps = np.fromiter((r[1] for r in rows), np.int64, n)
    forces = np.array([r[4] for r in rows], dtype=np.float64).reshape(n, 4)
    friction = np.array([r[5] for r in rows], dtype=np.float64).reshape(n, len(FRICTION_COLUMNS))
    columns: dict = {'bag': [name] * n, 'tire': tire, 'stamp_ns': stamps,
                     'time_s': _time(stamps, t0),
                     'status': np.fromiter((r[2] for r in rows), np.uint8, n),
                     'reason': [r[3] for r in rows]}
    for k, (column, _) in enumerate(_WRENCH_COLUMNS):
        columns[column] = forces[:, k]
    for k, (_, column, _) in enumerate(FRICTION_COLUMNS):
        columns[column] = friction[:, k]
    has = np.zeros(n, bool)
    true_mu = np.full(n, math.nan)
    sliding = np.full(n, math.nan)
    adhesion = np.full(n, math.nan)
    tires = np.array(tire, dtype=object)
    names = [c for c, _, k, _ in TRUTH_COLUMNS if k == 'friction']
    mu_index = names.index('true_mu')
    sliding_index = names.index('true_mu_sliding')
    af_index = names.index('true_adhesion_fraction')
    for t, streams in truth.items():
        mine = np.flatnonzero(tires == t)
        series, values = streams['truth_friction'].arrays()
        if not mine.size or not series.size:
            continue
        # As analysis.compare.match_mu: mu steps (the sample at or before the pass), the
        # adhesion fraction is smooth (interpolated between the samples around it).
        s = stamps[mine]
        index = np.clip(np.searchsorted(series, s, side='right') - 1, 0, series.size - 1)
        true_mu[mine] = values[mu_index][index]
        sliding[mine] = values[sliding_index][index]
        adhesion[mine] = np.interp((s - series[0]).astype(float),
                                   (series - series[0]).astype(float), values[af_index])
        has[mine] = True
    columns['truth'] = has
    columns['true_mu'] = true_mu
    columns['true_mu_sliding'] = sliding
    columns['true_adhesion_fraction'] = adhesion
    for t, acc in accumulators.items():
        mine = tires == t
        if mine.any():
            _accumulate_passes(acc, {k: v[mine] for k, v in columns.items()
                                     if isinstance(v, np.ndarray)})
    return columns


def evaluate_to_bytes(bag: str, setup: VehicleSetup, name: Optional[str] = None,
                      progress: Optional[Callable[[float], None]] = None,
                      started: Optional[Callable[[float], None]] = None) -> dict:
    """
    Evaluate one bag in memory (a Dask task): the two Parquet files as bytes and the summary.

    Never raises for a bad bag: ``{'error': line}`` instead, so one bad bag of a batch does not
    fail the others.
    """
    cycles, passes = io.BytesIO(), io.BytesIO()
    try:
        run = evaluate_bag(bag, setup, cycles, passes, name, progress, started)
    except EvaluateError as error:
        return {'bag': str(bag), 'error': str(error)}
    return {'bag': str(bag), 'cycles': cycles.getvalue(), 'passes': passes.getvalue(),
            'run': run}
