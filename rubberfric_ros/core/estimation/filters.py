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
Recursive estimators of slowly varying tire quantities from the tread passes (tags I2, I4).

:class:`LevelFilter` is the scalar Kalman filter (Kalman 1960) of a random-walk level, used for
the friction level: predict ``P += q dt``, update with a measurement ``z`` of variance
``R = r_meas + r_model``: ``K = P / (P + R)``, ``x += K (z - x)``, ``P = (1 - K) P``. An
innovation test ``(z - x)^2 / (P + R) > gate^2`` rejects a measurement; a run of
``reinit_count`` rejected measurements that agree with each other re-initialises the level to
their weighted mean (a real step, such as a wet patch, rather than an outlier); the first
measurement after the prior is never gated. The reported
variance adds ``r_model`` to ``P``: the model error of a measurement is largely a bias shared by
successive passes, which averaging does not remove.

:class:`LoadFilter` is a Kalman filter of the normal load from each pass's contact length,
``Fz = c0 + c1 a_x + c2 a_y``: a static part with a memory of ``tau`` and the load transfer of
the body acceleration, learned from the passes, so a transfer shows between passes; it has the
same kind of innovation gate and re-initialisation.

Both keep the stamps [s] of their updates and answer for any stamp, so a cycle stamped before a
pass that has already been applied still sees the state that held at its own stamp.
After each update both hold what it saw: ``last_innovation`` (z minus the prediction),
``last_innovation_variance`` (the variance the filter expected of it, the one its gate tests)
and ``last_gated`` (whether the gate rejected it); NaN and False when there was no prediction
(the load filter's first pass).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, replace
import enum
import math
from typing import Optional

__all__ = ['LevelFilter', 'LevelState', 'BiasedLevelFilter', 'BiasedLevelState', 'Verdict',
           'FallingLevelFilter', 'FallingLevelState',
           'LoadFilter', 'LoadState', 'GainFilter',
           'agreeing_mean', 'run_mean', 'contact_length_load', 'load_contact_length', 'load_slope']

# Snapshots kept per filter (a cycle waits a few ms for its inputs; passes come every ~0.1 s).
_HISTORY = 16


class Verdict(enum.Enum):
    """What an update did with its measurement."""

    ACCEPTED = 'accepted'
    REJECTED = 'rejected'
    REINITIALISED = 'reinitialised'


@dataclass(frozen=True)
class LevelState:
    """
    The level filter after an update at ``stamp`` [s].

    ``value`` and ``variance`` are x and P (without the model-error floor); ``updates`` counts
    accepted measurements since the prior; ``run`` holds the rejected (z, R) of the current run.
    """

    stamp: float
    value: float
    variance: float
    updates: int = 0
    run: tuple = ()


class _StampedHistory:
    """The states of a level filter after each update, oldest first (``self._history``)."""

    @property
    def state(self):
        """Return the state after the latest update."""
        return self._history[-1]

    def _state_at(self, stamp: float):
        # The latest state at or before ``stamp``; the prior for an earlier stamp.
        for state in reversed(self._history):
            if state.stamp <= stamp:
                return state
        return self._history[0]


def _check_level_arguments(reinit_count: int, /, **non_negative: float) -> None:
    """
    Refuse what no level filter can run with: ValueError naming the argument.

    ``non_negative``: name -> value, each finite and >= 0, ``prior_variance`` among them (> 0).
    """
    for name, value in non_negative.items():
        if not (math.isfinite(value) and value >= 0.0):
            raise ValueError(f'{name} must be finite and >= 0, got {value!r}')
    prior_variance = non_negative['prior_variance']
    if not prior_variance > 0.0:
        raise ValueError(f'prior_variance must be > 0, got {prior_variance!r}')
    if not (isinstance(reinit_count, int) and reinit_count >= 1):
        raise ValueError(f'reinit_count must be an integer >= 1, got {reinit_count!r}')


class LevelFilter(_StampedHistory):
    """
    Scalar Kalman filter of a random-walk level with an innovation gate (tag I4).

    ``prior`` and ``prior_variance`` the level before any measurement; ``process_noise`` q
    [unit^2/s]; ``model_variance`` r_model [unit^2], added to every measurement variance and
    to the reported variance; ``gate`` in standard deviations of the innovation; a run of
    ``reinit_count`` rejected, mutually consistent measurements re-initialises the level. The
    variance never grows beyond the prior's: with no measurement for long, the filter knows as
    much as the prior, not less.
    """

    def __init__(self, prior: float, prior_variance: float, process_noise: float,
                 model_variance: float, gate: float, reinit_count: int) -> None:
        """Create the filter at its prior."""
        _check_level_arguments(reinit_count, prior_variance=prior_variance,
                               process_noise=process_noise, model_variance=model_variance,
                               gate=gate)
        self.prior = float(prior)
        self.prior_variance = float(prior_variance)
        self.process_noise = float(process_noise)
        self.model_variance = float(model_variance)
        self.gate = float(gate)
        self.reinit_count = reinit_count
        self.reset()

    def reset(self) -> None:
        """Return to the prior; forget every update."""
        self._history: deque = deque([LevelState(-math.inf, self.prior, self.prior_variance)],
                                     maxlen=_HISTORY)
        _no_innovation(self)

    def _predicted(self, state: LevelState, stamp: float) -> float:
        if state.variance >= self.prior_variance:
            return state.variance
        dt = max(0.0, stamp - state.stamp) if math.isfinite(state.stamp) else 0.0
        return min(self.prior_variance, state.variance + self.process_noise * dt)

    def at(self, stamp: float) -> tuple[float, float]:
        """
        Return (level, reported variance) at ``stamp`` [s].

        The state of the latest update stamped at or before ``stamp``, predicted to it; the
        variance includes the model-error floor and a pending run's offset (:func:`_unresolved`).
        """
        state = self._state_at(stamp)
        return state.value, self._predicted(state, stamp) + self.model_variance \
            + _STEP_SHARE * _unresolved(state) ** 2

    def predict(self, stamp: float) -> None:
        """Advance to ``stamp`` [s] without a measurement: the variance grows (no update)."""
        state = self.state
        if stamp > state.stamp:
            self._history.append(replace(state, stamp=stamp,
                                         variance=self._predicted(state, stamp)))

    def update(self, stamp: float, z: float, variance: float) -> Verdict:
        """
        Take measurement ``z`` of variance ``variance`` (before the model floor) at ``stamp``.

        A stamp earlier than the latest update's is applied at the latest update's time (the
        history is not rewritten).
        """
        state = self.state
        stamp = max(stamp, state.stamp)
        p = self._predicted(state, stamp)
        r = max(0.0, variance) + self.model_variance
        innovation = z - state.value
        s = p + r
        # The gate guards an estimate made of measurements; the prior is none, and a first
        # measurement far from it says the prior was wrong, not that the measurement is.
        _record(self, innovation, s, state.updates > 0 and innovation * innovation
                > self.gate * self.gate * s)
        if self.last_gated:
            run = self._consistent_run(state.run + ((z, r),))
            if len(run) >= self.reinit_count:
                weights = [1.0 / max(ri, 1e-300) for _, ri in run]
                total = sum(weights)
                value = sum(w * zi for w, (zi, _) in zip(weights, run)) / total
                self._history.append(LevelState(stamp, value, min(1.0 / total,
                                                                  self.prior_variance),
                                                state.updates + 1))
                return Verdict.REINITIALISED
            self._history.append(replace(state, stamp=stamp, variance=p, run=run))
            return Verdict.REJECTED
        gain = p / s
        self._history.append(LevelState(stamp, state.value + gain * innovation,
                                        (1.0 - gain) * p, state.updates + 1))
        return Verdict.ACCEPTED

    def _consistent_run(self, run: tuple) -> tuple:
        return _consistent_run(run, self.gate)


def _no_innovation(filter_) -> None:
    filter_.last_innovation = math.nan
    filter_.last_innovation_variance = math.nan
    filter_.last_gated = False


def _record(filter_, innovation: float, variance: float, gated: bool) -> None:
    # What the latest update saw, for consistency checks (normalised innovation squared
    # nu^2 / S, chi-square with one degree of freedom for a consistent filter).
    filter_.last_innovation = innovation
    filter_.last_innovation_variance = variance
    filter_.last_gated = bool(gated)


def _consistent_run(run: tuple, gate: float) -> tuple:
    """
    Drop the oldest (z, r, ...) until every one lies within ``gate`` sigma of the run's mean.

    Entries may carry more after z and r (what the caller needs to re-initialise from them).
    """
    while len(run) > 1:
        weights = [1.0 / max(entry[1], 1e-300) for entry in run]
        mean = sum(w * entry[0] for w, entry in zip(weights, run)) / sum(weights)
        if all((entry[0] - mean) ** 2 <= gate * gate * entry[1] for entry in run):
            break
        run = run[1:]
    return run


def agreeing_mean(pending: list, gate: float, bounds: tuple) -> Optional[float]:
    """
    Return the weighted mean of a run of gated (x, variance) if they agree, else None.

    What re-initialises a one-value learned state after a run of rejected measurements: a real
    change (a new payload, a new tire) if their spread is within ``gate`` sigma on average and
    the mean within ``bounds``.
    """
    weights = [1.0 / v if v > 0.0 else 1e300 for _, v in pending]
    mean = sum(w * x for w, (x, _) in zip(weights, pending)) / sum(weights)
    spread = sum((x - mean) ** 2 / max(v, 1e-300) for x, v in pending)
    if spread > gate * gate * len(pending) or not bounds[0] <= mean <= bounds[1]:
        return None
    return mean


def run_mean(pending: list, entry: tuple, count: int, gate: float,
             bounds: tuple) -> tuple[list, Optional[float]]:
    """
    Add a gated (x, variance) to the run; return (the run kept, the mean to re-initialise to).

    The mean is None until ``count`` measurements are in the run, and when they do not agree
    (:func:`agreeing_mean`); once ``count`` are in, the run starts again either way.
    """
    pending.append(entry)
    if len(pending) < count:
        return pending, None
    return [], agreeing_mean(pending, gate, bounds)


def contact_length_load(length: float, stiffness: float, radius: float) -> float:
    """
    Return the normal load Fz [N] of contact length ``length`` [m] (tag I2).

    Flat-patch chord (Pacejka, Tire and Vehicle Dynamics, 3rd ed., contact-length relations):
    ``delta = R0 - sqrt(R0^2 - (l/2)^2)``, ``Fz = k_z delta``; ``stiffness`` k_z [N/m],
    ``radius`` R0 [m]. A chord longer than the diameter is refused (ValueError).
    """
    half = 0.5 * length
    if not (0.0 < half < radius):
        raise ValueError(f'contact length {length!r} m must be in (0, 2 R0 = {2 * radius:g} m)')
    # R0 - sqrt(R0^2 - h^2) = h^2 / (R0 + sqrt(R0^2 - h^2)), without cancellation.
    return stiffness * half * half / (radius + math.sqrt(radius * radius - half * half))


def load_slope(length: float, stiffness: float, radius: float) -> float:
    """Return dFz/dl = k_z (l/4) / sqrt(R0^2 - (l/2)^2) [N/m] at ``length`` [m] (tag I2)."""
    half = 0.5 * length
    return stiffness * 0.5 * half / math.sqrt(radius * radius - half * half)


def load_contact_length(load: float, stiffness: float, radius: float) -> float:
    """Return the contact length [m] of load ``load`` [N]: l = 2 sqrt(delta (2 R0 - delta))."""
    delta = min(max(load / stiffness, 0.0), radius)
    return 2.0 * math.sqrt(delta * (2.0 * radius - delta))


@dataclass(frozen=True)
class LoadState:
    """
    The load filter after the latest pass it took, at ``stamp`` [s] (a rejected pass keeps it).

    ``coefficients`` (c0 [N], c1, c2 [N s^2/m]) of Fz = c0 + c1 a_x + c2 a_y and their
    ``covariance``; ``variance`` the measurement variance of the latest accepted pass [N^2];
    ``passes`` the passes since the filter (re)started; ``verdict`` what the latest pass did;
    ``run`` the rejected passes since the latest accepted one, as (static load [N], gate
    variance [N^2]).
    """

    stamp: float
    coefficients: tuple
    covariance: tuple
    variance: float
    passes: int
    verdict: Verdict = Verdict.ACCEPTED
    run: tuple = ()


class LoadFilter:
    """
    Kalman filter of the normal load from one measurement per tread pass (tags I2, I4, I5).

    The load is a static part plus the quasi-static load transfer of the body acceleration
    (Gillespie, Fundamentals of Vehicle Dynamics, ch. 2: a longitudinal and a lateral
    transfer proportional to a_x and a_y): ``Fz = c0 + c1 a_x + c2 a_y``. The coefficients
    depend on mass, centre-of-gravity height, wheelbase, track and roll-stiffness share, none
    of which the estimator is told, so they are the filter's state, learned from the passes:
    a measurement z of variance R at accelerations phi = (1, a_x, a_y) updates them by the
    Kalman equations. Between passes the load follows the acceleration of every cycle, so a
    load transfer shows at once instead of at the next pass.

    Process noise: c0 is a random walk whose variance grows by R per ``time_constant`` tau [s]
    (so tau is the memory of the static part), c1, c2 drift slowly (a change of payload).
    ``relative_error`` [-] is the relative standard deviation of a pass's load beyond its
    measurement noise (the quasi-static law: a load transfer that lags, the chord), in the
    innovation gate and the NIS; ``calibration_error`` [-] (default: ``relative_error``) that
    of the one-point calibration the measured loads all share, added to the reported variance.
    A bias shared by every pass does not show in the innovations, and the pass-to-pass error
    the filter averages away is not in its estimate, so each goes where it acts. Without
    accelerations (phi = (1, 0, 0)) this is a scalar Kalman filter of a random-walk load.

    Innovation gate, as the friction level's (I4): a pass whose innovation exceeds ``gate``
    standard deviations (of the prediction, the pass and the load law's relative error
    together) is rejected and leaves the coefficients as they were; ``reinit_count`` rejected
    passes in a row that agree with each other re-initialise the static part c0 to their
    weighted mean (c1, c2 kept): a corrupt contact length is one pass, a real change of load
    (payload) persists. The first pass is never gated; it is the Kalman update of a static
    part not known at all (:meth:`_first`).
    """

    # Prior standard deviation of c1, c2 [N s^2/m]: a car's m h / (2 L) is about 150.
    COEFFICIENT_PRIOR_STD = 300.0
    # Random walk of c1, c2 [(N s^2/m)^2 / s]: a few N s^2/m per minute.
    COEFFICIENT_DRIFT = 1.0

    def __init__(self, time_constant: float, relative_error: float, gate: float = math.inf,
                 reinit_count: int = 2, prior_coefficients: tuple = (0.0, 0.0),
                 calibration_error: Optional[float] = None) -> None:
        """
        Create an empty filter (no load known); ``gate`` inf: no pass is rejected.

        ``prior_coefficients`` (c1, c2) [N s^2/m] the prior mean of the load transfer (0, 0:
        none known), with the standard deviation ``COEFFICIENT_PRIOR_STD``.
        """
        if not (math.isfinite(time_constant) and time_constant > 0.0):
            raise ValueError(f'time_constant must be finite and > 0 s, got {time_constant!r}')
        if not (math.isfinite(relative_error) and relative_error >= 0.0):
            raise ValueError(f'relative_error must be finite and >= 0, got {relative_error!r}')
        if not gate > 0.0:
            raise ValueError(f'gate must be > 0 (inf: none), got {gate!r}')
        if not (isinstance(reinit_count, int) and reinit_count >= 1):
            raise ValueError(f'reinit_count must be an integer >= 1, got {reinit_count!r}')
        self.time_constant = float(time_constant)
        self.relative_error = float(relative_error)
        calibration_error = relative_error if calibration_error is None else calibration_error
        if not (math.isfinite(calibration_error) and calibration_error >= 0.0):
            raise ValueError('calibration_error must be finite and >= 0, got '
                             f'{calibration_error!r}')
        self.calibration_error = float(calibration_error)
        self.gate = float(gate)
        self.reinit_count = reinit_count
        self.prior_coefficients = (float(prior_coefficients[0]), float(prior_coefficients[1]))
        self.reset()

    def reset(self) -> None:
        """Forget every pass."""
        self._history: deque = deque(maxlen=_HISTORY)
        _no_innovation(self)

    @property
    def state(self) -> Optional[LoadState]:
        """Return the state after the latest pass (None before the first)."""
        return self._history[-1] if self._history else None

    def _predicted(self, state: LoadState, stamp: float) -> list:
        dt = max(0.0, stamp - state.stamp)
        p = [list(row) for row in state.covariance]
        p[0][0] += state.variance / self.time_constant * dt
        p[1][1] += self.COEFFICIENT_DRIFT * dt
        p[2][2] += self.COEFFICIENT_DRIFT * dt
        return p

    def update(self, stamp: float, z: float, variance: float,
               acceleration: tuple = (0.0, 0.0)) -> LoadState:
        """
        Take the load ``z`` [N] of variance ``variance`` [N^2] measured by the pass at ``stamp``.

        ``acceleration`` (a_x, a_y) [m/s^2] is the body acceleration at the pass. A pass at the
        latest pass's stamp is an update with no time between (two passes of one stamp, say a
        re-sent message, are two measurements, not a restart); a pass earlier than the latest
        (a time jump back: a bag replayed from the start) restarts the filter from it. The
        returned state's ``verdict`` says whether the pass was accepted, rejected by the gate
        or re-initialised c0.
        """
        phi = (1.0, float(acceleration[0]), float(acceleration[1]))
        state = self.state
        r = max(float(variance), 1e-12 * z * z, 1e-300)
        if state is None or stamp < state.stamp:
            # No prediction to compare the pass with: no innovation.
            _no_innovation(self)
            new = self._first(stamp, z, r, phi)
        else:
            p = self._predicted(state, stamp)
            ph = [sum(p[i][j] * phi[j] for j in range(3)) for i in range(3)]
            s = sum(phi[i] * ph[i] for i in range(3)) + r
            gain = [v / s for v in ph]
            predicted = sum(c * f for c, f in zip(state.coefficients, phi))
            innovation = z - predicted
            law = (self.relative_error * predicted) ** 2
            _record(self, innovation, s + law,
                    innovation * innovation > self.gate * self.gate * (s + law))
            if self.last_gated:
                new = self._gated(state, stamp, p, z - (predicted - state.coefficients[0]),
                                  r, law)
                self._history.append(new)
                return new
            c = tuple(ci + gi * innovation for ci, gi in zip(state.coefficients, gain))
            # Joseph-free form is fine here: P - K (P phi)^T, symmetrised.
            new_p = [[p[i][j] - gain[i] * ph[j] for j in range(3)] for i in range(3)]
            covariance = tuple(tuple(0.5 * (new_p[i][j] + new_p[j][i]) for j in range(3))
                               for i in range(3))
            new = LoadState(stamp, c, covariance, r, state.passes + 1)
        self._history.append(new)
        return new

    def _first(self, stamp: float, z: float, r: float, phi: tuple) -> LoadState:
        """
        Return the state after the first pass: the Kalman update of a diffuse static part.

        Before any pass c0 is unknown (infinite variance) and (c1, c2) have their prior
        (``prior_coefficients``, ``COEFFICIENT_PRIOR_STD``). One measurement z = c0 + c1 a_x +
        c2 a_y + noise then gives c0 = z - c1 a_x - c2 a_y, with var(c0) = r + a_x^2 P11 +
        a_y^2 P22 and cov(c0, c_k) = -a_k P_kk: a first pass taken while braking is a load that
        includes the transfer, and the static part knows it does not know how much.
        """
        prior = self.COEFFICIENT_PRIOR_STD ** 2
        c1, c2 = self.prior_coefficients
        _, ax, ay = phi
        c = (z - c1 * ax - c2 * ay, c1, c2)
        covariance = ((r + prior * (ax * ax + ay * ay), -prior * ax, -prior * ay),
                      (-prior * ax, prior, 0.0), (-prior * ay, 0.0, prior))
        return LoadState(stamp, c, covariance, r, 1)

    def _gated(self, state: LoadState, stamp: float, p: list, static: float, r: float,
               law: float) -> LoadState:
        """
        Return the state after a pass rejected by the gate.

        ``static`` [N] is its load less the transfer terms, ``r`` its variance and ``law`` the
        load law's [N^2].
        """
        run = _consistent_run(state.run + ((static, r + law),), self.gate)
        if len(run) < self.reinit_count:
            # The state keeps its stamp: a rejected pass does not make the load any younger
            # (max_tread_age), and the prediction from the old stamp is the same.
            return replace(state, verdict=Verdict.REJECTED, run=run)
        weights = [1.0 / max(r, 1e-300) for _, r in run]
        total = sum(weights)
        c0 = sum(w * z for w, (z, _) in zip(weights, run)) / total
        _, c1, c2 = state.coefficients
        covariance = ((1.0 / total, 0.0, 0.0), (0.0, p[1][1], p[1][2]), (0.0, p[2][1], p[2][2]))
        return LoadState(stamp, (c0, c1, c2), covariance, r, state.passes + 1,
                         Verdict.REINITIALISED)

    def at(self, stamp: float,
           acceleration: tuple = (0.0, 0.0)) -> Optional[tuple[float, float, float]]:
        """
        Return (Fz [N], variance [N^2], age [s]) at ``stamp`` [s], or None before any pass.

        The coefficients of the latest pass at or before ``stamp`` (the first one if all are
        later) at the body ``acceleration`` (a_x, a_y) [m/s^2] of that stamp; the variance is
        phi^T P phi with P predicted to the stamp, and the calibration's relative error on top.
        """
        history = self._history
        if not history:
            return None
        state = history[-1]
        if state.stamp > stamp:
            state = history[0]
            for candidate in reversed(history):
                if candidate.stamp <= stamp:
                    state = candidate
                    break
        ax, ay = acceleration
        c0, c1, c2 = state.coefficients
        value = c0 + c1 * ax + c2 * ay
        # phi^T P phi written out (this runs every cycle), P predicted by _predicted's rule.
        (p00, p01, p02), (_, p11, p12), (_, _, p22) = state.covariance
        dt = max(0.0, stamp - state.stamp)
        p00 += state.variance / self.time_constant * dt
        drift = self.COEFFICIENT_DRIFT * dt
        variance = p00 + (p11 + drift) * ax * ax + (p22 + drift) * ay * ay \
            + 2.0 * (p01 * ax + p02 * ay + p12 * ax * ay)
        variance += (self.calibration_error * value) ** 2
        return value, variance, stamp - state.stamp


class OffsetFilter:
    """
    Kalman filter of a constant-ish 2-D offset b (a random walk) seen through a Jacobian (I10).

    Used for an offset of the wheel-centre velocity (v_long, v_lat) [m/s]: a bias of the body
    velocity sensor, or of the yaw rate times the wheel's lever. A tread pass measures the
    tire's force directly (the integral of its stress profile); its difference e [N] from the
    brush model's force is, to first order, ``J (b_true - b)`` with J = dF/db [N s/m], so the
    Kalman update with measurement noise ``variance`` [N^2] on each force component moves b.
    ``prior_std`` [m/s] (0: the filter stays at 0), ``walk`` [m/s/sqrt(s)]; an innovation
    whose squared Mahalanobis length exceeds ``gate`` (chi^2 with 2 degrees of freedom) is
    rejected.
    """

    def __init__(self, prior_std: float, walk: float, gate: float = 13.8) -> None:
        """Create the filter at b = 0 with the prior covariance."""
        for name, value in (('prior_std', prior_std), ('walk', walk), ('gate', gate)):
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f'{name} must be finite and >= 0, got {value!r}')
        self.prior_variance = float(prior_std) ** 2
        self.walk_variance = float(walk) ** 2
        self.gate = float(gate)
        self.reset()

    def reset(self) -> None:
        """Return to b = 0 and the prior covariance."""
        self.value = (0.0, 0.0)
        self.covariance = ((self.prior_variance, 0.0), (0.0, self.prior_variance))
        self.stamp = -math.inf
        self._history: deque = deque([(-math.inf, self.value)], maxlen=_HISTORY)
        self._covariances: deque = deque([(-math.inf, self.covariance)], maxlen=_HISTORY)

    def covariance_at(self, stamp: float) -> tuple:
        """
        Return b's covariance (P_ll, P_tt, P_lt) [m^2/s^2] at ``stamp`` [s].

        That of the latest accepted update at or before it, grown by the random walk since
        (a rejected update only grows it alike), never beyond the prior.
        """
        for kept, ((p00, p01), (_, p11)) in reversed(self._covariances):
            if kept <= stamp:
                grow = self.walk_variance * (stamp - kept) if math.isfinite(kept) \
                    and math.isfinite(stamp) else 0.0
                return (min(p00 + grow, self.prior_variance),
                        min(p11 + grow, self.prior_variance), p01)
        ((p00, p01), (_, p11)) = self._covariances[0][1]
        return p00, p11, p01

    def at(self, stamp: float) -> tuple:
        """Return b of the latest update at or before ``stamp`` [s] (the prior's before any)."""
        history = self._history
        if history[-1][0] <= stamp:
            return history[-1][1]
        for kept, value in reversed(history):
            if kept <= stamp:
                return value
        return history[0][1]

    @property
    def enabled(self) -> bool:
        """Return whether an offset is estimated at all (a prior variance above 0)."""
        return self.prior_variance > 0.0

    def update(self, stamp: float, innovation: tuple, jacobian: tuple,
               variance: float) -> bool:
        """
        Take the force innovation ``innovation`` (e_x, e_y) [N] with ``jacobian`` 2 x 2 [N s/m].

        Return whether it was accepted (otherwise only the covariance grows).
        """
        if not self.enabled:
            return False
        dt = max(0.0, stamp - self.stamp) if math.isfinite(self.stamp) else 0.0
        grow = self.walk_variance * dt
        (p00, p01), (_, p11) = self.covariance
        p00 = min(p00 + grow, self.prior_variance)
        p11 = min(p11 + grow, self.prior_variance)
        self.stamp = max(self.stamp, stamp)
        (j00, j01), (j10, j11) = jacobian
        # P J^T, then S = J P J^T + R.
        a00, a01 = p00 * j00 + p01 * j01, p00 * j10 + p01 * j11
        a10, a11 = p01 * j00 + p11 * j01, p01 * j10 + p11 * j11
        s00 = j00 * a00 + j01 * a10 + variance
        s01 = j00 * a01 + j01 * a11
        s11 = j10 * a01 + j11 * a11 + variance
        det = s00 * s11 - s01 * s01
        e0, e1 = innovation
        if not (det > 0.0 and math.isfinite(det) and math.isfinite(e0) and math.isfinite(e1)):
            self.covariance = ((p00, p01), (p01, p11))
            return False
        i00, i01, i11 = s11 / det, -s01 / det, s00 / det
        if e0 * (i00 * e0 + i01 * e1) + e1 * (i01 * e0 + i11 * e1) > self.gate:
            self.covariance = ((p00, p01), (p01, p11))
            return False
        # K = P J^T S^-1.
        k00, k01 = a00 * i00 + a01 * i01, a00 * i01 + a01 * i11
        k10, k11 = a10 * i00 + a11 * i01, a10 * i01 + a11 * i11
        self.value = (self.value[0] + k00 * e0 + k01 * e1, self.value[1] + k10 * e0 + k11 * e1)
        self._history.append((self.stamp, self.value))
        # P - K J P, symmetrised.
        kj00, kj01 = k00 * j00 + k01 * j10, k00 * j01 + k01 * j11
        kj10, kj11 = k10 * j00 + k11 * j10, k10 * j01 + k11 * j11
        n00 = p00 - (kj00 * p00 + kj01 * p01)
        n01 = p01 - (kj00 * p01 + kj01 * p11)
        n10 = p01 - (kj10 * p00 + kj11 * p01)
        n11 = p11 - (kj10 * p01 + kj11 * p11)
        off = 0.5 * (n01 + n10)
        self.covariance = ((n00, off), (off, n11))
        self._covariances.append((self.stamp, self.covariance))
        return True


@dataclass(frozen=True)
class BiasedLevelState:
    """
    The biased level filter after an update at ``stamp`` [s].

    ``value`` (mu, beta) and ``covariance`` 2 x 2 of the level and the shared bias per unit
    leverage (beta = b mu, in units of the level); ``updates`` and ``run`` as in
    :class:`LevelState`.
    """

    stamp: float
    value: tuple
    covariance: tuple
    updates: int = 0
    run: tuple = ()
    leverage: float = 0.0
    noise_variance: float = math.nan


class BiasedLevelFilter(_StampedHistory):
    """
    Kalman filter of a random-walk level mu and a bias beta shared by its measurements.

    A tread pass measures the friction where its patch slides through the pressure model there;
    an error of that model (the pressure shape, which a user does not know, and the sensor's
    gain) is a relative bias b of every pass, larger where the pass's sliding zone lies where
    the pressure is small: ``z = mu + L beta + noise``, L the pass's pressure leverage
    (:class:`~.tread.ProfileResult`) and ``beta = b mu`` the bias in units of the level (linear
    in the state, so the filter is an ordinary Kalman filter and stays consistent; an extended
    filter of (mu, b) learns b from its own changes of linearisation point). beta is a state
    with prior standard deviation ``bias_std`` times the prior level and a slow random walk
    ``bias_walk`` [1/sqrt(s)] (relative), not noise added to every pass: averaging passes does
    not remove a shared bias, and the reported variance of mu is its marginal variance, which
    keeps what beta leaves unknown (where L hardly varies, about ``(L std(beta))^2``) and
    shrinks where passes of different leverage tell beta apart.

    With ``learn_bias`` False beta is a consider parameter: beta keeps its prior, and the level
    is a recursive weighted mean of the passes whose weights allow each pass its share of the
    bias (gain ``K = P_w / (P_w + r + (L std(beta))^2)``: a pass whose sliding zone lies where
    the pressure is small weighs less), while the reported variance is the exact one of that
    estimate with one bias shared by all the passes, not one per pass: the noise part
    ``P_n = (1 - K)^2 P_n + K^2 r`` (plus the level's random walk) and the bias at the
    estimate's own leverage, ``L_eff = (1 - K) L_eff + K L``: ``P_n + (L_eff std(beta))^2``.
    That is what the estimator uses: learning beta from the spread of leverage (or weighing
    passes by their correlated errors, as a Schmidt consider filter does) extrapolates the
    passes to zero leverage, and where the leverage goes with the sliding speed (a longer
    sliding zone slides faster) that extrapolation takes the speed dependence of the friction
    for a pressure bias.

    The gate, the run of rejected measurements that re-initialises mu and the bound of mu's
    variance by its prior are those of :class:`LevelFilter`; a re-initialisation (a road step)
    keeps b, the relative bias of the sensor, so beta and its variance scale with the level.
    """

    def __init__(self, prior: float, prior_variance: float, process_noise: float,
                 bias_std: float, bias_walk: float, gate: float, reinit_count: int,
                 learn_bias: bool = True) -> None:
        """Create the filter at its prior (beta = 0); ``learn_bias`` False: a consider state."""
        _check_level_arguments(reinit_count, prior_variance=prior_variance,
                               process_noise=process_noise, bias_std=bias_std,
                               bias_walk=bias_walk, gate=gate)
        self.prior = float(prior)
        self.prior_variance = float(prior_variance)
        self.process_noise = float(process_noise)
        self.bias_std = float(bias_std)
        self.bias_walk = float(bias_walk) ** 2
        self.gate = float(gate)
        self.reinit_count = reinit_count
        self.learn_bias = bool(learn_bias)
        self.reset()

    def reset(self) -> None:
        """Return to the prior; forget every update."""
        beta = (self.bias_std * self.prior) ** 2
        self._history: deque = deque([BiasedLevelState(
            -math.inf, (self.prior, 0.0), ((self.prior_variance, 0.0), (0.0, beta)))],
            maxlen=_HISTORY)
        _no_innovation(self)

    def _predicted(self, state: BiasedLevelState, stamp: float) -> tuple:
        (p00, p01), (_, p11) = state.covariance
        dt = max(0.0, stamp - state.stamp) if math.isfinite(state.stamp) else 0.0
        if dt > 0.0:
            if p00 < self.prior_variance and self.process_noise > 0.0:
                p00 = min(self.prior_variance, p00 + self.process_noise * dt)
            ceiling = (self.bias_std * state.value[0]) ** 2
            if p11 < ceiling and self.bias_walk > 0.0:
                p11 = min(ceiling, p11 + self.bias_walk * state.value[0] ** 2 * dt)
        return p00, p01, p11

    def at(self, stamp: float) -> tuple[float, float]:
        """Return (level, its marginal variance) at ``stamp`` [s]."""
        state = self._state_at(stamp)
        p00, _, p11 = self._predicted(state, stamp)
        unresolved = _STEP_SHARE * _unresolved(state) ** 2
        if self.learn_bias or state.updates == 0:
            return state.value[0], p00 + unresolved
        noise = self._grown(state.noise_variance, state.stamp, stamp)
        return state.value[0], noise + state.leverage * state.leverage * p11 + unresolved

    def _grown(self, variance: float, since: float, stamp: float) -> float:
        """Return a noise variance grown by the level's random walk to ``stamp``, bounded."""
        dt = max(0.0, stamp - since) if math.isfinite(since) else 0.0
        if variance >= self.prior_variance or not (dt > 0.0 and self.process_noise > 0.0):
            return variance
        return min(self.prior_variance, variance + self.process_noise * dt)

    def bias(self) -> tuple[float, float]:
        """Return the relative bias b = beta / mu of the latest update and its variance."""
        state = self.state
        mu = state.value[0]
        if not mu > 0.0:
            return math.nan, math.nan
        return state.value[1] / mu, state.covariance[1][1] / (mu * mu)

    def predict(self, stamp: float) -> None:
        """Advance to ``stamp`` [s] without a measurement: the variances grow."""
        state = self.state
        if stamp > state.stamp:
            p00, p01, p11 = self._predicted(state, stamp)
            self._history.append(replace(state, stamp=stamp,
                                         covariance=((p00, p01), (p01, p11))))

    def update(self, stamp: float, z: float, variance: float,
               leverage: float = 1.0) -> Verdict:
        """
        Take measurement ``z`` of noise variance ``variance`` and ``leverage`` L at ``stamp``.

        A stamp earlier than the latest update's is applied at the latest update's time.
        """
        state = self.state
        stamp = max(stamp, state.stamp)
        p00, p01, p11 = self._predicted(state, stamp)
        mu, beta = state.value
        if not math.isfinite(leverage):
            leverage = 1.0
        if state.updates == 0 and math.isfinite(z) and z > 0.0:
            # The bias is relative: its scale is the level's, which the first pass says
            # better than the prior does.
            p01, p11 = 0.0, (self.bias_std * z) ** 2
        r = max(0.0, variance)
        innovation = z - (mu + leverage * beta)
        if not self.learn_bias:
            return self._consider_update(state, stamp, z, r, leverage, p00, p11)
        a0 = p00 + p01 * leverage
        a1 = p01 + p11 * leverage
        s = a0 + leverage * a1 + r
        _record(self, innovation, s,
                state.updates > 0 and innovation * innovation > self.gate * self.gate * s)
        if not (s > 0.0 and math.isfinite(s) and math.isfinite(innovation)):
            return Verdict.REJECTED
        if state.updates > 0 and innovation * innovation > self.gate * self.gate * s:
            # The run is judged on the level each pass says, the bias taken out, with the
            # noise and the bias's own uncertainty.
            level = z - leverage * beta
            run = _consistent_run(state.run + ((level, r + leverage * leverage * p11),),
                                  self.gate)
            if len(run) >= self.reinit_count:
                weights = [1.0 / max(ri, 1e-300) for _, ri in run]
                total = sum(weights)
                value = sum(w * zi for w, (zi, _) in zip(weights, run)) / total
                scale = value / mu if mu > 0.0 and value > 0.0 else 1.0
                self._history.append(BiasedLevelState(
                    stamp, (value, beta * scale),
                    ((min(1.0 / total, self.prior_variance), 0.0), (0.0, p11 * scale * scale)),
                    state.updates + 1))
                return Verdict.REINITIALISED
            self._history.append(replace(state, stamp=stamp,
                                         covariance=((p00, p01), (p01, p11)), run=run))
            return Verdict.REJECTED
        k0 = a0 / s
        # A consider state (Schmidt): its own gain is 0, so it is never moved and its variance
        # stays, while its cross-covariance with mu is carried into mu's variance.
        k1 = a1 / s if self.learn_bias else 0.0
        n00 = p00 - k0 * a0
        n01 = p01 - k0 * a1
        n11 = p11 - k1 * a1
        self._history.append(BiasedLevelState(
            stamp, (mu + k0 * innovation, beta + k1 * innovation),
            ((n00, n01), (n01, n11)), state.updates + 1))
        return Verdict.ACCEPTED

    def _consider_update(self, state: BiasedLevelState, stamp: float, z: float, r: float,
                         leverage: float, p00: float, p11: float) -> Verdict:
        """Update mu with beta a consider parameter (see the class); return the verdict."""
        mu = state.value[0]
        innovation = z - mu
        share = leverage * leverage * p11
        s = p00 + r + share
        _record(self, innovation, s,
                state.updates > 0 and innovation * innovation > self.gate * self.gate * s)
        if not (s > 0.0 and math.isfinite(s) and math.isfinite(innovation)):
            return Verdict.REJECTED
        noise = state.noise_variance if state.updates else self.prior_variance
        noise = self._grown(noise, state.stamp, stamp)
        if state.updates > 0 and innovation * innovation > self.gate * self.gate * s:
            run = _consistent_run(state.run + ((z, r + share, r, leverage),), self.gate)
            if len(run) >= self.reinit_count:
                weights = [1.0 / max(entry[1], 1e-300) for entry in run]
                total = sum(weights)
                value = sum(w * entry[0] for w, entry in zip(weights, run)) / total
                scale = value / mu if mu > 0.0 and value > 0.0 else 1.0
                shares = [w / total for w in weights]
                self._history.append(BiasedLevelState(
                    stamp, (value, 0.0), ((min(1.0 / total, self.prior_variance), 0.0),
                                          (0.0, p11 * scale * scale)),
                    state.updates + 1, (),
                    sum(c * entry[3] for c, entry in zip(shares, run)),
                    sum(c * c * entry[2] for c, entry in zip(shares, run))))
                return Verdict.REINITIALISED
            self._history.append(replace(state, stamp=stamp,
                                         covariance=((p00, 0.0), (0.0, p11)), run=run,
                                         noise_variance=noise))
            return Verdict.REJECTED
        gain = p00 / s
        self._history.append(BiasedLevelState(
            stamp, (mu + gain * innovation, 0.0), (((1.0 - gain) * p00, 0.0), (0.0, p11)),
            state.updates + 1, (), (1.0 - gain) * state.leverage + gain * leverage,
            (1.0 - gain) ** 2 * noise + gain * gain * r))
        return Verdict.ACCEPTED


@dataclass(frozen=True)
class FallingLevelState:
    """
    The falling level filter after an update at ``stamp`` [s].

    ``value`` (mu_s, d): the static level and its fall d = f mu_s (units of the level);
    ``weights`` the 2 x 2 covariance the gains are computed from (each pass allowed its share
    of the bias), ``noise`` the exact 2 x 2 covariance of the estimate's noise part and
    ``sensitivity`` (S_mu, S_d) its error per unit of the shared bias beta, whose variance is
    ``bias_variance``; ``updates`` and ``run`` as in :class:`LevelState`; ``basis`` the
    estimate's own basis h, the passes' weighted mean (where the passes slide).
    """

    stamp: float
    value: tuple
    weights: tuple
    noise: tuple
    sensitivity: tuple = (0.0, 0.0)
    bias_variance: float = 0.0
    updates: int = 0
    run: tuple = ()
    basis: float = 0.0


class FallingLevelFilter(_StampedHistory):
    """
    Kalman filter of a static friction level, its fall with sliding speed and a shared bias.

    A pass measures the sliding friction at its sliding speed v through a basis h(v)
    (:mod:`.fall`): ``z = mu_s - h d + L beta + noise``, with the state (mu_s, d), d = f mu_s the
    fall in units of the level, linear in the state. mu_s is a random walk (``process_noise``
    q, variance bounded by the prior's) and d a slow one (``fall_walk`` [1/sqrt(s)], relative
    to the level, bounded by its prior ``(fall_std mu)^2``), so a change of the tread or the
    road is followed. The shared bias beta (pressure shape, gain) is a consider parameter as in
    :class:`BiasedLevelFilter` with ``learn_bias`` False: the gains allow each pass its share
    ``(L std(beta))^2``, the reported covariance is the exact one of the estimate with one bias
    shared by all the passes, ``N + S S^T var(beta)``, N the noise part
    ``N = A N A^T + K r K^T`` (A = I - K H) and S its sensitivity to beta, ``S = A S + K L``.

    The prior of d is ``prior_fall`` f0 times the level, standard deviation ``fall_std`` times
    the level; the first pass sets the scale of both (and of beta) from its own level. The
    gate and the run that re-initialises the level are those of :class:`LevelFilter`, on the
    level each pass implies (``z + h d``); a re-initialisation keeps the relative fall f.
    The static level is the passes' friction carried to zero sliding speed through the basis;
    where the true fall has another form, that extrapolation is off by a share of the fall
    between zero and the passes' speeds: ``form_error`` e adds ``(e d h_bar)^2`` to the
    reported variance of mu_s, h_bar the estimate's own basis (the passes' mean, weighed as
    the level weighs them), not to the friction at a pass's speed, where the passes pin it.
    With ``fall_std`` 0 and ``prior_fall`` 0 (or every h = 0) it is the biased level filter
    with a consider bias, the same numbers.
    """

    def __init__(self, prior: float, prior_variance: float, process_noise: float,
                 bias_std: float, bias_walk: float, gate: float, reinit_count: int,
                 prior_fall: float = 0.0, fall_std: float = 0.0,
                 fall_walk: float = 0.0, form_error: float = 0.0) -> None:
        """Create the filter at its prior."""
        _check_level_arguments(reinit_count, prior_variance=prior_variance,
                               process_noise=process_noise, bias_std=bias_std,
                               bias_walk=bias_walk, gate=gate, fall_std=fall_std,
                               fall_walk=fall_walk, form_error=form_error)
        if not math.isfinite(prior_fall):
            raise ValueError(f'prior_fall must be finite, got {prior_fall!r}')
        self.prior = float(prior)
        self.prior_variance = float(prior_variance)
        self.process_noise = float(process_noise)
        self.bias_std = float(bias_std)
        self.bias_walk = float(bias_walk) ** 2
        self.gate = float(gate)
        self.reinit_count = reinit_count
        self.prior_fall = float(prior_fall)
        self.fall_std = float(fall_std)
        self.fall_walk = float(fall_walk) ** 2
        self.form_error = float(form_error)
        self.reset()

    def reset(self) -> None:
        """Return to the prior; forget every update."""
        fall = (self.fall_std * self.prior) ** 2
        prior = ((self.prior_variance, 0.0), (0.0, fall))
        self._history: deque = deque([FallingLevelState(
            -math.inf, (self.prior, self.prior_fall * self.prior), prior, prior, (0.0, 0.0),
            (self.bias_std * self.prior) ** 2)], maxlen=_HISTORY)
        _no_innovation(self)

    def _grow(self, matrix: tuple, level: float, dt: float) -> tuple:
        """Return a 2 x 2 covariance grown by the random walks over ``dt`` [s], bounded."""
        (p00, p01), (_, p11) = matrix
        if dt > 0.0:
            if p00 < self.prior_variance and self.process_noise > 0.0:
                p00 = min(self.prior_variance, p00 + self.process_noise * dt)
            ceiling = (self.fall_std * level) ** 2
            if p11 < ceiling and self.fall_walk > 0.0:
                p11 = min(ceiling, p11 + self.fall_walk * level * level * dt)
        return (p00, p01), (p01, p11)

    def _grown(self, state: FallingLevelState, stamp: float) -> tuple:
        """Return (weights, noise, bias variance) of ``state`` predicted to ``stamp``."""
        dt = max(0.0, stamp - state.stamp) if math.isfinite(state.stamp) else 0.0
        if not dt > 0.0:
            return state.weights, state.noise, state.bias_variance
        mu = state.value[0]
        bias = state.bias_variance
        ceiling = (self.bias_std * mu) ** 2
        if bias < ceiling and self.bias_walk > 0.0:
            bias = min(ceiling, bias + self.bias_walk * mu ** 2 * dt)
        return self._grow(state.weights, mu, dt), self._grow(state.noise, mu, dt), bias

    def _predicted(self, state: FallingLevelState, stamp: float) -> FallingLevelState:
        dt = max(0.0, stamp - state.stamp) if math.isfinite(state.stamp) else 0.0
        if not dt > 0.0:
            return state
        weights, noise, bias = self._grown(state, stamp)
        return replace(state, stamp=stamp, weights=weights, noise=noise, bias_variance=bias)

    def _covariance(self, state: FallingLevelState, grown: Optional[tuple] = None) -> tuple:
        """Return the reported covariance (n00, n01, n11) of (mu_s, d) of a predicted state."""
        weights, noise, b = grown if grown is not None else (
            state.weights, state.noise, state.bias_variance)
        if state.updates == 0:
            (w00, w01), (_, w11) = weights
            return w00, w01, w11
        (n00, n01), (_, n11) = noise
        s0, s1 = state.sensitivity
        return n00 + s0 * s0 * b, n01 + s0 * s1 * b, n11 + s1 * s1 * b

    def _reported(self, stamp: float) -> tuple:
        # The state at ``stamp`` and its reported covariance, without building a new state
        # (this runs every cycle).
        state = self._state_at(stamp)
        return state, self._covariance(state, self._grown(state, stamp))

    def at(self, stamp: float) -> tuple[float, float]:
        """Return (static level mu_s, its reported variance) at ``stamp`` [s]."""
        state, covariance = self._reported(stamp)
        return state.value[0], self._static_variance(state, covariance)

    def _static_variance(self, state: FallingLevelState, covariance: tuple) -> float:
        # mu_s is the passes' friction carried to zero sliding speed through the basis; where
        # the true fall has another form, that extrapolation is off by a share of the fall
        # between zero and the passes' own speeds (a consider term, zero without a fall).
        form = self.form_error * state.value[1] * state.basis
        return covariance[0] + form * form + _STEP_SHARE * _unresolved(state) ** 2

    def fall_at(self, stamp: float) -> tuple[float, float]:
        """Return (d, its reported variance) at ``stamp`` [s]: the fall in units of the level."""
        state, covariance = self._reported(stamp)
        return state.value[1], covariance[2]

    def sliding_at(self, stamp: float, basis) -> tuple:
        """
        Return (mu_s, var mu_s, mu(v), var mu(v)) at ``stamp`` for a pass of basis h(v).

        ``mu(v) = mu_s - h d`` is the sliding friction at the sliding speed of basis ``basis``
        (a float, or an array: the last two alike).
        """
        state, covariance = self._reported(stamp)
        c00, c01, c11 = covariance
        mu, d = state.value
        variance = c00 - 2.0 * basis * c01 + basis * basis * c11
        shift = _unresolved(state)
        if shift:
            # The run's level at this speed: the relative fall held, as a re-initialisation
            # keeps it.
            keep = 1.0 - (d / mu if mu > 0.0 else 0.0) * basis
            variance = variance + _STEP_SHARE * (shift * keep) ** 2
        return mu, self._static_variance(state, covariance), mu - basis * d, variance

    def predict(self, stamp: float) -> None:
        """Advance to ``stamp`` [s] without a measurement: the variances grow."""
        state = self.state
        if stamp > state.stamp:
            self._history.append(self._predicted(state, stamp))

    def update(self, stamp: float, z: float, variance: float, leverage: float = 1.0,
               basis: float = 0.0) -> Verdict:
        """
        Take the sliding friction ``z`` of noise ``variance`` at basis ``basis`` h(v_s).

        ``leverage`` L the pass's pressure leverage; a stamp earlier than the latest update's
        is applied at the latest update's time.
        """
        state = self.state
        stamp = max(stamp, state.stamp)
        state = self._predicted(state, stamp)
        if state.updates == 0 and math.isfinite(z) and z > 0.0:
            # The bias and the fall are relative: their scale is the level's, which the first
            # pass says better than the prior does.
            fall = (self.fall_std * z) ** 2
            (w00, _), _ = state.weights
            (n00, _), _ = state.noise
            state = replace(state, value=(state.value[0], self.prior_fall * z),
                            weights=((w00, 0.0), (0.0, fall)),
                            noise=((n00, 0.0), (0.0, fall)),
                            bias_variance=(self.bias_std * z) ** 2)
        if not math.isfinite(leverage):
            leverage = 1.0
        if not math.isfinite(basis):
            basis = 0.0
        mu, d = state.value
        (w00, w01), (_, w11) = state.weights
        r = max(0.0, variance)
        share = leverage * leverage * state.bias_variance
        h = basis
        innovation = z - (mu - h * d)
        a0 = w00 - h * w01
        a1 = w01 - h * w11
        s = a0 - h * a1 + r + share
        gated = state.updates > 0 and innovation * innovation > self.gate * self.gate * s
        _record(self, innovation, s, gated)
        if not (s > 0.0 and math.isfinite(s) and math.isfinite(innovation)):
            return Verdict.REJECTED
        if state.updates == 0:
            state = replace(state, noise=state.weights)
        if gated:
            return self._rejected(state, z, r, share, leverage, h)
        k0, k1 = a0 / s, a1 / s
        # A = I - K H with H = (1, -h).
        g00, g01, g10, g11 = 1.0 - k0, k0 * h, -k1, 1.0 + k1 * h
        # The gains' covariance by the Kalman form (I - K H) W; the noise part by Joseph's.
        (w00, w01), (_, w11) = state.weights
        weights = ((g00 * w00 + g01 * w01, g00 * w01 + g01 * w11),
                   (g00 * w01 + g01 * w11, g10 * w01 + g11 * w11))
        noise = _transformed((g00, g01, g10, g11), state.noise, r, (k0, k1))
        s0, s1 = state.sensitivity
        sensitivity = (g00 * s0 + g01 * s1 + k0 * leverage, g10 * s0 + g11 * s1 + k1 * leverage)
        self._history.append(replace(
            state, stamp=stamp, value=(mu + k0 * innovation, d + k1 * innovation),
            weights=weights, noise=noise, sensitivity=sensitivity, updates=state.updates + 1,
            run=(), basis=g00 * state.basis + k0 * h))
        return Verdict.ACCEPTED

    def _rejected(self, state: FallingLevelState, z: float, r: float, share: float,
                  leverage: float, h: float) -> Verdict:
        """Keep a rejected pass in the run; re-initialise mu_s from a consistent run."""
        mu, d = state.value
        w11 = state.weights[1][1]
        # The level a pass implies at the relative fall held now (a road step keeps f).
        keep = 1.0 - (d / mu if mu > 0.0 else 0.0) * h
        keep = keep if keep > 0.0 else 1.0
        run = _consistent_run(state.run + ((z / keep, (r + share) / (keep * keep)
                                            + h * h * w11, r, leverage, h),), self.gate)
        if len(run) < self.reinit_count:
            self._history.append(replace(state, run=run))
            return Verdict.REJECTED
        weights = [1.0 / max(entry[1], 1e-300) for entry in run]
        total = sum(weights)
        value = sum(w * entry[0] for w, entry in zip(weights, run)) / total
        scale = value / mu if mu > 0.0 and value > 0.0 else 1.0
        shares = [w / total for w in weights]
        mean_h = sum(c * entry[4] for c, entry in zip(shares, run))
        # The levels the run implies carry the fall's error at their mean basis.
        w11 = w11 * scale * scale
        n11 = state.noise[1][1] * scale * scale
        s1 = state.sensitivity[1]
        self._history.append(replace(
            state, value=(value, d * scale),
            weights=((min(1.0 / total + mean_h * mean_h * w11, self.prior_variance),
                      mean_h * w11), (mean_h * w11, w11)),
            noise=((sum(c * c * entry[2] for c, entry in zip(shares, run))
                    + mean_h * mean_h * n11, mean_h * n11), (mean_h * n11, n11)),
            sensitivity=(sum(c * entry[3] for c, entry in zip(shares, run)) + mean_h * s1, s1),
            bias_variance=state.bias_variance * scale * scale, updates=state.updates + 1,
            run=(), basis=mean_h))
        return Verdict.REINITIALISED


# The odds of a new road against an outlier while a run is pending: even. About the kept
# estimate, a mixture of 'no change' and 'moved by the run's offset D' at even odds has the
# variance D^2 / 2.
_STEP_SHARE = 0.5


def _unresolved(state) -> float:
    """
    Return how far the pending run of rejected passes puts mu_s from the estimate [-].

    A pass the gate rejects is an outlier or the first pass on a new road; until the next
    pass agrees with the estimate (the run is dropped) or with the run (a re-initialisation),
    the estimator cannot tell which, so the reported variance holds ``_STEP_SHARE`` times the
    run's offset from the estimate squared, for one pass interval or two. 0 with no run.
    """
    run = state.run
    if not run:
        return 0.0
    weights = [1.0 / max(entry[1], 1e-300) for entry in run]
    value = state.value if isinstance(state.value, float) else state.value[0]
    return sum(w * entry[0] for w, entry in zip(weights, run)) / sum(weights) - value


def _transformed(a: tuple, matrix: tuple, r: float, gain: tuple) -> tuple:
    """Return ``A M A^T + r K K^T`` of 2 x 2 ``a`` = (a00, a01, a10, a11), symmetric ``M``."""
    g00, g01, g10, g11 = a
    (m00, m01), (_, m11) = matrix
    k0, k1 = gain
    n00 = g00 ** 2 * m00 + 2.0 * g00 * g01 * m01 + g01 ** 2 * m11 + k0 * k0 * r
    n01 = g00 * g10 * m00 + (g00 * g11 + g01 * g10) * m01 + g01 * g11 * m11 + k0 * k1 * r
    n11 = g10 ** 2 * m00 + 2.0 * g10 * g11 * m01 + g11 ** 2 * m11 + k1 * k1 * r
    return (n00, n01), (n01, n11)


class GainFilter:
    """
    Kalman filter of one slowly drifting calibration value x (a random walk) seen linearly.

    Used for the tread sensor's gain G [-] (reported / true deformation): a pass's measured
    adhesion slope is ``z = h x + noise`` with ``h`` the kinematic theoretical slip of its cycle
    (see :meth:`~.estimator.TireEstimator.apply_pass`). ``prior`` and ``prior_std`` the start
    (std 0: nothing is learned, x stays the prior), ``walk`` [1/sqrt(s)] lets x follow a real
    change (its variance grows by walk^2 per second, never beyond the prior's); an innovation
    beyond ``gate`` standard deviations is rejected, and ``reinit_count`` consecutive rejected
    measurements that agree with each other restart x at their mean with the prior variance.
    x is kept within ``bounds`` (a sensor whose lateral axis is mounted the other way round
    would otherwise drive a gain through 0 to -1, flipping every pass): an update beyond them
    stops at the bound, a restart beyond them is refused.
    """

    def __init__(self, prior: float, prior_std: float, walk: float, gate: float = 3.0,
                 reinit_count: int = 5, bounds: tuple = (-math.inf, math.inf)) -> None:
        """Create the filter at the prior; raise ValueError on a non-finite or negative input."""
        for name, value in (('prior', prior), ('prior_std', prior_std), ('walk', walk),
                            ('gate', gate)):
            if not math.isfinite(value) or (name != 'prior' and value < 0.0):
                raise ValueError(f'{name} must be finite (and >= 0), got {value!r}')
        if reinit_count < 1:
            raise ValueError(f'reinit_count must be >= 1, got {reinit_count!r}')
        self.prior = float(prior)
        self.prior_variance = float(prior_std) ** 2
        self.walk_variance = float(walk) ** 2
        self.gate = float(gate)
        self.reinit_count = int(reinit_count)
        self.bounds = (float(bounds[0]), float(bounds[1]))
        if not self.bounds[0] <= self.prior <= self.bounds[1]:
            raise ValueError(f'prior {prior!r} is outside the bounds {bounds!r}')
        self.reset()

    def reset(self) -> None:
        """Return to the prior."""
        self.value = self.prior
        self.variance = self.prior_variance
        self.stamp = -math.inf
        self.updates = 0
        self.rejected = 0
        self.last_innovation = math.nan
        self.last_innovation_variance = math.nan
        self.last_gated = False
        self._pending: list = []
        self._history: deque = deque([(-math.inf, self.value, self.variance)], maxlen=_HISTORY)

    @property
    def enabled(self) -> bool:
        """Return whether anything is learned (a prior variance above 0)."""
        return self.prior_variance > 0.0

    def at(self, stamp: float) -> tuple[float, float]:
        """
        Return (x, its variance) of the latest update at or before ``stamp`` [s].

        The variance has grown by the random walk since that update (``stamp`` inf: the
        latest update's own variance).
        """
        for kept, value, variance in reversed(self._history):
            if kept <= stamp:
                grown = variance + self.walk_variance * (stamp - kept) \
                    if math.isfinite(kept) and math.isfinite(stamp) else variance
                return value, min(grown, self.prior_variance)
        return self._history[0][1], self._history[0][2]

    def update(self, stamp: float, z: float, h: float, variance: float) -> Verdict:
        """
        Take one measurement ``z = h x`` with noise ``variance``; return what was done.

        Measurements with ``h = 0``, a non-finite input or when nothing is learned change
        nothing (REJECTED is not counted then: there was nothing to judge).
        """
        if not (self.enabled and math.isfinite(z) and math.isfinite(h) and h != 0.0
                and math.isfinite(variance) and variance >= 0.0):
            return Verdict.REJECTED
        p = self.variance
        if math.isfinite(self.stamp):
            p = min(p + self.walk_variance * max(0.0, stamp - self.stamp), self.prior_variance)
        innovation = z - h * self.value
        s = h * h * p + variance
        self.last_innovation, self.last_innovation_variance = innovation, s
        self.stamp = max(self.stamp, stamp)
        self.last_gated = innovation * innovation > self.gate * self.gate * s
        if self.last_gated:
            self.variance = p
            self.rejected += 1
            # A run of rejected measurements: a real change if they agree with each other.
            self._pending, mean = run_mean(self._pending, (z / h, variance / (h * h)),
                                           self.reinit_count, self.gate, self.bounds)
            if mean is None:
                self._history.append((self.stamp, self.value, self.variance))
                return Verdict.REJECTED
            self.value, self.variance = mean, self.prior_variance
            self.updates += 1
            self._history.append((self.stamp, self.value, self.variance))
            return Verdict.REINITIALISED
        self._pending = []
        k = h * p / s
        self.value = min(max(self.value + k * innovation, self.bounds[0]), self.bounds[1])
        self.variance = (1.0 - k * h) * p
        self.updates += 1
        self._history.append((self.stamp, self.value, self.variance))
        return Verdict.ACCEPTED
