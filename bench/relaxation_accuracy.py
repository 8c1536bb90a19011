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
The learned relaxation length against the world's, and what using it does (docs/accuracy.md).

Each bag is re-estimated offline through the node's code path with its ``vehicle.yaml`` three
times: as written (nothing learned), with ``relaxation_length_std`` 0.15 m (learned and
published, the cycles keep ``relaxation_length``), and with ``relaxation_source: learned``
too (the cycles use it). Printed per tire: the world's relaxation length at the static load
(its truth calibration), the learned value with its standard deviation at the end, the passes
that updated it, the force error and the Fx / Fy coverage without and with the learned value
used, and the CPU time of the three runs. Usage (repository root)::

    .venv/bin/python bench/relaxation_accuracy.py [--cases NAME...] [--out DIR]

Cases: the bundled bags by name, and the cases of ``bench/learn_accuracy.py`` (synthesised into
``--out`` when missing, scored from their own start time).
"""

from __future__ import annotations

import argparse
import io
from pathlib import Path
import sys
import time

import numpy as np
import pyarrow.parquet as pq

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / 'bench'))

from learn_accuracy import CASES, synth, truth_calibration, with_overrides  # noqa: E402, I100
from rubberfric_ros.analysis.accuracy import accuracy_by_tire  # noqa: E402
from rubberfric_ros.analysis.offline import evaluate_bag  # noqa: E402
from rubberfric_ros.analysis.paramfile import vehicle_setup  # noqa: E402
from rubberfric_ros.core.estimation.calibration import learned_calibration  # noqa: E402
from rubberfric_ros.sim.realistic import BUNDLED  # noqa: E402

VARIANTS = (('off', {}), ('published', {'relaxation_length_std': 0.15}),
            ('used', {'relaxation_length_std': 0.15, 'relaxation_source': 'learned'}))


def run(bag: Path, since: float, overrides: dict):
    """Return ({tire: TireAccuracy}, {tire: TireCalibration}, relaxation updates, CPU [s])."""
    setup = with_overrides(vehicle_setup(bag / 'vehicle.yaml'), overrides)
    vehicle = setup.estimator()
    cycles = io.BytesIO()
    start = time.process_time()
    evaluate_bag(str(bag), setup, cycles, io.BytesIO(), vehicle=vehicle)
    cpu = time.process_time() - start
    table = pq.read_table(io.BytesIO(cycles.getvalue()))
    if since > 0.0:
        table = table.filter(np.asarray(table['time_s']) >= since)
    excited = {name: channel.estimator._relaxation.excited
               for name, channel in vehicle.channels.items()}
    return accuracy_by_tire(table), learned_calibration(vehicle), excited, cpu


def main(argv=None) -> int:
    """Print the table rows of docs/accuracy.md, "The relaxation length"."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--cases', nargs='+', metavar='NAME',
                        default=list(BUNDLED) + ['slalom-swift', 'testdrive-swift',
                                                 'testdrive-power'])
    parser.add_argument('--out', default='/tmp/rubberfric_learn_bags')
    args = parser.parse_args(argv)
    synthetic = {case[0]: case for case in CASES}
    print('| bag | tire | sigma world [m] | learned [m] | (learned - world) / std | passes | '
          'force % | used | coverage Fx % | used | coverage Fy % | used |')
    print('|---|---|---|---|---|---|---|---|---|---|---|---|')
    cpu_rows = []
    for name in args.cases:
        if name in synthetic:
            _, scenario, seed, duration, since, extra = synthetic[name]
            bag = synth(Path(args.out), name, scenario, seed, extra, duration)
        elif name in BUNDLED:
            bag, since = ROOT / 'bags' / name, 0.0
        else:
            parser.error(f'unknown case {name!r}')
        truth = truth_calibration(bag)
        runs = {label: run(bag, since, overrides) for label, overrides in VARIANTS}
        off, used = runs['off'][0], runs['used'][0]
        learned, excited = runs['published'][1], runs['published'][2]
        for tire in off:
            cal, world = learned[tire], truth[tire]['relaxation_length']
            z = (cal.relaxation_length - world) / cal.relaxation_length_std
            print(f'| {name} | {tire} | {world:.3f} | {cal.relaxation_length:.3f} +- '
                  f'{cal.relaxation_length_std:.3f} | {z:+.1f} | {excited[tire]} | '
                  f'{off[tire].force_pct:.2f} | {used[tire].force_pct:.2f} | '
                  f'{100 * off[tire].coverage_fx:.1f} | {100 * used[tire].coverage_fx:.1f} | '
                  f'{100 * off[tire].coverage_fy:.1f} | {100 * used[tire].coverage_fy:.1f} |',
                  flush=True)
        cpu_rows.append((name, *(runs[label][3] for label, _ in VARIANTS)))
    print('\n| bag | CPU off [s] | learned, published | learned, used |')
    print('|---|---|---|---|')
    for name, *cpu in cpu_rows:
        print(f'| {name} | ' + ' | '.join(f'{value:.2f}' for value in cpu) + ' |')
    return 0


if __name__ == '__main__':
    sys.exit(main())
