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
Benchmark of the brush model's slip derivatives: closed form against forward differences.

What an uncertain slip adds to a cycle's force bands (``sync_wait: 0``'s extrapolated
velocity) needs d(Fx, Fy, Mz)/d(slip ratio, slip angle) at the cycle's slip. The estimator
computes them in closed form (``brush.slip_derivatives``, docs/models.md I8); the forward
differences it used before (``covariance.slip_derivatives``: two more model runs, still the
path with camber) are timed beside them in the same run on the same drive-like cycles
(``bench_breakaway.inputs``: filled tread, 4 kN, contact length 0.12-0.16 m), per cycle on
floats and over blocks of 64 (microseconds per cycle, CPU, best of ``--repeat``), with the
largest difference between the two relative to each cycle's largest force derivative.

Run from the repository root: ``python bench/bench_slip_derivatives.py [--cycles N]``.
"""

from __future__ import annotations

import argparse
from pathlib import Path
import sys
import time

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from baseline import best  # noqa: E402
from bench_breakaway import inputs  # noqa: E402
import numpy as np  # noqa: E402
from rubberfric_ros.core.estimation.covariance import ARRAYS, FLOATS  # noqa: E402
from rubberfric_ros.core.estimation.covariance import slip_derivatives as differences  # noqa
from rubberfric_ros.core.tire import brush  # noqa: E402
from rubberfric_ros.core.tire.gim import ContactPatch  # noqa: E402
from rubberfric_ros.core.tire.hyperelastic import LopezPamies  # noqa: E402

FILLED = LopezPamies(0.8097e6, 5.313e-5 * 1e6, 1.08, 4.40)
FZ, WIDTH, TREAD = 4000.0, 0.2, 0.008
BLOCK = 64


def main() -> int:
    """Print the table (module docstring)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--cycles', type=int, default=2048)
    parser.add_argument('--repeat', type=int, default=5)
    args = parser.parse_args()
    s, alpha, mu, length = inputs(args.cycles)
    patches = [ContactPatch.trusted(FZ, 1.0, WIDTH, x, TREAD, 0.3, 2.0) for x in length]
    runs = [brush.combined_slip_floats(FILLED, p, a, b, mu=m, strain_cap=False)
            for p, a, b, m in zip(patches, s.tolist(), alpha.tolist(), mu.tolist())]
    cycles = list(zip(patches, s.tolist(), alpha.tolist(), mu.tolist(), length.tolist(), runs))

    def closed_floats():
        return [brush.slip_derivatives(FILLED, FZ, x, WIDTH, TREAD, a, b, m, r[3])
                for _, a, b, m, x, r in cycles]

    def differences_floats():
        out = []
        for p, a, b, m, _, r in cycles:
            def wrench(ratio, angle, p=p, m=m):
                return brush.combined_slip_floats(FILLED, p, ratio, angle, mu=m,
                                                  strain_cap=False)[:3]
            out.append(differences(wrench, a, b, r[:3], FLOATS))
        return out

    fz = np.full(args.cycles, FZ)
    u_b = np.array([r[3] for r in runs])
    base = tuple(np.array([r[k] for r in runs]) for k in range(3))
    blocks = [slice(k, k + BLOCK) for k in range(0, args.cycles, BLOCK)]

    def closed_blocks():
        return [brush.slip_derivatives(FILLED, fz[b], length[b], WIDTH, TREAD, s[b], alpha[b],
                                       mu[b], u_b[b]) for b in blocks]

    def differences_blocks():
        out = []
        for b in blocks:
            def wrench(ratio, angle, b=b):
                return brush.combined_slip_block(FILLED, fz[b], length[b], WIDTH, TREAD, ratio,
                                                 angle, mu[b])[:3]
            out.append(differences(wrench, s[b], alpha[b], tuple(w[b] for w in base), ARRAYS))
        return out

    per = 1e6 / args.cycles
    rows = []
    for label, closed, forward in (('floats, per cycle', closed_floats, differences_floats),
                                   (f'blocks of {BLOCK}', closed_blocks, differences_blocks)):
        t_forward = best(forward, args.repeat, time.thread_time)
        t_closed = best(closed, args.repeat, time.thread_time)
        rows.append((label, t_forward * per, t_closed * per))
    exact = np.array(closed_floats())
    approximate = np.array(differences_floats())
    scale = np.maximum(np.max(np.abs(exact[:, [0, 1, 3, 4]]), axis=1), 1.0)[:, None]
    scale = scale * np.array([1.0, 1.0, 0.14, 1.0, 1.0, 0.14])
    gap = np.max(np.abs(exact - approximate) / scale)
    print(f'{args.cycles} drive-like cycles, CPU, best of {args.repeat}')
    print()
    print('| path | forward differences [us/cycle] | closed form [us/cycle] | ratio |')
    print('|---|---|---|---|')
    for label, t_forward, t_closed in rows:
        print(f'| {label} | {t_forward:.2f} | {t_closed:.2f} | {t_forward / t_closed:.2f} |')
    print()
    print(f"largest difference, relative to the cycle's largest force derivative: {gap:.1e}")
    return 0


if __name__ == '__main__':
    sys.exit(main())
