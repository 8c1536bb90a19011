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
Benchmark of offline re-estimation (``rubberfric evaluate``): real-time factor and Dask speed-up.

1. Real-time factor, local engine, pinned to one core: bags of four tires with 500 Hz wheel
   speed (the bundled 6 s bags and one synthesised 60 s bag) evaluated end to end, bag
   opening, reading, decoding and Parquet writing included; the factor is the bag's duration
   over the wall time (and over the CPU time, which load on the machine disturbs less). In the
   same run: the same evaluation with the estimator's calls replaced by a stored result
   ("around": what this package adds to the core; "core %" the rest), and the messages decoded
   with rosbags instead of the raw-CDR decoder; and with only the tire cycle replaced by a
   stored result ("free cycle": channels, synchronisation, tread passes and everything around
   them as in a real run), the most any speed-up of the cycle alone could give; and, taking
   turns with it, the evaluation one cycle at a time (``offline.DEFERRED`` False: the 0.2
   path, what the node runs), whose CPU time over the block path's is the "gain".
2. Dask: the same eight bags on a LocalCluster of one and of two workers (127.0.0.1 only),
   each warmed up first; the speed-up is the ratio of the two wall times in this run.

Run from the repository root: ``python bench/bench_evaluate.py [--repeat 2] [--long 60]``.
"""

from __future__ import annotations

import argparse
from contextlib import contextmanager
import io
import os
from pathlib import Path
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from rubberfric_ros.analysis import batch, offline  # noqa: E402
from rubberfric_ros.analysis.paramfile import vehicle_setup  # noqa: E402

BAGS = sorted(p for p in (ROOT / 'bags').iterdir() if (p / 'metadata.yaml').is_file())


def load() -> str:
    """Return the load averages and the busiest other processes, for the record."""
    one, five, _ = os.getloadavg()
    return f'load average {one:.2f} (1 min), {five:.2f} (5 min) on {os.cpu_count()} CPUs'


def evaluate(bag: Path) -> tuple[float, float, offline.BagRun]:
    """Return (wall s, CPU s, run) of one end-to-end evaluation into memory."""
    setup = vehicle_setup(offline_params(bag))
    wall, cpu = time.perf_counter(), time.process_time()
    run = offline.evaluate_bag(bag, setup, io.BytesIO(), io.BytesIO())
    return time.perf_counter() - wall, time.process_time() - cpu, run


def offline_params(bag: Path) -> Path:
    """Return the parameters file beside a bag."""
    from rubberfric_ros.analysis.paramfile import default_parameter_file
    return default_parameter_file(bag)


@contextmanager
def estimator_replaced():
    """
    Replace the VehicleEstimator's calls by a stored result while the block runs.

    Everything else evaluate_bag does (bag, decoding, readers, rows, Parquet) then costs what
    it costs in a real run: that is the part of the time this package adds around the core.
    """
    from rubberfric_ros.core.estimation.estimator import SteeringSample, VelocitySample
    from rubberfric_ros.core.estimation.vehicle import TireCycle, TirePass, VehicleEstimator
    names = ('wheel_speed', 'velocity', 'steering', 'tread')
    saved = {name: getattr(VehicleEstimator, name) for name in names}
    stored = {}

    def wheel_speed(self, tire, tag, stamp, value, reason=''):
        if 'cycle' not in stored:
            velocity = VelocitySample(stamp, 20.0, 0.0, 0.0)
            stored['cycle'] = self.channels[tire].estimator.cycle(
                stamp, 20.0 / 0.4, velocity, SteeringSample(stamp, 0.0))
        return [TireCycle(tire, tag, stored['cycle'])]

    def tread(self, tire, stamp, profile):
        if 'pass' not in stored:
            stored['pass'] = saved['tread'](self, tire, stamp, profile)
        return TirePass(tire, stored['pass'].result)
    VehicleEstimator.wheel_speed = wheel_speed
    VehicleEstimator.tread = tread
    VehicleEstimator.velocity = lambda self, sample: []
    VehicleEstimator.steering = lambda self, tire, sample: []
    try:
        yield
    finally:
        for name, method in saved.items():
            setattr(VehicleEstimator, name, method)


@contextmanager
def cycle_replaced():
    """
    Replace TireEstimator.cycle by a stored result while the block runs.

    The channels (sync at the stamp, interpolation), the tread passes and everything around
    the estimator still run: the time left is a bound that no faster cycle can beat. It is
    slightly optimistic, as a pass then finds no cycle to compare its forces with.
    """
    from rubberfric_ros.core.estimation.estimator import TireEstimator
    saved = TireEstimator.cycle
    saved_block = TireEstimator.cycle_block
    stored = {}

    def cycle(self, stamp, wheel_speed, velocity, steering=None):
        if 'result' not in stored:
            stored['result'] = saved(self, stamp, wheel_speed, velocity, steering)
        return stored['result']
    TireEstimator.cycle = cycle
    # Blocks decline, so every cycle goes through the stored one.
    TireEstimator.cycle_block = lambda self, *args: None
    try:
        yield
    finally:
        TireEstimator.cycle = saved
        TireEstimator.cycle_block = saved_block


@contextmanager
def per_cycle():
    """Evaluate one cycle at a time, as version 0.2 did (no deferred blocks)."""
    saved = offline.DEFERRED
    offline.DEFERRED = False
    try:
        yield
    finally:
        offline.DEFERRED = saved


def rosbags_decoding(bag: Path) -> tuple[float, float]:
    """Return CPU s to decode the bag's messages with rosbags and with the raw-CDR decoder."""
    from rosbags.rosbag2 import Reader

    from rubberfric_ros.bag.msgdefs import typestore
    store = typestore()
    with Reader(bag) as reader:
        raw = [(c, bytes(d)) for c, _, d in reader.messages()]
    decoders = {c.id: offline._decoder(c.msgtype, c.msgdef.data) for c, _ in raw}
    start = time.process_time()
    for connection, data in raw:
        store.deserialize_cdr(data, connection.msgtype)
    slow = time.process_time() - start
    start = time.process_time()
    for connection, data in raw:
        decoders[connection.id](data)
    return slow, time.process_time() - start


def synth_long(folder: Path, seconds: float) -> Path:
    """Write a synthetic four-tire bag of ``seconds`` s (500 Hz wheel speed) and return it."""
    out = folder / f'cornering_{int(seconds)}s'
    subprocess.run([sys.executable, '-m', 'rubberfric_ros.cli', 'synth', 'cornering',
                    str(out), '--duration', str(seconds)], check=True, cwd=ROOT,
                   stdout=subprocess.DEVNULL)
    return out


def real_time(bags: list[Path], repeat: int) -> None:
    """Print the real-time factor per bag (best of ``repeat``) and the cost breakdown."""
    print(f'== real-time factor, local engine, one core ({load()})')
    print(f'{"bag":<26}{"data [s]":>9}{"cycles":>8}{"wall [s]":>10}{"x real":>8}'
          f'{"CPU [s]":>9}{"x real":>8}{"per-cycle CPU [s]":>18}{"x real":>8}{"gain":>6}'
          f'{"around [s]":>11}{"x real":>8}{"core %":>8}'
          f'{"free cycle [s]":>15}{"x real":>8}')
    total_data = total_wall = total_cpu = total_free = total_old = 0.0
    for bag in bags:
        # The block path and the per-cycle path take turns, so load hits both alike.
        runs, old_runs = [], []
        for _ in range(repeat):
            runs.append(evaluate(bag))
            with per_cycle():
                old_runs.append(evaluate(bag))
        wall, cpu, run = min(runs, key=lambda r: r[0])
        old = min(r[1] for r in old_runs)
        total_old += old
        with estimator_replaced():
            around = min(evaluate(bag)[1] for _ in range(repeat))
        with cycle_replaced():
            free = min(evaluate(bag)[1] for _ in range(repeat))
        total_free += free
        total_data += run.duration
        total_wall += wall
        total_cpu += cpu
        print(f'{bag.name:<26}{run.duration:>9.1f}{run.cycles:>8}{wall:>10.3f}'
              f'{run.duration / wall:>8.1f}{cpu:>9.3f}{run.duration / cpu:>8.1f}'
              f'{old:>18.3f}{run.duration / old:>8.1f}{old / cpu:>6.2f}'
              f'{around:>11.3f}{run.duration / around:>8.1f}{100 * (1 - around / cpu):>8.0f}'
              f'{free:>15.3f}{run.duration / free:>8.1f}')
    print(f'{"all":<26}{total_data:>9.1f}{"":>8}{total_wall:>10.3f}'
          f'{total_data / total_wall:>8.1f}{total_cpu:>9.3f}{total_data / total_cpu:>8.1f}'
          f'{total_old:>18.3f}{total_data / total_old:>8.1f}{total_old / total_cpu:>6.2f}'
          f'{"":>27}{total_free:>15.3f}{total_data / total_free:>8.1f}')
    slow, fast = rosbags_decoding(bags[0])
    print(f'decoding every message of {bags[0].name}: rosbags {slow * 1e3:.1f} ms, '
          f'raw CDR {fast * 1e3:.1f} ms ({slow / fast:.1f}x)')


def dask_speedup(bags: list[Path], folder: Path, repeat: int) -> None:
    """
    Print the wall time of eight bags on one and on two workers, and the ratio.

    Both clusters stay up and take turns ``repeat`` times, so a burst of load from other
    processes hits both alike; the best time of each counts.
    """
    from contextlib import ExitStack

    from distributed import Client
    eight = [bags[k % len(bags)] for k in range(8)]
    names = []
    for k, bag in enumerate(eight):
        copy = folder / f'bag{k}'
        if not copy.exists():
            shutil.copytree(bag, copy)
        names.append(str(copy))
    jobs = batch.plan(names)
    times: dict = {1: [], 2: []}
    data = 0.0
    with ExitStack() as stack:
        clients = {}
        for workers in (1, 2):
            cluster = stack.enter_context(batch.local_cluster(workers))
            clients[workers] = stack.enter_context(Client(cluster))
            clients[workers].wait_for_workers(workers)
            # Warm up: every worker imports the package and builds an estimator once.
            list(batch.run_dask(jobs[:workers], folder / 'warm', client=clients[workers]))
        for _ in range(repeat):
            for workers, client in clients.items():
                start = time.perf_counter()
                outcomes = list(batch.run_dask(jobs, folder / f'out{workers}', client=client))
                times[workers].append(time.perf_counter() - start)
                assert not [o.error for o in outcomes if o.error]
                data = sum(o.run.duration for o in outcomes)
    one, two = min(times[1]), min(times[2])
    print(f'== Dask, 8 bags ({data:.0f} s of data), LocalCluster on 127.0.0.1 ({load()})')
    print(f'1 worker: {one:.2f} s, 2 workers: {two:.2f} s (best of {repeat} each, taking '
          f'turns), speed-up {one / two:.2f}x')


def main() -> int:
    """Run both benchmarks."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--repeat', type=int, default=2, help='runs per bag (best counts)')
    parser.add_argument('--long', type=float, default=60.0,
                        help='duration of the synthesised long bag [s] (0: none)')
    parser.add_argument('--skip-dask', action='store_true', help='only the real-time factor')
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix='rubberfric-bench-evaluate-') as tmp:
        folder = Path(tmp)
        for directory in ('warm', 'out1', 'out2'):
            (folder / directory).mkdir()
        bags = list(BAGS)
        if args.long > 0:
            bags.append(synth_long(folder, args.long))
        cpus = sorted(os.sched_getaffinity(0))
        os.sched_setaffinity(0, {cpus[-1]})
        real_time(bags, args.repeat)
        os.sched_setaffinity(0, set(cpus))
        if not args.skip_dask:
            dask_speedup(list(BAGS), folder, args.repeat)
    return 0


if __name__ == '__main__':
    sys.exit(main())
