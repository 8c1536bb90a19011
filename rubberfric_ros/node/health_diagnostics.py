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
The health figures of one tire in the node's diagnostics, over each diagnostics period.

ROS-free glue between the node and :class:`~rubberfric_ros.core.estimation.health.TireHealth`:
:class:`HealthWindow` is attached to a tire's estimator (the filters' innovations), counts the
cycles and tread passes the node publishes, and gives the ``health.*`` diagnostic keys of the
period, which starts again with every diagnostics message. A period of 1 s holds about ten tread
passes per tire, so the mean NIS comes with its 95 % bounds for that many updates.
"""

from __future__ import annotations

import math

from rubberfric_ros.core.estimation.health import calibration_values, TireHealth

__all__ = ['HealthWindow']

# Diagnostic key -> (figure, digits).
_KEYS = (
    ('health.load_nis.updates', 'load_updates', None),
    ('health.load_nis.mean', 'load_nis_mean', 3),
    ('health.load_nis.bound_low', 'load_nis_low', 3),
    ('health.load_nis.bound_high', 'load_nis_high', 3),
    ('health.load_nis.outside_share', 'load_nis_outside', 3),
    ('health.mu_nis.updates', 'mu_updates', None),
    ('health.mu_nis.mean', 'mu_nis_mean', 3),
    ('health.mu_nis.bound_low', 'mu_nis_low', 3),
    ('health.mu_nis.bound_high', 'mu_nis_high', 3),
    ('health.mu_nis.outside_share', 'mu_nis_outside', 3),
    ('health.tread_force_rms [% of Fz]', 'tread_force_rms_percent', 2),
    ('health.passes.gated_share', 'passes_gated', 3),
    ('health.passes.refused_share', 'passes_refused', 3),
    ('health.cycles.refused_share', 'cycles_refused', 4),
    ('health.calibration_drift', 'calibration_drift', 4),
    ('health.load_law_nis.rounds', 'load_law_rounds', None),
    ('health.load_law_nis.mean', 'load_law_nis_mean', 3),
    ('health.load_law_nis.gated_share', 'load_law_gated', 3),
)


class HealthWindow:
    """One tire's health over the current diagnostics period."""

    def __init__(self) -> None:
        """Start an empty period."""
        self.health = TireHealth()

    def attach(self, estimator) -> None:
        """Receive the innovations of ``estimator`` (a TireEstimator)."""
        estimator.innovation_observer = self.health.innovation

    def cycle(self, result) -> None:
        """Count one cycle the node published (``result`` a CycleResult)."""
        wrench = result.wrench
        if wrench is None:
            self.health.cycle(result.stamp, int(result.status))
        else:
            self.health.cycle(result.stamp, int(result.status), wrench.fx, wrench.fy, wrench.fz)

    def tread(self, result, calibration=None) -> None:
        """
        Count one tread pass (``result`` a TreadResult); compare its force with the model's.

        ``calibration``, the tire's learned calibration after the pass (a TireCalibration),
        feeds the drift of the period.
        """
        if calibration is not None:
            self.health.calibration(calibration_values(calibration))
        wrench = result.wrench
        if wrench is None:
            self.health.tread_pass(result.stamp, int(result.status))
        else:
            self.health.tread_pass(result.stamp, int(result.status), wrench.fx, wrench.fy)

    def values(self) -> dict[str, str]:
        """Return the ``health.*`` diagnostic keys of the period so far ('nan': nothing seen)."""
        figures = self.health.figures()
        out = {}
        for key, name, digits in _KEYS:
            value = getattr(figures, name)
            if digits is None:
                out[key] = str(int(value))
            else:
                out[key] = f'{value:.{digits}f}' if math.isfinite(value) else 'nan'
        return out

    def start_period(self) -> None:
        """Begin the next period."""
        self.health.reset()
