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
The estimators of a vehicle's tires, fed their inputs in arrival order: what the node runs.

A :class:`TireChannel` is one tire: it pairs the tire's wheel-speed cycles with the shared body
velocity and its own steering angle (:mod:`.sync`), runs the per-cycle :class:`TireEstimator`
and inverts the tire's tread passes. A :class:`VehicleEstimator` holds the channels of several
tires and hands the shared inputs to each. The node converts messages into these calls and
publishes what they return; offline re-estimation makes the same calls with the messages of a
bag in stamp order. Both therefore run one code path.

A call returns the cycles it completed, and those need not include the cycle it was given: a
cycle may wait for the input samples it is evaluated with, so a velocity sample can complete
earlier wheel-speed cycles. Each cycle is returned exactly once, in stamp order per tire (and
the cycles of several tires that one call completes merged by stamp), with
the opaque ``tag`` its wheel-speed call carried (the node passes the message's header stamp,
so outputs carry the input stamp unchanged).

Synchronisation at the stamp (tag I6): a cycle at stamp t is evaluated with the body velocity
and the steering angle *at* t, interpolated linearly between the samples on either side of t.
It waits for the later of the two, but only until some input of the tire carries a stamp
``sync_wait`` past t; then it uses what there is: the last sample, extrapolated along its last
two samples by at most one sample interval (or a sample just ahead of t, held), with the
covariance of what extrapolating adds (:mod:`.extrapolation`) in the sample's ``extrapolation``
for the estimator to add to the wrench covariance. Stamps decide
everything, so the arrival order of the topics (live replay) gives the cycles that processing
the same bag in stamp order gives. :meth:`TireChannel.flush` completes the waiting cycles when
the inputs stop.

A model that raises on inputs the checks let through (an arithmetic corner case) does not stop
the caller: the cycle or pass is reported INVALID_INPUT with ``error`` set.
"""

from __future__ import annotations

from collections import Counter, deque
from dataclasses import dataclass, fields, replace
import math
from operator import itemgetter
import re
from typing import Any, Mapping, Optional, Sequence

import numpy as np

from rubberfric_ros.core.estimation.estimator import (_built, CycleResult, EstimatorConfig,
                                                      SteeringSample, TireEstimator,
                                                      TreadProfile, TreadResult,
                                                      VelocitySample)
from rubberfric_ros.core.estimation.extrapolation import SlopeMoments
from rubberfric_ros.core.estimation.load_law import VehicleLoadLaw
from rubberfric_ros.core.estimation.params import PARAMETERS_BY_NAME
from rubberfric_ros.core.estimation.sync import LatestSampleSync, Sample

__all__ = ['TireCycle', 'TirePass', 'TireChannel', 'VehicleEstimator', 'in_stamp_order',
           'tire_parameters']

_VELOCITY = 'vehicle_velocity'
_STEERING = 'steering'
# Default of TireChannel.block_min (see there).
_BLOCK_MIN = 32


# The first part of dotted estimator parameters (lopez_pamies.mu1, payne.E0, ...): a tire may not
# be named like one, or 'payne.E0' would read as tire 'payne''s parameter 'E0'.
_GROUPS = frozenset(name.split('.')[0] for name in PARAMETERS_BY_NAME if '.' in name)
_TIRE_NAME = re.compile(r'[A-Za-z][A-Za-z0-9_]*\Z')


def tire_parameters(values: Mapping[str, Any], tires: Sequence[str] = ()) -> dict[str, dict]:
    """
    Split flat ROS parameter values into the estimator parameters of each tire.

    With no ``tires`` the one tire ``''`` takes every estimator parameter by its own name. With
    tires, an unprefixed estimator parameter is the default of every tire and ``<tire>.<name>``
    (``fl.wheel_joint``) overrides it for that tire. Other names (the node's own parameters,
    ``qos_overrides...``) are left out. A prefixed name that is no estimator parameter, a
    repeated tire and a tire named like a parameter group raise ValueError.
    """
    shared = {name: value for name, value in values.items() if name in PARAMETERS_BY_NAME}
    if not tires:
        return {'': shared}
    out: dict[str, dict] = {}
    for tire in tires:
        if not isinstance(tire, str) or not _TIRE_NAME.match(tire) or tire in _GROUPS:
            raise ValueError(f'tire name {tire!r} must be a letter then letters, digits or _, '
                             f'and not one of {", ".join(sorted(_GROUPS))}')
        if tire in out:
            raise ValueError(f'tire {tire!r} is listed twice in tires')
        own = dict(shared)
        prefix = tire + '.'
        for name, value in values.items():
            if name.startswith(prefix):
                leaf = name[len(prefix):]
                if leaf not in PARAMETERS_BY_NAME:
                    raise ValueError(f'unknown estimator parameter {name!r}')
                own[leaf] = value
        out[tire] = own
    return out


@dataclass(frozen=True)
class TireCycle:
    """
    One completed wheel-speed cycle of one tire.

    ``tire`` the channel's name, ``tag`` what the wheel-speed call carried, ``result`` the
    estimator's outcome; ``error`` is the text of a model error ('' when there was none).
    """

    tire: str
    tag: Any
    result: CycleResult
    error: str = ''


@dataclass(frozen=True)
class TirePass:
    """One tread pass of one tire: the inversion's ``result``; ``error`` as in TireCycle."""

    tire: str
    result: TreadResult
    error: str = ''


@dataclass(frozen=True)
class _Waiting:
    """A wheel-speed cycle waiting for the input samples after its stamp."""

    tag: Any
    stamp: float
    wheel_speed: float
    reason: str


_WAITING_NAMES = tuple(f.name for f in fields(_Waiting))


class _Deferred:
    """
    A ready cycle whose inputs are taken but whose estimator cycle has not run yet.

    Its place among the outputs is fixed when it becomes ready (``stamp`` [s] orders it as
    the finished cycle would be); ``done`` holds the TireCycle once it has run.
    """

    __slots__ = ('cycle', 'stamp', 'velocity', 'steering', 'done')

    def __init__(self, cycle: _Waiting, velocity, steering) -> None:
        self.cycle = cycle
        self.stamp = cycle.stamp
        self.velocity = velocity
        self.steering = steering
        self.done: Optional[TireCycle] = None


_CYCLE_NAMES = tuple(f.name for f in fields(TireCycle))


class TireChannel:
    """
    One tire: synchronisation of its inputs, its estimator and its tread inversion.

    Stamps are message stamps [s]; the node's clock plays no part, so a replayed bag gives the
    same outputs every time.
    """

    # Ready cycles from this many on run as one block (TireEstimator.cycle_block): below
    # it numpy's call overhead costs more than the per-cycle path.
    block_min = _BLOCK_MIN

    def __init__(self, config: Optional[EstimatorConfig] = None, name: str = '') -> None:
        """Create the channel of tire ``name``; raise ValueError when ``config`` is invalid."""
        self.name = name
        self.estimator = TireEstimator(config)
        # Samples ahead of a new timeline by more than max_input_age are dropped on a jump.
        self._sync = LatestSampleSync(future_tolerance=self.estimator.config.max_input_age)
        self.last_time_jump = 0.0
        self._waiting: deque = deque()
        self._passes: deque = deque()
        self._horizon = -math.inf
        self._last_wheel = -math.inf
        # Deferred evaluation (offline): ready cycles wait in _deferred, inputs taken, until
        # something reads or changes the estimator; then they run as blocks.
        self.defer = False
        self._deferred: list = []
        # Called with this channel before it applies a pass (the vehicle's cross-tire check).
        self.before_apply = None
        # What the friction filter did with each applied pass (accepted, rejected, ...).
        self.mu_updates: Counter = Counter()
        # Slope changes of the inputs, for the variance of an extrapolated sample.
        self._moments = {_VELOCITY: SlopeMoments(3), _STEERING: SlopeMoments(1)}

    @property
    def config(self) -> EstimatorConfig:
        """Return the config in effect (a staged one applies at the next call)."""
        return self.estimator.config

    @property
    def time_jumps(self) -> int:
        """Return how many backward jumps of the wheel-speed stamps were seen."""
        return self._sync.resets

    @property
    def waiting(self) -> int:
        """Return how many wheel-speed cycles wait for their input samples."""
        return len(self._waiting)

    def stage(self, config: EstimatorConfig) -> Optional[str]:
        """Validate and stage ``config`` for the next call; return the reason if refused."""
        self.run_deferred()
        reason = self.estimator.stage(config)
        if reason is None:
            self._sync.future_tolerance = config.max_input_age
        return reason

    def reset(self) -> None:
        """Return the load and friction filters to their priors (the samples are kept)."""
        self.run_deferred()
        self.estimator.reset()

    def latest(self, name: str):
        """Return the latest sample of ``vehicle_velocity`` or ``steering`` (None: none)."""
        return self._sync.latest(name)

    def velocity(self, sample: VelocitySample) -> list[TireCycle]:
        """
        Take a body-velocity sample (flagged by ``reason`` if unusable).

        The channel adds the body acceleration of the load-transfer term (tag I5): the slopes
        of least-squares lines through the usable samples of the last
        ``load_acceleration_window`` seconds, ``a_x = dv_x/dt - r v_y``, ``a_y = dv_y/dt + r v_x``
        (r, v of this sample).
        """
        window = self.estimator.config.load_acceleration_window
        if window > 0.0 and not sample.reason and math.isfinite(sample.stamp):
            kept = self._sync.window(_VELOCITY, sample.stamp - window, sample.stamp)
            recent = [s.value for s in kept if not s.value.reason and s.stamp < sample.stamp]
            ax, ay = _acceleration(recent + [sample])
            # What dataclasses.replace gives, without its field-by-field walk (4 tires x 100 Hz).
            sample = VelocitySample(sample.stamp, sample.vx, sample.vy, sample.yaw_rate,
                                    sample.reason, ax, ay)
        self._sync.put(_VELOCITY, sample.stamp, sample)
        if not sample.reason:
            self._moments[_VELOCITY].add(sample.stamp, (sample.vx, sample.vy, sample.yaw_rate),
                                         self.estimator.config.max_input_age)
        self._horizon = max(self._horizon, sample.stamp)
        return self._complete()

    def steering(self, sample: SteeringSample) -> list[TireCycle]:
        """Take this wheel's road-wheel angle; ignored for a wheel that does not steer."""
        if not self.estimator.config.steering_joint:
            return []
        self._sync.put(_STEERING, sample.stamp, sample)
        if not sample.reason:
            self._moments[_STEERING].add(sample.stamp, (sample.angle,),
                                         self.estimator.config.max_input_age)
        self._horizon = max(self._horizon, sample.stamp)
        return self._complete()

    def wheel_speed(self, tag: Any, stamp: float, wheel_speed: float,
                    reason: str = '') -> list[TireCycle]:
        """
        Take this wheel's spin rate [rad/s] at ``stamp`` [s]: one cycle, now or later.

        ``reason`` non-empty means the message could not be read (the cycle is INVALID_INPUT
        with that reason). :attr:`last_time_jump` [s] is set to how far the stamp jumped back
        (0.0 when it did not); the cycles of the old timeline are completed first.
        """
        out: list[TireCycle] = []
        stamp = float(stamp)
        if math.isfinite(stamp) and stamp < self._last_wheel:
            out.extend(self.flush())
            self._horizon = -math.inf
        self.last_time_jump = self._sync.observe(stamp)
        if math.isfinite(stamp):
            self._last_wheel = stamp
            self._horizon = max(self._horizon, stamp)
        self._waiting.append(_built(_Waiting, _WAITING_NAMES, (tag, stamp, wheel_speed, reason)))
        out.extend(self._complete())
        return out

    def _ready(self, cycle: _Waiting) -> bool:
        if cycle.reason or not math.isfinite(cycle.stamp):
            return True
        if self._horizon >= cycle.stamp + self.estimator.config.sync_wait:
            return True
        if not self._covered(_VELOCITY, cycle.stamp):
            return False
        return not self.estimator.config.steering_joint or self._covered(_STEERING, cycle.stamp)

    def _covered(self, name: str, stamp: float) -> bool:
        """Return whether a sample of ``name`` at or after ``stamp`` has arrived."""
        before, after = self._sync.bracket(name, stamp)
        return after is not None or (before is not None and before.stamp == stamp)

    def _complete(self) -> list[TireCycle]:
        out: list[TireCycle] = []
        while True:
            self._apply_passes()
            if not (self._waiting and self._ready(self._waiting[0])):
                return out
            if self.defer:
                # The inputs as they are now (what the cycle would run with now); the
                # estimator's part runs later, before anything reads or changes it.
                cycle = self._waiting.popleft()
                entry = _Deferred(cycle, *self._inputs(cycle))
                self._deferred.append(entry)
                out.append(entry)
                continue
            size = self._block_size()
            if size >= self.block_min:
                out.extend(self._run_block([self._waiting.popleft() for _ in range(size)]))
            else:
                # The run's cycles are all ready and no pass is due between them, so they go
                # one by one without asking again (asking per cycle walked the queue each
                # time: quadratic in the cycles one velocity sample completes). A staged
                # config applies at the first and may change what the others wait for.
                for _ in range(1 if self.estimator.staged else max(size, 1)):
                    out.append(self._run(self._waiting.popleft()))

    def _block_size(self) -> int:
        """
        Return how many waiting cycles from the first can run as one block.

        The ready cycles, with a readable message and a finite stamp, up to the first before
        which a waiting pass is to be applied: nothing reads or changes the estimator between
        them, so :meth:`TireEstimator.cycle_block` gives what one call per cycle would.
        """
        size = 0
        limit = self._passes[0].result.stamp if self._passes else math.inf
        for cycle in self._waiting:
            if cycle.reason or not math.isfinite(cycle.stamp) or not self._ready(cycle) \
                    or (size and limit <= cycle.stamp):
                break
            size += 1
        return size

    def _run_block(self, cycles: list, inputs: Optional[list] = None) -> list[TireCycle]:
        if inputs is None:
            inputs = [self._inputs(cycle) for cycle in cycles]
        velocities = [i[0] for i in inputs]
        steerings = [i[1] for i in inputs] if self.estimator.config.steering_joint else None
        results = self.estimator.cycle_block([cycle.stamp for cycle in cycles],
                                             [cycle.wheel_speed for cycle in cycles],
                                             velocities, steerings)
        if results is None:
            # A cycle off the common path: each runs alone and reports its own status.
            return [self._run(cycle, i) for cycle, i in zip(cycles, inputs)]
        return [_built(TireCycle, _CYCLE_NAMES, (self.name, cycle.tag, result, ''))
                for cycle, result in zip(cycles, results)]

    def _inputs(self, cycle: _Waiting) -> tuple:
        """Return the (velocity, steering) samples to run ``cycle`` with, as they are now."""
        stamp = cycle.stamp
        if cycle.reason or not math.isfinite(stamp):
            return None, None
        steering = self._at(_STEERING, stamp) if self.estimator.config.steering_joint \
            else None
        return self._at(_VELOCITY, stamp), steering

    def run_deferred(self) -> None:
        """Run the deferred cycles (runs of at least ``block_min`` as blocks), in order."""
        deferred, self._deferred = self._deferred, []
        start = 0
        while start < len(deferred):
            end = start
            while end < len(deferred) and not deferred[end].cycle.reason:
                end += 1
            if end - start >= self.block_min:
                run = deferred[start:end]
                done = self._run_block([e.cycle for e in run],
                                       [(e.velocity, e.steering) for e in run])
                for entry, cycle in zip(run, done):
                    entry.done = cycle
                start = end
            else:
                entry = deferred[start]
                entry.done = self._run(entry.cycle, (entry.velocity, entry.steering))
                start += 1

    def _apply_passes(self, every: bool = False) -> None:
        """
        Apply the waiting passes that no waiting cycle precedes (``every``: all of them).

        A pass's load, friction and offset updates use the cycles up to its stamp (their
        acceleration, their model force), so it is applied once those are complete: the
        same in stamp order and in live arrival order.
        """
        while self._passes and (every or not self._waiting
                                or self._passes[0].result.stamp <= self._waiting[0].stamp):
            if self._deferred:
                self.run_deferred()
            if self.before_apply is not None:
                self.before_apply(self)
            prepared = self._passes.popleft()
            try:
                verdict = self.estimator.apply_pass(prepared)
            except (ArithmeticError, ValueError):
                verdict = 'error'
            if verdict:
                self.mu_updates[verdict] += 1

    def flush(self) -> list[TireCycle]:
        """Complete every waiting cycle with what is known now (end of a bag, inputs stopped)."""
        self.run_deferred()
        out: list[TireCycle] = []
        while self._waiting:
            self._apply_passes()
            out.append(self._run(self._waiting.popleft()))
        self._apply_passes(every=True)
        return out

    def _at(self, name: str, stamp: float):
        """Return the sample of ``name`` to evaluate a cycle at ``stamp`` with (tag I6)."""
        before, after = self._sync.bracket(name, stamp)
        max_age = self.estimator.config.max_input_age
        before_ok = before is not None and stamp - before.stamp <= max_age
        after_ok = after is not None and after.stamp - stamp <= max_age
        if before_ok and (before.stamp == stamp or before.value.reason):
            return before.value
        if before_ok and after_ok and not after.value.reason:
            return _interpolate(before, after, stamp)
        if before_ok:
            value, interval = _extrapolate(self._sync.previous(name, before), before, stamp,
                                           max_age)
            if stamp > before.stamp:
                horizon = stamp - before.stamp
                moments = self._moments[name]
                value = _with_extrapolation(value, moments.covariance(horizon, interval),
                                            horizon, moments.correlations())
            return value
        if after_ok:
            # A fresh sample just ahead beats a stale one behind (clock jitter, a dropout).
            if after.value.reason:
                return after.value
            horizon = after.stamp - stamp
            moments = self._moments[name]
            return _with_extrapolation(after.value, moments.covariance(horizon, 0.0), horizon,
                                       moments.correlations())
        if before is not None:
            return before.value
        return None if after is None else after.value

    def _run(self, cycle: _Waiting, inputs: Optional[tuple] = None) -> TireCycle:
        if cycle.reason:
            return TireCycle(self.name, cycle.tag,
                             self.estimator.invalid(cycle.stamp, cycle.reason))
        stamp = cycle.stamp
        if inputs is None:
            velocity = self._at(_VELOCITY, stamp) if math.isfinite(stamp) else None
            steering = self._at(_STEERING, stamp) \
                if self.estimator.config.steering_joint and math.isfinite(stamp) else None
        else:
            velocity, steering = inputs
        try:
            result = self.estimator.cycle(stamp, cycle.wheel_speed, velocity, steering)
        except (ArithmeticError, ValueError) as error:
            return TireCycle(self.name, cycle.tag,
                             self.estimator.invalid(stamp, f'model error: {error}'),
                             str(error))
        return _built(TireCycle, _CYCLE_NAMES, (self.name, cycle.tag, result, ''))

    def tread(self, stamp: float, profile: TreadProfile) -> TirePass:
        """
        Invert one tread-deformation pass that left the patch at ``stamp`` [s].

        The inversion is returned at once; its filter updates are applied as soon as no
        waiting wheel-speed cycle is stamped before it (at once, unless cycles wait for their
        velocity sample), so ``result.mu_update`` is empty here and :attr:`mu_updates` counts
        what the friction filter did.
        """
        self.run_deferred()
        try:
            prepared = self.estimator.prepare_pass(stamp, profile)
        except (ArithmeticError, ValueError) as error:
            empty = TreadProfile(0.0, 0.0, 0.0, np.zeros(0))
            result = self.estimator.tread(stamp, empty)
            return TirePass(self.name, replace(result, reason=f'model error: {error}'),
                            str(error))
        self._passes.append(prepared)
        self._apply_passes()
        return TirePass(self.name, prepared.result)

    def input_age(self, name: str, stamp: float) -> float:
        """Return the age [s] of the latest ``name`` sample at ``stamp`` (inf when none)."""
        sample = self._sync.latest(name)
        if sample is None or not math.isfinite(stamp):
            return math.inf
        return stamp - sample.stamp


def _acceleration(samples: list) -> tuple[float, float]:
    """Return (a_x, a_y) [m/s^2] of velocity samples by line fits (NaN for fewer than 3)."""
    n = len(samples)
    if n < 3:
        return math.nan, math.nan
    t0 = samples[-1].stamp
    ts = [s.stamp - t0 for s in samples]
    mean_t = sum(ts) / n
    stt = sum((t - mean_t) ** 2 for t in ts)
    if not stt > 0.0:
        return math.nan, math.nan
    last = samples[-1]
    slope_x = sum((t - mean_t) * s.vx for t, s in zip(ts, samples)) / stt
    slope_y = sum((t - mean_t) * s.vy for t, s in zip(ts, samples)) / stt
    # The centripetal part r v needs no differentiation: the latest sample's, without lag.
    return slope_x - last.yaw_rate * last.vy, slope_y + last.yaw_rate * last.vx


def _blend(a: float, b: float, w: float, fallback: float) -> float:
    """
    Return ``a + w (b - a)``; where the difference of finite extremes overflows, the same.

    Overflow only: ``(1 - w) a + w b`` for a weight in [0, 1] (it cannot overflow), else
    ``fallback`` (an extrapolation beyond the float range). A NaN or infinite input gives the
    non-finite result, which the estimator refuses.
    """
    value = a + w * (b - a)
    if math.isfinite(value) or not (math.isfinite(a) and math.isfinite(b)):
        return value
    if 0.0 <= w <= 1.0:
        value = (1.0 - w) * a + w * b
        if math.isfinite(value):
            return value
    return fallback


_VELOCITY_NAMES = tuple(f.name for f in fields(VelocitySample))
_FULLY_CORRELATED = VelocitySample.correlation


def _interpolate(before: Sample, after: Sample, stamp: float):
    """Return the sample linearly interpolated at ``stamp`` [s], stamped ``stamp``."""
    w = (stamp - before.stamp) / (after.stamp - before.stamp)
    a, b = before.value, after.value
    # The fallback for a blend that overflows even in convex form (it cannot, for w in [0, 1]).
    near = a if w < 0.5 else b
    if isinstance(a, VelocitySample):
        return _built(VelocitySample, _VELOCITY_NAMES, (
            stamp, _blend(a.vx, b.vx, w, near.vx), _blend(a.vy, b.vy, w, near.vy),
            _blend(a.yaw_rate, b.yaw_rate, w, near.yaw_rate), '',
            _blend(a.ax, b.ax, w, near.ax), _blend(a.ay, b.ay, w, near.ay), None, 0.0,
            _FULLY_CORRELATED))
    return SteeringSample(stamp, _blend(a.angle, b.angle, w, near.angle))


def _extrapolate(previous: Optional[Sample], last: Sample, stamp: float,
                 max_age: float) -> tuple:
    """
    Return (``last`` extrapolated along (previous, last) to ``stamp``, the interval [s]).

    By one interval at most. The result keeps ``last``'s stamp, so its age is still checked
    against max_input_age; an unusable or missing previous sample, or one more than ``max_age``
    [s] before ``last`` (a dropout: its slope says nothing about now), leaves ``last`` as it is
    (held, interval 0.0), and so does a slope whose extrapolation overflows.
    """
    if previous is None or previous.value.reason or not stamp > last.stamp:
        return last.value, 0.0
    interval = last.stamp - previous.stamp
    if not 0.0 < interval <= max_age:
        return last.value, 0.0
    w = -min(stamp - last.stamp, interval) / interval
    a, b = previous.value, last.value
    if isinstance(b, VelocitySample):
        # The acceleration is held: it already is a slope over the recent samples.
        return VelocitySample(b.stamp, _blend(b.vx, a.vx, w, b.vx), _blend(b.vy, a.vy, w, b.vy),
                              _blend(b.yaw_rate, a.yaw_rate, w, b.yaw_rate), '', b.ax,
                              b.ay), interval
    return SteeringSample(b.stamp, _blend(b.angle, a.angle, w, b.angle)), interval


def _with_extrapolation(value, covariance: Optional[tuple], horizon: float,
                        correlation: tuple):
    """
    Return the sample ``value`` carrying ``covariance`` (packed), ``horizon`` [s] past its own.

    ``correlation`` the slope changes' lag correlations (for the transient slip's memory).

    None (the moments not known yet, the first samples) carries the horizon alone (the transient
    slip's memory of the extrapolation needs it all the same).
    """
    if isinstance(value, VelocitySample):
        return VelocitySample(value.stamp, value.vx, value.vy, value.yaw_rate, value.reason,
                              value.ax, value.ay, covariance, horizon, correlation)
    return SteeringSample(value.stamp, value.angle, value.reason,
                          0.0 if covariance is None else covariance[0], horizon, correlation)


def in_stamp_order(batches: Sequence[list[TireCycle]]) -> list[TireCycle]:
    """
    Merge the cycles of several tires, each batch in its tire's order, by stamp.

    Each tire's own order is kept (a cycle with a non-finite stamp stays where its tire had
    it); among tires, the older stamp comes first and equal stamps keep the tires' order.
    """
    batches = [batch for batch in batches if batch]
    if len(batches) < 2:
        return batches[0] if batches else []
    keyed = []
    for rank, batch in enumerate(batches):
        latest = -math.inf
        for position, cycle in enumerate(batch):
            stamp = cycle.stamp if type(cycle) is _Deferred else cycle.result.stamp
            if stamp > latest:
                latest = stamp
            # A running maximum: never decreasing along a tire's batch, so sorting on it
            # keeps that batch's order whatever its stamps (NaN compares false above).
            keyed.append((latest, rank, position, cycle))
    # (latest, rank, position) is unique, so the cycles themselves are never compared.
    keyed.sort(key=itemgetter(0, 1, 2))
    return [entry[3] for entry in keyed]


class VehicleEstimator:
    """
    The channels of several tires; shared inputs go to each, per-tire inputs to one.

    ``configs`` maps each tire's name to its config (one entry named '' for a single tire).
    ``vehicle_mass`` [kg] (0 = unknown): with two tires or more, the vehicle's load law
    (:class:`~.load_law.VehicleLoadLaw`: the loads add up to m g) learns each tire's load-law
    slope from the passes; one tire, or no mass, keeps the slope at its prior.
    """

    def __init__(self, configs: Mapping[str, EstimatorConfig],
                 vehicle_mass: float = 0.0) -> None:
        """Create one channel per tire; raise ValueError naming the tire of a bad config."""
        if not configs:
            raise ValueError('a vehicle estimator needs at least one tire')
        if not (isinstance(vehicle_mass, (int, float)) and math.isfinite(vehicle_mass)
                and vehicle_mass >= 0.0):
            raise ValueError(f'vehicle_mass must be finite and >= 0 kg, got {vehicle_mass!r}')
        self.channels: dict[str, TireChannel] = {}
        for name, config in configs.items():
            try:
                self.channels[name] = TireChannel(config, name)
            except ValueError as error:
                raise ValueError(f'tire {name!r}: {error}' if name else str(error)) from None
        self.vehicle_mass = float(vehicle_mass)
        self.load_law: Optional[VehicleLoadLaw] = None
        self._attach_load_law()
        self._deferred = False
        # Deferred cycles and finished ones behind them, in the order they are returned.
        self._outbox: deque = deque()

    @property
    def deferred(self) -> bool:
        """
        Return whether ready cycles are evaluated later, as blocks (offline re-estimation).

        Set it True and each tire's ready cycles take their inputs at once but run when
        something reads or changes that tire's estimator (a tread pass, a staged config, a
        reset, the end): up to a tread-pass interval of cycles as one block
        (:meth:`TireEstimator.cycle_block`). The outputs are those of immediate evaluation
        in the same order; the calls return them when they have run, so a call may return
        cycles completed by earlier ones. For a live node, which must publish each cycle at
        once, it stays False.
        """
        return self._deferred

    @deferred.setter
    def deferred(self, value: bool) -> None:
        if not value:
            for channel in self.channels.values():
                channel.run_deferred()
        self._deferred = bool(value)
        for channel in self.channels.values():
            channel.defer = self._deferred
            channel.before_apply = self._before_apply if self._deferred else None

    def _before_apply(self, applying: TireChannel) -> None:
        """
        Run the other tires' deferred cycles that a pass about to be applied could change.

        A pass changes other tires only through the vehicle's load law, whose rounds hold
        from their stamp plus one period on (:class:`~.load_law.LawSchedule`): deferred
        cycles stamped before the earliest such start are unaffected, later ones run first.
        """
        law = self.load_law
        if law is None:
            return
        start = law._next_round + law.period
        for channel in self.channels.values():
            if channel is not applying and channel._deferred \
                    and not channel._deferred[-1].stamp < start:
                channel.run_deferred()

    def held_tags(self) -> list:
        """Return the tags of the cycles completed but not yet returned (deferred ones)."""
        return [entry.cycle.tag if type(entry) is _Deferred else entry.tag
                for entry in self._outbox]

    def _release(self, cycles: list) -> list[TireCycle]:
        """Return the finished cycles in order; deferred ones wait until they have run."""
        if not self._deferred and not self._outbox:
            return cycles
        box = self._outbox
        box.extend(cycles)
        out = []
        while box:
            head = box[0]
            if type(head) is _Deferred:
                if head.done is None:
                    break
                head = head.done
            out.append(head)
            box.popleft()
        return out

    def _law_innovation(self, stamp: float, innovation: float, variance: float,
                        gated: bool) -> None:
        """Hand a load-law round to every tire's innovation observer (kind ``'law'``)."""
        for channel in self.channels.values():
            observer = channel.estimator.innovation_observer
            if observer is not None:
                observer('law', stamp, innovation, variance, gated)

    def _attach_load_law(self) -> None:
        """Create the vehicle's load law and let each tire's passes feed it (mass and tires)."""
        for channel in self.channels.values():
            channel.estimator.load_listener = None
        self.load_law = None
        if self.vehicle_mass <= 0.0 or len(self.channels) < 2:
            return
        first = next(iter(self.channels.values())).config
        law = VehicleLoadLaw(self.tires, [ch.config.normal_load for ch in self.channels.values()],
                             self.vehicle_mass, prior_std=first.load_law_exponent_std,
                             tire_std=first.load_law_tire_std,
                             thetas=[ch.config.load_law_exponent
                                     for ch in self.channels.values()])
        self.load_law = law
        law.innovation_observer = self._law_innovation
        for name, channel in self.channels.items():
            estimator = channel.estimator
            law.schedules[name] = estimator.law_schedule

            def listener(measurement, _name=name, _estimator=estimator):
                if _estimator.law_schedule is not law.schedules[_name]:
                    # The tire's load filter restarted (a load parameter changed): so does
                    # its part of the law.
                    law.schedules[_name] = _estimator.law_schedule
                law.observe(_name, measurement, _estimator.acceleration_at)
            estimator.load_listener = listener

    @classmethod
    def from_parameters(cls, values: Mapping[str, Any], tires: Sequence[str] = (),
                        vehicle_mass: float = 0.0) -> VehicleEstimator:
        """Return the estimator of ``tires`` configured from flat ROS parameter ``values``."""
        configs = {}
        for tire, own in tire_parameters(values, tires).items():
            try:
                configs[tire] = EstimatorConfig.from_parameters(own)
            except (TypeError, ValueError) as error:
                raise ValueError(f'tire {tire!r}: {error}' if tire else str(error)) from None
        return cls(configs, vehicle_mass)

    @property
    def tires(self) -> tuple[str, ...]:
        """Return the tire names in configuration order."""
        return tuple(self.channels)

    def velocity(self, sample: VelocitySample) -> list[TireCycle]:
        """
        Give the body velocity to every tire; return the cycles it completed.

        In stamp order across the tires (see :func:`in_stamp_order`): one velocity sample
        can complete some ten cycles of each tire, and the oldest of them have waited longest.
        """
        return self._release(in_stamp_order([channel.velocity(sample)
                                             for channel in self.channels.values()]))

    def steering(self, tire: str, sample: SteeringSample) -> list[TireCycle]:
        """Give ``tire`` its road-wheel angle; return the cycles it completed."""
        return self._release(self.channels[tire].steering(sample))

    def steering_message(self, samples: Sequence[tuple[str, SteeringSample]]) -> list[TireCycle]:
        """Give each (tire, angle) of one steering message; return the cycles, in stamp order."""
        return self._release(in_stamp_order([self.channels[tire].steering(sample)
                                             for tire, sample in samples]))

    def wheel_speed(self, tire: str, tag: Any, stamp: float, wheel_speed: float,
                    reason: str = '') -> list[TireCycle]:
        """Run one cycle of ``tire`` (see :meth:`TireChannel.wheel_speed`)."""
        return self._release(self.channels[tire].wheel_speed(tag, stamp, wheel_speed, reason))

    def tread(self, tire: str, stamp: float, profile: TreadProfile) -> TirePass:
        """Invert one tread pass of ``tire``."""
        return self.channels[tire].tread(stamp, profile)

    def flush(self) -> list[TireCycle]:
        """Complete every waiting cycle of every tire; return them in stamp order."""
        return self._release(in_stamp_order([channel.flush()
                                             for channel in self.channels.values()]))

    def reset(self) -> None:
        """Return every tire's load and friction filters, and the load law, to their priors."""
        for channel in self.channels.values():
            channel.run_deferred()
        for channel in self.channels.values():
            channel.reset()
        if self.load_law is not None:
            self.load_law.reset()
