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
Benchmark of the brush model's breakaway solve: this tree against a baseline commit, one run.

The baseline's ``core/tire/brush.py`` is read from git (``--baseline``, default the commit
before the shared Newton kernel) and imported beside the current one, so both are timed
alternately in the same process on the same inputs: a sweep of slip magnitudes and friction
levels like a drive's cycles (filled tread, 4 kN, contact length 0.12-0.16 m).

- per cycle: ``_solve_u_scalar`` (parabola) and ``_solve_u_scalar_n`` (n = 4), and the whole
  float brush call ``combined_slip_floats``, in microseconds per call (best of ``--repeat``);
- per block: ``_solve_u_newton`` on blocks of 50 and 2000 cycles, microseconds per cycle;
- the largest difference of the results against the baseline (the float path must be the
  same bit for bit; the block path within 1e-12 relative of the float path).

Run from the repository root: ``python bench/bench_breakaway.py [--baseline REV]``.
"""

from __future__ import annotations

import argparse
from pathlib import Path
import sys

from baseline import best, module_at
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from rubberfric_ros.core.tire import brush  # noqa: E402
from rubberfric_ros.core.tire.gim import ContactPatch  # noqa: E402
from rubberfric_ros.core.tire.hyperelastic import LopezPamies  # noqa: E402

FILLED = LopezPamies(0.8097e6, 53.13, 1.08, 4.40)
BASELINE = '5682918'


def baseline_module(rev: str):
    """Import brush.py of commit ``rev`` as a module of its own."""
    return module_at(rev, 'rubberfric_ros/core/tire/brush.py', 'brush_baseline')


def inputs(count: int, seed: int = 1):
    """Return (slip ratio, slip angle, mu, length) arrays of a drive-like sweep."""
    rng = np.random.default_rng(seed)
    s = rng.normal(0.0, 0.03, count).clip(-0.5, 0.5)
    alpha = rng.normal(0.0, 0.03, count).clip(-0.4, 0.4)
    mu = rng.uniform(0.3, 1.2, count)
    length = rng.uniform(0.12, 0.16, count)
    return s, alpha, mu, length


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    parser.add_argument('--baseline', default=BASELINE)
    parser.add_argument('--cycles', type=int, default=4000)
    parser.add_argument('--repeat', type=int, default=7)
    args = parser.parse_args()
    old = baseline_module(args.baseline)
    s, alpha, mu, length = inputs(args.cycles)
    patches = [ContactPatch(4000.0, 1.0, 0.16, float(x), 0.008, 0.3) for x in length]
    sa = np.tan(alpha) * np.where(s > 0, 1.0 - s, 1.0)
    c = np.hypot(s, sa) * length / 0.008
    p_m = np.array([p.peak_pressure for p in patches])
    q2 = 4.0 * mu * p_m
    qn = mu * p_m * 1.5          # a p0 of the same order as the parabola's peak
    pairs = list(zip(c.tolist(), q2.tolist()))
    pairs_n = list(zip(c.tolist(), qn.tolist()))
    floats = list(zip(patches, s.tolist(), alpha.tolist(), mu.tolist()))
    cases = {
        'breakaway, parabola, per cycle': (
            lambda m: [m._solve_u_scalar(FILLED, a, b) for a, b in pairs], args.cycles),
        'breakaway, n = 4, per cycle': (
            lambda m: [m._solve_u_scalar_n(FILLED, a, b, 4.0) for a, b in pairs_n], args.cycles),
        'combined_slip_floats, per cycle': (
            lambda m: [m.combined_slip_floats(FILLED, p, x, y, mu=z, strain_cap=False)
                       for p, x, y, z in floats], args.cycles),
        'breakaway, parabola, blocks of 50': (
            lambda m: [m._solve_u_newton(FILLED, c[i:i + 50], q2[i:i + 50])
                       for i in range(0, args.cycles, 50)], args.cycles),
        'breakaway, parabola, one block of 2000': (
            lambda m: m._solve_u_newton(FILLED, c[:2000], q2[:2000]), 2000),
    }
    print(f'{args.cycles} drive-like cycles, best of {args.repeat}; baseline {args.baseline}')
    print()
    print('| case | baseline [us/cycle] | this tree [us/cycle] | ratio |')
    print('|---|---|---|---|')
    for name, (run, count) in cases.items():
        t_old = t_new = float('inf')
        for _ in range(args.repeat):
            t_old = min(t_old, best(lambda: run(old), 1))
            t_new = min(t_new, best(lambda: run(brush), 1))
        print(f'| {name} | {1e6 * t_old / count:.2f} | {1e6 * t_new / count:.2f} | '
              f'{t_new / t_old:.2f} |')
    print()
    same = [old._solve_u_scalar(FILLED, a, b) == brush._solve_u_scalar(FILLED, a, b)
            for a, b in pairs]
    same_n = [old._solve_u_scalar_n(FILLED, a, b, 4.0)
              == brush._solve_u_scalar_n(FILLED, a, b, 4.0) for a, b in pairs_n]
    floats_new = np.array([brush._solve_u_scalar(FILLED, a, b) for a, b in pairs])
    block_new = brush._solve_u_newton(FILLED, c, q2)
    block_old = old._solve_u_newton(FILLED, c, q2)
    rel = np.abs(block_new - floats_new) / np.maximum(np.abs(floats_new), 1e-300)
    rel_old = np.abs(block_old - floats_new) / np.maximum(np.abs(floats_new), 1e-300)
    print(f'float solve equal to the baseline bit for bit: parabola {sum(same)}/{len(same)}, '
          f'n = 4 {sum(same_n)}/{len(same_n)}')
    print(f'block vs float solve, largest relative difference: this tree {rel.max():.2e}, '
          f'baseline array path {rel_old.max():.2e}')


if __name__ == '__main__':
    main()
