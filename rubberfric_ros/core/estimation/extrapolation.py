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
How far an input extrapolated past its last sample may be from the one interpolated there.

A cycle evaluated without waiting for the input sample after its stamp (``sync_wait`` 0, or a
wait that ran out) uses the last sample ``v_k`` moved along the last slope
``s_k = (v_k - v_(k-1)) / T_k``: ``v_k + h s_k`` at ``h`` past ``t_k``. Had it waited, it would
have interpolated towards the next sample, ``v_k + h s_(k+1)``. The two differ by ``h q`` with the
slope change ``q = s_(k+1) - s_k``, so the variance of what extrapolating adds is
``h^2 E[q q^T]``. The slope change is measured each time a sample arrives (the residual of the
last extrapolation by one interval, divided by that interval): :class:`SlopeMoments` keeps a
running mean of ``q q^T`` over the last :data:`MEMORY` samples, and of ``s s^T`` for a sample
held without a slope (no usable previous one: the interpolation would move along a slope not
known, ``h^2 E[s s^T]``).
Beyond one interval the extrapolation stops moving (it is capped there) while the interpolation
would go on along ``s_(k+1)``: ``(h - T)^2 E[s s^T]`` is added (the cross term of q and s is left
out). Noise in the samples is in q as it is in the interpolation's difference: measured, no floor.

A quadratic ``v = a + b t + c t^2`` sampled every T has ``q = 2 c T`` at every sample, so the
variance is ``(2 c T h)^2``: the square of the extrapolation's distance from the interpolation.

Consecutive slope changes are correlated: the same for a smooth manoeuvre (correlation 1),
-2/3 at lag 1, 1/6 at lag 2 and 0 beyond for white sensor noise (q is its second difference).
A model that averages the inputs of several intervals (the transient slip) needs that: the
moments keep the correlation of q at lags 1 to :data:`LAGS` (:meth:`SlopeMoments.correlations`,
the components pooled).
"""

from __future__ import annotations

from collections import deque
import math
from typing import Optional, Sequence

__all__ = ['MEMORY', 'LAGS', 'SlopeMoments']

# Samples the running means remember (an exponential window after the first MEMORY): 0.5 s of a
# 100 Hz velocity, long enough for a stable mean, short enough to follow a manoeuvre.
MEMORY = 50
# Lags of the slope changes' correlation kept.
LAGS = 8
# Samples taken but not yet folded into the moments, at most: the moments are needed only when
# a cycle is extrapolated (with the default sync_wait, rarely), so samples wait until then; a
# longer wait keeps the last PENDING (four memories: what the means would still remember).
PENDING = 4 * MEMORY


def _packed_outer(values: Sequence[float]) -> tuple:
    """Return the distinct entries of v v^T: the diagonal, then (0, 1), (0, 2), (1, 2)."""
    n = len(values)
    diagonal = tuple(v * v for v in values)
    if n == 1:
        return diagonal
    return diagonal + tuple(values[i] * values[j] for i in range(n) for j in range(i + 1, n))


class SlopeMoments:
    """
    Running second moments of the slope and of the slope change of a sampled vector signal.

    Feed the samples with :meth:`add` as they arrive; :meth:`covariance` returns the variance of
    an extrapolation (module docstring). Entries are packed: the diagonal, then the upper
    triangle row by row ((0, 1), (0, 2), (1, 2) for three components). The samples are folded
    in when a figure is asked for (up to :data:`PENDING` of them; older ones left out).
    """

    def __init__(self, size: int, memory: int = MEMORY) -> None:
        """Create empty moments of a ``size``-component signal."""
        self.size = int(size)
        self.memory = int(memory)
        self._last: Optional[tuple] = None
        self._slope: Optional[tuple] = None
        self._slopes = 0
        self._changes = 0
        self._slope_moment: Optional[tuple] = None
        self._change_moment: Optional[tuple] = None
        self._pending: deque = deque()
        self._dropped = False
        # Running means of q_k . q_(k-1), q_k . q_(k-2) and q_k . q_k (the components pooled).
        self._recent: list = []
        self._lag_counts = [0] * LAGS
        self._lags = [0.0] * LAGS
        self._power = 0.0

    def restart(self) -> None:
        """Forget the last sample and slope (a new timeline); the moments are kept."""
        self._pending.append(None)

    def _restart(self) -> None:
        self._last = None
        self._slope = None
        self._recent = []

    @property
    def slopes(self) -> int:
        """Return how many slopes the moments hold."""
        self._fold()
        return self._slopes

    @property
    def changes(self) -> int:
        """Return how many slope changes the moments hold."""
        self._fold()
        return self._changes

    @property
    def slope_moment(self) -> Optional[tuple]:
        """Return the running mean of s s^T, packed (None: no slope yet)."""
        self._fold()
        return self._slope_moment

    @property
    def change_moment(self) -> Optional[tuple]:
        """Return the running mean of q q^T, packed (None: no slope change yet)."""
        self._fold()
        return self._change_moment

    def add(self, stamp: float, values: Sequence[float], max_gap: float) -> None:
        """
        Take a sample of the signal at ``stamp`` [s].

        A sample more than ``max_gap`` [s] after the previous one (a dropout) starts a new chain:
        the slope across the gap is not one the extrapolation would use. A sample not after the
        previous one, or with a non-finite entry, restarts the chain and adds nothing.
        """
        pending = self._pending
        if len(pending) >= PENDING:
            # The oldest waiting sample is left out: the chain restarts after it.
            pending.popleft()
            self._dropped = True
        pending.append((stamp, values, max_gap))

    def _fold(self) -> None:
        """Fold the waiting samples into the moments, in the order they came."""
        pending = self._pending
        if self._dropped:
            self._dropped = False
            self._restart()
        while pending:
            sample = pending.popleft()
            if sample is None:
                self._restart()
            else:
                self._take(*sample)

    def _take(self, stamp: float, values: Sequence[float], max_gap: float) -> None:
        if not all(math.isfinite(v) for v in values) or not math.isfinite(stamp):
            self._restart()
            return
        last = self._last
        self._last = (stamp, tuple(values))
        if last is None or not 0.0 < stamp - last[0] <= max_gap:
            self._slope = None
            self._recent = []
            return
        interval = stamp - last[0]
        slope = tuple((v - u) / interval for v, u in zip(values, last[1]))
        self._slopes += 1
        self._slope_moment = self._mean(self._slope_moment, self._slopes, _packed_outer(slope))
        previous, self._slope = self._slope, slope
        if previous is None:
            return
        change = tuple(s - p for s, p in zip(slope, previous))
        self._changes += 1
        self._change_moment = self._mean(self._change_moment, self._changes,
                                         _packed_outer(change))
        w = 1.0 / min(self._changes, self.memory)
        self._power += w * (sum(c * c for c in change) - self._power)
        for lag, earlier in enumerate(reversed(self._recent)):
            self._lag_counts[lag] += 1
            product = sum(c * e for c, e in zip(change, earlier))
            self._lags[lag] += (product - self._lags[lag]) / min(self._lag_counts[lag],
                                                                 self.memory)
        self._recent = (self._recent + [change])[-LAGS:]

    def correlations(self) -> tuple:
        """
        Return the correlations of q at lags 1 to :data:`LAGS` [-], each in [-1, 1].

        1.0 (the same slope change throughout: the larger variance for an average of
        extrapolations) while fewer than two lagged pairs were seen.
        """
        self._fold()
        if self._power <= 0.0:
            return (1.0,) * LAGS
        return tuple(max(-1.0, min(1.0, lag / self._power)) if count >= 2 else 1.0
                     for lag, count in zip(self._lags, self._lag_counts))

    def _mean(self, mean: Optional[tuple], count: int, value: tuple) -> tuple:
        if mean is None:
            return value
        w = 1.0 / min(count, self.memory)
        return tuple(m + w * (x - m) for m, x in zip(mean, value))

    def covariance(self, horizon: float, interval: float) -> Optional[tuple]:
        """
        Return the packed covariance of a sample extrapolated ``horizon`` [s] past its stamp.

        ``interval`` [s] is the interval of the slope it was extrapolated along (0: held, no
        slope). None while the moments it needs are not known yet (the first samples).
        """
        h = abs(horizon)
        if interval > 0.0:
            change = self.change_moment
            if change is None:
                return None
            beyond = h - interval
            if beyond > 0.0 and self.slope_moment is not None:
                h2, b2 = h * h, beyond * beyond
                return tuple(h2 * c + b2 * s for c, s in zip(change, self.slope_moment))
            h2 = h * h
            return tuple(h2 * c for c in change)
        if self.slope_moment is None:
            return None
        h2 = h * h
        return tuple(h2 * s for s in self.slope_moment)
