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
Benchmark of the tire cycle over blocks against one call per cycle, in the same run.

One estimator configured as the bundled bags' front-left tire (load from the contact length,
fused friction level, transient slip, velocity offset, steering) gets a drive-like stream of
500 Hz cycles (braking in a turn with noise), once through ``TireEstimator.cycle`` per cycle
and once through ``TireEstimator.cycle_block`` in blocks of 4 to 512 cycles (a block is what
lies between two tread passes or what one velocity sample completes). Each case starts from a
fresh estimator; the figure is the best of ``--repeat`` of CPU microseconds per cycle, and the
ratio to the per-cycle path of the same run. The largest relative difference of the forces
between the two paths is printed as a check.

Run from the repository root: ``python bench/bench_block.py [--cycles 4096] [--repeat 5]``.
"""

from __future__ import annotations

import argparse
from pathlib import Path
import sys
import time

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from rubberfric_ros.analysis.paramfile import default_parameter_file, vehicle_setup  # noqa: E402
from rubberfric_ros.core.estimation.estimator import (SteeringSample, TireEstimator,  # noqa: E402
                                                      VelocitySample)

BAG = ROOT / 'bags' / 'braking_in_turn'


def config():
    """Return the bundled bag's front-left estimator config."""
    setup = vehicle_setup(default_parameter_file(BAG))
    return setup.estimator().channels['fl'].config


def stream(count: int, seed: int = 3):
    """Return (stamps, wheel speeds, velocity samples, steering samples) of a drive."""
    rng = np.random.default_rng(seed)
    t = 1.0 + np.arange(count) * 0.002
    speed = 25.0 - 3.0 * (t - 1.0) + rng.normal(0, 0.01, count)
    yaw = 0.15 + rng.normal(0, 0.002, count)
    slip = -0.04 + rng.normal(0, 0.003, count)
    wheel = speed * (1.0 + slip) / 0.309
    velocities = [VelocitySample(a, b, 0.3 + 0.01 * np.sin(a), c, '', -3.0, 3.5)
                  for a, b, c in zip(t.tolist(), speed.tolist(), yaw.tolist())]
    steerings = [SteeringSample(a, 0.04) for a in t.tolist()]
    return t.tolist(), wheel.tolist(), velocities, steerings


def per_cycle(cfg, data) -> tuple[float, list]:
    """Return (CPU s, forces) of one cycle() call per cycle."""
    estimator = TireEstimator(cfg)
    start = time.process_time()
    out = [estimator.cycle(*row) for row in zip(*data)]
    return time.process_time() - start, [r.wrench.fx for r in out]


def blocks(cfg, data, size: int) -> tuple[float, list]:
    """Return (CPU s, forces) of cycle_block() over consecutive blocks of ``size``."""
    estimator = TireEstimator(cfg)
    stamps, wheel, velocities, steerings = data
    out = []
    start = time.process_time()
    for i in range(0, len(stamps), size):
        part = slice(i, i + size)
        results = estimator.cycle_block(stamps[part], wheel[part], velocities[part],
                                        steerings[part])
        if results is None:
            results = [estimator.cycle(*row) for row in zip(stamps[part], wheel[part],
                                                            velocities[part], steerings[part])]
        out.extend(results)
    return time.process_time() - start, [r.wrench.fx for r in out]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1])
    parser.add_argument('--cycles', type=int, default=4096)
    parser.add_argument('--repeat', type=int, default=5)
    args = parser.parse_args()
    cfg = config()
    data = stream(args.cycles)
    reference = None
    best = {}
    sizes = (4, 16, 64, 256, 512)
    for _ in range(args.repeat):
        dt, forces = per_cycle(cfg, data)
        best['per cycle'] = min(best.get('per cycle', np.inf), dt)
        reference = np.array(forces)
        for size in sizes:
            dt, forces = blocks(cfg, data, size)
            key = f'blocks of {size}'
            best[key] = min(best.get(key, np.inf), dt)
            rel = np.max(np.abs(np.array(forces) - reference) / np.abs(reference))
            best[key + ' rel'] = max(best.get(key + ' rel', 0.0), rel)
    base = best['per cycle']
    print(f'{args.cycles} cycles of one tire (500 Hz), best of {args.repeat}, CPU time')
    print()
    print('| path | us per cycle | x real time per core (one tire) | vs per cycle | '
          'max rel. diff. of Fx |')
    print('|---|---|---|---|---|')
    print(f'| per cycle | {1e6 * base / args.cycles:.1f} | {args.cycles * 0.002 / base:.0f} '
          f'| 1.00 | - |')
    for size in sizes:
        dt = best[f'blocks of {size}']
        print(f'| blocks of {size} | {1e6 * dt / args.cycles:.1f} | '
              f'{args.cycles * 0.002 / dt:.0f} | {base / dt:.2f} | '
              f'{best[f"blocks of {size} rel"]:.1e} |')


if __name__ == '__main__':
    main()
