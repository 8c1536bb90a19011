"""
Latest-sample synchroniser: the newest sample of each input with its stamp, aged on request.

The estimator cycle is driven by one input (wheel speed); the others (velocity, steering) are
used as their latest sample if it is no older than ``max_age`` relative to the cycle stamp.
Stamps are message stamps [s], not arrival times, so a replayed bag gives the same result.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Any, Generic, Optional, TypeVar

__all__ = ['Sample', 'LatestSampleSync']

T = TypeVar('T')


@dataclass(frozen=True)
class Sample(Generic[T]):
    """One stored sample: its ``stamp`` [s] and ``value``."""

    stamp: float
    value: T


class LatestSampleSync:
    """
    Keep the latest sample per named input; return it only while fresh.

    ``future_tolerance`` [s] is how far a sample may lie ahead of the cycle stamp and still be
    used (clock jitter between sensors). ``jump_back`` [s]: a stamp older than the newest stamp
    seen by more than this is taken as the clock jumping backwards (a bag restarted, a simulator
    reset) and clears every input, so no sample from the old timeline is used on the new one.
    """

    def __init__(self, future_tolerance: float = 0.01, jump_back: float = 1.0) -> None:
        """Create an empty synchroniser (tolerances in seconds, both >= 0)."""
        if not (math.isfinite(future_tolerance) and future_tolerance >= 0.0):
            raise ValueError(
                f'future_tolerance must be finite and >= 0 s, got {future_tolerance!r}')
        if not (math.isfinite(jump_back) and jump_back >= 0.0):
            raise ValueError(f'jump_back must be finite and >= 0 s, got {jump_back!r}')
        self.future_tolerance = float(future_tolerance)
        self.jump_back = float(jump_back)
        self._samples: dict[str, Sample[Any]] = {}
        self._newest = -math.inf
        self.resets = 0

    def _observe(self, stamp: float) -> None:
        if stamp < self._newest - self.jump_back:
            self.reset()
            self.resets += 1
        self._newest = max(self._newest, stamp)

    def put(self, name: str, stamp: float, value: Any) -> None:
        """Store ``value`` as the latest sample of ``name`` at ``stamp`` [s]."""
        stamp = float(stamp)
        if not math.isfinite(stamp):
            raise ValueError(f'stamp of {name!r} must be finite, got {stamp!r}')
        self._observe(stamp)
        self._samples[name] = Sample(stamp, value)

    def observe(self, stamp: float) -> None:
        """Note a cycle stamp [s] (detects a backward jump of the driving input)."""
        stamp = float(stamp)
        if math.isfinite(stamp):
            self._observe(stamp)

    def latest(self, name: str) -> Optional[Sample[Any]]:
        """Return the latest sample of ``name`` regardless of age, or None."""
        return self._samples.get(name)

    def age(self, name: str, stamp: float) -> float:
        """Return the age [s] of ``name``'s latest sample at ``stamp`` (inf when none)."""
        sample = self._samples.get(name)
        if sample is None:
            return math.inf
        return float(stamp) - sample.stamp

    def get(self, name: str, stamp: float, max_age: float) -> Optional[Sample[Any]]:
        """
        Return the latest sample of ``name`` if fresh at the cycle ``stamp`` [s], else None.

        Fresh: ``-future_tolerance <= stamp - sample.stamp <= max_age`` [s].
        """
        sample = self._samples.get(name)
        if sample is None:
            return None
        age = float(stamp) - sample.stamp
        if age > max_age or age < -self.future_tolerance:
            return None
        return sample

    def reset(self) -> None:
        """Forget every sample and the newest stamp seen."""
        self._samples.clear()
        self._newest = -math.inf
