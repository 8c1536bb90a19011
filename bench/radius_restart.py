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
The rolling radius per load after a restart from a saved calibration (docs/accuracy.md, I13).

Each bundled bag is re-estimated offline with its own ``vehicle.yaml``; its learned
calibration is saved as ``~/save_calibration`` saves it and read back twice: as saved (eta,
the radius's fall with load, kept) and with eta taken out of the file (a restart from eta's
prior 0 +- 0.3, what a saved calibration did before it kept eta). Printed per tire at 60 % and
140 % of the static load: the error of R_e(Fz) [mm] against the world's true rolling radius at
that load (its truth calibration) and the error over the reported standard deviation (z), at
the end of the drive and at the start of each restart. Usage (repository root)::

    .venv/bin/python bench/radius_restart.py [BAG...]   (default: bags/slalom bags/braking_in_turn)
"""

from __future__ import annotations

import io
import json
import math
from pathlib import Path
import sys
import tempfile

from rubberfric_ros.analysis.offline import evaluate_bag
from rubberfric_ros.analysis.paramfile import vehicle_setup
from rubberfric_ros.core.estimation.calibration import learned_calibration
from rubberfric_ros.support.calibration_file import parameters_document
import yaml

ROOT = Path(__file__).resolve().parent.parent
DEFAULT = ('bags/slalom', 'bags/braking_in_turn')
ETA = ('effective_radius_deflection', 'effective_radius_deflection_std')


def _truth(bag: Path) -> dict:
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text(encoding='utf-8'))
    return json.loads(meta['rosbag2_bagfile_information']['custom_data'][
        'rubberfric.truth_calibration'])


def restarts(bag: Path, folder: Path) -> tuple:
    """Return (setup, the estimator at the end, restarted as saved, restarted without eta)."""
    setup = vehicle_setup(str(bag / 'vehicle.yaml'))
    vehicle = setup.estimator()
    evaluate_bag(str(bag), setup, io.BytesIO(), io.BytesIO(), vehicle=vehicle)
    node_values = {k: v for k, v in setup.node[setup.nodes[0]].items() if k != 'tires'}
    saved = folder / f'{bag.name}.yaml'
    saved.write_text(parameters_document('/**/estimator', node_values, setup.values,
                                         setup.tires, learned_calibration(vehicle)),
                     encoding='utf-8')
    doc = yaml.safe_load(saved.read_text(encoding='utf-8'))
    for tire in setup.tires:
        for name in ETA:
            doc['/**/estimator']['ros__parameters'][tire].pop(name, None)
    without = folder / f'{bag.name}-without-eta.yaml'
    without.write_text(yaml.safe_dump(doc), encoding='utf-8')
    return (setup, vehicle, vehicle_setup(str(saved)).estimator(),
            vehicle_setup(str(without)).estimator())


def main(argv: list) -> int:
    """Print the table of every bag."""
    with tempfile.TemporaryDirectory() as tmp:
        for argument in argv or DEFAULT:
            bag = Path(argument) if Path(argument).is_absolute() else ROOT / argument
            truth = _truth(bag)
            setup, *runs = restarts(bag, Path(tmp))
            print(f'{bag.name}: R_e(Fz) error [mm] and z, at the end / restarted as saved / '
                  'restarted without eta')
            for tire in setup.tires:
                for point in truth[tire]['load_law']:
                    if point['load_share'] not in (0.6, 1.4):
                        continue
                    row = [f'  {tire:4} {point["load_share"]:4.1f} Fz']
                    for vehicle in runs:
                        radius, variance = vehicle.channels[tire].estimator.rolling_radius(
                            load=point['load'])
                        error = radius - point['rolling_radius']
                        row.append(f'{1e3 * error:+7.3f} {error / math.sqrt(variance):+5.1f}')
                    print('   '.join(row))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
