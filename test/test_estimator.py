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

"""The per-cycle estimator without ROS: parameter table, statuses, signs, physics wiring."""

from dataclasses import fields
import math

from conftest import REPO_ROOT
import numpy as np
import pytest
from rubberfric_ros.core.estimation.estimator import EstimatorConfig, Status, SteeringSample, \
    TireEstimator, TreadProfile, VelocitySample
from rubberfric_ros.core.estimation.kinematics import slip_state, wheel_frame_velocity
from rubberfric_ros.core.estimation.params import estimator_yaml, markdown_table, PARAMETERS
from rubberfric_ros.core.friction.flash import flash_temperature
from rubberfric_ros.core.tire.brush import combined_slip, ContactPatch
import yaml

R = 0.3


def forward(speed=20.0, stamp=0.0, vy=0.0, yaw_rate=0.0):
    """Return a velocity sample of the body moving forward at ``speed`` [m/s]."""
    return VelocitySample(stamp, speed, vy, yaw_rate)


def omega(circumferential_speed):
    """Return the wheel spin rate [rad/s] for a tread speed [m/s]."""
    return circumferential_speed / R


@pytest.fixture(scope='module')
def estimator():
    return TireEstimator()


def test_config_fields_are_the_parameter_table():
    names = [f.name for f in fields(EstimatorConfig)]
    assert names == [spec.attribute for spec in PARAMETERS]
    config = EstimatorConfig()
    for spec in PARAMETERS:
        assert getattr(config, spec.attribute) == spec.default
        assert isinstance(getattr(config, spec.attribute), spec.kind)
        assert spec.description and (spec.kind is not float or spec.minimum <= spec.default
                                     <= spec.maximum)


def flatten(tree, prefix=''):
    out = {}
    for key, value in tree.items():
        if isinstance(value, dict):
            out.update(flatten(value, f'{prefix}{key}.'))
        else:
            out[prefix + key] = value
    return out


def test_config_yaml_holds_every_parameter_with_its_default():
    # The file holds the node's own parameters too (test_node_params.py checks those); the
    # estimator's part is this table's text unchanged.
    text = (REPO_ROOT / 'config' / 'estimator.yaml').read_text()
    core = estimator_yaml().split('  ros__parameters:\n', 1)[1]
    assert text.endswith(core), 'regenerate config/estimator.yaml (tools/regen_docs.py)'
    values = flatten(yaml.safe_load(text)['/**']['ros__parameters'])
    assert {k: v for k, v in values.items() if k in {spec.name for spec in PARAMETERS}} == \
        {spec.name: spec.default for spec in PARAMETERS}


def test_node_doc_parameter_table_is_current():
    text = (REPO_ROOT / 'docs' / 'node.md').read_text()
    table = text.split('<!-- parameters:begin -->\n')[1].split('<!-- parameters:end -->')[0]
    assert table == markdown_table(), 'regenerate the table in docs/node.md from params.py'


@pytest.mark.parametrize('name, value, words', [
    ('mu', 20.0, 'outside'),
    ('min_speed', -1.0, 'outside'),
    ('contact_length', math.nan, 'finite'),
    ('sliding_friction', 'magic', 'not one of'),
    ('input_qos', 'fast', 'not one of'),
    ('tread_thickness', 'thick', 'number'),
    ('wheel_joint', 3, 'str'),
])
def test_out_of_range_values_are_refused_with_a_reason(name, value, words):
    config = EstimatorConfig().with_parameters({name: value})
    reason = config.validate()
    assert reason is not None and words in reason and name in reason
    with pytest.raises(ValueError, match=name):
        TireEstimator(config)


def test_cross_checks_from_the_models():
    config = EstimatorConfig().with_parameters({'lopez_pamies.mu1': 0.0,
                                                'lopez_pamies.mu2': 0.0})
    assert 'mu1 + mu2' in config.validate()
    cold = EstimatorConfig().with_parameters({'temperature': 150.0})
    assert 'singular' in cold.validate()


def test_unknown_parameter_name_is_an_error():
    with pytest.raises(ValueError, match='unknown estimator parameter'):
        EstimatorConfig.from_parameters({'mu_peak': 1.0})


def test_braking_gives_negative_fx_and_slip(estimator):
    result = estimator.cycle(0.01, omega(18.0), forward(20.0))
    assert result.status == Status.OK
    # No tread pass yet: the load is the normal_load fallback, and the result says so.
    assert result.load_fallback and 'normal_load' in result.reason
    assert result.friction.slip_ratio == pytest.approx(-0.1)
    assert result.wrench.fx < 0.0
    assert result.wrench.fz == 1962.0
    assert result.friction.sliding_velocity == pytest.approx(2.0)


def test_traction_gives_positive_fx(estimator):
    result = estimator.cycle(0.01, omega(20.4), forward(20.0))
    assert result.friction.slip_ratio > 0.0 and result.wrench.fx > 0.0
    assert 0.0 < result.friction.adhesion_fraction < 1.0
    assert result.friction.mu_utilized == pytest.approx(result.wrench.fx / 1962.0)


def test_steering_left_gives_positive_alpha_fy_and_negative_mz():
    est = TireEstimator(EstimatorConfig(steering_joint='steer'))
    steer = SteeringSample(0.0, math.radians(1.0))
    result = est.cycle(0.01, omega(20.0), forward(20.0), steer)
    assert result.status == Status.OK
    assert result.friction.slip_angle == pytest.approx(math.radians(1.0))
    assert result.wrench.fy > 0.0
    assert result.wrench.mz < 0.0


def test_cycle_equals_the_core_models_for_the_same_inputs():
    config = EstimatorConfig(steering_joint='steer', wheel_x=1.3, wheel_y=0.8)
    est = TireEstimator(config)
    velocity = VelocitySample(0.0, 15.0, 0.3, 0.2)
    steer = SteeringSample(0.0, 0.03)
    result = est.cycle(0.01, omega(14.5), velocity, steer)
    v_long, v_lat = wheel_frame_velocity(15.0, 0.3, 0.2, 1.3, 0.8, 0.03)
    slip = slip_state(v_long, v_lat, omega(14.5), R, 0.5)
    expected = combined_slip(config.material(), config.patch(), float(slip.slip_ratio),
                             float(slip.slip_angle), mu=config.mu)
    assert result.friction.slip_ratio == pytest.approx(float(slip.slip_ratio), rel=1e-12)
    assert result.friction.slip_angle == pytest.approx(float(slip.slip_angle), rel=1e-12)
    assert result.wrench.fx == pytest.approx(float(expected.fx), rel=1e-12)
    assert result.wrench.fy == pytest.approx(float(expected.fy), rel=1e-12)
    assert result.wrench.mz == pytest.approx(float(expected.mz), rel=1e-12)
    assert result.friction.adhesion_fraction == pytest.approx(float(expected.adhesion_fraction))


def test_hysteresis_friction_and_flash_temperature_match_physics_reference(estimator):
    # Sliding speed exactly 1 m/s; docs/models.md F: T(8 %) = 300.1 K, mu = 0.068 with d = l.
    result = estimator.cycle(0.01, omega(19.0), forward(20.0))
    assert result.friction.sliding_velocity == pytest.approx(1.0)
    assert result.friction.mu_hysteresis == pytest.approx(0.068, abs=5e-4)
    assert result.friction.flash_temperature == pytest.approx(300.1, abs=0.05)
    config = estimator.config
    oracle = flash_temperature(config.viscoelastic(), config.surface(), 1.0, 0.08, 2e5, 293.15,
                               config.wlf(), config.thermal(), 0.1)
    assert result.friction.mu_hysteresis == pytest.approx(float(oracle.mu), rel=1e-3)


def test_heinrich_kluppel_mode_uses_mu_adhesion_plus_mu_h():
    est = TireEstimator(EstimatorConfig(sliding_friction='heinrich_kluppel', mu_adhesion=1.0))
    result = est.cycle(0.01, omega(16.0), forward(20.0))
    mu_slide = 1.0 + result.friction.mu_hysteresis
    assert result.friction.mu_peak == pytest.approx(mu_slide)
    # Fully sliding at this slip: |Fx| = mu Fz.
    assert result.friction.adhesion_fraction == 0.0
    assert result.wrench.fx == pytest.approx(-mu_slide * 1962.0, rel=1e-9)
    constant = TireEstimator().cycle(0.01, omega(16.0), forward(20.0))
    assert constant.wrench.fx == pytest.approx(-1.241 * 1962.0, rel=1e-9)


def test_stale_missing_and_future_inputs(estimator):
    assert estimator.cycle(1.0, omega(20.0), None).status == Status.STALE_INPUT
    stale = estimator.cycle(1.0, omega(20.0), forward(stamp=0.9))
    assert stale.status == Status.STALE_INPUT and stale.wrench is None
    assert 'old' in stale.reason
    ahead = estimator.cycle(1.0, omega(20.0), forward(stamp=1.1))
    assert ahead.status == Status.STALE_INPUT and 'ahead' in ahead.reason
    edge = estimator.cycle(1.0, omega(20.0), forward(stamp=0.96))
    assert edge.status == Status.OK
    assert math.isnan(stale.friction.slip_ratio)
    assert stale.friction.normal_load == 1962.0


def test_stale_steering_only_matters_for_a_steered_wheel():
    steered = TireEstimator(EstimatorConfig(steering_joint='steer'))
    old = SteeringSample(0.0, 0.0)
    assert steered.cycle(1.0, omega(20.0), forward(stamp=1.0), old).status \
        == Status.STALE_INPUT
    assert steered.cycle(1.0, omega(20.0), forward(stamp=1.0), None).status \
        == Status.STALE_INPUT
    fixed = TireEstimator()
    assert fixed.cycle(1.0, omega(20.0), forward(stamp=1.0), old).status == Status.OK


@pytest.mark.parametrize('wheel, velocity, steer', [
    (math.nan, forward(), SteeringSample(0.0, 0.0)),
    (math.inf, forward(), SteeringSample(0.0, 0.0)),
    (omega(20.0), VelocitySample(0.0, math.nan, 0.0, 0.0), SteeringSample(0.0, 0.0)),
    (omega(20.0), VelocitySample(0.0, 20.0, 0.0, math.inf), SteeringSample(0.0, 0.0)),
    (omega(20.0), forward(), SteeringSample(0.0, math.nan)),
    (omega(20.0), VelocitySample(0.0, 20.0, 0.0, 0.0, 'bad message'), None),
    (omega(20.0), forward(), SteeringSample(0.0, 0.0, 'unknown joint')),
])
def test_non_finite_or_flagged_input_is_invalid(wheel, velocity, steer):
    est = TireEstimator(EstimatorConfig(steering_joint='steer'))
    result = est.cycle(0.01, wheel, velocity, steer)
    assert result.status == Status.INVALID_INPUT
    assert result.wrench is None and result.reason
    # The estimator keeps working on the next good input.
    assert est.cycle(0.01, omega(20.0), forward(), SteeringSample(0.0, 0.0)).status == Status.OK


def test_overflowing_speeds_are_invalid_not_infinite(estimator):
    huge = VelocitySample(0.0, 1.7e308, 1e308, 0.0)
    result = estimator.cycle(0.01, 0.0, huge)
    assert result.status == Status.INVALID_INPUT and 'overflow' in result.reason
    # Large but representable speeds still compute, with finite fields.
    fast = estimator.cycle(0.01, 0.0, VelocitySample(0.0, 1e6, 0.0, 0.0))
    assert fast.status == Status.OK and math.isfinite(fast.friction.sliding_velocity)


def test_invalid_helper_for_unreadable_messages(estimator):
    result = estimator.invalid(2.0, 'wheel_joint missing')
    assert result.status == Status.INVALID_INPUT and result.reason == 'wheel_joint missing'
    assert result.stamp == 2.0


def test_low_speed_has_no_wrench_but_finite_slip(estimator):
    result = estimator.cycle(0.01, omega(0.2), forward(0.3))
    assert result.status == Status.LOW_SPEED and result.wrench is None
    assert math.isfinite(result.friction.slip_ratio)
    assert 'min_speed' in result.reason


def test_staged_config_applies_at_next_cycle_and_rebuilds_table_only_when_needed():
    est = TireEstimator()
    assert est.table_builds == 1
    before = est.cycle(0.01, omega(20.4), forward())
    assert est.stage(est.config.with_parameters({'tread_thickness': 0.016})) is None
    assert est.table_builds == 1
    assert est.config.tread_thickness == 0.008
    after = est.cycle(0.01, omega(20.4), forward())
    assert est.config.tread_thickness == 0.016
    # A thicker tread is softer: less force at the same small slip.
    assert 0.0 < after.wrench.fx < before.wrench.fx
    assert est.stage(est.config.with_parameters({'temperature': 313.15})) is None
    assert est.table_builds == 2
    assert 'outside' in est.stage(est.config.with_parameters({'normal_load': -1.0}))
    assert est.config.normal_load == 1962.0


def test_tread_pass_sets_mu_tread_for_later_cycles():
    # The load of the profile below is the parameter's (the contact-length law gives 1960.6 N).
    est = TireEstimator(EstimatorConfig(load_source='parameter'))
    xi = np.linspace(0.0, 0.1, 101)
    material = est.config.material()
    pressure = 4.0 * (1.5 * 1962.0 / (0.16 * 0.1)) * (xi / 0.1) * (1.0 - xi / 0.1)
    # Full sliding at mu = 0.9: the strain carries mu p everywhere.
    lon = 0.008 * material.shear_strain(0.9 * pressure)
    profile = TreadProfile(0.1, 0.0, 0.001, lon, np.zeros(0), 1e-12)
    tread = est.tread(3.0, profile)
    assert tread.status == Status.OK and tread.friction.mu_tread == pytest.approx(0.9)
    assert tread.wrench.fx == pytest.approx(0.9 * 1962.0, rel=1e-3)
    assert est.cycle(0.01, omega(20.0), forward()).friction.mu_tread == pytest.approx(0.9)
    bad = est.tread(3.1, TreadProfile(0.1, 0.0, 0.0, lon, np.zeros(0), 0.0))
    assert bad.status == Status.INVALID_INPUT and bad.wrench is None
    assert 'x_increment' in bad.reason
    assert est.cycle(0.01, omega(20.0), forward()).friction.mu_tread == pytest.approx(0.9)
    flat = est.tread(3.2, TreadProfile(0.1, 0.0, 0.001, np.zeros(101), np.zeros(0), 0.0))
    assert flat.status == Status.LOW_EXCITATION and math.isnan(flat.friction.mu_tread)


def test_a_pass_reporting_a_patch_longer_than_the_tire_is_refused():
    """A contact length of the tire's diameter or more is corrupt: no force, no level update."""
    est = TireEstimator(EstimatorConfig(load_source='parameter', unloaded_radius=0.3))
    twin = TireEstimator(EstimatorConfig(load_source='parameter', unloaded_radius=0.3))
    xi = np.linspace(0.0, 0.1, 101)
    material = est.config.material()
    pressure = 4.0 * (1.5 * 1962.0 / (0.16 * 0.1)) * (xi / 0.1) * (1.0 - xi / 0.1)
    lon = 0.008 * material.shear_strain(0.9 * pressure)
    # The same samples said to lie on a 0.6 m (= 2 R) patch: on its word, a tiny mu.
    bad = est.tread(3.0, TreadProfile(0.6, 0.0, 0.001, lon, np.zeros(0), 1e-12))
    assert bad.status == Status.INVALID_INPUT and bad.wrench is None
    assert 'diameter' in bad.reason and math.isnan(bad.friction.mu_tread)
    later = est.cycle(3.01, omega(20.0), forward())
    assert later.friction.mu_estimate == twin.cycle(3.01, omega(20.0), forward()).friction \
        .mu_estimate
    good = est.tread(3.1, TreadProfile(0.1, 0.0, 0.001, lon, np.zeros(0), 1e-12))
    assert good.status == Status.OK and good.friction.mu_tread == pytest.approx(0.9)


def test_one_corrupt_contact_length_leaves_the_load_and_later_passes_alone():
    """
    A pass reporting a 1e-200 m patch (load 0 N by the chord law) among honest ones.

    Before the load had a gate, that pass set Fz to 0 N, and a later pass that reports no
    length (so takes the filter's) was refused as reaching beyond a 2 mm patch.
    """
    est = TireEstimator(EstimatorConfig())
    twin = TireEstimator(EstimatorConfig())
    xi = np.linspace(0.0, 0.1, 101)
    material = est.config.material()
    pressure = 4.0 * (1.5 * 1962.0 / (0.16 * 0.1)) * (xi / 0.1) * (1.0 - xi / 0.1)
    lon = 0.008 * material.shear_strain(0.9 * pressure)
    for k in range(5):
        honest = TreadProfile(0.1 + 1e-4 * (k % 2), 0.0, 0.001, lon, np.zeros(0), 1e-12)
        for e in (est, twin):
            assert e.tread(0.1 * k, honest).status == Status.OK
    tiny = 1e-200
    corrupt = est.tread(0.55, TreadProfile(tiny, 0.0, tiny / 101, lon, np.zeros(0), 1e-12))
    assert corrupt.status != Status.INVALID_INPUT     # legal, and its own load is 0 N
    assert est.load_updates == {'accepted': 5, 'rejected': 1}
    unknown = TreadProfile(0.0, 0.0, 0.001, lon, np.zeros(0), 1e-12)
    after, twin_after = est.tread(0.6, unknown), twin.tread(0.6, unknown)
    assert after.status == Status.OK and after.friction.normal_load == \
        twin_after.friction.normal_load
    assert est.cycle(0.61, omega(20.0), forward(stamp=0.6)).friction.normal_load == \
        pytest.approx(twin.cycle(0.61, omega(20.0), forward(stamp=0.6)).friction.normal_load,
                      rel=1e-12)


def test_a_pass_whose_residual_moments_overflow_leaves_the_noise_pool_alone():
    """
    Deformations of 1e24 m on a 2.6e-151 m patch: legal, and the fit's moments overflow.

    Pooled, their NaN and inf stayed in the pooled noise correlation for good; the passes after
    such a pass must be inverted as by a twin that never saw it.
    """
    est = TireEstimator(EstimatorConfig(load_source='parameter'))
    twin = TireEstimator(EstimatorConfig(load_source='parameter'))
    n = 101
    xi = np.arange(n) / (n - 1)
    length = 2.6e-151
    wild = TreadProfile(length, 0.0, length / (n - 1) * (1.0 - 1e-9),
                        1e24 * np.minimum(xi, 1.5 * xi * (1.0 - xi)), np.zeros(0), 0.0)
    rng = np.random.default_rng(3)
    material = est.config.material()
    pressure = 4.0 * (1.5 * 1962.0 / (0.16 * 0.1)) * xi * (1.0 - xi)
    shape = 0.008 * material.shear_strain(np.minimum(0.9 * pressure, 2e5 * xi))

    def honest():
        return TreadProfile(0.1, 0.0, 0.001, shape + rng.normal(0.0, 5e-6, n), np.zeros(0),
                            0.0)
    for k in range(8):
        profile = honest()
        assert est.tread(0.1 * k, profile).status == twin.tread(0.1 * k, profile).status
    assert est.tread(0.85, wild).status == Status.OK
    passed = 0
    for k in range(9, 15):
        profile = honest()
        ours, theirs = est.tread(0.1 * k, profile), twin.tread(0.1 * k, profile)
        assert ours.status == theirs.status
        assert ours.profile.noise_correlation == theirs.profile.noise_correlation
        assert ours.friction.mu_tread == theirs.friction.mu_tread or \
            math.isnan(ours.friction.mu_tread) and math.isnan(theirs.friction.mu_tread)
        passed += ours.status == Status.OK
    assert passed > 0 and math.isfinite(est._noise_correlation())


def test_tread_pass_after_a_refused_cycle_does_not_repeat_old_model_fields():
    """A stale cycle clears the model fields that the next tread pass reports."""
    est = TireEstimator(EstimatorConfig())
    ok = est.cycle(1.0, 20.0 / 0.3 * 0.9, VelocitySample(1.0, 20.0, 0.0, 0.0), None)
    assert ok.status == Status.OK and math.isfinite(ok.friction.slip_ratio)
    stale = est.cycle(9.0, 60.0, VelocitySample(1.0, 20.0, 0.0, 0.0), None)
    assert stale.status == Status.STALE_INPUT
    profile = TreadProfile(0.1, 0.0015, 0.003, np.zeros(32))
    passed = est.tread(9.0, profile)
    assert math.isnan(passed.friction.slip_ratio)
    assert math.isnan(passed.friction.mu_utilized)


# The documented parameter names, copied by hand: the contract other people's YAML relies on.
# (The estimator.yaml and docs tests compare generated text with the table; this one pins names.)
DESIGN_PARAMETERS = [
    'wheel_joint', 'steering_joint', 'tire_frame', 'input_qos', 'max_input_age', 'min_speed',
    'wheel_x', 'wheel_y', 'effective_radius',
    'normal_load', 'contact_length', 'contact_width', 'tread_thickness', 'camber', 'mu',
    'lopez_pamies.mu1', 'lopez_pamies.mu2', 'lopez_pamies.alpha1', 'lopez_pamies.alpha2',
    'payne.E0', 'payne.E1', 'payne.tau', 'payne.alpha', 'payne.c', 'payne.m',
    'surface.wavelength', 'surface.amplitude', 'strain_amplitude', 'normal_stress',
    'sliding_friction',
]


def test_every_parameter_named_in_the_design_contract_is_declared():
    """Each documented parameter exists under exactly that name."""
    declared = {spec.name for spec in PARAMETERS}
    missing = [name for name in DESIGN_PARAMETERS if name not in declared]
    assert not missing, f'documented parameters not declared: {missing}'
    choices = {spec.name: spec for spec in PARAMETERS}['sliding_friction']
    assert 'constant' in repr(choices) and 'heinrich_kluppel' in repr(choices)


# --- version 0.2: load, friction level, transient slip, uncertainty --------------------------

K_Z, R0 = 4.0e5, 0.316
WORLD = {'vertical_stiffness': K_Z, 'unloaded_radius': R0, 'effective_radius': R,
         'contact_width': 0.16, 'velocity_bias_std': 0.0, 'load_acceleration_window': 0.0}


def chord_load(length):
    """Return k_z (R0 - sqrt(R0^2 - (l/2)^2)) [N], written out here (I2)."""
    return K_Z * (R0 - math.sqrt(R0 ** 2 - (length / 2) ** 2))


def sliding_profile(config, fz, length, mu, samples=32, n=None):
    """Return a noiseless profile that slides everywhere at ``mu`` on the I1 pressure."""
    n = config.pressure_exponent if n is None else n
    dx = length / samples
    xi = 0.5 * dx + dx * np.arange(samples)
    p0 = fz * (n + 1) / (n * config.contact_width * length)
    pressure = p0 * (1.0 - np.abs(2.0 * xi / length - 1.0) ** n)
    lon = -config.tread_thickness * config.material().shear_strain(mu * pressure)
    return TreadProfile(length, 0.5 * dx, dx, lon, np.zeros(samples), 1e-14)


def test_load_comes_from_the_passes_contact_length_and_the_model_uses_it():
    config = EstimatorConfig(pressure_exponent=4.0, **WORLD)
    est = TireEstimator(config)
    before = est.cycle(0.99, omega(19.0), forward(20.0, 0.99))
    assert before.load_fallback and before.wrench.fz == config.normal_load
    assert math.isnan(before.friction.normal_load_variance)
    length = 0.158
    est.tread(1.0, TreadProfile(length, 0.0025, 0.005, np.zeros(32), np.zeros(32), 2.5e-11))
    result = est.cycle(1.001, omega(19.0), forward(20.0, 1.001))
    fz = chord_load(length)
    assert not result.load_fallback and result.reason == ''
    assert result.wrench.fz == pytest.approx(fz, rel=1e-9)
    # The brush model sees that load and that length (so p0 follows).
    patch = ContactPatch(fz, 1.0, 0.16, length, 0.008, R, 4.0)
    expected = combined_slip(config.material(), patch, result.friction.slip_ratio, 0.0,
                             mu=result.friction.mu_peak)
    assert result.wrench.fx == pytest.approx(float(expected.fx), rel=1e-9)
    # One pass: the variance is the measurement's, (dFz/dl sigma_l)^2, plus the one-point
    # calibration's error at the calibration load and the slope theta of the law beyond it
    # (a consider parameter at its prior: (Fz ln(Fz / normal_load))^2 var(theta), zero at the
    # calibration load).
    slope = K_Z * (length / 4) / math.sqrt(R0 ** 2 - (length / 2) ** 2)
    var = (slope * config.contact_length_std) ** 2 * (1 + 0.001 / config.load_time_constant)
    theta_variance = config.load_law_exponent_std ** 2 + config.load_law_tire_std ** 2
    law = (fz * math.log(fz / config.normal_load)) ** 2 * theta_variance
    assert result.friction.normal_load_variance == pytest.approx(
        var + (config.load_calibration_error * fz) ** 2 + law, rel=1e-6)


def test_an_old_pass_falls_back_to_normal_load_and_says_so():
    est = TireEstimator(EstimatorConfig(**WORLD))
    est.tread(1.0, TreadProfile(0.15, 0.0025, 0.005, np.zeros(30), np.zeros(30), 0.0))
    fresh = est.cycle(1.5, omega(20.0), forward(20.0, 1.5))
    old = est.cycle(2.5, omega(20.0), forward(20.0, 2.5))
    assert not fresh.load_fallback and old.load_fallback
    assert old.status == Status.OK and 'old' in old.reason
    assert old.wrench.fz == est.config.normal_load
    parameter = TireEstimator(EstimatorConfig(load_source='parameter'))
    never = parameter.cycle(1.0, omega(20.0), forward(20.0, 1.0))
    assert not never.load_fallback and never.reason == ''
    assert math.isnan(never.friction.normal_load_variance)


def test_a_sliding_pass_sets_the_level_the_model_saturates_at():
    # No fall basis: the level is the sliding friction itself (test_fall.py has the fall).
    config = EstimatorConfig(load_source='parameter', mu=1.0, mu_prior_std=0.5,
                             mu_fall_shape='none')
    est = TireEstimator(config)
    est.tread(1.0, sliding_profile(config, 1962.0, 0.1, 0.6))
    # Full sliding: |Fx| = mu_peak Fz, and mu_peak is the fused level (about 0.6, not mu).
    result = est.cycle(1.01, omega(10.0), forward(20.0, 1.01))
    assert result.friction.mu_estimate == pytest.approx(0.6, abs=0.02)
    assert result.friction.mu_peak == result.friction.mu_estimate
    assert result.wrench.fx == pytest.approx(-result.friction.mu_peak * 1962.0, rel=1e-9)
    # A pass without a sliding part leaves the level and lets its variance grow.
    level, variance = result.friction.mu_estimate, result.friction.mu_estimate_variance
    flat = TreadProfile(0.1, 0.0015, 0.003, np.zeros(33), np.zeros(0), 1e-12)
    assert est.tread(2.0, flat).mu_update == ''
    later = est.cycle(2.01, omega(10.0), forward(20.0, 2.01))
    assert later.friction.mu_estimate == level
    assert later.friction.mu_estimate_variance > variance


@pytest.mark.parametrize('refusal', ['stale', 'future', 'missing', 'invalid', 'unreadable'])
def test_a_refused_cycle_reports_the_load_and_level_the_filters_hold(refusal):
    # No fall basis: a pass before any cycle sets the level (with one, it needs a cycle).
    config = EstimatorConfig(mu=1.0, mu_prior_std=0.5, mu_fall_shape='none', **WORLD)
    length = 0.15

    def after_pass():
        est = TireEstimator(config)
        est.tread(1.0, sliding_profile(config, chord_load(length), length, 0.6))
        return est
    refused_by = {
        'stale': lambda est: est.cycle(1.2, omega(19.0), forward(20.0, 1.0)),
        'future': lambda est: est.cycle(1.2, omega(19.0), forward(20.0, 1.4)),
        'missing': lambda est: est.cycle(1.2, omega(19.0), None),
        'invalid': lambda est: est.cycle(1.2, math.nan, forward(20.0, 1.2)),
        'unreadable': lambda est: est.invalid(1.2, 'bad message'),
    }
    refused = refused_by[refusal](after_pass())
    ok = after_pass().cycle(1.2, omega(19.0), forward(20.0, 1.2))
    assert refused.status != Status.OK and ok.status == Status.OK
    assert refused.wrench is None and math.isnan(refused.friction.slip_ratio)
    # The load of the pass (I2, written out in chord_load), not the normal_load parameter.
    assert refused.friction.normal_load == pytest.approx(chord_load(length), rel=1e-9)
    assert refused.friction.mu_estimate == pytest.approx(0.6, abs=0.02)
    for name in ('normal_load', 'normal_load_variance', 'mu_estimate', 'mu_estimate_variance'):
        assert getattr(refused.friction, name) == getattr(ok.friction, name), name
    # Before any pass the fallback (the parameter, no variance); with no finite stamp too.
    fresh = TireEstimator(config).cycle(1.2, omega(19.0), None)
    assert fresh.friction.normal_load == config.normal_load
    assert math.isnan(fresh.friction.normal_load_variance)
    unstamped = after_pass().cycle(math.inf, omega(19.0), forward(20.0, 1.2))
    assert unstamped.status == Status.INVALID_INPUT
    assert unstamped.friction.normal_load == config.normal_load
    assert math.isnan(unstamped.friction.mu_estimate)


def test_heinrich_kluppel_fuses_the_adhesion_part():
    config = EstimatorConfig(load_source='parameter', sliding_friction='heinrich_kluppel',
                             mu_adhesion=1.0, mu_prior_std=0.5)
    est = TireEstimator(config)
    first = est.cycle(0.99, omega(16.0), forward(20.0, 0.99))
    mu_h = first.friction.mu_hysteresis
    # The pass measures the total sliding friction 0.7 at that cycle's sliding speed.
    passed = est.tread(1.0, sliding_profile(config, 1962.0, 0.1, 0.7))
    assert passed.mu_update == 'accepted'
    result = est.cycle(1.001, omega(16.0), forward(20.0, 1.001))
    assert result.friction.mu_estimate == pytest.approx(0.7 - mu_h, abs=0.02)
    assert result.friction.mu_peak == pytest.approx(result.friction.mu_estimate + mu_h,
                                                    rel=1e-12)
    assert result.wrench.fx == pytest.approx(-result.friction.mu_peak * 1962.0, rel=1e-9)


def test_wrench_std_is_the_derivative_propagation_of_the_load_and_level_variances():
    config = EstimatorConfig(pressure_exponent=3.0, mu_fall_shape='none', **WORLD)
    est = TireEstimator(config)
    est.tread(1.0, TreadProfile(0.14, 0.0025, 0.005, np.zeros(28), np.zeros(28), 0.0))
    result = est.cycle(1.01, omega(19.6), forward(20.0, 1.01, vy=-0.4))
    f = result.friction
    assert math.isfinite(f.force_x_std) and f.force_x_std > 0.0

    def wrench(fz, mu):
        length = 0.14
        patch = ContactPatch(fz, 1.0, 0.16, length, 0.008, R, 3.0)
        r = combined_slip(config.material(), patch, f.slip_ratio, f.slip_angle, mu=mu)
        return np.array([float(r.fx), float(r.fy), float(r.mz)])
    # Independent derivatives: central differences of the brush model.
    fz, mu = f.normal_load, f.mu_peak
    d_fz = (wrench(fz * (1 + 1e-6), mu) - wrench(fz * (1 - 1e-6), mu)) / (2e-6 * fz)
    d_mu = (wrench(fz, mu * (1 + 1e-6)) - wrench(fz, mu * (1 - 1e-6))) / (2e-6 * mu)
    # The forces add the model-error floor e_F Fz in quadrature; the moment has none.
    floor = config.force_model_error * fz
    std = np.sqrt(d_fz ** 2 * f.normal_load_variance + d_mu ** 2 * f.mu_estimate_variance
                  + np.array([floor, floor, 0.0]) ** 2)
    np.testing.assert_allclose([f.force_x_std, f.force_y_std, f.torque_z_std], std, rtol=1e-4)
    assert d_mu[1] ** 2 * f.mu_estimate_variance > 0.01 * floor ** 2   # both terms matter


def test_force_std_with_load_and_level_as_parameters_is_the_floor_alone():
    config = EstimatorConfig(load_source='parameter', mu_source='parameter')
    f = TireEstimator(config).cycle(1.0, omega(19.6), forward(20.0, 1.0, vy=-0.4)).friction
    assert math.isnan(f.normal_load_variance) and math.isnan(f.mu_estimate_variance)
    assert f.force_x_std == f.force_y_std == pytest.approx(config.force_model_error * 1962.0)
    assert math.isnan(f.torque_z_std)


def test_force_std_in_the_adhesion_range_is_the_model_error_floor():
    # Near free rolling dF/dmu and dF/dFz vanish: what is left is e_F Fz, not zero.
    config = EstimatorConfig(**WORLD).with_parameters({'force_model_error': 0.02})
    est = TireEstimator(config)
    est.tread(1.0, TreadProfile(0.14, 0.0025, 0.005, np.zeros(28), np.zeros(28), 0.0))
    f = est.cycle(1.01, omega(20.0 * (1 - 2e-4)), forward(20.0, 1.01)).friction
    assert f.adhesion_fraction > 0.99
    assert f.force_x_std == pytest.approx(0.02 * f.normal_load, rel=1e-3)
    assert f.torque_z_std < 1e-3 * f.force_x_std * 0.14


def test_transient_slip_follows_the_exact_first_order_update():
    sigma = 0.5
    config = EstimatorConfig(load_source='parameter', mu_source='parameter',
                             relaxation_length=sigma, velocity_bias_std=0.0)
    est = TireEstimator(config)
    steady = TireEstimator(config.with_parameters({'relaxation_length': 0.0}))
    est.cycle(1.0, omega(20.0), forward(20.0, 1.0))           # free rolling, s' = 0
    dt = 0.002
    for k in range(1, 6):
        result = est.cycle(1.0 + k * dt, omega(19.0), forward(20.0, 1.0 + k * dt))
    # s' after 5 steps of a slip step to s: s (1 - exp(-V 5 dt / sigma)), by hand.
    s = -0.05
    relaxed = s * (1.0 - math.exp(-20.0 * 5 * dt / sigma))
    want = combined_slip(config.material(), config.patch(), relaxed, 0.0, mu=config.mu)
    assert result.friction.slip_ratio == pytest.approx(s)       # reported: the kinematic slip
    assert result.wrench.fx == pytest.approx(float(want.fx), rel=1e-9)
    assert steady.cycle(1.01, omega(19.0), forward(20.0, 1.01)).wrench.fx < result.wrench.fx


def test_reset_returns_the_filters_to_their_priors():
    config = EstimatorConfig(mu=1.0, mu_fall_shape='none', **WORLD)
    est = TireEstimator(config)
    est.tread(1.0, sliding_profile(config, chord_load(0.15), 0.15, 0.5))
    moved = est.cycle(1.01, omega(10.0), forward(20.0, 1.01))
    assert moved.friction.mu_estimate < 0.6 and not moved.load_fallback
    est.reset()
    back = est.cycle(1.02, omega(10.0), forward(20.0, 1.02))
    assert back.friction.mu_estimate == 1.0 and back.load_fallback
    # The prior of the level itself: the passes' shared bias is a state, not a floor on top.
    assert back.friction.mu_estimate_variance == pytest.approx(config.mu_prior_std ** 2)


def test_pooled_noise_correlation_keeps_false_sliding_below_one_percent():
    # Pure AR(1) noise passes (rho = 0.8, the variance reported, correlation not): the
    # estimator pools the residual moments of its passes and whitens with the pooled rho.
    from scipy.signal import lfilter
    est = TireEstimator(EstimatorConfig(load_source='parameter'))
    rng = np.random.default_rng(8)
    rho, sigma, runs = 0.8, 5e-6, 1500
    sliding = 0
    for k in range(runs):
        noise = rng.normal(0.0, sigma, (2, 32))
        noise[:, 1:] *= math.sqrt(1 - rho * rho)
        lon, lat = lfilter([1.0], [1.0, -rho], noise, axis=1)
        result = est.tread(1.0 + 0.1 * k, TreadProfile(0.1, 0.0015625, 0.003125, lon, lat,
                                                       sigma ** 2))
        sliding += result.status != Status.LOW_EXCITATION
    assert sliding <= 0.01 * runs
    assert est._noise_correlation() == pytest.approx(rho, abs=0.05)


def test_the_friction_variance_from_the_load_is_the_total_derivative_of_this_pass():
    # mu = stress / p0 with p0 ~ Fz(l) / l: a contact-length error e moves p0 by
    # (dFz/dl / Fz - 1 / l) e, not dFz/dl / Fz e (Fz and l are one measurement, not two).
    config = EstimatorConfig(**WORLD).with_parameters(
        {'mu_model_error': 0.0, 'mu_prior_std': 0.5, 'mu': 1.0, 'mu_fall_shape': 'none'})
    est = TireEstimator(config)
    est.cycle(0.999, omega(10.0), forward(20.0, 0.999))
    length = 0.15
    fz = chord_load(length)
    result = est.tread(1.0, sliding_profile(config, fz, length, 0.7))
    assert result.mu_update == 'accepted'
    mu = result.profile.mu
    slope = K_Z * (length / 4) / math.sqrt(R0 ** 2 - (length / 2) ** 2)
    relative = (slope / fz - 1.0 / length) * config.contact_length_std
    r = result.profile.mu_variance + (mu * relative) ** 2
    p = config.mu_prior_std ** 2
    _, variance = est.friction_at(1.0)
    assert variance == pytest.approx(p * r / (p + r), rel=1e-9)
    # 0.2's independent-load form would have been four times the load part here.
    wrong = result.profile.mu_variance + (mu * slope * config.contact_length_std / fz) ** 2
    assert abs(p * wrong / (p + wrong) - variance) > 0.1 * variance


def test_reported_slip_is_kinematic_and_the_corrected_slip_is_reported_beside_it():
    # A velocity offset learned from the passes changes the model's slip, never the reported
    # slip_ratio / slip_angle (0.2 reported the corrected slip without saying so).
    config = EstimatorConfig(**{**WORLD, 'velocity_bias_std': 0.2})
    est = TireEstimator(config)
    length = 0.14
    fz = chord_load(length)
    for k in range(30):
        t = 1.0 + 0.01 * k
        est.cycle(t, omega(19.9), forward(20.0, t))
        # The tread says the tire brakes harder than the model's slip gives: an offset.
        est.tread(t + 0.001, sliding_profile(config, fz, length, 0.3, n=2.0))
    offset = est.velocity_offset()
    assert abs(offset[0]) > 1e-3
    t = 1.5
    result = est.cycle(t, omega(19.9), forward(20.0, t, vy=0.2))
    f = result.friction
    raw = wheel_frame_velocity(20.0, 0.2, 0.0, 0.0, 0.0, 0.0)
    kinematic = slip_state(raw[0], raw[1], omega(19.9), R, config.min_speed)
    corrected = slip_state(raw[0] + offset[0], raw[1] + offset[1], omega(19.9), R,
                           config.min_speed)
    assert f.slip_ratio == pytest.approx(float(kinematic.slip_ratio), rel=1e-12)
    assert f.slip_angle == pytest.approx(float(kinematic.slip_angle), rel=1e-12)
    assert f.slip_ratio_corrected == pytest.approx(float(corrected.slip_ratio), rel=1e-12)
    assert f.slip_angle_corrected == pytest.approx(float(corrected.slip_angle), rel=1e-12)
    assert abs(f.slip_ratio_corrected - f.slip_ratio) > 1e-5
    # Without an offset filter both are the same.
    plain = TireEstimator(EstimatorConfig(**WORLD)).cycle(t, omega(19.9), forward(20.0, t))
    assert plain.friction.slip_ratio_corrected == plain.friction.slip_ratio
