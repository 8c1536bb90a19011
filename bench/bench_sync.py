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
Benchmark of the channels' synchronisation: the vehicle estimator against a baseline commit's.

One ``VehicleEstimator`` for four tires at 1 kHz wheel speed with a body velocity (and the
front wheels' steering) at 100 Hz, as the node's core: the cycles of a tire wait for the
velocity sample after their stamp, so each velocity sample completes about ten cycles per
tire, forty in all, and the time of that step is the core's share of the latency from the
complete inputs to the last cycle (``bench_node.py --latency-only`` adds the node's reading
and publishing). The baseline's ``core/estimation/vehicle.py`` is read from git
(``--baseline``) and run on this tree's tire estimator, so the difference is the
synchronisation alone. Reported: CPU time of this thread per velocity step and per wheel-speed
step [us], the best of ``--repeat`` runs of each taking turns, and whether both gave the same
cycles (every force and status). Run from the repository root:
``python bench/bench_sync.py [--baseline REV] [--repeat N] [--messages N]``.
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path
import sys
import time

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from baseline import module_at  # noqa: E402
from bench_node import four_tire_parameters, TIRES  # noqa: E402
import numpy as np  # noqa: E402
from rubberfric_ros.core.estimation import vehicle  # noqa: E402
from rubberfric_ros.core.estimation.estimator import SteeringSample, VelocitySample  # noqa: E402

BASELINE = '16b517c'


def inputs(count: int) -> list:
    """Return (stamp [s], speed [m/s] or None, four wheel spin rates [rad/s]) per message."""
    rng = np.random.default_rng(7)
    out = []
    for i in range(count):
        speed = 20.0 + 5.0 * np.sin(i / 500.0)
        omegas = [float(speed * (1.0 + rng.uniform(-0.1, 0.1)) / 0.3) for _ in TIRES]
        out.append((1000.0 + i * 1e-3, float(speed) if i % 10 == 0 else None, omegas))
    return out


def run(module, messages: list) -> tuple[float, float, list]:
    """Return (CPU per velocity step, per other step [s], the cycles' outputs) of one run."""
    estimator = module.VehicleEstimator.from_parameters(four_tire_parameters(), TIRES)
    clock = time.thread_time
    steps: dict = {True: 0.0, False: 0.0}
    counts = {True: 0, False: 0}
    outputs = []
    for stamp, speed, omegas in messages:
        start = clock()
        done = []
        if speed is not None:
            done += estimator.velocity(VelocitySample(stamp, speed, 0.0, 0.05))
            for name in ('fl', 'fr'):
                done += estimator.steering(name, SteeringSample(stamp, 0.02))
        for name, omega in zip(TIRES, omegas):
            done += estimator.wheel_speed(name, stamp, stamp, omega)
        steps[speed is not None] += clock() - start
        counts[speed is not None] += 1
        outputs += [(c.tire, c.result.stamp, int(c.result.status),
                     None if c.result.wrench is None else dataclasses.astuple(c.result.wrench))
                    for c in done]
    return steps[True] / counts[True], steps[False] / counts[False], outputs


def main() -> int:
    """Print the table (module docstring)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--baseline', default=BASELINE, help=f'baseline commit ({BASELINE})')
    parser.add_argument('--repeat', type=int, default=5)
    parser.add_argument('--messages', type=int, default=3000)
    args = parser.parse_args()
    old = module_at(args.baseline, 'rubberfric_ros/core/estimation/vehicle.py',
                    'vehicle_baseline')
    messages = inputs(args.messages)
    run(vehicle, messages[:300])                      # warm-up of both
    run(old, messages[:300])
    best: dict = {}
    outputs: dict = {}
    for _ in range(args.repeat):
        for label, module in (('baseline', old), ('this tree', vehicle)):
            at_velocity, other, outputs[label] = run(module, messages)
            prior = best.get(label, (np.inf, np.inf))
            best[label] = (min(prior[0], at_velocity), min(prior[1], other))
    print(f'{args.messages} wheel-speed messages, four tires at 1 kHz, velocity and steering at '
          f'100 Hz; CPU time, best of {args.repeat}')
    print()
    print('| vehicle.py | velocity step (completes ~40 cycles) [us] | other step [us] |')
    print('|---|---|---|')
    for label in ('baseline', 'this tree'):
        print(f'| {label} ({args.baseline if label == "baseline" else "HEAD"}) '
              f'| {best[label][0] * 1e6:.0f} | {best[label][1] * 1e6:.1f} |')
    ratio = best['baseline'][0] / best['this tree'][0]
    same = outputs['baseline'] == outputs['this tree']
    print()
    print(f'velocity step: baseline / this tree = {ratio:.2f}; same cycles: {same}')
    return 0 if same else 1


if __name__ == '__main__':
    sys.exit(main())
