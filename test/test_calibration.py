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
The learned calibration a user can see and keep, on a mismatched world.

A short bag of the realistic world with laws of its own (not the estimator's contact-length
law, a biased tread sensor) and the nominal calibration is generated in a temporary folder.
``rubberfric calibrate`` learns from it through the node's code path and writes a parameters
file: the file loads as the node would load it and starts the estimator from what was learned;
the learned load law lies within its reported 2 sigma of the world's own (the world writes its
true load law at 30-170 % of the static load into the bag's metadata); a user mistake is one
line and exit 2. The node publishes the same calibration on ``<tire>/calibration``, puts it in
the diagnostics and saves it with ``~/save_calibration``.
"""

import json
import math
from pathlib import Path
import subprocess
import sys

from conftest import REPO_ROOT
from node_helpers import Captured
import pytest
from rubberfric_ros.analysis.paramfile import vehicle_setup
from rubberfric_ros.cli import main
from rubberfric_ros.core.estimation.calibration import calibrated_parameters, TireCalibration
from rubberfric_ros.core.estimation.load_law import corrected_load, law_variance
from rubberfric_ros.support.calibration_file import parameters_document
from std_srvs.srv import Trigger
import yaml


@pytest.fixture(scope='module')
def world(tmp_path_factory):
    """Return a 6 s braking-in-a-turn bag: power-law contact length, nominal calibration."""
    folder = tmp_path_factory.mktemp('learn') / 'bit'
    subprocess.run([sys.executable, '-m', 'rubberfric_ros.cli', 'synth', 'braking_in_turn',
                    str(folder), '--seed', '7', '--contact-law', 'power'], check=True,
                   cwd=REPO_ROOT, stdout=subprocess.DEVNULL)
    return folder


@pytest.fixture(scope='module')
def calibrated(world, tmp_path_factory):
    out = tmp_path_factory.mktemp('cal') / 'calibrated.yaml'
    code = main(['calibrate', str(world), '--params', str(world / 'vehicle.yaml'),
                 '--out', str(out)])
    assert code == 0
    return out


def _truth(world: Path) -> dict:
    text = (world / 'metadata.yaml').read_text(encoding='utf-8')
    for line in text.splitlines():
        if 'rubberfric.truth_calibration:' in line:
            return json.loads(yaml.safe_load(line.split(':', 1)[1]))
    raise AssertionError('the world wrote no truth_calibration')


def test_the_calibrated_file_loads_and_starts_from_what_was_learned(world, calibrated):
    setup = vehicle_setup(calibrated)
    original = vehicle_setup(world / 'vehicle.yaml')
    assert setup.tires == original.tires
    vehicle = setup.estimator()
    assert vehicle.load_law is not None
    text = calibrated.read_text(encoding='utf-8')
    # Keyed as the vehicle.yaml it came from: the node in any namespace.
    assert list(yaml.safe_load(text)) == ['/**/estimator']
    for tire in setup.tires:
        config = vehicle.channels[tire].config
        assert config.load_law_tire_std == 0.0
        assert config.load_law_exponent != 0.0
        assert f'load_law_exponent: {config.load_law_exponent!r}' in text
        # The learned fall of the sliding friction with sliding speed is the next prior.
        assert f'mu_fall: {config.mu_fall!r}' in text and config.mu_fall_std < 0.3
        # So is the rolling radius's fall with load, eta (I13), learned from the load swings
        # of the drive below its prior std 0.3, and the restarted filter holds it.
        assert f'effective_radius_deflection: {config.effective_radius_deflection!r}' in text
        assert 0.0 < config.effective_radius_deflection_std < 0.9 * 0.3
        eta, variance = vehicle.channels[tire].estimator.rolling_radius_share()
        assert eta == config.effective_radius_deflection
        assert math.sqrt(variance) == pytest.approx(config.effective_radius_deflection_std,
                                                    rel=1e-12)
        # What the user gave is kept: the one-point calibration and the geometry.
        assert config.normal_load == original.estimator().channels[tire].config.normal_load
    theta, variance = vehicle.load_law.thetas()[setup.tires[0]]
    assert theta == vehicle.channels[setup.tires[0]].config.load_law_exponent
    assert math.sqrt(variance) == pytest.approx(
        vehicle.channels[setup.tires[0]].config.load_law_exponent_std, rel=1e-9)


def test_the_learned_load_law_covers_the_worlds_within_two_sigma(world, calibrated):
    # At 60 % and 140 % of the static load the world's sensor gives a contact length whose
    # calibrated chord load is off by -6 % / +5 %; the corrected law must reach the true load
    # within two of its reported standard deviations, and do better than the chord.
    truth = _truth(world)
    vehicle = vehicle_setup(calibrated).estimator()
    checked = 0
    for tire, own in truth.items():
        config = vehicle.channels[tire].config
        theta = config.load_law_exponent
        variance = config.load_law_exponent_std ** 2
        for point in own['load_law']:
            if point['load_share'] not in (0.6, 1.4):
                continue
            chord = point['calibrated_chord_load']
            load = corrected_load(chord, config.normal_load, theta)
            std = math.sqrt(law_variance(load, config.normal_load, theta, variance))
            assert abs(load - point['load']) <= 2.0 * std, (tire, point['load_share'], load,
                                                            point['load'], std)
            checked += 1
    assert checked == 8


def test_calibrate_mistakes_are_one_line(tmp_path, capsys, world):
    assert main(['calibrate', str(world), '--params', str(tmp_path / 'none.yaml'),
                 '--out', str(tmp_path / 'x.yaml')]) == 2
    err = capsys.readouterr().err
    assert err.count('\n') == 1 and 'does not exist' in err
    assert main(['calibrate', str(tmp_path), '--params', str(world / 'vehicle.yaml'),
                 '--out', str(tmp_path / 'x.yaml')]) == 2
    assert 'no bag' in capsys.readouterr().err


def test_calibrated_parameters_are_only_what_was_learned():
    learned = {'fl': TireCalibration('fl', 1.0, 10, vehicle_mass=1500.0, vehicle_mass_std=5.0,
                                     load_law_exponent=-0.1, load_law_exponent_std=0.02,
                                     load_transfer_x=-150.0, load_transfer_y=-200.0),
               'rr': TireCalibration('rr', 1.0, 0)}
    out = calibrated_parameters(learned)
    assert out['fl'] == {'load_law_exponent': -0.1, 'load_law_exponent_std': 0.02,
                         'load_law_tire_std': 0.0, 'load_transfer_x': -150.0,
                         'load_transfer_y': -200.0}
    assert out['rr'] == {} and out[None] == {'vehicle_mass': 1500.0}
    # The fall is kept, the road's static level is not.
    fall = calibrated_parameters({'fl': TireCalibration('fl', 1.0, 10, static_friction=0.9,
                                                        static_friction_std=0.05,
                                                        sliding_fall=0.12,
                                                        sliding_fall_std=0.04)})
    assert fall['fl'] == {'mu_fall': 0.12, 'mu_fall_std': 0.04}
    text = parameters_document('/estimator', {'vehicle_mass': 1400.0},
                               {'fl.normal_load': 4000.0, 'rr.normal_load': 3000.0,
                                'lopez_pamies.mu1': 8e5}, ('fl', 'rr'), learned)
    tree = yaml.safe_load(text)['/estimator']['ros__parameters']
    assert tree['vehicle_mass'] == 1500.0 and tree['tires'] == ['fl', 'rr']
    assert tree['fl']['load_law_exponent'] == -0.1 and tree['fl']['normal_load'] == 4000.0
    assert tree['lopez_pamies']['mu1'] == 8e5 and 'load_law_exponent' not in tree['rr']


# --- the node ----------------------------------------------------------------------------------

def test_the_message_carries_every_learned_field():
    from builtin_interfaces.msg import Time
    from rubberfric_msgs.msg import TireCalibration as TireCalibrationMsg
    from rubberfric_ros.node.calibration import calibration_message
    record = ('tire', 'stamp', 'passes')
    names = [n for n in TireCalibration.__dataclass_fields__ if n not in record]
    # Each field a value of its own, so a field copied into another's slot shows.
    cal = TireCalibration('rl', 12.5, 321, **{n: 0.001 * (k + 1) for k, n in enumerate(names)})
    msg = calibration_message(cal, Time(sec=12, nanosec=500000000))
    assert msg.tire == 'rl' and msg.passes == 321 and msg.header.stamp.sec == 12
    assert msg.effective_radius_deflection == cal.effective_radius_deflection
    assert msg.effective_radius_deflection_std == cal.effective_radius_deflection_std
    for name in names:
        assert getattr(msg, name) == getattr(cal, name), name
    # Every float of the message is a field of the record (none left at its default).
    floats = [n for n, t in TireCalibrationMsg.get_fields_and_field_types().items()
              if t == 'double']
    assert sorted(floats) == sorted(names)


TIRES = ('fl', 'fr')


def test_the_node_publishes_diagnoses_and_saves_its_calibration(tmp_path):
    path = tmp_path / 'saved.yaml'
    params = {'tires': list(TIRES), 'vehicle_mass': 1200.0, 'calibration_file': str(path),
              'fl.wheel_joint': 'wheel_fl', 'fr.wheel_joint': 'wheel_fr'}
    node = Captured(params)
    try:
        node.node._calibration.publish()
        topics = [topic for topic, _ in node.out]
        assert '/fl/calibration' in topics and '/fr/calibration' in topics
        shown = dict(node.out)['/fl/calibration']
        assert "tire='fl'" in shown and 'vehicle_mass=1200.0' in shown
        # Nothing learned yet: the rolling radius's fall with load is at its prior 0 +- 0.3.
        assert 'effective_radius_deflection=0.0' in shown
        assert 'effective_radius_deflection_std=0.3' in shown
        values = {kv.key: kv.value for kv in node.node.diagnostics('fl').values}
        assert values['calibration.vehicle_mass'] == '1200'
        assert values['calibration.effective_radius_deflection_std'] == '0.3'
        assert values['calibration.passes'] == '0'
        response = node.node._calibration._on_save(Trigger.Request(), Trigger.Response())
        assert response.success, response.message
        setup = vehicle_setup(path)
        assert setup.tires == TIRES
        assert setup.node_value('vehicle_mass') == 1200.0
        vehicle = setup.estimator()
        assert vehicle.channels['fl'].config.wheel_joint == 'wheel_fl'
        assert vehicle.load_law is not None
        # A file that cannot be written is an answer, not a dead node.
        from rclpy.parameter import Parameter
        missing = tmp_path / 'no' / 'such' / 'folder.yaml'
        node.node.set_parameters([Parameter('calibration_file', value=str(missing))])
        response = node.node._calibration._on_save(Trigger.Request(), Trigger.Response())
        assert not response.success and 'not saved' in response.message
    finally:
        node.close()
