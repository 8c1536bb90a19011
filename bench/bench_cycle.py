"""
Benchmark of one estimator cycle: everything the node computes for one wheel-speed message.

Three figures per sliding-friction mode, each the median and p99 of single calls timed one by
one (perf_counter around each call, its own overhead included): the core cycle
(``TireEstimator.cycle``: kinematics, friction-table lookup, combined-slip brush model), the
cycle plus the message conversions the node does around it (JointState in, WrenchStamped and
FrictionEstimate out; no DDS), and a plain Python call as the same-run baseline. Inputs sweep
braking, traction and cornering so every branch of the brush model is exercised.

Run from the repository root: ``python bench/bench_cycle.py [--calls N]``.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
import sys
import time

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from rubberfric_ros.core.estimator import EstimatorConfig, SteeringSample, \
    TireEstimator, VelocitySample  # noqa: E402

R = 0.3


def inputs(count: int, seed: int = 7) -> list[tuple]:
    """Return (stamp, wheel_speed, velocity, steering) tuples over a slip sweep."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(count):
        speed = rng.uniform(5.0, 35.0)
        slip = rng.uniform(-0.3, 0.3)
        angle = rng.uniform(-0.1, 0.1)
        stamp = 1.0 + i * 1e-3
        out.append((stamp, speed * (1.0 + slip) / R,
                    VelocitySample(stamp, speed, rng.uniform(-0.5, 0.5), rng.uniform(-0.3, 0.3)),
                    SteeringSample(stamp, angle)))
    return out


def timed(func, args_list) -> np.ndarray:
    """Return the time [s] of each call."""
    timer = time.perf_counter
    out = np.empty(len(args_list))
    for k, args in enumerate(args_list):
        start = timer()
        func(*args)
        out[k] = timer() - start
    return out


def _noop(*args) -> None:
    return None


def with_messages(estimator: TireEstimator):
    """Return a function doing the node's conversions around one cycle (no DDS)."""
    from builtin_interfaces.msg import Time
    from rubberfric_ros.node.conversions import friction_message, read_wheel_speed, \
        wrench_message
    from sensor_msgs.msg import JointState

    def run(stamp, wheel_speed, velocity, steering):
        msg = JointState(name=['wheel_rl', 'wheel'], velocity=[0.0, wheel_speed])
        msg.header.stamp = Time(sec=int(stamp), nanosec=int((stamp % 1.0) * 1e9))
        omega, _ = read_wheel_speed(msg, 'wheel')
        result = estimator.cycle(stamp, omega, velocity, steering)
        if result.wrench is not None:
            wrench_message(msg.header.stamp, 'tire', result.wrench)
        friction_message(msg.header.stamp, 'tire', result.status, result.friction)
    return run


def row(name: str, times: np.ndarray, base: float) -> str:
    """Return one markdown line: microseconds, and the ratio to the baseline median."""
    median = float(np.median(times)) * 1e6
    p99 = float(np.percentile(times, 99)) * 1e6
    return f'| {name} | {median:.1f} | {p99:.1f} | {median / base:.0f} |'


def main() -> int:
    """Print the benchmark table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--calls', type=int, default=20000)
    args = parser.parse_args()
    cases = inputs(args.calls)
    print(f'{args.calls} calls each; inputs: speed 5-35 m/s, slip ratio -0.3..0.3, '
          f'steering -0.1..0.1 rad, yaw rate and lateral velocity')
    print()
    print('| path | median [us] | p99 [us] | median / plain call |')
    print('|---|---|---|---|')
    baseline = timed(_noop, cases)
    base = float(np.median(baseline)) * 1e6
    print(row('plain Python call (baseline)', baseline, base))
    statuses = {}
    for mode in ('constant', 'heinrich_kluppel'):
        estimator = TireEstimator(EstimatorConfig(steering_joint='steer', wheel_x=1.3,
                                                  wheel_y=0.8, sliding_friction=mode))
        timed(estimator.cycle, cases[:500])   # warm caches (brush-model strain cap, imports)
        core = timed(estimator.cycle, cases)
        print(row(f'core cycle, sliding_friction={mode}', core, base))
        full = with_messages(estimator)
        timed(full, cases[:500])
        print(row(f'cycle + message conversions, {mode}', timed(full, cases), base))
        results = [estimator.cycle(*c).status for c in cases[:2000]]
        statuses[mode] = {s.name: results.count(s) for s in set(results)}
    print()
    print(f'statuses of the first 2000 inputs: {statuses}')
    budget = 1e6 / 1000.0
    print(f'budget at 1 kHz: {budget:.0f} us per message')
    return 0 if math.isfinite(base) else 1


if __name__ == '__main__':
    sys.exit(main())
