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
Benchmark of one tread pass's inversion: this tree against a baseline commit, one run.

The baseline's ``core/estimation/tread.py`` is read from git (``--baseline``, default the
commit before the tread inversion was reworked) and imported beside the current one; both
analyse the same profiles alternately in one process: a brush-like pass (adhesion slope, a
sliding tail, white noise of unknown level, so each profile estimates its own noise
correlation, the path a pass takes before the pool has any) with 32 samples (the bundled
sensor) up to 512. Reported: CPU microseconds per analysis (best of ``--repeat``), the ratio,
and the largest difference of mu and of the noise correlation against the baseline.

OpenBLAS's thread count is the environment's: run it once as is and once with
``OPENBLAS_NUM_THREADS=1`` (the baseline's n x n products used BLAS threads from about 100
samples on). Run from the repository root: ``python bench/bench_tread.py [--baseline REV]``.
"""

from __future__ import annotations

import argparse
import math
import os
from pathlib import Path
import sys
import time

from baseline import best, module_at
import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from rubberfric_ros.core.estimation import tread  # noqa: E402
from rubberfric_ros.core.tire.hyperelastic import LopezPamies  # noqa: E402

FILLED = LopezPamies(0.8097e6, 53.13, 1.08, 4.40)
BASELINE = '1ef7d28'
FZ, WIDTH, LENGTH, L0 = 1962.0, 0.16, 0.10, 0.008


def baseline_module(rev: str):
    """Import tread.py of commit ``rev`` as a module of its own."""
    return module_at(rev, 'rubberfric_ros/core/estimation/tread.py', 'tread_baseline')


def profiles(module, samples: int, count: int, seed: int = 3) -> list:
    """Return ``count`` brush-like passes of ``samples`` samples as ``module``'s profiles."""
    rng = np.random.default_rng(seed)
    dx = LENGTH / samples
    xi = 0.5 * dx + dx * np.arange(samples)
    u = xi / LENGTH
    out = []
    for _ in range(count):
        slip = rng.uniform(0.002, 0.05)
        mu = rng.uniform(0.5, 1.2)
        # Stuck at slip xi until the stress reaches mu p, then at mu p (parabolic pressure).
        sliding = L0 * FILLED.shear_strain(mu * 6.0 * FZ / (WIDTH * LENGTH) * u * (1.0 - u))
        lon = np.minimum(slip * xi, sliding) + rng.normal(0.0, 5e-6, samples)
        lat = 0.3 * np.minimum(slip * xi, sliding) + rng.normal(0.0, 5e-6, samples)
        out.append(module.TreadProfile(LENGTH, 0.5 * dx, dx, lon, lat, 0.0))
    return out


def analyse_all(module, passes: list) -> list:
    """Return each pass's result through ``module``'s inversion."""
    return [module.analyse_profile(FILLED, p, L0, WIDTH, FZ, LENGTH) for p in passes]


def main() -> int:
    """Print the table; return 0."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--baseline', default=BASELINE, help=f'baseline commit ({BASELINE})')
    parser.add_argument('--repeat', type=int, default=5, help='best of (default 5)')
    args = parser.parse_args()
    old = baseline_module(args.baseline)
    threads = os.environ.get('OPENBLAS_NUM_THREADS', 'unset')
    print(f'tread inversion, baseline {args.baseline}, OPENBLAS_NUM_THREADS={threads}, '
          f'CPU us per analysis (best of {args.repeat})')
    print(f'{"samples":>8} {"baseline":>10} {"this tree":>10} {"ratio":>7} '
          f'{"max |d mu|":>11} {"max |d rho|":>12}')
    for samples in (32, 64, 128, 512):
        count = 200 if samples <= 64 else 20
        mine, theirs = profiles(tread, samples, count), profiles(old, samples, count)
        t_old = best(lambda: analyse_all(old, theirs), args.repeat, time.process_time) / count
        t_new = best(lambda: analyse_all(tread, mine), args.repeat, time.process_time) / count
        new, base = analyse_all(tread, mine), analyse_all(old, theirs)
        d_mu = max((abs(a.mu - b.mu) for a, b in zip(new, base)
                    if math.isfinite(a.mu) and math.isfinite(b.mu)), default=0.0)
        d_rho = max(abs(a.noise_correlation - b.noise_correlation) for a, b in zip(new, base))
        same = all(a.status == b.status and a.sliding_samples == b.sliding_samples
                   for a, b in zip(new, base))
        print(f'{samples:>8} {t_old * 1e6:>10.0f} {t_new * 1e6:>10.0f} {t_old / t_new:>7.2f} '
              f'{d_mu:>11.1e} {d_rho:>12.1e}' + ('' if same else '  (statuses differ)'))
    return 0


if __name__ == '__main__':
    sys.exit(main())
