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
Sliding-friction error and coverage on the bundled bags: constant, HK illustrative, HK measured.

Each bag is re-estimated by ``rubberfric evaluate`` with its ``vehicle.yaml`` changed only in the
sliding friction: ``constant`` (as shipped), ``constant_no_fall`` (``mu_fall_shape: none``: no
fall with sliding speed learned), ``hk_illustrative`` (``heinrich_kluppel`` with the default
illustrative set and ``mu_adhesion`` 1.15) and ``hk_measured`` (``heinrich_kluppel`` with
Lion & Kardelky's compound, matched at ``strain_amplitude`` 0.08, its assumed WLF and the derived
``mu_adhesion``, default 0.82). Scored over the OK cycles with a reference sample where some of
the true patch slides, from 0.6 s after the road friction last stepped: the sliding friction the
model saturates at (``mu_peak``) against the friction acting in the true sliding zone
(``true_mu_sliding``, which falls with sliding speed in the world): mean absolute error, bias,
and the share within two reported standard deviations (``mu_estimate_variance``).

Run from the repository root: ``.venv/bin/python tools/compound_accuracy.py [--mu-adhesion X]
[--out DIR] [BAG ...]`` (about 3 minutes for the eight bags).
"""

from __future__ import annotations

import argparse
import copy
import json
import math
from pathlib import Path
import subprocess
import sys

import numpy as np
import pyarrow.parquet as pq

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from rubberfric_ros.analysis.accuracy import _since_step, accuracy_by_tire, SETTLE  # noqa
from rubberfric_ros.core.friction.viscoelastic import LionKardelkyConstants  # noqa: E402
from rubberfric_ros.core.friction.wlf import WLF  # noqa: E402
from rubberfric_ros.sim.realistic import BUNDLED  # noqa: E402
import yaml  # noqa: E402

TABLE1 = LionKardelkyConstants(1.86e6, 10.24e6, 421.0, 1.0, 0.449, 0.494, 51078.0, 0.89)


def configurations(mu_adhesion: float) -> dict:
    """Return the per-tire parameter overrides of the three configurations."""
    matched = TABLE1.matched_intrinsic_time(0.08)
    wlf = WLF.universal(283.15, 223.15)
    return {
        'constant': {},
        # The estimator before the fall of friction with sliding speed was a state (I12).
        'constant_no_fall': {'mu_fall_shape': 'none'},
        'hk_illustrative': {'sliding_friction': 'heinrich_kluppel', 'mu_adhesion': 1.15},
        'hk_measured': {
            'sliding_friction': 'heinrich_kluppel', 'mu_adhesion': mu_adhesion,
            'payne': {'E0': matched.E0, 'E1': matched.E1, 'tau': matched.tau,
                      'alpha': matched.alpha, 'c': matched.c, 'm': matched.m},
            'wlf': {'c1': wlf.c1, 'c2': wlf.c2,
                    'reference_temperature': wlf.reference_temperature}},
    }


def score(cycles_file: Path) -> dict:
    """Return per tire the sliding-friction figures and the force RMS of one cycle table."""
    table = pq.read_table(cycles_file)
    col = {k: np.asarray(v) for k, v in table.to_pydict().items() if k not in ('bag', 'reason')}
    out = {}
    for tire, acc in accuracy_by_tire(table).items():
        rows = np.flatnonzero(col['tire'] == tire)
        rows = rows[np.argsort(col['stamp_ns'][rows], kind='stable')]
        c = {k: v[rows] for k, v in col.items()}
        ref = c['truth'].astype(bool)
        since = np.full(rows.size, -np.inf)
        since[ref] = _since_step(c['time_s'][ref], c['true_mu'][ref])
        use = ref & (c['status'] == 0) & np.isfinite(c['true_mu_sliding']) \
            & (c['true_adhesion_fraction'] < 1.0) & (since >= SETTLE)
        err = c['mu_peak'][use] - c['true_mu_sliding'][use]
        std = np.sqrt(np.nan_to_num(c['mu_estimate_variance'][use]))
        n = int(use.sum())
        out[tire] = {'n': n, 'force_pct': acc.force_pct,
                     'mae': float(np.mean(np.abs(err))) if n else math.nan,
                     'bias': float(np.mean(err)) if n else math.nan,
                     'coverage': float(np.mean(np.abs(err) <= 2.0 * std)) if n else math.nan}
    return out


def pooled(results: dict, config: str, skip=()) -> dict:
    """Return the cycle-weighted figures of one configuration over every bag and tire."""
    n = ae = bias = cov = 0.0
    force = []
    for bag, by_config in results.items():
        for tire, r in by_config[config].items():
            if (bag, tire) in skip:
                continue
            force.append(r['force_pct'])
            if r['n']:
                n += r['n']
                ae += r['n'] * r['mae']
                bias += r['n'] * r['bias']
                cov += r['n'] * r['coverage']
    return {'cycles': int(n), 'mae': ae / n, 'bias': bias / n, 'coverage': cov / n,
            'worst_force_pct': max(force)}


def main(argv=None) -> int:
    """Evaluate, score and print one JSON object."""
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument('bags', nargs='*', default=list(BUNDLED))
    parser.add_argument('--mu-adhesion', type=float, default=0.82)
    parser.add_argument('--out', default='/tmp/rubberfric_compound_accuracy')
    args = parser.parse_args(argv)
    results = {}
    for bag in args.bags:
        base = yaml.safe_load((ROOT / 'bags' / bag / 'vehicle.yaml').read_text())
        for name, extra in configurations(args.mu_adhesion).items():
            doc = copy.deepcopy(base)
            # The one node the file configures, whatever its key ('/estimator', '/**/estimator').
            params = next(iter(doc.values()))['ros__parameters']
            for tire in params['tires']:
                params[tire].update(copy.deepcopy(extra))
            folder = Path(args.out) / f'{name}_{bag}'
            folder.mkdir(parents=True, exist_ok=True)
            (folder / 'params.yaml').write_text(yaml.safe_dump(doc))
            run = subprocess.run(
                [sys.executable, '-m', 'rubberfric_ros.cli', 'evaluate', str(ROOT / 'bags' / bag),
                 '--params', str(folder / 'params.yaml'), '--out', str(folder), '--json'],
                capture_output=True, text=True, cwd=ROOT)
            if run.returncode:
                sys.stderr.write(f'{bag} {name}: {run.stderr.strip()[-300:]}\n')
                return 1
            results.setdefault(bag, {})[name] = score(next(folder.glob('cycles*')))
    icy = {('split_mu', 'fl'), ('split_mu', 'rl')}
    summary = {name: {'all': pooled(results, name), 'without_icy_side': pooled(results, name, icy)}
               for name in configurations(args.mu_adhesion)}
    json.dump({'summary': summary, 'per_bag': results}, sys.stdout, indent=1)
    sys.stdout.write('\n')
    return 0


if __name__ == '__main__':
    sys.exit(main())
