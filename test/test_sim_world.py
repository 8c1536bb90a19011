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
Whole runs of the realistic world: loads, signs, road events, driver, determinism, isolation.

Short noiseless runs are generated here; the bundled bags (made by the same generator, which
test_bag_io regenerates byte for byte) give the full-length scenarios without generating them
again. The project's kinematics (core) read the noiseless sensors as an independent check of
the world's own kinematics.
"""

import subprocess
import sys

from conftest import REPO_ROOT
import numpy as np
import pytest
from rubberfric_ros.analysis.truth import read_truth
from rubberfric_ros.bag.reader import bag_info, read_messages
from rubberfric_ros.core.estimation.kinematics import slip_state, wheel_frame_velocity
from rubberfric_ros.sim import realistic
from rubberfric_ros.sim.common import GRAVITY, TIRES
from rubberfric_ros.sim.patch import TireSpec
from rubberfric_ros.sim.sensors import SensorSpec
from rubberfric_ros.sim.vehicle import VehicleSpec

BAGS_DIR = REPO_ROOT / 'bags'
# The bundled bags (the test drive is too long to bundle).
SCENARIOS = sorted(p.name for p in BAGS_DIR.iterdir() if (p / 'metadata.yaml').is_file())
QUIET = SensorSpec().scaled(0.0)


@pytest.fixture(scope='module')
def quiet():
    """Noiseless 4 s runs of a combined, an asymmetric and an alternating scenario."""
    return {name: realistic.generate(name, duration=4.0, sensors=QUIET)
            for name in ('braking_in_turn', 'split_mu', 'slalom')}


@pytest.fixture(scope='module')
def bags():
    """Ground truth and metadata of every bundled bag."""
    out = {}
    for name in SCENARIOS:
        bag = BAGS_DIR / name
        out[name] = {'truth': read_truth(bag), 'info': bag_info(bag).parameters()}
    return out


def _at(info, truth, phase):
    """Return a mask of the truth stamps inside the named phase."""
    p = next(p for p in info['phases'] if p['name'] == phase)
    t = (truth.stamps - info['start_time']) * 1e-9
    return (t >= p['start']) & (t < p['end'])


@pytest.mark.parametrize('name', SCENARIOS)
def test_loads_vary_and_add_up_to_m_g(bags, name):
    """At every truth stamp the four true loads add up to m g; each varies by > 5 %."""
    truth, info = bags[name]['truth'], bags[name]['info']
    total = sum(truth[t].fz for t in TIRES)
    np.testing.assert_allclose(total, info['vehicle']['mass'] * GRAVITY, rtol=1e-9)
    for tire in TIRES:
        fz = truth[tire].fz
        assert np.ptp(fz) > 0.05 * np.mean(fz), (tire, np.ptp(fz))


@pytest.mark.parametrize('name', SCENARIOS)
def test_truth_forces_are_smooth_in_steady_phases(bags, name):
    """
    Under a steady driver input the true force moves by < 1.5 % of Fz per 10 ms sample.

    From 0.1 s into each steady phase (a road edge ends a transition phase with a step); a
    numerical flutter of the patch (a force turning back and forth from step to step, as a
    soft carcass on a sliding patch once did) breaks this at once.
    """
    truth, info = bags[name]['truth'], bags[name]['info']
    for tire in TIRES:
        t = truth[tire]
        time = (t.stamps - info['start_time']) * 1e-9
        steady = np.zeros(time.size, dtype=bool)
        for phase in info['phases']:
            if phase['steady']:
                steady |= (time >= phase['start'] + 0.1) & (time < phase['end'])
        both = steady[1:] & steady[:-1]
        change = np.hypot(np.diff(t.fx), np.diff(t.fy))[both] / t.fz[1:][both]
        assert both.sum() > 50 and change.max() < 0.015, (tire, float(change.max()))


def test_braking_moves_load_forward_and_slip_and_force_are_negative(bags):
    """Braking: Fx < 0 with slip < 0; the front loads rise above static, the rear ones fall."""
    truth, info = bags['braking']['truth'], bags['braking']['info']
    static = info['static_loads']
    for tire in TIRES:
        brake = _at(info, truth[tire], 'brake')
        assert np.all(truth[tire].slip_ratio[brake] < 0) and np.all(truth[tire].fx[brake] < 0)
        if tire[0] == 'f':
            assert np.all(truth[tire].fz[brake] > static[tire] * 1.15)
        else:
            assert np.all(truth[tire].fz[brake] < static[tire] * 0.85)


def test_left_turn_signs_and_outer_wheels_gain(bags):
    """Left turn: alpha > 0, Fy > 0, Mz < 0 on every tire; right (outer) wheels carry more."""
    truth, info = bags['cornering']['truth'], bags['cornering']['info']
    for tire in TIRES:
        turn = _at(info, truth[tire], 'turn')
        assert np.all(truth[tire].slip_angle[turn] > 0.005)
        assert np.all(truth[tire].fy[turn] > 0) and np.all(truth[tire].mz[turn] < 0)
    for left, right in (('fl', 'fr'), ('rl', 'rr')):
        turn = _at(info, truth[left], 'turn')
        assert np.all(truth[right].fz[turn] > truth[left].fz[turn] + 1000.0)


def test_slalom_alternates_the_lateral_load_transfer(bags):
    """The right-minus-left load on the front axle changes sign at least four times."""
    truth, info = bags['slalom']['truth'], bags['slalom']['info']
    transfer = truth['fr'].fz - truth['fl'].fz
    slalom = _at(info, truth['fl'], 'slalom')
    signs = np.sign(transfer[slalom][np.abs(transfer[slalom]) > 500.0])
    assert np.count_nonzero(np.diff(signs)) >= 4
    assert np.max(np.abs(transfer)) > 2000.0


@pytest.mark.parametrize('name, level', [('mu_step', 'wet_mu'), ('low_mu_patch', 'wet_mu')])
def test_wet_road_reaches_the_front_axle_first(bags, name, level):
    """The true road friction drops to the wet level, at the front axle before the rear."""
    truth, info = bags[name]['truth'], bags[name]['info']
    wet = info['road'][level]
    dry = info['road']['dry_mu']

    def first_wet(tire):
        return truth[tire].stamps[np.argmax(truth[tire].mu < 0.5 * (wet + dry))]
    for tire in TIRES:
        assert np.min(truth[tire].mu) == pytest.approx(wet, rel=0.05)
        assert np.max(truth[tire].mu) == pytest.approx(dry, rel=0.05)
    assert first_wet('fl') < first_wet('rl') and first_wet('fr') < first_wet('rr')
    if name == 'low_mu_patch':
        assert truth['rl'].mu[-1] == pytest.approx(dry, rel=0.05)
    else:
        assert truth['rl'].mu[-1] == pytest.approx(wet, rel=0.05)


def test_split_mu_left_on_ice_and_the_driver_holds_the_line(bags, quiet):
    """Left wheels on ice, right wheels dry; the braked car's yaw rate stays small."""
    truth, info = bags['split_mu']['truth'], bags['split_mu']['info']
    brake = _at(info, truth['fl'], 'brake_ice')
    for tire in ('fl', 'rl'):
        assert np.all(truth[tire].mu[brake] == pytest.approx(info['road']['ice_mu'], rel=0.05))
    for tire in ('fr', 'rr'):
        assert np.all(truth[tire].mu[brake] > 0.9 * info['road']['dry_mu'])
    # The right side brakes far harder: a yaw moment the driver answers by steering.
    assert np.mean(truth['fr'].fx[brake]) < 3.0 * np.mean(truth['fl'].fx[brake])
    data = quiet['split_mu']
    assert np.max(np.abs(data.velocity.values[:, 2])) < 0.1
    assert np.max(np.abs(data.steering.values)) > 0.002


@pytest.mark.parametrize('name', ['braking_in_turn', 'split_mu', 'slalom'])
def test_noiseless_sensors_give_the_true_slip_through_core_kinematics(quiet, name):
    """
    The project's kinematics on noiseless sensors reproduce the truth slip.

    Steering and body velocity are consistent with the front slip angles to 1e-9 rad; the slip
    ratio agrees to the encoder's half-period lag (it reports the mean over its last period).
    """
    data = quiet[name]
    vehicle = VehicleSpec()
    stamps = data.truth['fl'].stamps
    rows = np.searchsorted(data.wheel_speed.stamps, stamps)
    vel = np.searchsorted(data.velocity.stamps, stamps)
    vx, vy, r = data.velocity.values[vel].T
    steer = data.steering.values[np.searchsorted(data.steering.stamps, stamps)]
    for index, tire in enumerate(TIRES):
        x, y = vehicle.position(tire)
        delta = steer[:, index] if tire[0] == 'f' else 0.0
        u, v = wheel_frame_velocity(vx, vy, r, x, y, delta)
        truth = data.truth[tire]
        # The world's rolling radius follows the load (MF law): the kinematics get its value.
        radius = TireSpec().rolling_radius(truth.fz)
        slip = slip_state(u, v, data.wheel_speed.values[rows, index], radius)
        np.testing.assert_allclose(slip.slip_angle, truth.slip_angle, atol=1e-9)
        np.testing.assert_allclose(slip.slip_ratio, truth.slip_ratio, atol=1e-3)


def test_other_seed_other_noise_same_truth():
    """
    Another seed changes the noise and the road texture only.

    (That the same seed gives the same bag byte for byte is test_bag_io's.)
    """
    a = realistic.generate('acceleration', seed=3, duration=2.0)
    c = realistic.generate('acceleration', seed=4, duration=2.0)
    assert not np.array_equal(a.wheel_speed.values, c.wheel_speed.values)
    assert not np.array_equal(a.tread['rl'].longitudinal, c.tread['rl'].longitudinal)
    # The texture differs, so the truth differs a little; the manoeuvre does not.
    np.testing.assert_allclose(a.truth['rr'].fx, c.truth['rr'].fx, rtol=0.05, atol=20.0)
    np.testing.assert_allclose(a.truth['rr'].slip_ratio, c.truth['rr'].slip_ratio, atol=1e-12)


def test_tread_passes_once_per_revolution_with_varying_contact_length(bags):
    """About one pass per revolution per tire; the reported contact length follows the load."""
    bag = BAGS_DIR / 'braking'
    lengths = {t: [] for t in TIRES}
    for topic, _, msg in read_messages(bag, [f'/{t}/tread_deformation' for t in TIRES]):
        lengths[topic.split('/')[1]].append(msg.contact_length)
        assert len(msg.longitudinal) == len(msg.lateral) == 32 and msg.variance > 0
    info = bags['braking']['info']
    for tire in TIRES:
        assert len(lengths[tire]) > 40
        assert np.ptp(lengths[tire]) > 0.01, tire
    # Front tires carry more load when braking, so their patches are longer.
    assert max(lengths['fl']) > max(lengths['rl']) + 0.02
    assert info['laws']['contact_length'] != 'chord' and info['laws']['pressure'] == 'beta'


def test_world_modules_import_nothing_of_the_estimator():
    """Every realistic-world module loads without rubberfric_ros.core, ROS or bag libraries."""
    modules = ['common', 'rubber', 'kinematics', 'patch', 'vehicle', 'road', 'sensors',
               'scenarios', 'realistic', 'tirelaws']
    code = ('import sys\n'
            f'for m in {modules!r}:\n'
            '    __import__("rubberfric_ros.sim." + m)\n'
            'bad = [m for m in sys.modules if m.startswith("rubberfric_ros.core") or '
            'm.split(".")[0] in ("rclpy", "rosbags", "mcap", "rubberfric_msgs")]\n'
            'print(bad); sys.exit(1 if bad else 0)')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=60, cwd=REPO_ROOT)
    assert out.returncode == 0, out.stdout + out.stderr


def test_invalid_arguments_name_the_argument():
    """Bad scenario, duration or seed: ValueError naming it (before anything is simulated)."""
    for kwargs, word in (({'name': 'drifting'}, 'scenario'), ({'duration': 1.0}, 'duration'),
                         ({'seed': -1}, 'seed'), ({'duration': 121.0}, 'duration'),
                         ({'seed': True}, 'seed')):
        kwargs.setdefault('name', 'braking')
        with pytest.raises(ValueError, match=word):
            realistic.generate(**kwargs)


def test_a_run_that_stops_the_car_says_so():
    """A scenario that slows the car below 2 m/s is a ValueError naming the cure."""
    # A parachute: v(t) = v0 / (1 + k v0 t) falls below 2 m/s within 3 s.
    drag = VehicleSpec(drag_area=400.0)
    with pytest.raises(ValueError, match='below 2 m/s; choose a shorter duration'):
        realistic.generate('cornering', duration=4.0, vehicle=drag)
