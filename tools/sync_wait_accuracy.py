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
Force accuracy with ``sync_wait: 0`` (extrapolated velocity) against interpolation at the stamp.

Each bundled bag is re-estimated twice offline, with its parameters as they are and with
``sync_wait`` 0 for every tire (a cycle then runs as soon as its wheel speed arrives, the
velocity extrapolated along the last two samples), and the force RMS error against the ground
truth (% of the tire's mean true Fz, :mod:`rubberfric_ros.analysis.accuracy`) is printed per
tire with the ratio of the two; the issue's goal is a ratio of at most 1.1.

Run from the repository root: ``.venv/bin/python tools/sync_wait_accuracy.py``.
"""

from __future__ import annotations

import io
from pathlib import Path
import sys

import pyarrow.parquet as pq

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from rubberfric_ros.analysis import offline  # noqa: E402
from rubberfric_ros.analysis.accuracy import accuracy_by_tire  # noqa: E402
from rubberfric_ros.analysis.paramfile import default_parameter_file, vehicle_setup  # noqa: E402
from rubberfric_ros.core.estimation.vehicle import VehicleEstimator  # noqa: E402


def force_errors(bag: Path, sync_wait=None) -> dict:
    """Return {tire: force RMS [% of mean Fz]} of one offline run (``sync_wait`` [s] or as set)."""
    setup = vehicle_setup(default_parameter_file(bag))
    vehicle = setup.estimator()
    if sync_wait is not None:
        vehicle = VehicleEstimator({t: ch.config.with_parameters({'sync_wait': sync_wait})
                                    for t, ch in vehicle.channels.items()},
                                   vehicle.vehicle_mass)
    cycles = io.BytesIO()
    offline.evaluate_bag(bag, setup, cycles, io.BytesIO(), vehicle=vehicle)
    table = pq.read_table(io.BytesIO(cycles.getvalue()))
    return {t: a.force_pct for t, a in accuracy_by_tire(table).items()}


def main() -> int:
    """Print the table and the largest ratio."""
    bags = sorted(p for p in (ROOT / 'bags').iterdir() if (p / 'metadata.yaml').is_file())
    print('| bag | tire | force RMS at the stamp [% Fz] | with sync_wait 0 | ratio |')
    print('|---|---|---|---|---|')
    worst = 0.0
    for bag in bags:
        at_stamp, at_once = force_errors(bag), force_errors(bag, 0.0)
        for tire, value in at_stamp.items():
            ratio = at_once[tire] / value
            worst = max(worst, ratio)
            print(f'| {bag.name} | {tire} | {value:.2f} | {at_once[tire]:.2f} | {ratio:.3f} |')
    print(f'\nlargest ratio {worst:.3f} (goal <= 1.1)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
