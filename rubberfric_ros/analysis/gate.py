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
The accuracy gate of ``rubberfric evaluate --gate FILE``: limits on each tire's figures.

ROS-free. A gate file is YAML: ``default:`` holds the limits of every tire, a section named
after a tire (``fl:``) overrides some of them for that tire; each section maps limit names
(:data:`LIMITS`) to numbers. :func:`load_gate` reads and checks one (:class:`GateError`, one
line, for a bad file: not YAML, an unknown key, a value that is not a finite number);
:func:`check` returns one line per limit a tire's figures
(:class:`~rubberfric_ros.analysis.health.TireFigures`) do not hold. A limit on a figure the
bag cannot give (accuracy without ground truth, NIS without a tread sensor, calibration drift
before anything is learned) fails and says why; a limit that is absent is not checked, nor one on
a figure the drive did not exercise (the friction level of a tire that never slid), which is
reported as skipped.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from pathlib import Path
from typing import Callable, Mapping, Optional

__all__ = ['GateError', 'Gate', 'Limit', 'LIMITS', 'load_gate', 'parse_gate', 'check']


class GateError(ValueError):
    """A gate file that cannot be used; the message is one line naming the file and why."""


@dataclass(frozen=True)
class Limit:
    """One limit: ``bound`` 'max' or 'min' on what ``read`` returns ((label, value, why)...)."""

    bound: str
    read: Callable
    meaning: str


# A figure is read as (label, value, why): ``why`` says why the value is NaN, and a
# ``_QUIET`` reason marks a figure the drive did not exercise (the tire never slid), which a
# limit skips; any other reason (no ground truth, no tread sensor) fails the limit.
_QUIET = 'not exercised: '
NO_TRUTH = 'no ground truth in the bag'
_NO_PASSES = 'no tread pass in the bag'
_NO_LOAD = 'no load filter update (no tread pass with a contact length)'
_NO_SLIDING = _QUIET + 'no sliding cycle to judge the friction level'
_NO_LEVEL_UPDATE = _QUIET + 'no friction-level update (no pass with a sliding part)'
_NO_LAW = _QUIET + 'no load-law round (vehicle_mass 0, or a node of one tire)'


def _accuracy(field: str, why: str = NO_TRUTH) -> Callable:
    def read(f):
        if f.accuracy is None:
            return (('', math.nan, NO_TRUTH),)
        return (('', getattr(f.accuracy, field), why),)
    return read


def _coverage(f):
    if f.accuracy is None:
        return (('', math.nan, NO_TRUTH),)
    return (('Fz', f.accuracy.coverage_load, 'no cycle with a measured load'),
            ('friction level', f.accuracy.coverage_level, _NO_SLIDING))


def _health(field: str, why: str) -> Callable:
    return lambda f: (('', getattr(f.health, field), why),)


def _load(field: str) -> Callable:
    return lambda f: (('', getattr(f.health, field),
                       _NO_PASSES if not f.health.passes else _NO_LOAD),)


def _level(field: str) -> Callable:
    return lambda f: (('', getattr(f.health, field),
                       _NO_PASSES if not f.health.passes else _NO_LEVEL_UPDATE),)


LIMITS: dict[str, Limit] = {
    'force_rms_percent': Limit('max', _accuracy('force_pct'),
                               'RMS of the (Fx, Fy) error in % of the mean true Fz'),
    'load_rms_percent': Limit('max', _accuracy('load_pct', 'no cycle with a measured load'),
                              'RMS of the Fz error in % of the mean true Fz (measured cycles)'),
    'mu_error': Limit('max', _accuracy('level_mean_abs', _NO_SLIDING),
                      'mean |mu_estimate - true road friction| where the patch slides'),
    'coverage_min': Limit('min', _coverage, 'share of cycles within the 2-sigma band (Fz and '
                          'friction level, each)'),
    'coverage_max': Limit('max', _coverage, 'share of cycles within the 2-sigma band (Fz and '
                          'friction level, each): bands wider than needed are wrong too'),
    'answered_min': Limit('min', lambda f: (('', f.answered, 'no cycles'),),
                          'share of cycles with status OK'),
    'load_nis_max': Limit('max', _load('load_nis_mean'),
                          'mean NIS of the load filter (1 when consistent)'),
    'load_nis_min': Limit('min', _load('load_nis_mean'),
                          'mean NIS of the load filter (1 when consistent)'),
    'load_nis_outside_max': Limit('max', _load('load_nis_outside'),
                                  'share of load NIS outside the 95 % chi2(1) bounds'),
    'load_nis_above_max': Limit('max', _load('load_nis_above'),
                                'share of load NIS above the 97.5 % point of chi2(1)'),
    'mu_nis_max': Limit('max', _level('mu_nis_mean'),
                        'mean NIS of the friction-level filter (1 when consistent)'),
    'mu_nis_min': Limit('min', _level('mu_nis_mean'),
                        'mean NIS of the friction-level filter (1 when consistent)'),
    'mu_nis_outside_max': Limit('max', _level('mu_nis_outside'),
                                'share of friction-level NIS outside the 95 % chi2(1) bounds'),
    'mu_nis_above_max': Limit('max', _level('mu_nis_above'),
                              'share of friction-level NIS above the 97.5 % point of chi2(1)'),
    'tread_force_rms_percent': Limit(
        'max', _health('tread_force_rms_percent', 'no tread pass with a model cycle beside it'),
        'RMS of tread-measured minus model (Fx, Fy) in % of the model Fz'),
    'passes_gated_max': Limit('max', _health('passes_gated', 'no valid tread pass'),
                              'share of valid tread passes a filter gate rejected'),
    'passes_refused_max': Limit('max', _health('passes_refused', _NO_PASSES),
                                'share of tread passes refused (invalid profile)'),
    'cycles_refused_max': Limit('max', _health('cycles_refused', 'no cycles'),
                                'share of cycles refused (stale or invalid inputs)'),
    'calibration_drift_max': Limit('max', _health('calibration_drift', 'no learned calibration'),
                                   'largest relative change of a learned calibration value'),
    'load_law_nis_max': Limit('max', _health('load_law_nis_mean', _NO_LAW),
                              'mean NIS of the load-law rounds (the four loads against m g)'),
    'load_law_gated_max': Limit('max', _health('load_law_gated', _NO_LAW),
                                'share of load-law rounds the gate rejected (a wrong '
                                'vehicle_mass rejects them all)'),
}
DEFAULT = 'default'


@dataclass(frozen=True)
class Gate:
    """The limits of a gate file: ``default`` for every tire, ``tires`` overrides by name."""

    path: str
    default: Mapping[str, float]
    tires: Mapping[str, Mapping[str, float]]

    def limits(self, tire: str) -> dict[str, float]:
        """Return the limits that apply to ``tire`` (its overrides over the defaults)."""
        return {**self.default, **self.tires.get(tire, {})}


def _number(path: str, section: str, key: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or \
            not math.isfinite(value):
        raise GateError(f'gate {path}: {section}.{key} must be a finite number, got {value!r}')
    return float(value)


def parse_gate(data, path: str = '<gate>') -> Gate:
    """Return the Gate of already-parsed YAML ``data`` (GateError when it is not one)."""
    if not isinstance(data, dict) or not data:
        raise GateError(f'gate {path}: expected a map of sections (default: and/or <tire>:), '
                        f'got {type(data).__name__ if data is not None else "an empty file"}')
    sections = {}
    for section, limits in data.items():
        name = str(section)
        if limits is None:
            limits = {}
        if not isinstance(limits, dict):
            raise GateError(f'gate {path}: section {name} must map limit names to numbers, '
                            f'got {limits!r}')
        checked = {}
        for key, value in limits.items():
            if key not in LIMITS:
                raise GateError(f'gate {path}: {name}: unknown limit {key!r} (known: '
                                f'{", ".join(LIMITS)})')
            checked[key] = _number(path, name, key, value)
        sections[name] = checked
    default = sections.pop(DEFAULT, {})
    return Gate(path, default, sections)


def load_gate(path) -> Gate:
    """Read and check the gate file at ``path`` (GateError with one line when it is bad)."""
    import yaml
    label = str(path)
    try:
        text = Path(path).read_text(encoding='utf-8')
    except (OSError, UnicodeDecodeError) as error:
        raise GateError(f'gate {label}: cannot read it: '
                        f'{getattr(error, "strerror", None) or error}') from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as error:
        mark = getattr(error, 'problem_mark', None)
        where = f' at line {mark.line + 1}' if mark is not None else ''
        problem = getattr(error, 'problem', None) or str(error).splitlines()[0]
        raise GateError(f'gate {label}: not valid YAML{where}: {problem}') from None
    return parse_gate(data, label)


def _shown(value: float) -> str:
    return f'{value:.4g}'


def check(gate: Gate, tire: str, figures, where: str = '',
          skipped: Optional[list] = None) -> list[str]:
    """
    Return one line per limit of ``gate`` that ``figures`` (a TireFigures) do not hold.

    ``where`` prefixes each line (the bag's name). A limit on a figure the drive did not
    exercise (a tire that never slid has no friction-level error) is not judged: its line goes
    to ``skipped`` when given. A limit on a figure the bag cannot give fails with the reason.
    """
    failed = []
    head = f'{where} {tire}'.strip() if tire else (where or '-')
    for key, limit in gate.limits(tire).items():
        spec = LIMITS[key]
        for label, value, why in spec.read(figures):
            name = f'{key} ({label})' if label else key
            if value is None or not math.isfinite(value):
                line = f'{head}: {name} {_shown(limit)}: {why}'
                if why.startswith(_QUIET):
                    if skipped is not None:
                        skipped.append(line)
                else:
                    failed.append(line)
            elif spec.bound == 'max' and value > limit:
                failed.append(f'{head}: {name} = {_shown(value)} > {_shown(limit)}')
            elif spec.bound == 'min' and value < limit:
                failed.append(f'{head}: {name} = {_shown(value)} < {_shown(limit)}')
    return failed
