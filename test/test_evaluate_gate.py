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
``rubberfric evaluate --gate``: the gate file, each limit's verdict, the exit codes.

And the health figures on sound bags, on a broken tread sensor and with wrong parameters files.

Broken inputs are made by editing the messages of a bundled bag (rubberfric_ros.testing.bags);
the wrong parameters files are the bag's vehicle.yaml with one value changed.
"""

import contextlib
import io
import json
import math
import shutil
import subprocess

from conftest import flat_parameters, REPO_ROOT
import pytest
from robust_helpers import assert_one_clear_line
from rubberfric_ros.analysis.accuracy import tire_accuracy
from rubberfric_ros.analysis.gate import check, GateError, LIMITS, load_gate, parse_gate
from rubberfric_ros.analysis.health import bag_figures, TireFigures
from rubberfric_ros.core.estimation.health import TireHealth
from rubberfric_ros.testing.bags import bundled_bag, edited_copy, stuck_contact_length, tread_gain
import yaml

GATE = REPO_ROOT / 'config' / 'gate.yaml'
TIRES = ('fl', 'fr', 'rl', 'rr')
HEALTH_LIMITS = ('load_nis_max', 'load_nis_min', 'load_nis_above_max', 'mu_nis_max',
                 'mu_nis_above_max', 'tread_force_rms_percent', 'passes_gated_max',
                 'passes_refused_max', 'cycles_refused_max', 'load_law_nis_max',
                 'load_law_gated_max')


def _cli(*args) -> subprocess.CompletedProcess:
    """
    Run ``rubberfric evaluate`` in this process, its output captured as a process's would be.

    (test_evaluate.py runs the command in a process of its own; here the evaluations are the
    cost, and a Python start-up per call added a quarter to it.)
    """
    from rubberfric_ros.cli import main
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(['evaluate', *args])
    return subprocess.CompletedProcess(args, code, out.getvalue(), err.getvalue())


def _gate_lines(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines() if line.startswith('rubberfric evaluate: gate:')]


# The gate file --------------------------------------------------------------------------------

@pytest.mark.parametrize('text, words', [
    ('default:\n  forse_rms_percent: 3\n', ['unknown limit', 'forse_rms_percent']),
    ('default:\n  force_rms_percent: three\n', ['force_rms_percent', 'finite number']),
    ('default:\n  force_rms_percent: true\n', ['finite number']),
    ('default:\n  force_rms_percent: .nan\n', ['finite number']),
    ('default: [1, 2\n', ['not valid YAML', 'line']),
    ('', ['empty']),
    ('- force_rms_percent: 3\n', ['map of sections']),
    ('fl: 3\n', ['section fl', 'map limit names']),
])
def test_a_bad_gate_file_is_one_line_and_exit_2_before_any_bag(tmp_path, text, words):
    gate = tmp_path / 'gate.yaml'
    gate.write_text(text)
    # The bag does not exist: the gate is refused first, with exit 2 (not 1 for the bag).
    result = _cli(str(tmp_path / 'no_bag'), '--out', str(tmp_path / 'out'), '--gate', str(gate))
    assert result.returncode == 2
    assert_one_clear_line(result.returncode, result.stderr, words=['gate', *words])


def test_a_missing_gate_file_is_exit_2(tmp_path):
    result = _cli(str(tmp_path), '--gate', str(tmp_path / 'nope.yaml'))
    assert result.returncode == 2
    assert_one_clear_line(result.returncode, result.stderr, words=['nope.yaml', 'cannot read'])


def test_the_shipped_gate_file_parses_and_names_every_limit_it_sets():
    gate = load_gate(GATE)
    assert set(gate.default) <= set(LIMITS) and len(gate.default) >= 10
    assert gate.tires == {}
    text = GATE.read_text()
    for key in LIMITS:
        # Every limit is documented in the file, set or commented out.
        assert key in text, key


def test_tire_sections_override_the_default():
    gate = parse_gate({'default': {'force_rms_percent': 3.0, 'answered_min': 0.99},
                       'fr': {'force_rms_percent': 4.0}, 'rl': None})
    assert gate.limits('fr') == {'force_rms_percent': 4.0, 'answered_min': 0.99}
    assert gate.limits('fl') == gate.limits('rl') == {'force_rms_percent': 3.0,
                                                      'answered_min': 0.99}
    with pytest.raises(GateError):
        parse_gate({'fl': {'mu_error': 'x'}})


# Each limit's verdict -------------------------------------------------------------------------

def _accuracy(load=4000.0, error_fx=40.0):
    import numpy as np
    n = 100
    rows = {'status': np.zeros(n, dtype=np.int64), 'truth': np.ones(n, dtype=bool),
            'time_s': np.arange(n) * 0.01, 'true_fx_n': np.zeros(n), 'true_fy_n': np.zeros(n),
            'true_fz_n': np.full(n, load), 'true_mu': np.full(n, 0.9),
            'true_mu_sliding': np.full(n, 0.9), 'true_adhesion_fraction': np.full(n, 0.5),
            'fx_n': np.full(n, error_fx), 'fy_n': np.zeros(n),
            'normal_load_n': np.full(n, load + 40.0),
            'normal_load_variance_n2': np.full(n, 30.0 ** 2), 'mu_estimate': np.full(n, 0.95),
            'mu_estimate_variance': np.full(n, 0.03 ** 2), 'force_x_std_n': np.full(n, 30.0),
            'force_y_std_n': np.full(n, 30.0)}
    return tire_accuracy('fl', rows)


def _figures(accuracy=True, answered=1.0) -> TireFigures:
    health = TireHealth()
    for k in range(20):
        health.cycle(0.1 * k, 0, 100.0, 0.0, 4000.0)
        health.tread_pass(0.1 * k, 0, 104.0, 3.0)
        health.innovation('load', 0.1 * k, 30.0, 900.0, False)
    return TireFigures('fl', answered, health.figures(), _accuracy() if accuracy else None)


def test_every_limit_holds_or_fails_by_its_bound():
    f = _figures()
    # By hand: Fx error 40 N on 4000 N -> 1 %; Fz 40 N -> 1 %; level 0.05; coverage: Fz
    # 40 <= 60 yes, level 0.05 <= 0.06 yes -> 1.0; NIS 900 / 900 = 1; tread 5 N -> 0.125 %.
    assert f.accuracy.force_pct == pytest.approx(1.0) and f.accuracy.load_pct == pytest.approx(1)
    assert f.accuracy.level_mean_abs == pytest.approx(0.05)
    assert f.health.load_nis_mean == pytest.approx(1.0)
    assert f.health.tread_force_rms_percent == pytest.approx(0.125)
    holds = {'force_rms_percent': 1.1, 'load_rms_percent': 1.1, 'mu_error': 0.06,
             'coverage_min': 1.0, 'coverage_max': 1.0, 'answered_min': 1.0, 'load_nis_max': 1.1,
             'load_nis_min': 0.9, 'load_nis_outside_max': 0.0, 'load_nis_above_max': 0.0,
             'tread_force_rms_percent': 0.13, 'passes_gated_max': 0.0,
             'passes_refused_max': 0.0, 'cycles_refused_max': 0.0}
    assert check(parse_gate({'default': holds}), 'fl', f) == []
    fails = {'force_rms_percent': 0.9, 'load_rms_percent': 0.9, 'mu_error': 0.04,
             'coverage_max': 0.9, 'load_nis_max': 0.9, 'load_nis_min': 1.1,
             'tread_force_rms_percent': 0.12}
    lines = check(parse_gate({'default': fails}), 'fl', f, 'bag')
    # coverage_max is judged on Fz and on the friction level: two lines.
    assert len(lines) == len(fails) + 1
    assert 'bag fl: force_rms_percent = 1 > 0.9' in lines
    assert 'bag fl: load_nis_min = 1 < 1.1' in lines
    assert sum('coverage_max' in line for line in lines) == 2


def test_a_limit_the_bag_cannot_give_fails_with_the_reason():
    f = _figures(accuracy=False)
    gate = parse_gate({'default': {'force_rms_percent': 3.0, 'coverage_min': 0.9,
                                   'calibration_drift_max': 0.1, 'mu_nis_max': 3.0,
                                   'load_nis_max': 2.0}})
    skipped = []
    lines = check(gate, 'fl', f, 'drive', skipped)
    assert 'drive fl: force_rms_percent 3: no ground truth in the bag' in lines
    assert 'drive fl: coverage_min 0.9: no ground truth in the bag' in lines
    assert 'drive fl: calibration_drift_max 0.1: no learned calibration' in lines
    # The passes had no sliding part: the friction level was not exercised, so not judged.
    assert len(lines) == 3 and len(skipped) == 1 and 'not exercised' in skipped[0]
    empty = TireFigures('fl', math.nan, TireHealth().figures(), None)
    lines = check(gate, 'fl', empty)
    assert any('mu_nis_max 3: no tread pass in the bag' in line for line in lines)


# The command ----------------------------------------------------------------------------------

BUNDLED = sorted(p.name for p in (REPO_ROOT / 'bags').iterdir() if (p / 'metadata.yaml').is_file())


def _plain(value):
    """Figures as the command's JSON has them: non-finite floats as None."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _bag_figures(bundled_offline, name: str) -> dict:
    result = bundled_offline(name)
    assert 'error' not in result, result
    return bag_figures(result['cycles'], result['passes'], result['run'].health)


def test_every_bundled_bag_passes_the_shipped_gate(bundled_offline):
    """
    The figures of a consistent estimator on sound data (README, "Accuracy gate").

    The eight bags' offline runs are shared with the other bundled-bag tests (one run each per
    test session); the command itself is checked on two of them below.
    """
    gate = load_gate(GATE)
    assert len(BUNDLED) == 8
    failed, skipped = [], []
    for name in BUNDLED:
        for tire, f in _bag_figures(bundled_offline, name).items():
            failed += check(gate, tire, f, name, skipped)
            h = f.health
            assert f.answered == 1.0 and h.cycles_refused == 0.0, (name, tire)
            assert h.passes_refused == 0.0 and h.load_updates >= 50, (name, tire)
            # Consistent or cautious, never overconfident: below the upper 95 % bound.
            assert h.load_nis_mean <= h.load_nis_high, (name, tire)
            # Tread and model forces agree within 6.5 % of Fz (worst cornering rl, 5.9 %: the
            # level's pressure-shape bias on a tire with a forward-leaning pressure peak).
            assert h.tread_force_rms_percent < 6.5, (name, tire)
    assert failed == []
    # Only the front tires of the acceleration run never slide: skipped, not failed.
    assert skipped
    assert all(line.startswith(('acceleration fl', 'acceleration fr')) for line in skipped)


def test_the_command_gates_the_figures_the_library_computes(tmp_path, bundled_offline):
    """``evaluate --gate --json``: exit 0, the same figures in its JSON and summary Parquet."""
    import pyarrow.parquet as pq
    names = ('acceleration', 'braking')
    result = _cli(*(str(REPO_ROOT / 'bags' / n) for n in names), '--out', str(tmp_path / 'out'),
                  '--gate', str(GATE), '--json')
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report['gate']['failed'] == [] and len(report['bags']) == 2
    assert report['gate']['skipped'] and all(
        line.startswith(('acceleration fl', 'acceleration fr'))
        for line in report['gate']['skipped'])
    for bag in report['bags']:
        library = _bag_figures(bundled_offline, bag['name'])
        assert set(bag['figures']) == set(library) == set(TIRES)
        for tire, f in bag['figures'].items():
            # Same code, same inputs, another process: equal within a last-bit tolerance.
            mine, theirs = flat_parameters(f), flat_parameters(_plain(library[tire].as_dict()))
            assert set(mine) == set(theirs)
            for key, value in theirs.items():
                assert mine[key] == (pytest.approx(value, rel=1e-12)
                                     if isinstance(value, float) else value), (tire, key)
    table = pq.read_table(tmp_path / 'out' / 'summary' / 'braking.parquet').to_pydict()
    json_fl = [b for b in report['bags'] if b['name'] == 'braking'][0]['figures']['fl']
    row = table['tire'].index('fl')
    assert table['load_nis_mean'][row] == json_fl['health']['load_nis_mean']
    assert table['force_pct'][row] == json_fl['accuracy']['force_pct']


@pytest.fixture(scope='module')
def faulty(tmp_path_factory):
    """Bags with a broken sensor or a wrong parameters file, made from the braking bag."""
    root = tmp_path_factory.mktemp('faulty')
    source = bundled_bag('braking')
    bags = {'gain': tread_gain(source, root / 'gain', 1.5),
            'stuck': stuck_contact_length(source, root / 'stuck')}
    for name, path, factor in (('stiffness', ('vertical_stiffness',), 2.0),
                               ('radius', ('effective_radius',), 1.03)):
        shutil.copytree(source, root / name)
        data = yaml.safe_load((root / name / 'vehicle.yaml').read_text())
        for tire in TIRES:
            data['/**/estimator']['ros__parameters'][tire][path[0]] *= factor
        (root / name / 'vehicle.yaml').write_text(yaml.safe_dump(data))
        bags[name] = root / name
    # A vehicle_mass half again the car's (the weight of the car with its fuel and driver
    # mistaken for a loaded one).
    shutil.copytree(source, root / 'mass')
    data = yaml.safe_load((root / 'mass' / 'vehicle.yaml').read_text())
    data['/**/estimator']['ros__parameters']['vehicle_mass'] *= 1.5
    (root / 'mass' / 'vehicle.yaml').write_text(yaml.safe_dump(data))
    bags['mass'] = root / 'mass'
    result = _cli(*(str(p) for p in bags.values()), '--out', str(root / 'out'), '--gate',
                  str(GATE), '--json')
    assert result.returncode == 1, result.stderr
    report = json.loads(result.stdout)
    assert report['failed'] == []
    lines = _gate_lines(result.stderr)
    assert [line.split('gate: ', 1)[1] for line in lines] == report['gate']['failed']
    failed: dict = {}
    for line in report['gate']['failed']:
        where, what = line.split(': ', 1)
        bag, tire = where.split()
        failed.setdefault(bag, {}).setdefault(tire, []).append(what.split()[0])
    return failed


def test_a_tread_sensor_reading_half_again_too_much_fails_without_ground_truth(faulty):
    for tire in TIRES:
        assert 'tread_force_rms_percent' in faulty['gain'][tire], tire


def test_a_stuck_contact_length_fails_without_ground_truth(faulty):
    for tire in TIRES:
        assert 'load_nis_min' in faulty['stuck'][tire], tire
        assert 'load_rms_percent' in faulty['stuck'][tire]


def test_a_wrong_effective_radius_fails_without_ground_truth(faulty):
    for tire in TIRES:
        assert 'tread_force_rms_percent' in faulty['radius'][tire], tire


def test_a_wrong_vehicle_mass_fails_without_ground_truth(faulty):
    """Every round of the load law is rejected: it learns nothing, and the gate says so."""
    for tire in TIRES:
        assert {'load_law_gated_max', 'load_law_nis_max'} <= set(faulty['mass'][tire]), tire


def test_a_doubled_vertical_stiffness_is_seen_by_the_vehicle_alone(faulty):
    """
    A load law twice too stiff is a consistent bias each tire's own figures cannot see.

    Fz doubles, the fused friction level halves, and their product (the force the patch can
    carry) stays: tread and model forces agree and the load filter's innovations are as
    before. The four loads then add to twice the weight: the load law's rounds against
    ``vehicle_mass`` are rejected, and without ground truth only they fail.
    """
    vehicle = {'load_law_nis_max', 'load_law_gated_max'}
    for tire in TIRES:
        missed = set(faulty['stiffness'][tire])
        assert 'load_rms_percent' in missed, tire
        assert vehicle <= missed and not (missed - vehicle) & set(HEALTH_LIMITS), missed


def test_a_drive_without_ground_truth_is_judged_on_health_alone(tmp_path):
    source = bundled_bag('cornering')
    truth = [f'/{t}/ground_truth/{kind}' for t in TIRES
             for kind in ('contact_wrench', 'friction')]
    drive = edited_copy(source, tmp_path / 'drive', lambda topic, msg: None, truth)
    full = _cli(str(drive), '--out', str(tmp_path / 'a'), '--gate', str(GATE))
    assert full.returncode == 1
    lines = _gate_lines(full.stderr)
    assert lines and all('no ground truth in the bag' in line for line in lines)
    # Four tires x (force, load, mu_error): one line each.
    assert len(lines) == 12, lines
    health = tmp_path / 'health.yaml'
    limits = {k: v for k, v in load_gate(GATE).default.items() if k in HEALTH_LIMITS}
    health.write_text(yaml.safe_dump({'default': limits}))
    result = _cli(str(drive), '--out', str(tmp_path / 'b'), '--gate', str(health))
    assert result.returncode == 0, result.stderr
    assert 'health' in result.stdout and 'NIS Fz' in result.stdout
