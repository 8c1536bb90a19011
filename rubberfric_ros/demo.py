"""
The main job (``make demo``): four live estimators against a bundled bag's ground truth.

``python -m rubberfric_ros.demo --out OUT [--bag NAME]`` starts the installed ``estimator``
four times (namespaces /fl, /fr, /rl, /rr, parameters from the bag's ``params.yaml``), records
their outputs with the ``record`` executable, replays the bag into them with ``replay``, then
prints the per-tire, per-phase RMS error of Fx, Fy, Mz and the tread friction estimate against
the bag's ground truth and writes a plot of estimated against true values into OUT. Every child
runs with localhost-only discovery and a domain id of the demo's own; all of them are stopped
on exit, also on Ctrl-C or SIGTERM.
"""

import argparse
import math
import os
from pathlib import Path
import signal
import subprocess
import sys
import threading
import time

from rubberfric_ros.cli.common import OneLineArgumentParser

PROG = 'python -m rubberfric_ros.demo'
DEFAULT_BAG = 'braking_in_turn'
OUTPUT_KINDS = {
    'contact_wrench': 'geometry_msgs/msg/WrenchStamped',
    'tread_wrench': 'geometry_msgs/msg/WrenchStamped',
    'friction': 'rubberfric_msgs/msg/FrictionEstimate',
}


class DemoError(Exception):
    """Something the user can fix (missing bag, set-up not done): one line, exit 1."""


class _Interrupted(Exception):
    """SIGINT or SIGTERM arrived."""


def bags_dir() -> Path:
    """Return the folder of the bundled bags (the checkout's ``bags/``)."""
    return Path(__file__).resolve().parent.parent / 'bags'


def resolve_bag(name: str) -> Path:
    """Return the bag folder for a bundled bag name or a path."""
    path = Path(name)
    if not (path / 'metadata.yaml').is_file():
        path = bags_dir() / name
    if not (path / 'metadata.yaml').is_file():
        known = sorted(p.name for p in bags_dir().iterdir() if (p / 'metadata.yaml').is_file()) \
            if bags_dir().is_dir() else []
        raise DemoError(f'no bag {name!r} (bundled: {", ".join(known) or "none"})')
    if not (path / 'params.yaml').is_file():
        raise DemoError(f'{path} has no params.yaml (make it with rubberfric synth)')
    return path


def executable(name: str) -> str:
    """Return ``<prefix>/lib/rubberfric_ros/<name>`` as ``ros2 run`` resolves it."""
    from ament_index_python.packages import get_package_prefix, PackageNotFoundError
    try:
        prefix = Path(get_package_prefix('rubberfric_ros'))
    except (PackageNotFoundError, OSError, ValueError, KeyError) as exc:
        raise DemoError(f'rubberfric_ros is not installed ({exc}); run make setup') from None
    path = prefix / 'lib' / 'rubberfric_ros' / name
    if not os.access(path, os.X_OK):
        raise DemoError(f'{path} is missing; run make setup')
    return str(path)


def child_environment(domain_id: int, log_dir: Path) -> dict:
    """Return the environment of every child: localhost discovery, our domain, a log folder."""
    env = dict(os.environ)
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    env['ROS_DOMAIN_ID'] = str(domain_id)
    env['ROS_LOG_DIR'] = str(log_dir)
    env.setdefault('AMENT_PREFIX_PATH', sys.prefix)
    env.setdefault('PYTHONUNBUFFERED', '1')
    return env


class Children:
    """The child processes; :meth:`stop_all` ends each one by its own id."""

    def __init__(self, env: dict, log_dir: Path) -> None:
        """Start nothing yet; children get ``env`` and log into ``log_dir``."""
        self.env = env
        self.log_dir = log_dir
        self.procs: dict = {}

    def start(self, name: str, argv: list, stdout=None) -> subprocess.Popen:
        """Start ``argv`` as child ``name`` (stderr, and stdout unless piped, into a log)."""
        log = open(self.log_dir / f'{name}.log', 'w', encoding='utf-8')
        proc = subprocess.Popen(argv, env=self.env, stdin=subprocess.DEVNULL,
                                stdout=stdout or log, stderr=log, text=True)
        self.procs[name] = (proc, log)
        return proc

    def stop(self, name: str, timeout: float = 5.0) -> None:
        """SIGTERM one child, then SIGKILL it if it has not ended after ``timeout`` [s]."""
        proc, log = self.procs.pop(name)
        if proc.poll() is None:
            proc.send_signal(signal.SIGTERM)
            try:
                proc.wait(timeout)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(5.0)
        log.close()

    def stop_all(self) -> None:
        """Stop every child still known, each by its process id."""
        for name in list(self.procs):
            self.stop(name)

    def log(self, name: str) -> str:
        """Return the last lines of a child's log."""
        path = self.log_dir / f'{name}.log'
        lines = path.read_text(encoding='utf-8', errors='replace').strip().splitlines() \
            if path.exists() else []
        return '\n'.join(lines[-5:])


def _wait_ready(proc: subprocess.Popen, word: str, timeout: float) -> bool:
    ready = threading.Event()

    def watch():
        for line in proc.stdout:
            if line.strip() == word:
                ready.set()
    threading.Thread(target=watch, daemon=True).start()
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and proc.poll() is None:
        if ready.wait(0.1):
            return True
    return ready.is_set()


def run_live(bag: Path, out: Path, domain_id: int, rate: float) -> Path:
    """Run estimators, recorder and replay; return the recorded outputs bag."""
    from rubberfric_ros.core.synth import TIRES
    estimator, replay, record = (executable(n) for n in ('estimator', 'replay', 'record'))
    log_dir = out / 'logs'
    log_dir.mkdir(parents=True, exist_ok=True)
    recorded = out / f'outputs_{bag.name}'
    if recorded.exists():
        import shutil
        shutil.rmtree(recorded)
    children = Children(child_environment(domain_id, log_dir), log_dir)
    try:
        for tire in TIRES:
            children.start(tire, [
                estimator, '--ros-args', '-r', f'__ns:=/{tire}',
                '-r', 'wheel_speed:=/wheel_speed', '-r', 'steering:=/steering',
                '-r', 'vehicle_velocity:=/vehicle_velocity',
                '--params-file', str(bag / 'params.yaml'),
                # Reliable inputs: the replay must not lose a message.
                '-p', 'input_qos:=reliable'])
        topics = [f'/{t}/{kind}' for t in TIRES for kind in OUTPUT_KINDS]
        types = [a for t in TIRES for kind, msgtype in OUTPUT_KINDS.items()
                 for a in ('--type', f'/{t}/{kind}={msgtype}')]
        recorder = children.start('record', [record, str(recorded), *topics, *types,
                                             '--wait-publishers', '--idle-timeout', '1.5'],
                                  stdout=subprocess.PIPE)
        print(f'started 4 estimators and a recorder (ROS_DOMAIN_ID={domain_id}, localhost '
              f'only); waiting for them ...', flush=True)
        if not _wait_ready(recorder, 'record: ready', 60.0):
            dead = [n for n, (p, _) in children.procs.items() if p.poll() is not None]
            detail = '; '.join(f'{n}: {children.log(n)}' for n in dead) or 'timed out'
            raise DemoError(f'the estimators did not come up: {detail}')
        inputs = ['/wheel_speed', '/vehicle_velocity', '/steering'] + \
            [f'/{t}/tread_deformation' for t in TIRES]
        start = time.monotonic()
        print(f'replaying {bag} at rate {rate:g} ...', flush=True)
        player = children.start('replay', [
            replay, str(bag), '--rate', str(rate), '--topics', *inputs,
            '--wait-for', '/wheel_speed=4', '--wait-for', '/vehicle_velocity=4',
            '--wait-for', '/steering=2', '--wait-timeout', '30', '--quiet',
            # Velocity and steering reach the estimators before the wheel speed of their stamp.
            '--same-stamp-gap', '0.001'])
        if player.wait() != 0:
            raise DemoError(f'replay failed: {children.log("replay")}')
        # The recorder stops itself 1.5 s after the last output.
        try:
            recorder.wait(60.0)
        except subprocess.TimeoutExpired:
            recorder.send_signal(signal.SIGINT)
            recorder.wait(10.0)
        if recorder.returncode != 0:
            raise DemoError(f'record failed: {children.log("record")}')
        print(f'replay and recording took {time.monotonic() - start:.1f} s', flush=True)
    finally:
        children.stop_all()
    return recorded


def plot(path: Path, bag_name: str, truth, outputs, tread_stamps, phases, start: int,
         rows) -> None:
    """Write the estimated-against-true figure (forces, moment, mu; one column per tire)."""
    import matplotlib
    matplotlib.use('Agg')
    from matplotlib.figure import Figure
    import numpy as np
    from rubberfric_ros.bag.evaluate import match_forces, match_mu, SUBSTANTIAL_SLIDING
    from rubberfric_ros.core.synth import TIRES

    fig = Figure(figsize=(16, 10.5), layout='constrained')
    axes = fig.subplots(4, 4, sharex=True)
    labels = ['Fx [N]', 'Fy [N]', 'Mz [N m]', 'mu [-]']
    names = {'fl': 'front left', 'fr': 'front right', 'rl': 'rear left', 'rr': 'rear right'}
    rms = {(r.tire, r.phase): r for r in rows}
    for col, tire in enumerate(TIRES):
        forces = match_forces(truth[tire], outputs[tire])
        t = (forces.stamps - start) * 1e-9
        t_true = (truth[tire].stamps - start) * 1e-9
        true = np.stack([truth[tire].fx, truth[tire].fy, truth[tire].mz], axis=1)
        for row in range(3):
            ax = axes[row, col]
            ax.plot(t_true, true[:, row], color='#9ecae1', lw=5, label='true')
            ax.plot(t, forces.estimated[:, row], color='#08306b', lw=0.9, label='estimated')
        mus = match_mu(truth[tire], outputs[tire], tread_stamps[tire])
        ax = axes[3, col]
        ax.step(t_true, truth[tire].mu, where='post', color='#9ecae1', lw=5, label='true mu')
        t_mu = (mus.stamps - start) * 1e-9
        ok = np.isfinite(mus.estimated)
        much = mus.adhesion_fraction < SUBSTANTIAL_SLIDING
        some = (mus.adhesion_fraction < 1.0 - 1e-9) & ~much
        ax.plot(t_mu[ok & much], mus.estimated[ok & much], 'o', ms=4, color='#08306b',
                label=f'mu_tread, sliding (u_b < {SUBSTANTIAL_SLIDING})')
        ax.plot(t_mu[ok & some], mus.estimated[ok & some], 'o', ms=5, mfc='none',
                color='#08306b', label='mu_tread, small sliding zone (not judged)')
        ax.plot(t_mu[ok & ~much & ~some], mus.estimated[ok & ~much & ~some], 'x', ms=4,
                color='#cb181d', label='mu_tread, no true sliding')
        ax.set_ylim(-0.1, max(1.6, float(np.nanmax(truth[tire].mu)) + 0.3))
        summary = rms.get((tire, 'all'))
        title = f'{tire} ({names[tire]})'
        if summary is not None:
            title += f'\nRMS Fx {summary.fx:.0f} N, Fy {summary.fy:.0f} N, Mz {summary.mz:.1f} N m'
        axes[0, col].set_title(title, fontsize=10)
        for row in range(4):
            ax = axes[row, col]
            for phase in phases:
                if phase.steady:
                    ax.axvspan(phase.start, phase.end, color='0.93', zorder=0)
            ax.grid(True, lw=0.3)
            if col == 0:
                ax.set_ylabel(labels[row])
        axes[3, col].set_xlabel('time [s]')
        # Phase names on a top axis of each column.
        top = axes[0, col].secondary_xaxis('top')
        top.set_xticks([(p.start + p.end) / 2 for p in phases],
                       [p.name for p in phases], rotation=35, ha='left', fontsize=7)
        top.tick_params(length=0, pad=1)
    axes[0, 0].legend(loc='lower left', fontsize=8)
    axes[3, 0].legend(loc='lower left', fontsize=7)
    fig.suptitle(f'rubberfric_ros estimator vs ground truth, bag {bag_name} '
                 f'(shaded: steady phases)', fontsize=12)
    fig.savefig(path, dpi=100)


def evaluate(bag: Path, recorded: Path, out: Path) -> int:
    """Print the tables and the summary, write the figure; return the exit code."""
    import numpy as np
    from rubberfric_ros.bag.evaluate import format_table, phase_errors, read_outputs, \
        read_phases, read_tread_stamps, SUBSTANTIAL_SLIDING
    from rubberfric_ros.bag.reader import bag_info, iter_raw
    from rubberfric_ros.bag.synthbag import read_truth
    from rubberfric_ros.core.synth import TIRES

    info = bag_info(bag)
    params = info.parameters()
    phases, start = read_phases(info)
    truth = read_truth(bag)
    outputs = read_outputs(recorded)
    tread = read_tread_stamps(bag)
    wheel = np.array([s for _, _, s, _ in iter_raw(bag, ['/wheel_speed'])], dtype=np.int64)
    fz = float(params['tire']['normal_load'])
    rows = phase_errors(truth, outputs, tread, phases, start)
    print()
    print(f'Estimator vs ground truth, bag {bag.name} ({info.duration:.1f} s; every tire '
          f'Fz = {fz:g} N static). RMS errors per tire and phase; "F %Fz" is the larger of')
    print('the Fx and Fy RMS in % of Fz; "mu" is the RMS of mu_tread - true mu over the tread '
          f'passes where the true patch slides (adhesion fraction < {SUBSTANTIAL_SLIDING}).')
    print()
    print(format_table(rows, fz))
    print()
    counts = []
    for tire in TIRES:
        got = int(np.isin(outputs[tire].friction_stamps, wheel).sum())
        counts.append(f'{tire} {got}/{wheel.size}')
    print('cycles answered (friction outputs per wheel-speed message): ' + ', '.join(counts))
    steady = [r for r in rows if r.steady and r.cycles]
    worst = max((max(r.fx, r.fy) for r in steady), default=math.nan)
    mu_rows = [r for r in rows if r.phase == 'all' and r.passes]
    worst_mu = max((r.mu for r in mu_rows), default=math.nan)
    print(f'steady phases: worst force RMS {worst:.1f} N = {100 * worst / fz:.2f} % of Fz; '
          f'mu_tread RMS where the patch slides: at most {worst_mu:.4f} per tire')
    if params.get('wet_mu') is not None:
        print(f'note: on the wet stretch (true mu {params["wet_mu"]:g}) the brush model keeps its '
              f'mu parameter ({params["tire"]["mu"]:g}), so its forces there are a dry road\'s; '
              f'the tread estimate mu_tread sees the water.')
    figure = out / f'demo_{bag.name}.png'
    plot(figure, bag.name, truth, outputs, tread, phases, start, rows)
    print(f'figure: {figure}')
    print(f'recorded outputs: {recorded}')
    answered = [int(np.isin(outputs[t].friction_stamps, wheel).sum()) for t in TIRES]
    if min(answered) < wheel.size:
        print(f'warning: {wheel.size * len(TIRES) - sum(answered)} cycles got no output: an '
              f'estimator fell more than its input queue (reliable, depth 200) behind the replay '
              f'on this busy machine; try a lower --rate')
    # Losing a few cycles to a busy machine is reported, not fatal; losing most of them is.
    return 0 if min(answered) >= 0.9 * wheel.size else 1


def build_parser() -> argparse.ArgumentParser:
    """Return the demo's command-line parser."""
    parser = OneLineArgumentParser(
        prog=PROG, description="Four live estimators against a bundled bag's ground truth.")
    parser.add_argument('--out', default='out', help='output folder (default out)')
    parser.add_argument('--bag', default=DEFAULT_BAG,
                        help=f'bundled bag name or bag folder (default {DEFAULT_BAG})')
    # Half speed: four estimators, the recorder and the replay share two cores, and an
    # estimator that falls 200 messages behind its reliable input queue loses data.
    parser.add_argument('--rate', type=float, default=0.5, help='replay speed (default 0.5)')
    parser.add_argument('--domain-id', type=int,
                        help='ROS_DOMAIN_ID of the demo (default: 60 + pid %% 40)')
    return parser


def main(argv=None) -> int:
    """Run the demo; return the exit code."""
    args = build_parser().parse_args(argv)
    domain_id = args.domain_id if args.domain_id is not None else 60 + os.getpid() % 40
    if not 0 <= domain_id <= 101:
        sys.stderr.write(f'{PROG}: error: --domain-id must be in [0, 101], got {domain_id}\n')
        return 2
    if not (math.isfinite(args.rate) and 0.05 <= args.rate <= 20):
        sys.stderr.write(f'{PROG}: error: --rate must be in [0.05, 20], got {args.rate}\n')
        return 2

    def interrupted(signum, frame):
        raise _Interrupted()
    previous = {s: signal.signal(s, interrupted) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        bag = resolve_bag(args.bag)
        began = time.monotonic()
        try:
            from rubberfric_ros.figures.brush import table1_text
        except ImportError:
            table1_text = None
        if table1_text is not None:
            print(table1_text())
            print()
        recorded = run_live(bag, out, domain_id, args.rate)
        code = evaluate(bag, recorded, out)
        print(f'demo finished in {time.monotonic() - began:.1f} s')
        return code
    except _Interrupted:
        sys.stderr.write(f'{PROG}: interrupted; every child stopped\n')
        return 130
    except (DemoError, OSError) as exc:
        sys.stderr.write(f'{PROG}: error: {exc}\n')
        return 1
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


if __name__ == '__main__':
    sys.exit(main())
