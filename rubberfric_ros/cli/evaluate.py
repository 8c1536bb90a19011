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
``rubberfric evaluate BAG...``: re-estimate recorded bags offline, faster than real time.

Each bag's sensor topics go through the estimator the node runs (same readers, same
``VehicleEstimator``, same synchronisation; no DDS) for every tire the parameters file
configures (by default the ``vehicle.yaml`` or ``params.yaml`` inside the bag's folder). Writes
``OUT/cycles/<bag>.parquet`` (one row per tire and cycle, with the bag's ground truth where it
has one), ``OUT/tread/<bag>.parquet`` (one row per tire and tread pass) and
``OUT/summary/<bag>.parquet`` (one row per tire: accuracy and health figures), prints the RMS
errors against the ground truth and the health figures, which need no ground truth (the
filters' normalised innovations, tread force against model force, gated and refused shares),
per bag and tire. A bag that fails gets one line on stderr, the others still run, and the exit
code is 1. ``--gate FILE`` checks every tire's figures against the limits of a gate file
(``config/gate.yaml`` is the project's): one line on stderr per limit that failed and exit code 1;
a gate file that cannot be used is one line and exit code 2 before any bag is read.
``--engine dask`` runs one task per bag on a Dask cluster (a local one on 127.0.0.1 by default)
and writes the same bytes.
"""

import argparse
import json
import math
from pathlib import Path
import sys

from rubberfric_ros.cli.common import UsageError

DEFAULT_OUT = 'evaluate'
DEFAULT_WORKERS = 2
# Table columns: (header, metric, width, digits).
_TABLE = (('Fx [N]', 'fx_n', 9, 1), ('Fy [N]', 'fy_n', 9, 1), ('Mz [Nm]', 'mz_nm', 9, 2),
          ('Fz [N]', 'fz_n', 9, 1), ('slip', 'slip_ratio', 9, 5),
          ('alpha [rad]', 'slip_angle_rad', 12, 5), ('mu', 'mu_estimate', 8, 4))


def _workers(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f'expected a whole number, got {text!r}') from None
    if not 1 <= value <= 256:
        raise argparse.ArgumentTypeError(f'workers must be 1 to 256, got {value}')
    return value


def add_parser(subparsers) -> None:
    """Register ``evaluate`` with the ``rubberfric`` parser."""
    parser = subparsers.add_parser(
        'evaluate', help='re-estimate recorded bags offline (Parquet out, errors vs truth)',
        description=__doc__.strip().splitlines()[0])
    parser.add_argument('bags', nargs='+', metavar='BAG',
                        help='bag folders or .mcap files; a folder that is no bag stands for '
                             'every bag below it')
    parser.add_argument('--params', metavar='FILE',
                        help='ROS parameters file for every bag (vehicle.yaml or params.yaml '
                             'layout); default: the one inside each bag folder')
    parser.add_argument('--out', metavar='DIR', default=DEFAULT_OUT,
                        help=f'folder for the Parquet files (default ./{DEFAULT_OUT})')
    parser.add_argument('--engine', choices=('local', 'dask'), default='local',
                        help='local: one bag after another in this process (default); dask: '
                             'one task per bag on a Dask cluster')
    parser.add_argument('--scheduler', metavar='ADDRESS',
                        help='address of a running Dask scheduler (tcp://host:8786); '
                             'default: a LocalCluster on 127.0.0.1')
    parser.add_argument('--workers', type=_workers, metavar='N',
                        help=f'worker processes of the LocalCluster (default {DEFAULT_WORKERS})')
    parser.add_argument('--gate', metavar='FILE',
                        help='YAML limits per tire (default: and <tire>: sections); exit 1 '
                             'when a limit fails, one line each (see config/gate.yaml)')
    parser.add_argument('--json', action='store_true', help='print one JSON object')
    parser.set_defaults(run=run)


def _number(value, width: int, digits: int) -> str:
    if value is None or not math.isfinite(value):
        return f'{"-":>{width}}'
    return f'{value:>{width}.{digits}f}'


def format_run(outcome) -> str:
    """Return the readable report of one evaluated bag."""
    run = outcome.run
    factor = run.duration / run.seconds if run.seconds > 0 else math.inf
    lines = [f'{run.name}: {run.bag} with {run.params}',
             f'  {run.duration:.1f} s of data in {run.seconds:.2f} s ({factor:.0f}x real time)'
             f' -> {", ".join(outcome.files)}']
    lines += [f'  note: {note}' for note in run.notes]
    for tire in run.tires:
        rejected = run.rejected.get(tire) or {}
        if rejected:
            counts = ', '.join(f'{key} x{count}' for key, count in sorted(rejected.items()))
            lines.append(f'  tire {tire or "-"} rejected inputs: {counts}')
    width = max([6] + [len(t) + 2 for t in run.tires])
    head = f'{"tire":<{width}}{"cycles":>8}{"ok":>8}{"truth":>7}' + \
        ''.join(f'{h:>{w}}' for h, _, w, _ in _TABLE) + f'{"passes":>8}{"mu_tread":>10}'
    lines.append(head)
    for tire in run.tires:
        e = run.errors[tire]
        rms = e['rms']
        lines.append(f'{tire or "-":<{width}}{e["cycles"]:>8}{e["ok"]:>8}{e["truth"]:>7}'
                     + ''.join(_number(rms[m], w, d) for _, m, w, d in _TABLE)
                     + f'{e["passes"]:>8}{_number(rms["mu_tread"], 10, 4)}')
    if outcome.figures:
        lines.append(format_health(outcome.figures, width))
    return '\n'.join(lines)


# Health table columns: (header, TireFigures -> value, width, digits).
_HEALTH = (
    ('answered', lambda f: f.answered, 9, 3),
    ('NIS Fz', lambda f: f.health.load_nis_mean, 8, 2),
    ('95% bounds', None, 13, 2),
    ('out', lambda f: f.health.load_nis_outside, 6, 2),
    ('NIS mu', lambda f: f.health.mu_nis_mean, 8, 2),
    ('out', lambda f: f.health.mu_nis_outside, 6, 2),
    ('tread-model %', lambda f: f.health.tread_force_rms_percent, 14, 2),
    ('gated', lambda f: f.health.passes_gated, 7, 3),
    ('refused p/c', None, 13, 3),
    ('drift', lambda f: f.health.calibration_drift, 7, 3),
    ('NIS m g', lambda f: f.health.load_law_nis_mean, 9, 2),
    ('gated', lambda f: f.health.load_law_gated, 7, 3),
)


def format_health(figures: dict, width: int) -> str:
    """Return the health table of one bag's tires (no ground truth needed)."""
    head = f'{"health":<{width}}' + ''.join(f'{h:>{w}}' for h, _, w, _ in _HEALTH)
    lines = [head]
    for tire, f in figures.items():
        h = f.health
        cells = []
        for header, read, w, d in _HEALTH:
            if header == '95% bounds':
                text = '-' if h.load_updates == 0 else \
                    f'{h.load_nis_low:.2f}-{h.load_nis_high:.2f}'
                cells.append(f'{text:>{w}}')
            elif header == 'refused p/c':
                text = f'{_number(h.passes_refused, 0, d).strip()}/' \
                       f'{_number(h.cycles_refused, 0, d).strip()}'
                cells.append(f'{text:>{w}}')
            else:
                cells.append(_number(read(f), w, d))
        lines.append(f'{tire or "-":<{width}}' + ''.join(cells))
    return '\n'.join(lines)


class _Progress:
    """A tqdm bar on stderr in seconds of bag data, only when stderr is a terminal."""

    def __init__(self, unit: str, total=None) -> None:
        from tqdm import tqdm
        self.bar = tqdm(total=total, unit=unit, file=sys.stderr, leave=False,
                        disable=not sys.stderr.isatty(), dynamic_ncols=True)

    def grow(self, amount: float) -> None:
        self.bar.total = (self.bar.total or 0) + amount
        self.bar.refresh()

    def advance(self, amount: float) -> None:
        self.bar.update(amount)

    def write(self, text: str, file=None) -> None:
        self.bar.write(text, file=file or sys.stderr)
        (file or sys.stderr).flush()

    def close(self) -> None:
        self.bar.close()


def run(args) -> int:
    """Evaluate the bags; exit code 0 when all were evaluated (and met the gate), else 1."""
    from rubberfric_ros.analysis.batch import plan, run_dask, run_local
    from rubberfric_ros.analysis.gate import check, GateError, load_gate
    from rubberfric_ros.analysis.paramfile import ParameterFileError

    if args.engine == 'local' and (args.scheduler or args.workers):
        raise UsageError('--scheduler and --workers need --engine dask')
    if args.scheduler and args.workers:
        raise UsageError('--workers sizes the local cluster; a --scheduler has its own workers')
    if args.params and not Path(args.params).is_file():
        raise UsageError(f'parameters file {args.params} does not exist')
    gate = None
    if args.gate:
        try:
            gate = load_gate(args.gate)
        except GateError as error:
            raise UsageError(str(error)) from None
    try:
        jobs = plan(args.bags, args.params)
    except ParameterFileError as error:
        raise UsageError(str(error)) from None
    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise UsageError(f'cannot create --out {out}: {error.strerror or error}') from None
    if args.engine == 'local':
        # In seconds of bag data: the bar's rate is the real-time factor.
        progress = _Progress('s')
        outcomes = run_local(jobs, out, progress.advance, progress.grow)
    else:
        progress = _Progress('bag', total=len(jobs))
        outcomes = run_dask(jobs, out, args.scheduler, args.workers or DEFAULT_WORKERS)
    done, failed, gate_failed, gate_skipped = [], [], [], []
    try:
        for outcome in outcomes:
            if args.engine != 'local':
                progress.advance(1)
            if outcome.error:
                failed.append(outcome)
                progress.write(f'rubberfric evaluate: {outcome.error}')
            else:
                done.append(outcome)
                if not args.json:
                    progress.write(format_run(outcome) + '\n', sys.stdout)
                if gate is not None:
                    lines = [line for tire, figures in outcome.figures.items()
                             for line in check(gate, tire, figures, outcome.job.name,
                                               gate_skipped)]
                    gate_failed.extend(lines)
                    for line in lines:
                        progress.write(f'rubberfric evaluate: gate: {line}')
    except ConnectionError as error:
        raise UsageError(str(error)) from None
    finally:
        progress.close()
    if args.json:
        result = {'engine': args.engine, 'out': str(out),
                  'bags': [dict(o.run.to_json(), files=list(o.files),
                                figures={t: _plain(f.as_dict()) for t, f in o.figures.items()})
                           for o in done],
                  'failed': [{'bag': o.job.bag, 'error': o.error} for o in failed]}
        if gate is not None:
            result['gate'] = {'file': gate.path, 'failed': gate_failed,
                              'skipped': gate_skipped}
        sys.stdout.write(json.dumps(result, allow_nan=False) + '\n')
    if failed:
        sys.stderr.write(f'rubberfric evaluate: {len(failed)} of {len(jobs)} bags failed\n')
        return 1
    return 1 if gate_failed else 0


def _plain(value):
    """Return ``value`` with every non-finite float as None (JSON has no NaN)."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value
