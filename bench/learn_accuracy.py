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
Accuracy of the learning estimator on mismatched worlds (docs/accuracy.md, "Learning the tire").

Each case is a bag of ``rubberfric synth`` in the realistic world with its own tire laws and the
nominal calibration (what a user has), re-estimated offline through the node's code path with
its ``vehicle.yaml``, once as written (``vehicle_mass`` set: the vehicle's load law learns) and
once with ``vehicle_mass`` 0 (nothing learns the load law: the 0.2 behaviour plus the honest
variance). Scored per tire by :mod:`rubberfric_ros.analysis.accuracy` over the cycles from
10 s on (2 s on the scenarios that slow the car down and cannot run longer than their
default). Usage (repository root)::

    .venv/bin/python bench/learn_accuracy.py [--out DIR] [--quick] [--cases NAME...]
        [--set NAME=VALUE ...] [--no-load-law]

``--set`` changes an estimator parameter on every tire (``--set mu_fall_shape=none``: the
level without its fall with sliding speed, docs/accuracy.md); ``--no-load-law`` leaves out the
learned load-law table (one re-estimation less per case).

The 18 s ``test_drive`` is the issue's drive: 10 s of ordinary driving, then a turn, braking in
the turn and a friction step 1.0 -> 0.5. Synthesising a 20 s bag takes about a minute on one
core; ``--quick`` runs the two test drives.
"""

from __future__ import annotations

import argparse
import io
import json
import math
from pathlib import Path
import subprocess
import sys
from typing import Optional

import numpy as np
import pyarrow.parquet as pq

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from rubberfric_ros.analysis.accuracy import accuracy_by_tire  # noqa: E402
from rubberfric_ros.analysis.offline import evaluate_bag, evaluate_to_bytes  # noqa: E402
from rubberfric_ros.analysis.paramfile import vehicle_setup  # noqa: E402
from rubberfric_ros.core.estimation.load_law import corrected_load, law_variance  # noqa: E402
import yaml  # noqa: E402

# (name, scenario, seed, duration [s], scored from [s], extra synth options): laws and sensors
# the estimator does not share (the world's defaults: MF-Swift contact length, or a power law).
CASES = (
    ('testdrive-swift', 'test_drive', 11, None, 10.0, ()),
    ('testdrive-power', 'test_drive', 12, None, 10.0, ('--contact-law', 'power')),
    ('slalom-swift', 'slalom', 3, 20.0, 10.0, ()),
    ('mustep-power', 'mu_step', 4, None, 2.0, ('--contact-law', 'power')),
    ('bit-swift', 'braking_in_turn', 1, None, 2.0, ()),
    ('bit-power', 'braking_in_turn', 2, None, 2.0, ('--contact-law', 'power')),
    ('split-swift', 'split_mu', 5, None, 2.0, ()),
    ('cornering-power', 'cornering', 6, 20.0, 10.0, ('--contact-law', 'power')),
)


def synth(out: Path, name: str, scenario: str, seed: int, extra: tuple,
          duration: Optional[float]) -> Path:
    """Write the bag of one case (kept when it exists) and return its folder."""
    bag = out / name
    if not (bag / 'vehicle.yaml').exists():
        length = () if duration is None else ('--duration', str(duration))
        subprocess.run([sys.executable, '-m', 'rubberfric_ros.cli', 'synth', scenario, str(bag),
                        '--seed', str(seed), *length, '--force', *extra],
                       check=True, cwd=ROOT, stdout=subprocess.DEVNULL)
    return bag


def score(bag: Path, mass: bool, since: float, overrides: Optional[dict] = None) -> dict:
    """Return {tire: TireAccuracy} of one bag, with or without the vehicle mass."""
    setup = with_overrides(vehicle_setup(bag / 'vehicle.yaml'), overrides)
    if not mass:
        setup = type(setup)(setup.path, setup.layout, setup.tires, setup.values, setup.nodes,
                            {k: {**v, 'vehicle_mass': 0.0} for k, v in setup.node.items()})
    result = evaluate_to_bytes(str(bag), setup)
    if 'error' in result:
        raise SystemExit(f'{bag}: {result["error"]}')
    table = pq.read_table(io.BytesIO(result['cycles']))
    keep = np.asarray(table['time_s']) >= since
    return accuracy_by_tire(table.filter(keep))


def with_overrides(setup, overrides: Optional[dict]):
    """Return ``setup`` with estimator parameters set alike on every tire."""
    if not overrides:
        return setup
    values = dict(setup.values)
    for tire in setup.tires:
        for name, value in overrides.items():
            values[f'{tire}.{name}' if tire else name] = value
    return type(setup)(setup.path, setup.layout, setup.tires, values, setup.nodes, setup.node)


def parse_override(text: str) -> tuple:
    """Return (name, value) of NAME=VALUE, the value read as YAML (a number, a word)."""
    name, sep, value = text.partition('=')
    if not sep or not name:
        raise argparse.ArgumentTypeError(f'expected NAME=VALUE, got {text!r}')
    return name, yaml.safe_load(value)


def truth_calibration(bag: Path) -> dict:
    """Return the world's own calibration truth written into the bag's metadata."""
    for line in (bag / 'metadata.yaml').read_text(encoding='utf-8').splitlines():
        if 'rubberfric.truth_calibration:' in line:
            return json.loads(yaml.safe_load(line.split(':', 1)[1]))
    return {}


def load_law_rows(name: str, bag: Path, overrides: Optional[dict] = None) -> list[str]:
    """Return table rows: the learned load law against the world's at 60 % and 140 % load."""
    setup = with_overrides(vehicle_setup(bag / 'vehicle.yaml'), overrides)
    vehicle = setup.estimator()
    evaluate_bag(bag, setup, io.BytesIO(), io.BytesIO(), vehicle=vehicle)
    rows = []
    for tire, own in truth_calibration(bag).items():
        config = vehicle.channels[tire].config
        theta, variance = vehicle.load_law.thetas()[tire]
        cells = []
        for point in own['load_law']:
            if point['load_share'] not in (0.6, 1.4):
                continue
            chord = point['calibrated_chord_load']
            load = corrected_load(chord, config.normal_load, theta)
            std = math.sqrt(law_variance(load, config.normal_load, theta, variance))
            error = 100.0 * (load - point['load']) / point['load']
            chord_error = 100.0 * (chord - point['load']) / point['load']
            cells.append(f'{chord_error:+.1f} | {error:+.1f} | {100 * std / point["load"]:.1f} | '
                         f'{"yes" if abs(load - point["load"]) <= 2 * std else "no"}')
        rows.append(f'| {name} | {tire} | {theta:+.3f} +- {math.sqrt(variance):.3f} | '
                    + ' | '.join(cells) + ' |')
    return rows


def main(argv=None) -> int:
    """Run the cases and print one markdown table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--out', default='/tmp/rubberfric_learn_bags')
    parser.add_argument('--quick', action='store_true')
    parser.add_argument('--cases', nargs='+', metavar='NAME',
                        help='run only these cases (names of the first column)')
    parser.add_argument('--set', dest='overrides', action='append', type=parse_override,
                        default=[], metavar='NAME=VALUE',
                        help='set an estimator parameter on every tire (repeatable), e.g. '
                             'mu_fall_shape=none')
    parser.add_argument('--no-load-law', action='store_true',
                        help='leave out the learned load-law table (one run less per case)')
    args = parser.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    print('| case | vehicle_mass | tire | force % | Fz % | mu RMS error | coverage Fz | '
          'coverage mu | coverage Fx | coverage Fy |')
    print('|---|---|---|---|---|---|---|---|---|---|')
    cases = CASES[:2] if args.quick else CASES
    if args.cases:
        unknown = set(args.cases) - {case[0] for case in CASES}
        if unknown:
            parser.error(f'unknown case(s): {", ".join(sorted(unknown))}')
        cases = tuple(case for case in CASES if case[0] in args.cases)
    laws = []
    for name, scenario, seed, duration, since, extra in cases:
        bag = synth(out, name, scenario, seed, extra, duration)
        overrides = dict(args.overrides)
        if not args.no_load_law:
            laws.extend(load_law_rows(name, bag, overrides))
        for mass in (True, False):
            for tire, a in score(bag, mass, since, overrides).items():
                mu_error = a.level_rms
                print(f'| {name} | {"set" if mass else "0"} | {tire} | {a.force_pct:.2f} | '
                      f'{a.load_pct:.2f} | {mu_error:.3f} | {100 * a.coverage_load:.0f} | '
                      f'{100 * a.coverage_level:.0f} | {100 * a.coverage_fx:.0f} | '
                      f'{100 * a.coverage_fy:.0f} |', flush=True)
    print()
    print("Learned load law at the end of each bag against the world's: error of the "
          'calibrated chord and of the learned law at 60 % and 140 % of the static load, in % '
          "of the true load, the learned law's standard deviation, and whether the truth is "
          'within 2 sigma.')
    print()
    print('| case | tire | slope theta | chord 60 % | learned 60 % | std 60 % | within 2 sigma | '
          'chord 140 % | learned 140 % | std 140 % | within 2 sigma |')
    print('|---|---|---|---|---|---|---|---|---|---|---|')
    for row in laws:
        print(row)
    return 0


if __name__ == '__main__':
    sys.exit(main())
