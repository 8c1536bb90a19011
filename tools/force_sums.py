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
How the four tires' force errors add up: what the forces' sums against m a could learn.

The vehicle knows its mass and its accelerations, so the sums of the four tires' forces are
known up to the drag (m a_x = sum F_x - D) and exactly laterally (m a_y = sum F_y). A bias the
four tires share (a tread gain, a pressure shape, a friction level read low on every tire)
shows in the sums; an error of opposite sign on the left and the right (a slip error that
follows the load transfer, as a rolling radius that changes with load) cancels in them and is
invisible. Each bundled bag is re-estimated offline with its ``vehicle.yaml`` and, over the
ground-truth stamps where all four tires have an OK cycle, this prints per force component the
RMS error of each tire, the RMS and the mean of the four errors' sum, and the correlation of
the errors between the tires of an axle (fl-fr, rl-rr) and of a side (fl-rl). Figures in % of
the mean true Fz of one tire. The errors are summed in the tire frames (the front road-wheel
angles stay below a few degrees in these drives, so the frames' difference is a small part of
the sums).

Run from the repository root: ``.venv/bin/python tools/force_sums.py [BAG ...]`` (the bundled
bags by default; about 5 s a bag).
"""

from __future__ import annotations

import argparse
import io
from pathlib import Path
import sys

import numpy as np
import pyarrow.parquet as pq

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from rubberfric_ros.analysis.offline import evaluate_to_bytes  # noqa: E402
from rubberfric_ros.analysis.paramfile import default_parameter_file, vehicle_setup  # noqa: E402

TIRES = ('fl', 'fr', 'rl', 'rr')


def force_errors(bag: Path) -> tuple[dict, float]:
    """Return ({component: (stamps x 4) errors [N]}, mean true Fz of one tire [N])."""
    result = evaluate_to_bytes(str(bag), vehicle_setup(default_parameter_file(bag)))
    rows = pq.read_table(io.BytesIO(result['cycles'])).to_pylist()
    by_stamp: dict = {}
    for row in rows:
        if row['truth'] and row['status'] == 0:
            by_stamp.setdefault(row['stamp_ns'], {})[row['tire']] = row
    complete = [tires for _, tires in sorted(by_stamp.items()) if len(tires) == len(TIRES)]
    errors = {axis: np.array([[tires[t][f'f{axis}_n'] - tires[t][f'true_f{axis}_n']
                               for t in TIRES] for tires in complete]) for axis in 'xy'}
    load = float(np.mean([[tires[t]['true_fz_n'] for t in TIRES] for tires in complete]))
    return errors, load


def main() -> int:
    """Print the table (module docstring)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('bags', nargs='*', type=Path,
                        help='bag folders (default: the bundled bags)')
    args = parser.parse_args()
    bags = args.bags or sorted(p.parent for p in (ROOT / 'bags').glob('*/vehicle.yaml'))
    print('| bag | force | RMS fl | fr | rl | rr | sum RMS | sum mean '
          '| corr fl-fr | rl-rr | fl-rl |')
    print('|---|---|---|---|---|---|---|---|---|---|---|')
    for bag in bags:
        errors, load = force_errors(bag)
        for axis, e in errors.items():
            per = np.sqrt(np.mean(e * e, axis=0)) / load * 100.0
            total = e.sum(axis=1)
            c = np.corrcoef(e.T)
            print(f'| {bag.name} | F{axis} | ' + ' | '.join(f'{v:.2f}' for v in per)
                  + f' | {np.sqrt(np.mean(total ** 2)) / load * 100.0:.2f} '
                  f'| {np.mean(total) / load * 100.0:+.2f} '
                  f'| {c[0, 1]:+.2f} | {c[2, 3]:+.2f} | {c[0, 2]:+.2f} |')
    return 0


if __name__ == '__main__':
    sys.exit(main())
