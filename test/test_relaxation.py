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
The relaxation length learned from the lag of the adhesion slope (issue 18 item 2, I14).

The recurrence and its derivative against a closed form and finite differences; the estimator
against passes written here: the slip the bristles' bases see is the kinematic slip through a
first-order lag of ``sigma - l/3`` (its closed form ``exp(-V dt / sigma)`` over each cycle,
written in this file), and a tread element travelling through the patch at V_c integrates it
into its deformation (quadrature here, not the estimator's slope-at-the-centre reading),
reported through a gain error with slip noise and a lateral velocity bias the estimator does
not see. Then the bundled slalom of the realistic world (whose relaxation length comes from its
own carcass and MF 6.1's law, ``sim/``) and a saved calibration read back: the relaxation
length, the rolling radius and its fall with load restart where the drive left them.
"""

import io
import json
import math

from conftest import REPO_ROOT
from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from rubberfric_ros.core.estimation.calibration import (calibrated_parameters,
                                                        learned_calibration, TireCalibration)
from rubberfric_ros.core.estimation.estimator import (EstimatorConfig, TireEstimator,
                                                      VelocitySample)
from rubberfric_ros.core.estimation.relaxation import RelaxationFilter, relaxed_slip
from rubberfric_ros.core.estimation.tread import TreadProfile
import yaml

R = 0.3          # [m], the default effective radius
LENGTH = 0.12    # [m], the contact length the passes report
SPEED = 20.0     # [m/s]
CYCLE = 0.004    # [s], 250 Hz wheel-speed cycles
PASS = 0.1       # [s] between tread passes


# --- the recurrence ----------------------------------------------------------------------------

def test_the_recurrence_is_the_lag_of_a_held_slip_and_its_derivative_is_the_slope():
    stamps = np.arange(0.0, 0.3, 0.002)
    slip = 0.02 * np.sin(2.0 * np.pi * 2.0 * stamps)
    rows = [(t, SPEED, s) for t, s in zip(stamps, slip)]
    sigma = 0.4
    value, derivative = relaxed_slip(rows, sigma, 0.25, 0.5)
    # Closed form: each slip held over the interval before its stamp, from the first's steady
    # state; the step ending at 0.25 s is the last whole one (0.25 is a stamp).
    expected = slip[0]
    for k in range(1, int(round(0.25 / 0.002)) + 1):
        expected = slip[k] + (expected - slip[k]) * math.exp(-SPEED * 0.002 / sigma)
    assert value == pytest.approx(expected, rel=1e-12)
    h = 1e-6
    up = relaxed_slip(rows, sigma + h, 0.25, 0.5)[0]
    down = relaxed_slip(rows, sigma - h, 0.25, 0.5)[0]
    assert derivative == pytest.approx((up - down) / (2.0 * h), rel=1e-6)
    # Between two stamps the last step is partial, with the later cycle's slip.
    half = relaxed_slip(rows, sigma, 0.251, 0.5)[0]
    assert half == pytest.approx(slip[126] + (expected - slip[126])
                                 * math.exp(-SPEED * 0.001 / sigma), rel=1e-12)
    assert relaxed_slip(rows, sigma, 0.5, 0.5) is None
    assert relaxed_slip(rows[:10] + rows[400:], sigma, 0.25, 0.01) is None


@settings(max_examples=30, deadline=None)
@given(st.lists(st.floats(-0.1, 0.1), min_size=3, max_size=40), st.floats(0.05, 2.0),
       st.floats(2.0, 40.0), st.floats(0.0, 1.0))
def test_the_derivative_is_the_recurrence_differentiated(slips, sigma, speed, where):
    rows = [(0.002 * k, speed, s) for k, s in enumerate(slips)]
    until = where * rows[-1][0]
    value, derivative = relaxed_slip(rows, sigma, until, 1.0)
    h = 1e-6 * sigma
    up = relaxed_slip(rows, sigma + h, until, 1.0)[0]
    down = relaxed_slip(rows, sigma - h, until, 1.0)[0]
    assert derivative == pytest.approx((up - down) / (2.0 * h), rel=1e-4, abs=1e-9)
    # The relaxed slip stays within the slips it relaxed.
    assert min(slips) - 1e-15 <= value <= max(slips) + 1e-15


@settings(max_examples=30, deadline=None)
@given(st.floats(-0.05, 0.05), st.floats(-0.05, 0.05), st.floats(-1e-3, 1e-3),
       st.floats(1e-8, 1e-5))
def test_a_pass_without_excitation_moves_neither_sigma_nor_its_variance(z, relaxed, derivative,
                                                                        noise):
    f = RelaxationFilter(0.5, 0.1, 0.0, 0.05, 0.002, 0.0, 0.0)
    # The pass alone would take less than the share 0.99 off sigma's prior: sigma not updated.
    h2p0 = derivative * derivative * 0.01
    if h2p0 >= 0.99 * (h2p0 + noise):
        return
    f.update(1.0, z, relaxed, derivative, noise, 0.99)
    assert f.x[0] == 0.5 and f.p[0][0] == pytest.approx(0.01, rel=1e-12)
    assert f.excited == 0


# --- the estimator on passes written here --------------------------------------------------------

def _drive(est, sigma_of_time, duration, rng, gain=1.03, bias=0.004, slip_noise=3e-4,
           amplitude=0.02, frequency=1.0, probe=None, block=False):
    """
    Run cycles and passes through ``est``; the tire's relaxation length ``sigma_of_time(t)``.

    The kinematic slip is a sine of ``amplitude`` [rad] and ``frequency`` [Hz] (0: constant);
    the velocity sensor reads the lateral velocity ``bias`` [m/s] off; each pass is the
    element's deformation in full adhesion, reported through ``gain`` with ``slip_noise`` [rad]
    of slip the sensor does not see and white noise of 2e-6 m per sample. ``probe``, a list,
    gets (stamp, learned sigma, its variance) after each pass. ``block``: the cycles between
    passes through ``cycle_block`` (the offline path), else one ``cycle`` each.
    """
    stamps = np.arange(0.0, duration, CYCLE)
    if frequency > 0.0:
        slips = amplitude * np.sin(2.0 * np.pi * frequency * stamps)
    else:
        slips = np.full(stamps.size, amplitude)
    xi = np.linspace(0.0, LENGTH, 61)
    fine = np.linspace(0.0, LENGTH, 1201)
    # The bases' slip at each cycle: the held kinematic slip through the carcass's lag.
    bases = np.empty(stamps.size)
    lags = np.empty(stamps.size)
    next_pass = 1.0
    waiting = []
    for k, (t, s) in enumerate(zip(stamps, slips)):
        lags[k] = sigma_of_time(t) - LENGTH / 3.0
        bases[k] = s if k == 0 else s + (bases[k - 1] - s) * math.exp(-SPEED * CYCLE / lags[k])
        waiting.append((t, SPEED / R, VelocitySample(t, SPEED, -s * SPEED + bias, 0.0)))
        if not block or t >= next_pass:
            if not (block and est.cycle_block(*zip(*waiting))):
                for cycle in waiting:
                    est.cycle(*cycle)
            waiting = []
        if t < next_pass:
            continue
        next_pass += PASS
        # The element entered l / V_c before the stamp and met the road at the bases' slip at
        # each point it passed (closed form within a cycle), plus what the sensor does not see.
        when = t - (LENGTH - fine) / SPEED
        j = np.searchsorted(stamps[:k + 1], when, side='left')
        held = slips[j]
        seen = held + (bases[j - 1] - held) * np.exp(-SPEED * (when - stamps[j - 1]) / lags[j])
        seen = seen + rng.normal(0.0, slip_noise)
        deformation = np.concatenate(([0.0], np.cumsum(
            0.5 * (seen[1:] + seen[:-1]) * np.diff(fine))))
        lateral = gain * np.interp(xi, fine, deformation) + rng.normal(0.0, 2e-6, xi.size)
        est.tread(t, TreadProfile(LENGTH, 0.0, LENGTH / 60, np.zeros(xi.size), lateral, 4e-12))
        if probe is not None:
            probe.append((t, *est.relaxation_length()))


def _config(**values):
    # mu high: the patch sticks everywhere, so the adhesion zone is the patch.
    base = {'load_source': 'parameter', 'velocity_bias_std': 0.0, 'relaxation_length': 0.5,
            'relaxation_length_std': 0.2, 'contact_length': LENGTH, 'mu': 5.0,
            'mu_source': 'parameter', 'effective_radius_std': 0.0}
    base.update(values)
    return EstimatorConfig(**base)


@pytest.mark.parametrize('truth,seed', [(0.55, 1), (0.38, 2)])
def test_a_known_relaxation_length_is_learned_within_two_sigma(truth, seed):
    est = TireEstimator(_config())
    _drive(est, lambda t: truth, 12.0, np.random.default_rng(seed))
    sigma, variance = est.relaxation_length()
    assert est.relaxation_updates['accepted'] > 90 and est._relaxation.excited > 40
    assert variance < 0.05 ** 2
    assert abs(sigma - truth) <= 2.0 * math.sqrt(variance)


def test_a_wrong_start_is_corrected_and_a_step_is_followed():
    est = TireEstimator(_config(relaxation_length=0.3, relaxation_length_walk=0.03))
    probe = []
    _drive(est, lambda t: 0.6 if t < 12.0 else 0.4, 30.0, np.random.default_rng(3), probe=probe)
    # From 0.3 m to the tire's 0.6 m before the step ...
    t, sigma, variance = [row for row in probe if row[0] < 12.0][-1]
    assert abs(sigma - 0.6) <= 2.0 * math.sqrt(variance) and variance < 0.06 ** 2
    # ... and to its 0.4 m after it.
    t, sigma, variance = probe[-1]
    assert abs(sigma - 0.4) <= 2.0 * math.sqrt(variance) and variance < 0.06 ** 2


def test_without_excitation_the_relaxation_length_does_not_move():
    est = TireEstimator(_config())
    _drive(est, lambda t: 0.3, 6.0, np.random.default_rng(4), frequency=0.0)
    sigma, variance = est.relaxation_length()
    assert est.relaxation_updates['accepted'] > 40 and est._relaxation.excited == 0
    # The gain and offset states learned from the same passes; sigma not at all.
    assert sigma == 0.5 and variance == pytest.approx(0.2 ** 2, rel=1e-12)


@pytest.mark.parametrize('source', ['parameter', 'learned'])
def test_blocks_of_cycles_learn_what_single_cycles_learn(source):
    learned = []
    for block in (False, True):
        est = TireEstimator(_config(relaxation_source=source))
        _drive(est, lambda t: 0.45, 4.0, np.random.default_rng(6), block=block)
        learned.append((est.relaxation_length(), dict(est.relaxation_updates),
                        est._relaxation.excited))
    (single, counts, excited), (blocks, block_counts, block_excited) = learned
    assert counts == block_counts and excited == block_excited > 10
    assert blocks[0] == pytest.approx(single[0], rel=1e-9)
    assert blocks[1] == pytest.approx(single[1], rel=1e-9)


def test_the_cycles_use_the_learned_relaxation_length_only_when_asked():
    for source in ('parameter', 'learned'):
        est = TireEstimator(_config(relaxation_length=0.3, relaxation_source=source))
        _drive(est, lambda t: 0.6, 5.0, np.random.default_rng(5))
        learned = est.relaxation_length()[0]
        assert learned > 0.4
        lag = learned if source == 'learned' else 0.3
        # A slip step from straight running: the model's slip angle follows
        # 1 - exp(-V t / sigma) of the lag in use.
        t0 = 6.0
        est.cycle(t0, SPEED / R, VelocitySample(t0, SPEED, 0.0, 0.0))
        result = est.cycle(t0 + 0.01, SPEED / R, VelocitySample(t0 + 0.01, SPEED, -0.4, 0.0))
        kinematic = result.friction.slip_angle
        speed = math.hypot(SPEED, 0.4)
        assert est._transient[2] == pytest.approx(
            kinematic * -math.expm1(-speed * 0.01 / lag), rel=1e-9)


def test_a_relaxation_length_without_a_nominal_value_is_not_learned():
    est = TireEstimator(_config(relaxation_length=0.0))
    assert math.isnan(est.relaxation_length()[1])
    assert EstimatorConfig().relaxation_length_std == 0.0


# --- the realistic world, and the calibration it saves -----------------------------------------

def test_the_bundled_slalom_teaches_the_world_relaxation_length_and_it_is_kept(tmp_path):
    """
    The world's truth is its carcass and MF 6.1's law at the static load (sim/, metadata).

    From the nominal 0.45 m of vehicle.yaml; the front tires' is 0.54 m, the rear's 0.415 m.
    """
    from rubberfric_ros.analysis.offline import evaluate_bag
    from rubberfric_ros.analysis.paramfile import vehicle_setup
    from rubberfric_ros.support.calibration_file import parameters_document
    bag = REPO_ROOT / 'bags' / 'slalom'
    doc = yaml.safe_load((bag / 'vehicle.yaml').read_text())
    node = doc['/**/estimator']['ros__parameters']
    for tire in node['tires']:
        node[tire]['relaxation_length_std'] = 0.15
    params = tmp_path / 'vehicle.yaml'
    params.write_text(yaml.safe_dump(doc))
    setup = vehicle_setup(str(params))
    vehicle = setup.estimator()
    evaluate_bag(str(bag), setup, io.BytesIO(), io.BytesIO(), vehicle=vehicle)
    meta = yaml.safe_load((bag / 'metadata.yaml').read_text())
    truth = json.loads(meta['rosbag2_bagfile_information']['custom_data'][
        'rubberfric.truth_calibration'])
    learned = learned_calibration(vehicle)
    for name, cal in learned.items():
        true_sigma = truth[name]['relaxation_length']
        assert cal.relaxation_length_std < 0.08
        assert abs(cal.relaxation_length - true_sigma) <= 2.0 * cal.relaxation_length_std
    front = 0.5 * (learned['fl'].relaxation_length + learned['fr'].relaxation_length)
    rear = 0.5 * (learned['rl'].relaxation_length + learned['rr'].relaxation_length)
    assert front > rear
    # Saved as rubberfric calibrate and ~/save_calibration save it, and read back.
    node_values = {k: v for k, v in setup.node[setup.nodes[0]].items() if k != 'tires'}
    saved = tmp_path / 'calibrated.yaml'
    saved.write_text(parameters_document('/**/estimator', node_values, setup.values,
                                         setup.tires, learned, 'test'))
    again = vehicle_setup(str(saved)).estimator()
    for name, cal in learned.items():
        restarted = again.channels[name].estimator
        sigma, variance = restarted.relaxation_length()
        assert sigma == pytest.approx(cal.relaxation_length, rel=1e-12)
        assert math.sqrt(variance) == pytest.approx(cal.relaxation_length_std, rel=1e-12)
        # The rolling radius and its fall with load restart where the drive left them (I13):
        # eta learned from the slalom's load swings, not its prior 0 +- 0.3 again.
        before = vehicle.channels[name].estimator
        assert cal.effective_radius_deflection_std < 0.9 * 0.3
        assert (cal.effective_radius_deflection, cal.effective_radius_deflection_std ** 2) == \
            pytest.approx(before.rolling_radius_share(), rel=1e-12)
        eta, eta_variance = restarted.rolling_radius_share()
        assert eta == pytest.approx(cal.effective_radius_deflection, rel=1e-12, abs=1e-15)
        assert math.sqrt(eta_variance) == pytest.approx(cal.effective_radius_deflection_std,
                                                        rel=1e-12)
        radius, radius_variance = restarted.rolling_radius()
        assert radius == pytest.approx(cal.effective_radius, rel=1e-12)
        assert math.sqrt(radius_variance) == pytest.approx(cal.effective_radius_std, rel=1e-12)


def test_the_learned_relaxation_length_is_kept_in_the_calibration():
    learned = {'fl': TireCalibration('fl', 1.0, 10, relaxation_length=0.512,
                                     relaxation_length_std=0.031)}
    assert calibrated_parameters(learned)['fl'] == {'relaxation_length': 0.512,
                                                    'relaxation_length_std': 0.031}
