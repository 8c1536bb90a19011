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
tire with the ratio of the two; the issue's goal is a ratio of at most 1.1. Beside it the 2-sigma
coverage of Fx and Fy (the share of cycles whose force error is within two reported standard
deviations) of both runs, and how well the variance the extrapolation adds describes what it
changes: over the cycles where it adds some, the force change between the two runs divided by
the square root of the variance added, z, by its median |z| (0.674 for a right variance and
a normal change, less if the variance is too large) and the share of |z| <= 2 (0.954). The
change also holds what differs between the runs for other reasons (the filters' states after
passes applied with other cycle forces, the transient slip): a heavy tail the median ignores.

The bundled bags carry their ground truth every fifth wheel-speed cycle, at the stamps of the
velocity samples, where extrapolating and interpolating give the same velocity: on them the
figures show only what the cycles in between change through the filters. To judge the
extrapolated cycles themselves, pass the directory of the same scenarios written with truth at
every cycle (``rubberfric synth <scenario> <dir>/<scenario> --truth-rate 500``, same seed)
as ``--bags``.

Run from the repository root: ``.venv/bin/python tools/sync_wait_accuracy.py [--bags DIR]``.
"""

from __future__ import annotations

import argparse
import io
import math
from pathlib import Path
import sys

import numpy as np
import pyarrow.parquet as pq

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from rubberfric_ros.analysis import offline  # noqa: E402
from rubberfric_ros.analysis.accuracy import accuracy_by_tire  # noqa: E402
from rubberfric_ros.analysis.paramfile import default_parameter_file, vehicle_setup  # noqa: E402
from rubberfric_ros.core.estimation.vehicle import VehicleEstimator  # noqa: E402


def accuracy(bag: Path, sync_wait=None) -> tuple:
    """Return ({tire: TireAccuracy}, cycle table) of one run (``sync_wait`` [s] or as set)."""
    setup = vehicle_setup(default_parameter_file(bag))
    vehicle = setup.estimator()
    if sync_wait is not None:
        vehicle = VehicleEstimator({t: ch.config.with_parameters({'sync_wait': sync_wait})
                                    for t, ch in vehicle.channels.items()},
                                   vehicle.vehicle_mass)
    cycles = io.BytesIO()
    offline.evaluate_bag(bag, setup, cycles, io.BytesIO(), vehicle=vehicle)
    table = pq.read_table(io.BytesIO(cycles.getvalue()))
    return accuracy_by_tire(table), table


def added_calibration(at_stamp, at_once, tire: str) -> tuple:
    """
    Return (median |z_x|, median |z_y|, share |z_x| <= 2, share |z_y| <= 2, cycles) of a tire.

    z is the force change from the run at the stamp to the run with sync_wait 0 over the
    square root of the variance the latter adds, on the OK cycles of both where it adds some.
    """
    def rows(table):
        keep = (np.asarray(table['tire']) == tire) & (np.asarray(table['status']) == 0)
        stamps = np.asarray(table['stamp_ns'])[keep]
        return {name: dict(zip(stamps.tolist(), np.asarray(table[name])[keep].tolist()))
                for name in ('fx_n', 'fy_n', 'force_x_variance', 'force_y_variance')}
    a, b = rows(at_stamp), rows(at_once)
    common = sorted(set(a['fx_n']) & set(b['fx_n']))
    out = []
    for force, variance in (('fx_n', 'force_x_variance'), ('fy_n', 'force_y_variance')):
        change = np.array([b[force][t] - a[force][t] for t in common])
        added = np.array([b[variance][t] - a[variance][t] for t in common])
        use = added > 0.0
        z = change[use] / np.sqrt(added[use])
        out.append((float(np.median(np.abs(z))) if z.size else math.nan,
                    float(np.mean(np.abs(z) <= 2.0)) if z.size else math.nan, int(use.sum())))
    return out[0][0], out[1][0], out[0][1], out[1][1], min(out[0][2], out[1][2])


def main() -> int:
    """Print the table and the largest ratio."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--bags', type=Path, default=ROOT / 'bags',
                        help='directory of bag directories (default: the bundled bags)')
    args = parser.parse_args()
    if not args.bags.is_dir():
        print(f'sync_wait_accuracy: no directory {args.bags}', file=sys.stderr)
        return 2
    bags = sorted(p for p in args.bags.iterdir() if (p / 'metadata.yaml').is_file())
    print('| bag | tire | force RMS at the stamp [% Fz] | with sync_wait 0 | ratio '
          '| Fx, Fy 2-sigma coverage at the stamp | with sync_wait 0 '
          '| change / added std: median Fx, Fy | within 2 added std |')
    print('|---|---|---|---|---|---|---|---|---|')
    worst = 0.0
    lowest = [1.0, 1.0, 1.0, 1.0]
    for bag in bags:
        (at_stamp, stamp_table), (at_once, once_table) = accuracy(bag), accuracy(bag, 0.0)
        for tire, a in at_stamp.items():
            b = at_once[tire]
            zx, zy, cx, cy, _ = added_calibration(stamp_table, once_table, tire)
            ratio = b.force_pct / a.force_pct
            worst = max(worst, ratio)
            figures = (a.coverage_fx, a.coverage_fy, b.coverage_fx, b.coverage_fy)
            lowest = [min(x, y) for x, y in zip(lowest, figures)]
            print(f'| {bag.name} | {tire} | {a.force_pct:.2f} | {b.force_pct:.2f} '
                  f'| {ratio:.3f} | {a.coverage_fx:.3f}, {a.coverage_fy:.3f} '
                  f'| {b.coverage_fx:.3f}, {b.coverage_fy:.3f} | {zx:.2f}, {zy:.2f} '
                  f'| {cx:.3f}, {cy:.3f} |')
    print(f'\nlargest ratio {worst:.3f} (goal <= 1.1)')
    print(f'lowest coverage Fx, Fy: at the stamp {lowest[0]:.3f}, {lowest[1]:.3f}; '
          f'with sync_wait 0 {lowest[2]:.3f}, {lowest[3]:.3f}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
