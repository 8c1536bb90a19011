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
The load law beyond a one-point calibration, learned from the vehicle's four loads.

A one-point calibration (a corner weight F_ref on scales, the sensor's contact length there)
fixes the contact-length law at one load. The chord law ``F_cal(l)`` through that point is
exact there and wrong elsewhere when the tire's real law is not the chord's (a contact length
that grows faster or slower with load, a progressive vertical stiffness, a sensor whose edge
detection adds a constant to l): to first order in ln F the error is a wrong slope of
``ln F`` against ``ln F_cal``. The correction is that slope, per tire::

    F = F_ref (F_cal / F_ref)^(1 + theta)           dF / dtheta = F ln(F_cal / F_ref)

theta = 0 is the calibrated chord law; the correction vanishes at the calibration point, as it
must, and grows with the distance from it in log load.

What a vehicle tells about theta: the four loads add up to the weight m g whatever the load
transfer (Gillespie, Fundamentals of Vehicle Dynamics, ch. 2: load transfer redistributes, the
sum is the weight, up to the body's heave and aerodynamic lift). A wrong slope shared by the
four tires cancels to first order in the transfer (the gains and losses are scaled alike) but
not to second: ``sum F_i ln r_i`` is about ``sum F_ref,i (r_i - 1)^2 / 2``, so the swings of a
lane change while braking, or of a hard turn, say how much the sum bends. A slope of one tire
alone shows to first order. :class:`VehicleLoadLaw` is a Kalman filter (Kalman 1960) of
``x = (dm / m, theta_1 .. theta_N)``: the relative error of the configured mass and each tire's
slope. Its measurement, at rounds ``period`` apart in stamp time, is the sum of the latest load
each tire's tread measured (its contact length through the corrected law, moved to the round's
stamp by that tire's learned load transfer and the acceleration change) minus ``m g``::

    z = sum_i F_i(theta_i) + c1_i (a_x - a_x,i) + c2_i (a_y - a_y,i) - m g (1 + dm/m) = 0

with H = (-m g, F_i ln r_i) and noise the passes' own variances plus the heave of the body
and the errors of moving each pass to the round (its prior standard deviation ``sum_noise``
m g; then measured, as the mean excess of the squared innovations over what the state and the
passes explain, over the last 50 rounds). The prior of theta is shared by the four tires (a
common part of standard deviation ``prior_std`` and a part of each tire, ``tire_std``): the
tires of a car are usually one model, so what one round says about the common slope is said
of every tire. Each state is a slow random walk (``walk`` [1/sqrt(s)] for theta,
``mass_walk`` for dm/m), so a change of payload or of the tread temperature is followed; an
innovation beyond ``gate`` standard deviations is rejected.

Rounds are defined by stamps only: the round at t_k takes each tire's latest measurement at or
before t_k (none older than ``period``), and is taken once every tire has a measurement after
t_k. A tire's passes arrive in its stamp order, so the same rounds are taken whatever the order
the tires' passes arrive in. Each round's result holds for the passes and cycles stamped from
``t_k + period`` on (:meth:`LawSchedule.at`).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
import math
from typing import Callable, Optional, Sequence

import numpy as np

__all__ = ['corrected_load', 'corrected_slope', 'law_variance', 'LawSchedule', 'LoadMeasurement',
           'VehicleLoadLaw', 'GRAVITY']

GRAVITY = 9.80665
# Measurements kept per tire (passes come every ~0.1 s; a round needs the last few).
_KEPT = 32
# Entries kept per schedule.
_SCHEDULE = 64
# Rounds of memory of the measured heave noise.
_HEAVE_MEMORY = 50.0


def corrected_load(calibrated: float, reference: float, theta: float) -> float:
    """Return F = F_ref (F_cal / F_ref)^(1 + theta) [N] (both loads [N], > 0)."""
    if theta == 0.0:
        return calibrated
    return reference * (calibrated / reference) ** (1.0 + theta)


def corrected_slope(calibrated: float, reference: float, theta: float) -> float:
    """Return dF / dF_cal = (1 + theta) F / F_cal [-] of :func:`corrected_load`."""
    if theta == 0.0:
        return 1.0
    return (1.0 + theta) * corrected_load(calibrated, reference, theta) / calibrated


def law_variance(load: float, reference: float, theta: float, variance: float) -> float:
    """
    Return the variance [N^2] the slope's own variance gives a load ``load`` [N].

    ``(F ln r)^2 var(theta)`` with ``ln r = ln(F / F_ref) / (1 + theta)`` the calibrated
    chord's log ratio of this load.
    """
    if not (variance > 0.0 and load > 0.0 and reference > 0.0):
        return 0.0
    log_ratio = math.log(load / reference) / (1.0 + theta)
    spread = load * log_ratio
    return spread * spread * variance


class LawSchedule:
    """
    The load-law slope of one tire over stamp time: (from stamp [s], theta, variance).

    Starts at the prior (``theta``, ``variance``); :meth:`at` answers for any stamp with the
    latest entry that holds at it.
    """

    def __init__(self, variance: float, theta: float = 0.0) -> None:
        """Start at the prior ``theta`` with its ``variance`` [-]."""
        self.prior_variance = float(variance)
        self.prior = float(theta)
        self.reset()

    def reset(self) -> None:
        """Return to the prior."""
        self._entries: deque = deque([(-math.inf, self.prior, self.prior_variance)],
                                     maxlen=_SCHEDULE)

    def put(self, stamp: float, theta: float, variance: float) -> None:
        """Let (``theta``, ``variance``) hold from ``stamp`` [s] on (back in time: a reset)."""
        if stamp < self._entries[-1][0]:
            self._entries.clear()
        self._entries.append((stamp, float(theta), float(variance)))

    def at(self, stamp: float) -> tuple[float, float]:
        """Return (theta, variance) that holds at ``stamp`` [s]."""
        entries = self._entries
        if entries[-1][0] <= stamp:
            return entries[-1][1], entries[-1][2]
        for start, theta, variance in reversed(entries):
            if start <= stamp:
                return theta, variance
        return entries[0][1], entries[0][2]


@dataclass(frozen=True)
class LoadMeasurement:
    """
    One tread pass's measured load, as the vehicle's load law takes it.

    ``stamp`` [s]; ``calibrated`` F_cal [N] of the pass's contact length through the calibrated
    chord; ``variance`` [N^2] of the corrected load from the contact length's error;
    ``acceleration`` (a_x, a_y) [m/s^2] at the pass; ``transfer`` (c1, c2) [N s^2/m] of the
    tire's load filter then.
    """

    stamp: float
    calibrated: float
    variance: float
    acceleration: tuple
    transfer: tuple


class VehicleLoadLaw:
    """
    Kalman filter of the vehicle mass error and each tire's load-law slope (see the module).

    ``tires`` the names, ``references`` each tire's F_ref [N], ``mass`` m [kg] (> 0),
    ``mass_std`` [-] relative prior standard deviation of m, ``prior_std`` and ``tire_std``
    [-] the common and per-tire prior standard deviations of theta, ``sum_noise`` [-] the
    relative standard deviation of the four loads' sum about m g at one instant, ``period``
    [s] between rounds, ``walk`` and ``mass_walk`` [1/sqrt(s)] the random walks, ``gate`` [-]
    the innovation gate in standard deviations; ``thetas`` the prior slopes (a saved
    calibration; 0 by default).

    ``innovation_observer(stamp, innovation, variance, gated)``, when set, is called for every
    round judged (accepted or rejected by the gate): a configured mass far from the real one
    is rejected round after round and so learns nothing, which only these figures show.
    """

    def __init__(self, tires: Sequence[str], references: Sequence[float], mass: float,
                 mass_std: float = 0.03, prior_std: float = 0.15, tire_std: float = 0.05,
                 sum_noise: float = 0.02, period: float = 0.2, walk: float = 0.002,
                 mass_walk: float = 0.002, gate: float = 4.0,
                 thetas: Optional[Sequence[float]] = None) -> None:
        """Create the filter at its prior."""
        if not (math.isfinite(mass) and mass > 0.0):
            raise ValueError(f'mass must be finite and > 0 kg, got {mass!r}')
        if len(tires) != len(references) or not tires:
            raise ValueError('one reference load per tire, at least one tire')
        for name, value in (('mass_std', mass_std), ('prior_std', prior_std),
                            ('tire_std', tire_std), ('sum_noise', sum_noise),
                            ('walk', walk), ('mass_walk', mass_walk)):
            if not (math.isfinite(value) and value >= 0.0):
                raise ValueError(f'{name} must be finite and >= 0, got {value!r}')
        if not (math.isfinite(period) and period > 0.0) or not gate > 0.0:
            raise ValueError('period and gate must be > 0')
        self.tires = tuple(tires)
        self.references = np.asarray(references, dtype=float)
        self.mass = float(mass)
        self.mass_std = float(mass_std)
        self.prior_std = float(prior_std)
        self.tire_std = float(tire_std)
        self.sum_noise = float(sum_noise)
        self.period = float(period)
        self.walk = float(walk)
        self.mass_walk = float(mass_walk)
        self.gate = float(gate)
        self.innovation_observer: Optional[Callable[[float, float, float, bool], None]] = None
        self.prior_thetas = np.zeros(len(self.tires)) if thetas is None \
            else np.asarray(thetas, dtype=float)
        self.schedules = {tire: LawSchedule(self.theta_prior_variance, theta)
                          for tire, theta in zip(self.tires, self.prior_thetas)}
        self.reset()

    @property
    def theta_prior_variance(self) -> float:
        """Return the prior variance of one tire's slope theta [-]."""
        return self.prior_std ** 2 + self.tire_std ** 2

    def reset(self) -> None:
        """Return to the prior; forget every measurement."""
        n = len(self.tires)
        self.x = np.concatenate([[0.0], self.prior_thetas])
        p = np.full((n + 1, n + 1), self.prior_std ** 2)
        p[0, :] = 0.0
        p[:, 0] = 0.0
        p[0, 0] = self.mass_std ** 2
        p[1:, 1:] += np.eye(n) * self.tire_std ** 2
        self.p = p
        self.stamp = -math.inf
        self.heave = (self.sum_noise * self.mass * GRAVITY) ** 2
        self.rounds = {'accepted': 0, 'rejected': 0}
        self._measurements = {tire: deque(maxlen=_KEPT) for tire in self.tires}
        self._next_round = -math.inf
        for schedule in self.schedules.values():
            schedule.reset()

    def _restart_time(self) -> None:
        """Forget the measurements and the time base, keep the state and its covariance."""
        for queue in self._measurements.values():
            queue.clear()
        self._next_round = -math.inf
        self.stamp = -math.inf
        for i, tire in enumerate(self.tires):
            self.schedules[tire].put(-math.inf, float(self.x[i + 1]), float(self.p[i + 1, i + 1]))

    def thetas(self) -> dict:
        """Return {tire: (theta, variance)} now."""
        return {tire: (float(self.x[i + 1]), float(self.p[i + 1, i + 1]))
                for i, tire in enumerate(self.tires)}

    def mass_estimate(self) -> tuple[float, float]:
        """Return (m [kg], its standard deviation [kg])."""
        return self.mass * (1.0 + float(self.x[0])), self.mass * math.sqrt(float(self.p[0, 0]))

    def observe(self, tire: str, measurement: LoadMeasurement,
                acceleration_at: Callable[[float], tuple]) -> int:
        """
        Take one tire's measured load; take every round it completes; return how many.

        ``acceleration_at(stamp)`` returns the body acceleration (a_x, a_y) [m/s^2] at a round's
        stamp. A measurement earlier than the tire's latest (a time jump back: a bag replayed,
        the next bag of a calibration) starts the rounds again; what was learned is kept.
        """
        kept = self._measurements[tire]
        if kept and measurement.stamp < kept[-1].stamp:
            self._restart_time()
            kept = self._measurements[tire]
        kept.append(measurement)
        if not math.isfinite(self._next_round):
            self._next_round = math.floor(measurement.stamp / self.period + 1.0) * self.period
        taken = 0
        while all(q and q[-1].stamp > self._next_round for q in self._measurements.values()):
            if self._round(self._next_round, acceleration_at):
                taken += 1
            self._next_round += self.period
        return taken

    def _round(self, stamp: float, acceleration_at: Callable[[float], tuple]) -> bool:
        chosen = []
        for tire in self.tires:
            latest: Optional[LoadMeasurement] = None
            for m in reversed(self._measurements[tire]):
                if m.stamp <= stamp:
                    latest = m
                    break
            if latest is None or stamp - latest.stamp > self.period:
                return False
            chosen.append(latest)
        ax, ay = acceleration_at(stamp)
        if not (math.isfinite(ax) and math.isfinite(ay)):
            ax, ay = 0.0, 0.0
        n = len(self.tires)
        if math.isfinite(self.stamp):
            dt = max(0.0, stamp - self.stamp)
            self.p[0, 0] += self.mass_walk ** 2 * dt
            self.p[1:, 1:] += np.eye(n) * (self.walk ** 2 * dt)
        self.stamp = stamp
        h = np.zeros(n + 1)
        weight = self.mass * GRAVITY
        h[0] = -weight
        total = -weight * (1.0 + self.x[0])
        passes = 0.0
        for i, m in enumerate(chosen):
            theta = self.x[i + 1]
            load = corrected_load(m.calibrated, self.references[i], theta)
            c1, c2 = m.transfer
            max_, may = m.acceleration
            total += load + c1 * (ax - max_) + c2 * (ay - may)
            h[i + 1] = load * math.log(m.calibrated / self.references[i])
            passes += m.variance
        innovation = -total
        ph = self.p @ h
        predicted = float(h @ ph) + passes
        s = predicted + self.heave
        if not (s > 0.0 and math.isfinite(s) and math.isfinite(innovation)):
            return False
        gated = innovation * innovation > self.gate * self.gate * s
        if self.innovation_observer is not None:
            self.innovation_observer(stamp, float(innovation), float(s), bool(gated))
        if gated:
            self.rounds['rejected'] += 1
            return False
        # The heave part of the noise is measured: the innovations' excess over what the state
        # and the passes explain, averaged over the recent rounds (never below a thousandth
        # of the weight, so one quiet stretch cannot make the filter certain).
        excess = max(innovation * innovation - predicted, (1e-3 * weight) ** 2)
        self.heave += (excess - self.heave) / _HEAVE_MEMORY
        gain = ph / s
        self.x = self.x + gain * innovation
        self.p = self.p - np.outer(gain, ph)
        self.p = 0.5 * (self.p + self.p.T)
        self.rounds['accepted'] += 1
        for i, tire in enumerate(self.tires):
            self.schedules[tire].put(stamp + self.period, float(self.x[i + 1]),
                                     float(self.p[i + 1, i + 1]))
        return True
