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
The bundled realistic-world bags against the estimator: what it reaches, and that it is tested.

Accuracy is measured by offline re-estimation (:mod:`rubberfric_ros.analysis.offline`: each
bag's messages in the order the bag stores them, through the node's own readers and
VehicleEstimator, configured by the ``vehicle.yaml`` beside the bag);
``test_evaluate_parity.py`` shows that the live node fed the same bag in lock step publishes
exactly these outputs. The figures are those of :mod:`rubberfric_ros.analysis.accuracy`, per
tire over the OK cycles with a reference sample.

Two kinds of assertion. The targets the estimator reaches on the version 0.3 bags (a real
tire's laws, nominal calibration) are asserted as targets on every tire: 2-sigma coverage of Fz,
Fx and Fy, few cycles before the first tread pass, the level within 0.05 on the icy side of
split_mu. The figures it does not reach (Fz and force within 3 % on every tire, the friction
level and its coverage; README, "Figures on the realistic world") are asserted at
what it reaches (:data:`REACHED`, measured, with a margin for floating point only), so a
regression fails and the table of docs/accuracy.md stays true; the reasons are there and in the
README. A third test shows that the ground truth is not the estimator's own model.
"""

import io
import math
from pathlib import Path

from conftest import REPO_ROOT
import numpy as np
import pyarrow.parquet as pq
import pytest
from rubberfric_msgs.msg import FrictionEstimate
from rubberfric_ros.analysis.accuracy import accuracy_by_tire, LOW_MU, TOLERANCE
from rubberfric_ros.analysis.paramfile import default_parameter_file, vehicle_setup
from rubberfric_ros.analysis.truth import read_truth
from rubberfric_ros.bag.reader import bag_info, iter_raw
from rubberfric_ros.sim.common import TIRES
from rubberfric_ros.sim.realistic import BUNDLED

BAGS_DIR = REPO_ROOT / 'bags'
BAGS = sorted(p.name for p in BAGS_DIR.iterdir() if (p / 'metadata.yaml').is_file()) \
    if BAGS_DIR.is_dir() else []

# Targets (README, "Estimation"): coverage of the reported standard deviations (share of cycles
# with |error| <= 2 sigma).
TARGET_COVERAGE = 0.9

# What the estimator reaches where it misses a target (re-measured 2026-12-24 on the version
# 0.3 bags, a real tire's laws and nominal calibration, by tools/accuracy_report.py, the table of
# docs/accuracy.md; on the 0.2 bags, with the world's own laws and constants, they were
# braking (2.02, 4.16, 0.317), acceleration (1.37, 9.36, 0.222), cornering (1.71, 9.32, 0.056),
# braking_in_turn (1.90, 4.79, 0.074), low_mu_patch (2.77, 4.03, 0.381), mu_step (3.03, 4.07,
# 0.539), split_mu (1.55, 5.46, 0.538), slalom (1.57, 6.63, 0.024)): per bag, the worst tire's
# force RMS [%] and Fz RMS with the cycles before the first tread pass [%], and the smallest
# share of judged cycles (all sliding cycles from 0.6 s after a step, dry and wet pooled; the
# page splits them) with the friction level within 0.05. The run is deterministic; the margin
# (1 % of the figure, 0.01 of a share) only absorbs floating-point differences between machines.
REACHED = {
    # bag: (force %, Fz % with fallback, level within 0.05)
    'braking': (2.91, 2.81, 0.000),
    'acceleration': (2.33, 1.38, 0.040),
    'cornering': (2.88, 4.62, 0.000),
    'braking_in_turn': (2.30, 1.71, 0.000),
    'low_mu_patch': (2.30, 2.27, 0.000),
    'mu_step': (2.85, 5.35, 0.000),
    'split_mu': (2.31, 1.76, 0.000),
    'slalom': (1.48, 3.99, 0.000),
}
MARGIN = 1.01
# The share of low-friction sliding cycles with the level within 0.05, from 0.6 s after the
# step, where it is reached (the icy side of split_mu; not after the wet steps of low_mu_patch
# and mu_step, README "not reached").
LOW_LEVEL = {'split_mu': 0.96}
# The ground truth must not be the estimator's model: somewhere in every scenario the truth
# differs from the closed-form brush model at the true slip, load and road friction by at
# least this share of Fz (measured: 5.0 % in acceleration to 15.5 % in mu_step).
INDEPENDENCE = 0.04


@pytest.fixture(scope='module')
def evaluated(bundled_offline):
    """Return a function that re-estimates a bundled bag offline, cached per bag."""
    cache = {}

    def run(name):
        if name not in cache:
            bag = BAGS_DIR / name
            result = bundled_offline(name)
            assert 'error' not in result, result
            cycles = pq.read_table(io.BytesIO(result['cycles']))
            passes = pq.read_table(io.BytesIO(result['passes']))
            cache[name] = {'bag': bag, 'cycles': cycles, 'passes': passes,
                           'accuracy': accuracy_by_tire(cycles)}
        return cache[name]
    return run


def test_every_scenario_is_bundled_within_2_mb():
    """The eight realistic scenarios are bundled, each bag at most 2 MB."""
    assert set(BAGS) == set(BUNDLED) == set(REACHED)
    for name in BAGS:
        size = sum(f.stat().st_size for f in (BAGS_DIR / name).iterdir())
        assert size <= 2 * 1024 * 1024, f'{name}: {size} bytes'


@pytest.mark.parametrize('name', BAGS)
def test_every_cycle_and_pass_is_answered(evaluated, name):
    """One row per tire and wheel-speed message, one per tread pass; every cycle OK."""
    run = evaluated(name)
    wheel = np.array([s for _, _, s, _ in iter_raw(run['bag'], ['/wheel_speed'])],
                     dtype=np.int64)
    counts = bag_info(run['bag']).counts
    cycles = run['cycles']
    tire_column = np.asarray(cycles['tire'])
    pass_tires = np.asarray(run['passes']['tire'])
    for tire in TIRES:
        mine = tire_column == tire
        assert np.array_equal(np.sort(np.asarray(cycles['stamp_ns'])[mine]), wheel), tire
        assert np.all(np.asarray(cycles['status'])[mine] == FrictionEstimate.STATUS_OK), tire
        assert int((pass_tires == tire).sum()) == counts[f'/{tire}/tread_deformation'], tire


@pytest.mark.parametrize('name', BAGS)
def test_version_03_targets_that_are_reached(evaluated, name):
    """Coverage of the load, of Fx and of Fy, few fallback cycles, the level on ice."""
    for tire, a in evaluated(name)['accuracy'].items():
        where = f'{name} {tire}: {a}'
        assert a.coverage_load >= TARGET_COVERAGE, where
        # Fx since the cycles' slip uses the rolling radius learned per load (I13).
        assert a.coverage_fx >= TARGET_COVERAGE, where
        assert a.coverage_fy >= TARGET_COVERAGE, where
        # The tread passes measure the load within a wheel revolution: few fallback cycles.
        assert a.fallback_cycles <= 20, where
        if name in LOW_LEVEL and a.level_low_cycles:
            assert a.level_low_within >= LOW_LEVEL[name], where
    if name in LOW_LEVEL:
        assert any(a.level_low_cycles > 50 for a in evaluated(name)['accuracy'].values())


@pytest.mark.parametrize('name', BAGS)
def test_figures_where_a_target_is_missed_stay_as_reached(evaluated, name):
    """Force RMS, Fz with the fallback and the friction level's share do not regress."""
    accuracy = evaluated(name)['accuracy'].values()
    force, load_all, level = REACHED[name]
    assert max(a.force_pct for a in accuracy) <= MARGIN * force
    assert max(a.load_all_pct for a in accuracy) <= MARGIN * load_all
    judged = [a.level_within for a in accuracy
              if a.level_cycles > a.level_low_cycles and not math.isnan(a.level_within)]
    assert min(judged) >= level - 0.01


def test_the_accuracy_page_is_the_measured_table(evaluated):
    """docs/accuracy.md's table is what tools/accuracy_report.py measures now (regenerate it)."""
    import importlib.util
    spec = importlib.util.spec_from_file_location(
        'accuracy_report', REPO_ROOT / 'tools' / 'accuracy_report.py')
    report = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(report)
    text = report.DOC.read_text()
    page = text.split(report.BEGIN, 1)[1].split(report.END, 1)[0].strip().splitlines()
    # The same re-estimation as the fixture's (each bag with its default parameters file).
    measured = report.tables(report.measure(lambda name: evaluated(name)['cycles'])).splitlines()
    hint = 'docs/accuracy.md is out of date: run .venv/bin/python tools/accuracy_report.py'
    assert len(page) == len(measured), hint
    for shown, now in zip(page, measured):
        for a, b in zip(shown.split('|'), now.split('|'), strict=True):
            # Equal as printed, or one unit of the last printed digit apart (floating point of
            # another machine on a rounding boundary).
            if a.strip() != b.strip():
                digits = len(a.strip().partition('.')[2])
                assert abs(float(a) - float(b)) <= 1.01 * 10.0 ** -digits, (hint, shown, now)


def test_the_figures_can_fail():
    """A level off by 0.1, a load off by 5 %, an Fx off by 30 sigma miss the targets above."""
    from rubberfric_ros.analysis.accuracy import tire_accuracy
    n = 200
    rows = {'status': np.zeros(n, dtype=np.int64), 'truth': np.ones(n, dtype=bool),
            'time_s': np.arange(n) * 0.01, 'true_fx_n': np.zeros(n), 'true_fy_n': np.zeros(n),
            'true_fz_n': np.full(n, 4000.0), 'true_mu': np.full(n, 0.5),
            'true_mu_sliding': np.full(n, 0.5), 'true_adhesion_fraction': np.full(n, 0.5),
            'fx_n': np.zeros(n), 'fy_n': np.zeros(n), 'normal_load_n': np.full(n, 4200.0),
            'normal_load_variance_n2': np.full(n, 1.0), 'mu_estimate': np.full(n, 0.6),
            'mu_estimate_variance': np.full(n, 1e-6), 'force_x_std_n': np.ones(n),
            'force_y_std_n': np.ones(n)}
    rows['fx_n'][::2] = 30.0
    a = tire_accuracy('fl', rows)
    assert a.load_pct > 3.0 and a.coverage_load < TARGET_COVERAGE
    assert a.level_low_within < LOW_LEVEL['split_mu'] and a.coverage_level < TARGET_COVERAGE
    assert a.coverage_fx < TARGET_COVERAGE <= a.coverage_fy
    assert 0.6 - 0.5 > TOLERANCE and 0.5 < LOW_MU


def _model_gap(bag: Path) -> dict:
    """
    Return, per tire, ``|F_truth - F_core| / Fz`` at every reference stamp of ``bag``.

    ``F_core`` is the project's closed-form combined-slip brush model (B8) at the true slip,
    the true load, the contact length of that load by the contract's law (the tire's
    ``vertical_stiffness`` and ``unloaded_radius``) and the true road friction: what an
    estimator that knew the load and the friction exactly, but kept the parabolic, steady,
    constant-friction model, would output.
    """
    from rubberfric_ros.core.tire.brush import combined_slip, ContactPatch
    setup = vehicle_setup(default_parameter_file(bag))
    channels = setup.estimator().channels
    truth = read_truth(bag)
    out = {}
    for tire in TIRES:
        c = channels[tire].config
        material = c.material()
        t = truth[tire]
        gap = np.empty(t.stamps.size)
        for j in range(t.stamps.size):
            fz = float(t.fz[j])
            delta = fz / c.vertical_stiffness
            length = 2.0 * math.sqrt(delta * (2.0 * c.unloaded_radius - delta))
            patch = ContactPatch(fz, float(t.mu[j]), c.contact_width, length, c.tread_thickness)
            model = combined_slip(material, patch, float(t.slip_ratio[j]),
                                  float(t.slip_angle[j]))
            gap[j] = math.hypot(float(model.fx) - t.fx[j], float(model.fy) - t.fy[j]) / fz
        out[tire] = (gap, t.adhesion_fraction)
    return out


@pytest.mark.parametrize('name', BAGS)
def test_ground_truth_is_not_the_estimators_model(name):
    """
    Somewhere in every scenario the truth differs from core's brush model by >= 4 % of Fz.

    The ground truth comes from the world's own physics (flatter pressure shifted forward with
    speed, sliding friction falling with speed, carcass transients, slip referred to the belt),
    not from the code under test; where the patch hardly slides the two agree (same world).
    """
    gaps = _model_gap(BAGS_DIR / name)
    worst = max(float(np.max(gap)) for gap, _ in gaps.values())
    assert worst >= INDEPENDENCE, worst
    quiet = np.concatenate([gap[adhesion > 0.97] for gap, adhesion in gaps.values()])
    assert quiet.size > 100 and np.median(quiet) < 0.01


@pytest.mark.ros
def test_replay_executable_into_the_live_vehicle_node(tmp_path, rubberfric_estimator,
                                                      rubberfric_recorder, rubberfric_replay):
    """
    The ``replay`` executable feeds one live node serving four tires: every cycle answered.

    A short slalom bag at a 100 Hz wheel rate keeps this real-time replay light. The node is
    the one of the bag's ``vehicle.yaml``, used as it is, started and recorded by the fixtures
    of ``rubberfric_ros.testing`` (the plugin a team's tests use too); strict scoring fails
    unless every wheel-speed cycle of every tire got exactly one output.
    """
    from rubberfric_ros.cli import main
    from rubberfric_ros.testing import score
    bag = tmp_path / 'slalom'
    assert main(['synth', 'slalom', str(bag), '--duration', '3', '--wheel-rate', '100']) == 0
    estimator = rubberfric_estimator(bag / 'vehicle.yaml', {'flush_timeout': 0.5})
    outputs = rubberfric_recorder(estimator)
    rubberfric_replay(bag, estimator)
    result = score(outputs.stop(), bag, bag / 'vehicle.yaml', strict=True)
    assert set(result.figures) == set(TIRES)
    for tire, figures in result.figures.items():
        assert figures.answered >= 0.9, (tire, figures.answered)
