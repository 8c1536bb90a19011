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
Measure the estimator's accuracy on every bundled bag and write it into docs/accuracy.md.

Each bag is re-estimated offline (the node's code path, configured by the bag's
``vehicle.yaml``) and scored by :mod:`rubberfric_ros.analysis.accuracy`, the figures that
``test/test_integration_bags.py`` asserts. The tables between the ``figures`` markers of
docs/accuracy.md are replaced; the figures the tests hold as reached are printed as a Python
literal to paste into that test when the estimator changes on purpose.

Run from the repository root: ``.venv/bin/python tools/accuracy_report.py [--check]``
(``--check``: exit 1 when the document is not up to date, write nothing).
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

from rubberfric_ros.analysis.accuracy import accuracy_by_tire  # noqa: E402
from rubberfric_ros.analysis.offline import evaluate_to_bytes  # noqa: E402
from rubberfric_ros.analysis.paramfile import default_parameter_file, vehicle_setup  # noqa
from rubberfric_ros.sim.realistic import BUNDLED as SCENARIOS  # noqa: E402

DOC = ROOT / 'docs' / 'accuracy.md'
BEGIN, END = '<!-- figures:begin -->', '<!-- figures:end -->'
COVERAGE = 0.9


def _pct(value: float, digits: int = 2) -> str:
    return '-' if math.isnan(value) else f'{value:.{digits}f}'


def _share(value: float) -> str:
    return '-' if math.isnan(value) else f'{max(0.0, 100.0 * value):.1f}'


def floor_for_coverage(cycles, tire: str, configured: float,
                       target: float = COVERAGE) -> float:
    """
    Return the smallest model-error floor [share of Fz] that gives ``target`` force coverage.

    The reported ``force_x_std`` and ``force_y_std`` already hold the floor ``configured``
    (``force_model_error``); it is taken out again, leaving the propagated part, and the
    smallest floor that brings the worse axis of the tire's OK cycles with a reference sample
    to ``target`` is found by bisection over [0, 0.2] (NaN when even 20 % of Fz does not).
    """
    rows = {name: np.asarray(cycles[name]) for name in (
        'tire', 'status', 'truth', 'fx_n', 'fy_n', 'true_fx_n', 'true_fy_n', 'normal_load_n',
        'force_x_std_n', 'force_y_std_n')}
    use = (rows['tire'] == tire) & (rows['status'] == 0) & rows['truth'].astype(bool)
    fz = rows['normal_load_n'][use]

    def coverage(floor: float) -> float:
        shares = []
        for axis in ('x', 'y'):
            error = np.abs(rows[f'f{axis}_n'][use] - rows[f'true_f{axis}_n'][use])
            reported = np.nan_to_num(rows[f'force_{axis}_std_n'][use])
            propagated = np.maximum(reported ** 2 - (configured * fz) ** 2, 0.0)
            std = np.sqrt(propagated + (floor * fz) ** 2)
            shares.append(float(np.mean(error <= 2.0 * std)))
        return min(shares)

    lo, hi = 0.0, 0.2
    if coverage(hi) < target:
        return math.nan
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if coverage(mid) < target else (lo, mid)
    return hi


def _floor_in_band(config) -> float:
    """
    Return the constant floor [share of Fz] the reported bands hold, to be taken out of them.

    ``force_model_error`` with ``force_model_error_source: parameter``; 0 with a measured floor,
    which changes from cycle to cycle and stays in: the column is then the floor a tire needs on
    top of its reported band (0.0: none).
    """
    return config.force_model_error if config.force_model_error_source == 'parameter' else 0.0


def measure(cycles_of=None) -> dict:
    """
    Return ``{bag: (accuracy by tire, floors by tire)}`` for every bundled bag.

    ``cycles_of(name)``, if given, returns the bag's per-cycle table re-estimated with its
    default parameters file (a caller that has them already, the tests); otherwise each bag is
    re-estimated here.
    """
    out = {}
    for name in SCENARIOS:
        bag = ROOT / 'bags' / name
        setup = vehicle_setup(default_parameter_file(bag))
        channels = setup.estimator().channels
        if cycles_of is not None:
            cycles = cycles_of(name)
        else:
            result = evaluate_to_bytes(str(bag), setup)
            if 'error' in result:
                raise SystemExit(f'{bag}: {result["error"]}')
            cycles = pq.read_table(io.BytesIO(result['cycles']))
        accuracy = accuracy_by_tire(cycles)
        out[name] = (accuracy, {
            t: floor_for_coverage(cycles, t, _floor_in_band(channels[t].config))
            for t in accuracy})
    return out


def tables(figures: dict) -> str:
    """Return the markdown tables of the measured figures."""
    lines = ['Per bag and tire (fl, fr, rl, rr), over the OK cycles with a reference sample;'
             " forces and loads in % of the tire's mean true Fz, shares in %.", '',
             '| bag | tire | force % | Fz % | Fz % with fallback | fallback cycles | '
             'level within 0.05 (dry) | level within 0.05 (wet/icy) | level bias | '
             'coverage Fz | coverage level | coverage Fx | coverage Fy | floor for 90 % |',
             '|---|---|---|---|---|---|---|---|---|---|---|---|---|---|']
    for name, (accuracy, floors) in figures.items():
        for tire, a in accuracy.items():
            dry = a.level_within if a.level_cycles > a.level_low_cycles else math.nan
            if a.level_low_cycles and a.level_cycles > a.level_low_cycles:
                # level_within pools both roads: take the dry share out of it.
                dry = (a.level_within * a.level_cycles - a.level_low_within
                       * a.level_low_cycles) / (a.level_cycles - a.level_low_cycles)
            lines.append(
                f'| {name} | {tire} | {_pct(a.force_pct)} | {_pct(a.load_pct)} | '
                f'{_pct(a.load_all_pct)} | {a.fallback_cycles} | {_share(dry)} | '
                f'{_share(a.level_low_within) if a.level_low_cycles else "-"} | '
                f'{_pct(a.level_bias, 3)} | {_share(a.coverage_load)} | '
                f'{_share(a.coverage_level)} | {_share(a.coverage_fx)} | '
                f'{_share(a.coverage_fy)} | {_share(floors[tire])} |')
    return '\n'.join(lines)


def reached(figures: dict) -> str:
    """Return the REACHED literal of the integration test (worst tire per bag)."""
    rows = []
    for name, (accuracy, _) in figures.items():
        values = accuracy.values()
        dry = [a.level_within for a in values
               if a.level_cycles > a.level_low_cycles and not math.isnan(a.level_within)]
        rows.append(f"    '{name}': ({max(a.force_pct for a in values):.2f}, "
                    f'{max(a.load_all_pct for a in values):.2f}, {min(dry):.3f}),')
    return 'REACHED = {\n' + '\n'.join(rows) + '\n}'


def main(argv=None) -> int:
    """Measure, then write (or check) the document; print the REACHED literal."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--check', action='store_true',
                        help='exit 1 if docs/accuracy.md is out of date; write nothing')
    args = parser.parse_args(argv)
    figures = measure()
    text = DOC.read_text()
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    new = f'{head}{BEGIN}\n{tables(figures)}\n{END}{tail}'
    print(reached(figures))
    if args.check:
        return 0 if new == text else 1
    DOC.write_text(new)
    return 0


if __name__ == '__main__':
    sys.exit(main())
