"""
Estimator outputs against a synthetic bag's ground truth: per-tire, per-phase RMS errors.

ROS-free: works on decoded messages from rclpy or rosbags alike (same field names). Forces and
moment are compared at the estimator's cycle stamps that coincide with ground-truth stamps
(ground truth is sampled on wheel-speed stamps, so they match exactly). The tread friction
estimate ``mu_tread`` of each tread pass is compared with the true mu where the true patch
slides (adhesion fraction below :data:`SUBSTANTIAL_SLIDING`).
"""

from dataclasses import dataclass
import math

import numpy as np

from rubberfric_ros.core.synth import Phase, TIRES

# A tread pass counts as sliding for the mu comparison when the true adhesion fraction is below
# this: a sliding zone of at least 5 of 32 samples, enough for the inversion to see mu. Passes
# with a smaller sliding zone are not judged.
SUBSTANTIAL_SLIDING = 0.85


@dataclass
class TireOutputs:
    """One tire's estimator outputs (stamps [ns]; forces [N], moment [N m])."""

    wrench_stamps: np.ndarray
    fx: np.ndarray
    fy: np.ndarray
    mz: np.ndarray
    friction_stamps: np.ndarray
    status: np.ndarray
    mu_tread: np.ndarray
    tread_wrench_stamps: np.ndarray
    tread_fx: np.ndarray
    tread_fy: np.ndarray
    tread_mz: np.ndarray


def _stamp(header) -> int:
    return int(header.stamp.sec) * 1_000_000_000 + int(header.stamp.nanosec)


def outputs_from_messages(items) -> dict:
    """Collect ``(topic, message)`` pairs of ``/<tire>/{contact_wrench,friction,...}``."""
    wrench = {t: [] for t in TIRES}
    friction = {t: [] for t in TIRES}
    tread = {t: [] for t in TIRES}
    for topic, msg in items:
        parts = topic.strip('/').split('/')
        if len(parts) != 2 or parts[0] not in wrench:
            continue
        tire, name = parts
        if name == 'contact_wrench':
            w = msg.wrench
            wrench[tire].append((_stamp(msg.header), w.force.x, w.force.y, w.torque.z))
        elif name == 'friction':
            friction[tire].append((_stamp(msg.header), int(msg.status), msg.mu_tread))
        elif name == 'tread_wrench':
            w = msg.wrench
            tread[tire].append((_stamp(msg.header), w.force.x, w.force.y, w.torque.z))
    out = {}
    for tire in TIRES:
        w = wrench[tire]
        f = friction[tire]
        out[tire] = TireOutputs(
            wrench_stamps=np.array([r[0] for r in w], dtype=np.int64),
            fx=np.array([r[1] for r in w], dtype=float),
            fy=np.array([r[2] for r in w], dtype=float),
            mz=np.array([r[3] for r in w], dtype=float),
            friction_stamps=np.array([r[0] for r in f], dtype=np.int64),
            status=np.array([r[1] for r in f], dtype=np.int64),
            mu_tread=np.array([r[2] for r in f], dtype=float),
            tread_wrench_stamps=np.array([r[0] for r in tread[tire]], dtype=np.int64),
            tread_fx=np.array([r[1] for r in tread[tire]], dtype=float),
            tread_fy=np.array([r[2] for r in tread[tire]], dtype=float),
            tread_mz=np.array([r[3] for r in tread[tire]], dtype=float))
    return out


def read_outputs(bag) -> dict:
    """Return ``{tire: TireOutputs}`` from a bag recorded from the four estimators."""
    from rubberfric_ros.bag.reader import read_messages
    return outputs_from_messages((topic, msg) for topic, _, msg in read_messages(bag))


def read_tread_stamps(bag) -> dict:
    """Return ``{tire: tread-pass stamps [ns]}`` of a synthetic bag."""
    from rubberfric_ros.bag.reader import read_messages
    topics = [f'/{t}/tread_deformation' for t in TIRES]
    stamps = {t: [] for t in TIRES}
    for topic, _, msg in read_messages(bag, topics):
        stamps[topic.split('/')[1]].append(_stamp(msg.header))
    return {t: np.array(v, dtype=np.int64) for t, v in stamps.items()}


def read_phases(info) -> tuple:
    """Return the scenario's phases and start time [ns] from a synthetic bag's metadata."""
    params = info.parameters()
    phases = tuple(Phase(p['name'], p['start'], p['end'], p['steady'])
                   for p in params.get('phases', []))
    return phases, int(params.get('start_time', info.start_time))


@dataclass(frozen=True)
class ForceMatch:
    """Estimated and true forces at the common stamps of one tire (SI units)."""

    stamps: np.ndarray
    estimated: np.ndarray    # (n, 3): Fx, Fy, Mz
    true: np.ndarray         # (n, 3)
    true_mu: np.ndarray


def match_forces(truth, outputs: TireOutputs) -> ForceMatch:
    """Pair the estimator's wrenches with the ground truth at equal stamps."""
    common, i_out, i_true = np.intersect1d(outputs.wrench_stamps, truth.stamps,
                                           return_indices=True)
    est = np.stack([outputs.fx[i_out], outputs.fy[i_out], outputs.mz[i_out]], axis=1)
    true = np.stack([truth.fx[i_true], truth.fy[i_true], truth.mz[i_true]], axis=1)
    return ForceMatch(common, est.reshape(-1, 3), true.reshape(-1, 3), truth.mu[i_true])


@dataclass(frozen=True)
class MuMatch:
    """Tread passes of one tire: stamp, status, mu_tread, true mu, true adhesion fraction."""

    stamps: np.ndarray
    status: np.ndarray
    estimated: np.ndarray
    true: np.ndarray
    adhesion_fraction: np.ndarray


def match_mu(truth, outputs: TireOutputs, tread_stamps: np.ndarray) -> MuMatch:
    """Pair the friction messages of tread passes with the true mu and adhesion fraction."""
    wanted = np.isin(outputs.friction_stamps, tread_stamps)
    stamps = outputs.friction_stamps[wanted]
    t_rel = (truth.stamps - truth.stamps[0]).astype(float)
    s_rel = (stamps - truth.stamps[0]).astype(float)
    # The truth is sampled at 100 Hz: the adhesion fraction is smooth (interpolate), mu steps
    # at the wet edges (take the previous sample).
    adhesion = np.interp(s_rel, t_rel, truth.adhesion_fraction)
    index = np.clip(np.searchsorted(truth.stamps, stamps, side='right') - 1, 0,
                    truth.stamps.size - 1)
    return MuMatch(stamps, outputs.status[wanted], outputs.mu_tread[wanted], truth.mu[index],
                   adhesion)


@dataclass(frozen=True)
class PhaseError:
    """RMS errors of one tire over one phase (forces [N], moment [N m], mu [-])."""

    tire: str
    phase: str
    steady: bool
    cycles: int
    fx: float
    fy: float
    mz: float
    passes: int
    mu: float


def _rms(values: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(values)))) if values.size else math.nan


def phase_errors(truth: dict, outputs: dict, tread_stamps: dict, phases, start_time: int,
                 mu_parameter: float | None = None) -> list:
    """
    Return a :class:`PhaseError` per tire and phase (and an 'all' row per tire).

    mu: RMS of ``mu_tread - true mu`` over the tread passes of the phase where the true patch
    slides substantially (:data:`SUBSTANTIAL_SLIDING`) and the estimator reported a value.
    """
    rows = []
    for tire in TIRES:
        forces = match_forces(truth[tire], outputs[tire])
        mus = match_mu(truth[tire], outputs[tire], tread_stamps[tire])
        t_force = (forces.stamps - start_time) * 1e-9
        t_mu = (mus.stamps - start_time) * 1e-9
        spans = [(p.name, p.start, p.end, p.steady) for p in phases]
        spans.append(('all', -math.inf, math.inf, False))
        for name, start, end, steady in spans:
            sel = (t_force >= start) & (t_force < end)
            err = forces.estimated[sel] - forces.true[sel]
            msel = (t_mu >= start) & (t_mu < end) \
                & (mus.adhesion_fraction < SUBSTANTIAL_SLIDING) \
                & np.isfinite(mus.estimated)
            rows.append(PhaseError(tire, name, steady, int(sel.sum()), _rms(err[:, 0]),
                                   _rms(err[:, 1]), _rms(err[:, 2]), int(msel.sum()),
                                   _rms(mus.estimated[msel] - mus.true[msel])))
    return rows


def format_table(rows, normal_load: float) -> str:
    """Return the per-tire, per-phase RMS table as text (forces also in % of Fz)."""
    head = (f'{"tire":<5}{"phase":<13}{"steady":>7}{"cycles":>7}{"Fx [N]":>9}{"Fy [N]":>9}'
            f'{"Mz [Nm]":>9}{"F %Fz":>7}{"passes":>7}{"mu":>8}')
    lines = [head, '-' * len(head)]
    previous = None
    for r in rows:
        if previous is not None and r.tire != previous:
            lines.append('')
        previous = r.tire
        worst = max((v for v in (r.fx, r.fy) if math.isfinite(v)), default=math.nan)
        pct = 100.0 * worst / normal_load

        def num(value, width, digits):
            return f'{"-":>{width}}' if not math.isfinite(value) else \
                f'{value:>{width}.{digits}f}'
        lines.append(f'{r.tire:<5}{r.phase:<13}{("yes" if r.steady else ""):>7}{r.cycles:>7}'
                     f'{num(r.fx, 9, 1)}{num(r.fy, 9, 1)}{num(r.mz, 9, 2)}{num(pct, 7, 2)}'
                     f'{r.passes:>7}{num(r.mu, 8, 4)}')
    return '\n'.join(lines)
