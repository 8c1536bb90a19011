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
Whether an estimate can be trusted without ground truth: the consistency of one tire's filters.

A consistent Kalman filter's innovations are what it expects them to be: each normalised
innovation squared ``NIS = nu^2 / S`` (nu the measurement minus the prediction, S the variance the
filter expects of it) follows a chi-square law with one degree of freedom, so its mean over N
updates is near 1 (95 % of such means lie between ``chi2_N(0.025) / N`` and
``chi2_N(0.975) / N``) and 5 % of the single values lie outside ``[chi2_1(0.025),
chi2_1(0.975)] = [0.00098, 5.02]`` (Bar-Shalom, Li and Kirubarajan, Estimation with
Applications to Tracking and Navigation, 2001, sec. 5.4). A mean well above 1 says the filter is
overconfident (a sensor worse than its stated noise, a wrong parameter), one well below says it
is too cautious. Beside that, what the tread sensor measures directly: the RMS of the tread
force (the integral of a pass's stress profile) against the model force of the cycle at the
pass, in % of the model load; the shares of refused cycles and passes and of updates rejected by
the filters' gates; and the drift of the learned calibration over the drive.

:class:`TireHealth` is fed in stamp order what the estimator produced, one call per event (the
node once per cycle and pass, offline re-estimation from its tables, so both compute each figure
the same way), and returns :class:`HealthFigures`; :meth:`TireHealth.reset` starts a new window.
"""

from __future__ import annotations

from collections import deque
from dataclasses import asdict, dataclass
import functools
import math
from typing import Mapping, Optional

__all__ = ['HealthFigures', 'TireHealth', 'HEALTH_FIELDS', 'DRIFT_VALUES', 'MODEL_MAX_AGE',
           'nis_bounds', 'calibration_values']

# A pass is compared with the latest OK cycle at most this much older than it [s] (a cycle
# every 2 ms, the pass computed from the same instant).
MODEL_MAX_AGE = 0.02
# OK cycles kept to find the one of a pass that arrives after later cycles.
_MODEL_HISTORY = 256
_REFUSED = (2, 3)           # Status.STALE_INPUT, Status.INVALID_INPUT
_INVALID = 3


@functools.lru_cache(maxsize=256)
def nis_bounds(count: int, share: float = 0.95) -> tuple[float, float]:
    """Return the two-sided ``share`` bounds of the mean of ``count`` chi2(1) values."""
    # chi2_k quantile = 2 P^-1(k/2, q), the inverse regularised lower incomplete gamma
    # function; scipy.special is loaded with the core already, scipy.stats would stall the
    # node's first tread pass by a second or more.
    from scipy.special import gammaincinv
    tail = 0.5 * (1.0 - share)
    half = 0.5 * count
    return (2.0 * float(gammaincinv(half, tail)) / count,
            2.0 * float(gammaincinv(half, 1.0 - tail)) / count)


# The learned values whose drift is judged: each has a scale of its own (a relative change
# means something) or is dimensionless (the load-law exponent, which starts at 0: its change is
# the change of d ln Fz / d ln F_chord). Not the load transfer coefficients: they start near 0
# in N s^2/m, where a relative change means nothing.
DRIFT_VALUES = ('vehicle_mass', 'static_load', 'load_law_exponent', 'tread_gain',
                'effective_radius', 'relaxation_length')


def calibration_values(calibration) -> dict[str, float]:
    """
    Return the learned values of one tire's calibration record, for :meth:`TireHealth.calibration`.

    ``calibration`` is a mapping or has ``as_dict()`` (a record of the learned calibration,
    each value beside its ``<name>_std``): the finite ones among :data:`DRIFT_VALUES`.
    """
    values = calibration.as_dict() if hasattr(calibration, 'as_dict') else dict(calibration)
    out = {}
    for name, value in values.items():
        if name not in DRIFT_VALUES or isinstance(value, (bool, str)):
            continue
        if isinstance(value, (int, float)) and math.isfinite(value):
            out[name] = float(value)
    return out


@dataclass(frozen=True)
class HealthFigures:
    """
    One tire's health over a window (shares in [0, 1]; NaN where nothing was there to judge).

    ``<f>_updates`` updates of filter f (``load``: normal load, ``mu``: friction level),
    ``<f>_nis_mean`` their mean NIS with its 95 % bounds ``<f>_nis_low`` .. ``<f>_nis_high``,
    ``<f>_nis_outside`` the share of single NIS outside the 95 % chi2(1) bounds (5 % when
    consistent), ``<f>_nis_above`` the share above the upper one (2.5 %), ``<f>_gated``
    the share rejected by the gate; ``passes_gated`` the share of valid passes with an update
    rejected; ``passes_refused`` and ``cycles_refused`` the shares refused (invalid profile;
    stale or invalid inputs); ``tread_force_rms_percent`` the RMS of the (Fx, Fy) difference
    tread minus model over ``tread_force_passes`` passes, in % of the model's mean Fz;
    ``calibration_drift`` the largest relative change of a learned calibration value from
    its first to its latest value (NaN until a learned calibration is fed); ``load_law_*`` the
    same NIS figures for the rounds of the vehicle's load law (the four loads against m g,
    with ``vehicle_mass``; the same for every tire of the vehicle, no rounds without it):
    a ``vehicle_mass`` far from the car's is a ``load_law_gated`` near 1.
    """

    cycles: int
    cycles_refused: float
    passes: int
    passes_refused: float
    passes_gated: float
    load_updates: int
    load_nis_mean: float
    load_nis_low: float
    load_nis_high: float
    load_nis_outside: float
    load_nis_above: float
    load_gated: float
    mu_updates: int
    mu_nis_mean: float
    mu_nis_low: float
    mu_nis_high: float
    mu_nis_outside: float
    mu_nis_above: float
    mu_gated: float
    tread_force_passes: int
    tread_force_rms_percent: float
    calibration_drift: float
    load_law_rounds: int
    load_law_nis_mean: float
    load_law_nis_low: float
    load_law_nis_high: float
    load_law_nis_outside: float
    load_law_nis_above: float
    load_law_gated: float

    def as_dict(self) -> dict:
        """Return the figures as plain types."""
        return asdict(self)


HEALTH_FIELDS = tuple(HealthFigures.__dataclass_fields__)


class _Nis:
    """Running count, NIS sum, values outside the single-value bounds and gated updates."""

    __slots__ = ('count', 'total', 'outside', 'above', 'gated')

    def __init__(self) -> None:
        self.count = 0
        self.total = 0.0
        self.outside = 0
        self.above = 0
        self.gated = 0

    def add(self, nis: float, gated: bool) -> None:
        low, high = nis_bounds(1)
        self.count += 1
        self.total += nis
        self.outside += not (low <= nis <= high)
        self.above += nis > high
        self.gated += bool(gated)

    def figures(self) -> tuple:
        n = self.count
        if not n:
            return 0, math.nan, math.nan, math.nan, math.nan, math.nan, math.nan
        low, high = nis_bounds(n)
        return n, self.total / n, low, high, self.outside / n, self.above / n, self.gated / n


def _share(part: int, whole: int) -> float:
    return part / whole if whole else math.nan


class TireHealth:
    """The running health figures of one tire (see the module docstring)."""

    def __init__(self) -> None:
        """Start an empty window."""
        self._model: deque = deque(maxlen=_MODEL_HISTORY)
        # Passes waiting for the cycles up to their stamp: live, a pass can arrive before the
        # cycle of its own stamp is published.
        self._waiting: deque = deque(maxlen=_MODEL_HISTORY)
        self.reset()

    def reset(self) -> None:
        """Start a new window (the OK cycles a later pass may need are kept)."""
        self._cycles = 0
        self._cycles_refused = 0
        self._passes = 0
        self._passes_refused = 0
        self._passes_gated = 0
        self._gated_stamp = math.nan
        self._nis = {'load': _Nis(), 'level': _Nis(), 'law': _Nis()}
        self._force_count = 0
        self._force_square = 0.0
        self._force_load = 0.0
        self._calibration_first: Optional[dict] = None
        self._calibration_latest: Optional[dict] = None

    def cycle(self, stamp: float, status: int, fx: float = math.nan, fy: float = math.nan,
              fz: float = math.nan) -> None:
        """Count one cycle at ``stamp`` [s]; an OK one's model force [N] is kept for passes."""
        self._cycles += 1
        if status in _REFUSED:
            self._cycles_refused += 1
        elif status == 0 and fz == fz:
            model = self._model
            if model and stamp < model[-1][0]:
                model.clear()
                self._waiting.clear()
            model.append((stamp, fx, fy, fz))
            waiting = self._waiting
            while waiting and waiting[0][0] <= stamp:
                self._compare(*waiting.popleft())

    def tread_pass(self, stamp: float, status: int, fx: float = math.nan,
                   fy: float = math.nan) -> None:
        """Count one tread pass; compare its force [N] with the model's at its stamp [s]."""
        self._passes += 1
        if status == _INVALID:
            self._passes_refused += 1
            return
        if not (math.isfinite(fx) and math.isfinite(fy)):
            return
        if self._model and self._model[-1][0] >= stamp:
            self._compare(stamp, fx, fy)
        else:
            self._waiting.append((stamp, fx, fy))

    def _compare(self, stamp: float, fx: float, fy: float) -> None:
        """Compare a pass's force with the latest OK cycle at or before its stamp."""
        for model_stamp, mx, my, mz in reversed(self._model):
            if model_stamp <= stamp:
                if stamp - model_stamp <= MODEL_MAX_AGE:
                    self._force_count += 1
                    self._force_square += (fx - mx) ** 2 + (fy - my) ** 2
                    self._force_load += mz
                return

    def innovation(self, kind: str, stamp: float, innovation: float, variance: float,
                   gated: bool) -> None:
        """
        Take one filter update: ``kind`` 'load', 'level' or 'law', the innovation, its variance.

        ``law`` is a round of the vehicle's load law. The signature of
        :attr:`TireEstimator.innovation_observer`; an update without a prediction (NaN) or a
        variance that is not positive is not judged. A rejected load-law round is no gated
        pass of this tire.
        """
        if not (math.isfinite(innovation) and variance > 0.0 and math.isfinite(variance)):
            return
        self._nis[kind].add(innovation * innovation / variance, gated)
        if gated and kind != 'law' and stamp != self._gated_stamp:
            # The load and level updates of one pass share its stamp: one gated pass.
            self._passes_gated += 1
            self._gated_stamp = stamp

    def calibration(self, values: Mapping[str, float]) -> None:
        """
        Take the learned calibration as it stands now (name -> value, SI units).

        The hook of the learned calibration (version 0.3): whoever holds it calls this as it
        is updated, e.g. ``health.calibration(calibration_values(record))`` for each tire's
        record; until something feeds it, the drift is NaN.
        """
        latest = {k: float(v) for k, v in values.items() if math.isfinite(float(v))}
        if self._calibration_first is None:
            self._calibration_first = latest
        self._calibration_latest = latest

    def _drift(self) -> float:
        first, latest = self._calibration_first, self._calibration_latest
        if not first or not latest:
            return math.nan
        drifts = [abs(latest[k] - v) / abs(v) if v else abs(latest[k])
                  for k, v in first.items() if k in latest]
        return max(drifts) if drifts else math.nan

    def figures(self) -> HealthFigures:
        """Return the figures of the window so far (waiting passes are compared now)."""
        while self._waiting:
            self._compare(*self._waiting.popleft())
        load = self._nis['load'].figures()
        level = self._nis['level'].figures()
        valid = self._passes - self._passes_refused
        n = self._force_count
        force = 100.0 * math.sqrt(self._force_square / n) / (self._force_load / n) \
            if n and self._force_load > 0.0 else math.nan
        return HealthFigures(
            self._cycles, _share(self._cycles_refused, self._cycles), self._passes,
            _share(self._passes_refused, self._passes), _share(self._passes_gated, valid),
            *load, *level, n, force, self._drift(), *self._nis['law'].figures())
