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
The estimator's parameters: one table of name, default, range and description (SI units).

This table is the single place where defaults and ranges live. :class:`EstimatorConfig` takes its
defaults from it, the node declares every ROS parameter (descriptor with description and range)
from it, ``config/estimator.yaml`` is generated from it (:func:`estimator_yaml`) and a test
checks the file against it. ROS names use dots (``lopez_pamies.mu1``); the matching Python
attribute replaces the dot with an underscore (``lopez_pamies_mu1``).
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Optional, Union

__all__ = ['ParamSpec', 'PARAMETERS', 'PARAMETERS_BY_NAME', 'SLIDING_FRICTION_MODES',
           'INPUT_QOS_MODES', 'FLASH_HEATING_MODES', 'attribute_name', 'check_value',
           'estimator_yaml', 'markdown_table']

Value = Union[float, int, str, bool]

SLIDING_FRICTION_MODES = ('constant', 'heinrich_kluppel')
INPUT_QOS_MODES = ('sensor_data', 'reliable')
FLASH_HEATING_MODES = ('block', 'asperity', 'off')


@dataclass(frozen=True)
class ParamSpec:
    """
    One parameter: ROS ``name``, ``default`` (its type is the parameter's type), range, text.

    Numbers must lie in ``[minimum, maximum]``; strings in ``choices`` when given (an empty
    ``choices`` means free text). ``group`` orders the YAML file and the docs; ``read_only``
    parameters can only be set at start (they shape subscriptions).
    """

    name: str
    default: Value
    minimum: Optional[float]
    maximum: Optional[float]
    description: str
    group: str
    choices: tuple[str, ...] = ()
    read_only: bool = False

    @property
    def attribute(self) -> str:
        """Return the Python attribute name (dots replaced by underscores)."""
        return attribute_name(self.name)

    @property
    def kind(self) -> type:
        """Return the Python type of the value (float, int, str or bool)."""
        return type(self.default)


def attribute_name(name: str) -> str:
    """Return the attribute name of ROS parameter ``name``."""
    return name.replace('.', '_')


def _f(name: str, default: float, minimum: float, maximum: float, description: str,
       group: str) -> ParamSpec:
    return ParamSpec(name, float(default), float(minimum), float(maximum), description, group)


def _i(name: str, default: int, minimum: int, maximum: int, description: str,
       group: str) -> ParamSpec:
    return ParamSpec(name, int(default), int(minimum), int(maximum), description, group)


def _s(name: str, default: str, description: str, group: str, choices: tuple[str, ...] = (),
       read_only: bool = False) -> ParamSpec:
    return ParamSpec(name, default, None, None, description, group, choices, read_only)


PARAMETERS: tuple[ParamSpec, ...] = (
    # Inputs, frames and timing.
    _s('wheel_joint', 'wheel', 'joint name of this wheel in the wheel_speed JointState',
       'inputs'),
    _s('steering_joint', '', 'joint name of the road-wheel angle in the steering JointState; '
       'empty = a wheel that does not steer (angle 0)', 'inputs'),
    _s('tire_frame', 'tire', 'header.frame_id of every output (x along the wheel heading, '
       'y left, z up)', 'inputs'),
    _s('input_qos', 'sensor_data', 'QoS of the input subscriptions: sensor_data (best effort) '
       'or reliable; read-only after start', 'inputs', INPUT_QOS_MODES, read_only=True),
    _f('max_input_age', 0.05, 0.0, 10.0, 'oldest vehicle_velocity / steering sample used, '
       'relative to the wheel-speed stamp [s]', 'inputs'),
    _f('min_speed', 0.5, 0.0, 50.0, 'wheel-centre speed below which slip is undefined '
       '(status LOW_SPEED, no wrench) [m/s]', 'inputs'),
    _f('diagnostics_period', 1.0, 0.05, 60.0, 'period of the /diagnostics message [s]',
       'inputs'),
    _f('sync_wait', 0.03, 0.0, 1.0, 'longest a wheel-speed cycle waits, in input stamps, for a '
       'vehicle_velocity / steering sample at or after its stamp to interpolate between; then '
       "it extrapolates, adding the extrapolation's measured variance to the wrench "
       'covariance; 0 = no wait [s]', 'inputs'),
    # Wheel geometry.
    _f('wheel_x', 0.0, -20.0, 20.0, 'wheel centre x in base_link (+ forward) [m]', 'wheel'),
    _f('wheel_y', 0.0, -20.0, 20.0, 'wheel centre y in base_link (+ left) [m]', 'wheel'),
    _f('effective_radius', 0.3, 0.01, 5.0, 'effective rolling radius R_e, V_c = omega R_e [m]',
       'wheel'),
    # Tire and contact patch (thesis Table 1 by default).
    _f('normal_load', 1962.0, 1.0, 1.0e6, 'normal load Fz [N]: the load when load_source = '
       'parameter, else the fallback until a valid tread pass arrives', 'tire'),
    _f('contact_length', 0.10, 0.001, 2.0, 'contact-patch length l [m]: used with '
       'normal_load (and for passes that report no length)', 'tire'),
    _f('contact_width', 0.16, 0.001, 2.0, 'contact-patch width w [m]', 'tire'),
    _f('tread_thickness', 0.008, 0.0005, 0.2, 'undeformed tread thickness L0 [m]', 'tire'),
    _f('camber', 0.0, -0.5, 0.5, 'camber angle gamma [rad]', 'tire'),
    _f('pressure_exponent', 2.0, 1.0, 50.0, 'contact pressure p(u) proportional to '
       '1 - |2u - 1|^n, u = xi / l, normalised to Fz; 2 = the parabola [-]', 'tire'),
    _f('pressure_tilt', 0.0, -0.9, 0.9, 'forward lean k0 of the pressure at rest: p(u) times '
       '1 + k (1 - 2u), k = pressure_tilt + pressure_tilt_speed |V|, u = 0 the leading edge '
       '(the centroid leads by k (n + 1) / (6 (n + 3)) l); used by the tread inversion, the '
       'brush model stays symmetric; 0 = the symmetric family [-]', 'tire'),
    _f('pressure_tilt_speed', 0.0, -0.05, 0.05, "rise k1 of the pressure's lean with the "
       'rolling speed |V| [s/m]', 'tire'),
    _f('pressure_tilt_std', 0.0, 0.0, 0.9, 'prior standard deviation of k0: a state learned '
       "from the shape of the passes' sliding-zone stress (mu profiled out), published in the "
       'learned calibration; 0 (default) = not learned [-]', 'tire'),
    _f('pressure_tilt_speed_std', 0.005, 0.0, 0.05, 'prior standard deviation of k1 when k0 is '
       'learned [s/m]', 'tire'),
    _f('pressure_tilt_walk', 0.005, 0.0, 1.0, 'random-walk rate of the learned k0 '
       '(and of the learned pressure_edge) [1/sqrt(s)]', 'tire'),
    _f('pressure_edge', 0.0, 0.0, 6.0, 'edge exponent q of the sine pressure family '
       'sin(pi u)^q (1 + k (1 - 2u)) used by the tread inversion instead of pressure_exponent '
       '(the pressure falls like (1 - u)^q at the trailing edge); held within [0.2, 6]; 0 '
       '(default) = the family of pressure_exponent [-]', 'tire'),
    _f('pressure_edge_std', 0.0, 0.0, 3.0, 'prior standard deviation of pressure_edge: with '
       "pressure_edge above 0, a state learned with the lean from the shape of the passes' "
       'sliding-zone stress (mu profiled out); 0 (default) = not learned [-]', 'tire'),
    _f('pressure_edge_anchor', 0.25, 0.0, 1.0, 'the largest breakaway (over the patch length) '
       'of a pass that teaches the learned pressure_edge and lean: a zone that slides over '
       'nearly the whole patch sees the shape that carries the level, a short one only its '
       'trailing edge; 1 = every pass [-]', 'tire'),
    _f('relaxation_length', 0.0, 0.0, 10.0, 'relaxation length sigma of first-order '
       'transient slip, d(s_t)/dt = (V / sigma)(s - s_t); 0 = steady state [m]', 'tire'),
    _s('sliding_friction', 'constant', 'sliding-zone friction of the brush model: constant '
       '(mu) or heinrich_kluppel (mu_adhesion + mu_H at the sliding speed)', 'tire',
       SLIDING_FRICTION_MODES),
    _f('mu', 1.241, 0.01, 10.0, 'sliding friction coefficient when sliding_friction = '
       'constant [-]', 'tire'),
    _f('mu_adhesion', 1.15, 0.0, 10.0, 'adhesion part of the friction, added to mu_H when '
       'sliding_friction = heinrich_kluppel [-] (illustrative default)', 'tire'),
    # Normal load from the contact length of each tread pass.
    _s('load_source', 'contact_length', 'where Fz comes from: contact_length (each valid tread '
       "pass's contact_length through the tire's vertical stiffness) or parameter "
       '(normal_load)', 'load', ('contact_length', 'parameter')),
    _f('vertical_stiffness', 6.35e5, 1.0e3, 1.0e8, 'tire vertical stiffness k_z, Fz = k_z '
       'delta [N/m] (default: Table 1, l = 0.10 m at 1962 N)', 'load'),
    _f('unloaded_radius', 0.4064, 0.05, 5.0, 'unloaded tire radius R0, delta = R0 - '
       'sqrt(R0^2 - (l/2)^2) [m]', 'load'),
    _f('max_tread_age', 1.0, 0.01, 60.0, 'oldest tread pass whose load is used; older: '
       'normal_load, and the status says so [s]', 'load'),
    _f('load_time_constant', 1.0, 0.01, 100.0, 'memory tau of the static part of Fz in its '
       "Kalman filter: its random-walk variance grows by one pass's measurement variance per "
       'tau [s]', 'load'),
    _f('load_acceleration_window', 0.15, 0.0, 2.0, 'window of the linear fit of the body '
       'velocity whose slope is the acceleration of the load-transfer term Fz = c0 + c1 a_x + '
       'c2 a_y; 0 = no load-transfer term [s]', 'load'),
    _f('contact_length_std', 1.0e-3, 1.0e-6, 0.1, "standard deviation of a pass's measured "
       'contact length (edge detection), the measurement noise of its Fz [m]', 'load'),
    _f('load_model_error', 0.02, 0.0, 1.0, "relative standard deviation of a pass's load beyond "
       'its contact-length noise (the quasi-static load law: the load transfer, the chord), in '
       'the innovation gate and the load NIS [-]', 'load'),
    _f('load_calibration_error', 0.005, 0.0, 1.0, 'relative standard deviation of the '
       "one-point load calibration at normal_load (the scales, the sensor's contact length "
       "there), added to normal_load_variance; the law's error away from that point is the "
       "slope's (load_law_exponent_std) [-]", 'load'),
    _f('load_gate', 5.0, 1.0, 100.0, 'innovation gate of the load: a pass whose contact length '
       'gives a load further than this many standard deviations (filter, pass and load law '
       'together) from the filtered load is rejected [-]', 'load'),
    _i('load_reinit_count', 2, 1, 100, 'consecutive rejected passes that agree with each other '
       'and re-initialise the static load (a real change, such as payload) [-]', 'load'),
    _f('load_law_exponent', 0.0, -0.9, 2.0, 'slope theta of the load law beyond the one-point '
       'calibration at normal_load, Fz = normal_load (F_chord / normal_load)^(1 + theta), at '
       'start (a saved calibration); learned from there with vehicle_mass [-]', 'load'),
    _f('load_transfer_x', 0.0, -1.0e5, 1.0e5, 'load transfer c1 of Fz = c0 + c1 a_x + c2 a_y at '
       'start (a saved calibration; + when the tire gains load under traction) [N s^2/m]',
       'load'),
    _f('load_transfer_y', 0.0, -1.0e5, 1.0e5, 'load transfer c2 at start (+ when the tire '
       'gains load as a_y grows, turning left for a right tire) [N s^2/m]', 'load'),
    _f('load_law_exponent_std', 0.15, 0.0, 2.0, 'prior standard deviation of the slope theta '
       'of the load law beyond the one-point calibration at normal_load, Fz = normal_load '
       '(F_chord / normal_load)^(1 + theta), the part the tires of the vehicle share; learned '
       'from the sum of the four loads with vehicle_mass, else a consider parameter of '
       'normal_load_variance [-]', 'load'),
    _f('load_law_tire_std', 0.05, 0.0, 2.0, 'prior standard deviation of the part of that slope '
       "that is this tire's own [-]", 'load'),
    # Friction level fused from the tread passes.
    _s('mu_source', 'tread', 'where the friction level comes from: tread (fused from the tread '
       'passes, mu as the prior) or parameter (mu)', 'friction_level', ('tread', 'parameter')),
    _f('mu_prior_std', 0.3, 0.001, 10.0, 'standard deviation of the prior friction level (mu, '
       'or mu_adhesion with heinrich_kluppel) [-]', 'friction_level'),
    _f('mu_random_walk', 0.2, 0.0, 10.0, 'random-walk rate of the friction level: its standard '
       'deviation grows by this times sqrt(time) between passes [1/sqrt(s)]',
       'friction_level'),
    _f('mu_model_error', 0.04, 0.0, 1.0, 'prior standard deviation of the relative bias the '
       "passes' friction shares (pressure shape, tread gain), times each pass's pressure "
       'leverage: a state of the friction filter, in mu_estimate_variance as far as the passes '
       'leave it unknown [-]', 'friction_level'),
    _s('mu_fall_shape', 'generic', 'how the sliding friction a pass measures at its sliding speed '
       'falls from the static friction mu_estimate: none (no fall: the level is the sliding '
       'friction), generic (mu_s (1 - f v / (v + mu_fall_speed)), prior f = mu_fall) or '
       'heinrich_kluppel (the normalised Heinrich-Klueppel curve of the configured compound, '
       'prior f = 1 + mu_fall); used with sliding_friction constant', 'friction_level',
       ('none', 'generic', 'heinrich_kluppel')),
    _f('mu_fall', 0.0, -2.0, 2.0, 'prior mean of the fall f of the sliding friction beyond the '
       "shape's own (generic: 0 = no fall known; heinrich_kluppel: the compound's own fall) [-]",
       'friction_level'),
    _f('mu_fall_std', 0.3, 0.0, 5.0, 'prior standard deviation of the fall f (a state of the '
       'friction filter, learned from passes at different sliding speeds) [-]',
       'friction_level'),
    _f('mu_fall_speed', 1.0, 0.01, 100.0, 'sliding speed v_f of the generic fall, where it '
       'reaches half its high-speed value [m/s]', 'friction_level'),
    _f('mu_gate', 3.0, 1.0, 100.0, 'innovation gate: a pass further than this many standard '
       'deviations from the fused level is rejected [-]', 'friction_level'),
    _i('mu_reinit_count', 2, 1, 100, 'consecutive rejected passes that agree with each other '
       'and re-initialise the fused level (a real change of the road) [-]', 'friction_level'),
    # Velocity offset of the wheel, from the forces the tread element measures.
    _f('velocity_bias_std', 0.05, 0.0, 10.0, 'prior standard deviation of an offset of the '
       "wheel-centre velocity (sensor bias), estimated from the tread passes' forces; 0 = no "
       'offset estimated [m/s]', 'velocity_bias'),
    _f('velocity_bias_walk', 0.005, 0.0, 10.0, 'random-walk rate of that offset: its standard '
       'deviation grows by this times sqrt(time) [m/s/sqrt(s)]', 'velocity_bias'),
    # Tread sensor's gain, learned from the adhesion zone's slope against the kinematic slip.
    _f('tread_gain', 1.0, 0.5, 2.0, "the tread sensor's gain G (reported / true deformation) at "
       'start (a saved calibration); every pass is divided by the learned G before it is used '
       '[-]', 'tread_gain'),
    _f('tread_gain_std', 0.0, 0.0, 0.5, 'prior standard deviation of G: a state learned from '
       "the adhesion zone's lateral slope against the kinematic slip angle of its cycle "
       '(0.05 for a sensor calibrated to some per cent); 0 (default) = G stays tread_gain [-]',
       'tread_gain'),
    _f('tread_gain_walk', 0.002, 0.0, 1.0, 'random-walk rate of G: its standard deviation grows '
       'by this times sqrt(time) [1/sqrt(s)]', 'tread_gain'),
    _f('effective_radius_std', 0.002, 0.0, 0.05, 'prior standard deviation of the rolling radius '
       "R_e at normal_load: a state learned from the adhesion zone's longitudinal slope "
       '(divided by the gain) against the kinematic slip ratio, published in the learned '
       'calibration and used by the cycles with radius_source learned; 0 = not learned [m]',
       'tread_gain'),
    _f('effective_radius_walk', 1.0e-4, 0.0, 0.01, 'random-walk rate of the learned R_e '
       '[m/sqrt(s)]', 'tread_gain'),
    _f('effective_radius_deflection', 0.0, 0.0, 1.0, 'prior of eta, the share of the '
       'vertical deflection (Fz - normal_load) / vertical_stiffness by which the rolling radius '
       'falls with load: R_e(Fz) = R_e - eta (Fz - normal_load) / vertical_stiffness, at start '
       '(a saved calibration keeps the learned eta and its std); learned with R_e [-]',
       'tread_gain'),
    _f('effective_radius_deflection_std', 0.3, 0.0, 1.0, 'prior standard deviation of eta, '
       'learned from the passes near free rolling at the loads of their cycles (0.3: a radius '
       'that falls by anything from 0 to about 2/3 of the deflection); 0 = eta stays '
       'effective_radius_deflection [-]', 'tread_gain'),
    _s('radius_source', 'learned', "rolling radius the cycles' slip uses: parameter "
       '(effective_radius; the learned one is published and kept by a saved calibration) or '
       "learned (the learned R_e at each cycle's load, when effective_radius_std is above 0); "
       'the reported slip_ratio stays the kinematic one of effective_radius',
       'tread_gain', ('parameter', 'learned')),
    _s('slip_variance', 'off', "force standard deviations with the slip's variance: off, or "
       'measured (the variance of the velocity offset and, with radius_source learned, of the '
       "learned rolling radius, through the brush model's slip derivatives; the cycles then run "
       'one by one, not in blocks)', 'tread_gain', ('off', 'measured')),
    # Relaxation length, learned from the lag of the adhesion zone's slope behind the slip.
    _f('relaxation_length_std', 0.0, 0.0, 2.0, 'prior standard deviation of the relaxation '
       "length: a state learned from the lag of the adhesion zone's lateral slope behind the "
       'kinematic slip angle (needs relaxation_length > 0; 0.15 for a nominal value), '
       'published in the learned calibration; 0 (default) = not learned [m]', 'relaxation'),
    _f('relaxation_length_walk', 0.01, 0.0, 1.0, 'random-walk rate of the learned relaxation '
       'length [m/sqrt(s)]', 'relaxation'),
    _s('relaxation_source', 'parameter', 'relaxation length the cycles use: parameter '
       '(relaxation_length; the learned one is published and kept by a saved calibration) or '
       'learned (the learned one at each cycle, when relaxation_length_std is above 0)',
       'relaxation', ('parameter', 'learned')),
    _f('force_model_error', 0.015, 1.0e-4, 1.0, "standard deviation of the brush model's force "
       "against a tread pass's measured force, relative to Fz; also the floor of force_x_std "
       'and force_y_std [-]', 'velocity_bias'),
    _s('force_model_error_source', 'measured_rate', 'floor of force_x_std and force_y_std: '
       "parameter (force_model_error) or measured (per axis, from the passes' tread force "
       "against the model's, with force_model_error as its prior) or measured_rate (the "
       'default: the same, growing with the square of the force the relaxation holds back, '
       'relaxation_length / V times dF/dt; as measured without a relaxation_length)',
       'velocity_bias',
       ('parameter', 'measured', 'measured_rate')),
    _f('force_model_error_passes', 10.0, 1.0, 1.0e4, 'weight of force_model_error as the prior '
       'of the measured floor, in passes [-]', 'velocity_bias'),
    _f('force_model_error_memory', 200.0, 2.0, 1.0e5, 'memory of the measured floor, in passes '
       '(the weight of a pass once that many have been seen) [-]', 'velocity_bias'),
    # Rubber: Lopez-Pamies shear law (filled tread, illustrative: 3 x Treloar NR).
    _f('lopez_pamies.mu1', 0.8097e6, 0.0, 1.0e9, 'Lopez-Pamies modulus mu_1 [Pa]', 'rubber'),
    _f('lopez_pamies.mu2', 5.313e1, 0.0, 1.0e9, 'Lopez-Pamies modulus mu_2 [Pa]', 'rubber'),
    _f('lopez_pamies.alpha1', 1.08, 0.5001, 50.0, 'Lopez-Pamies exponent alpha_1 [-]',
       'rubber'),
    _f('lopez_pamies.alpha2', 4.40, 0.5001, 50.0, 'Lopez-Pamies exponent alpha_2 [-]',
       'rubber'),
    # Viscoelastic: fractional SLS with the Payne amplitude law (illustrative set).
    _f('payne.E0', 3.0e6, 1.0, 1.0e11, 'relaxed modulus E0 [Pa]', 'viscoelastic'),
    _f('payne.E1', 8.0e6, 1.0, 1.0e11, 'relaxation strength E1 [Pa]', 'viscoelastic'),
    _f('payne.tau', 1.0, 1.0e-12, 1.0e6, 'relaxation time tau at the reference temperature '
       '[s]', 'viscoelastic'),
    _f('payne.alpha', 0.5, 0.01, 1.0, 'fractional order alpha [-]', 'viscoelastic'),
    _f('payne.c', 750.0, 0.0, 1.0e9, 'Payne amplitude coefficient c_p [-]', 'viscoelastic'),
    _f('payne.m', 0.9, 0.01, 10.0, 'Payne amplitude exponent m [-]', 'viscoelastic'),
    # Road surface and excitation.
    _f('surface.wavelength', 0.82e-3, 1.0e-7, 1.0, 'sinusoid wavelength lambda [m]',
       'surface'),
    _f('surface.amplitude', 0.2e-3, 1.0e-8, 0.1, 'sinusoid amplitude h (= <z_p>) [m]',
       'surface'),
    _f('strain_amplitude', 0.08, 1.0e-4, 1.0, 'excitation strain amplitude eps0 for the '
       'Payne effect [-]', 'surface'),
    _f('normal_stress', 2.0e5, 1.0, 1.0e9, 'nominal contact pressure sigma0 of the hysteresis '
       'friction [Pa]', 'surface'),
    # Thermal and WLF.
    _f('temperature', 293.15, 150.0, 500.0, 'background rubber temperature T0 [K]',
       'thermal'),
    _s('flash_heating', 'block', 'flash temperature: block (heating time d / v), asperity '
       '(lambda / (2 v)) or off (mu_H at T0)', 'thermal', FLASH_HEATING_MODES),
    _f('sliding_distance', 0.0, 0.0, 100.0, 'sliding distance d of block heating; 0 = the '
       'contact length [m]', 'thermal'),
    _f('thermal.conductivity', 0.25, 1.0e-3, 100.0, 'rubber thermal conductivity kappa '
       '[W/(m K)]', 'thermal'),
    _f('thermal.density', 1100.0, 1.0, 1.0e5, 'rubber density rho [kg/m^3]', 'thermal'),
    _f('thermal.heat_capacity', 1800.0, 1.0, 1.0e5, 'rubber heat capacity c_p [J/(kg K)]',
       'thermal'),
    _f('wlf.c1', 6.355254237288136, 0.01, 1000.0, 'WLF constant C1 about the reference '
       'temperature [-]', 'thermal'),
    _f('wlf.c2', 141.6, 0.01, 1000.0, 'WLF constant C2 about the reference temperature [K]',
       'thermal'),
    _f('wlf.reference_temperature', 293.15, 150.0, 500.0, 'DMA reference temperature T_ref '
       'of the viscoelastic constants [K]', 'thermal'),
)

PARAMETERS_BY_NAME: dict[str, ParamSpec] = {spec.name: spec for spec in PARAMETERS}


def check_value(spec: ParamSpec, value: object) -> Optional[str]:
    """Return why ``value`` is not acceptable for ``spec`` (None when it is)."""
    if spec.kind is int:
        if isinstance(value, bool) or not isinstance(value, int):
            return f'{spec.name} must be an integer, got {value!r}'
        if not spec.minimum <= value <= spec.maximum:
            return (f'{spec.name} = {value!r} is outside [{spec.minimum:g}, {spec.maximum:g}] '
                    f'({spec.description})')
        return None
    if spec.kind is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return f'{spec.name} must be a number, got {value!r}'
        number = float(value)
        if not math.isfinite(number):
            return f'{spec.name} must be finite, got {value!r}'
        if spec.minimum is not None and number < spec.minimum or \
                spec.maximum is not None and number > spec.maximum:
            return (f'{spec.name} = {number!r} is outside [{spec.minimum:g}, {spec.maximum:g}] '
                    f'({spec.description})')
        return None
    if not isinstance(value, spec.kind):
        return f'{spec.name} must be a {spec.kind.__name__}, got {value!r}'
    if spec.choices and value not in spec.choices:
        return f'{spec.name} = {value!r} is not one of {", ".join(spec.choices)}'
    return None


def _yaml_value(value: Value) -> str:
    if isinstance(value, str):
        return f"'{value}'"
    if isinstance(value, bool):
        return 'true' if value else 'false'
    return repr(value)


def estimator_yaml() -> str:
    """Return config/estimator.yaml: every parameter and its default, units in comments."""
    lines = ['# rubberfric_ros estimator: every parameter with its default (SI units).',
             '# Generated from rubberfric_ros/core/estimation/params.py (PARAMETERS); '
             'test_estimator.py checks it.',
             '# Ranges are enforced at start and on every live set_parameters.',
             '/**:', '  ros__parameters:']
    group = None
    prefix = ''
    for spec in PARAMETERS:
        if spec.group != group:
            group = spec.group
            lines.append(f'    # --- {group}')
        head, _, leaf = spec.name.rpartition('.')
        # Dotted names as nested maps: the form every rcl params-file parser reads.
        if head != prefix:
            prefix = head
            if head:
                lines.append(f'    {head}:')
        indent = '      ' if head else '    '
        if spec.kind in (float, int):
            limits = f'; range [{spec.minimum:g}, {spec.maximum:g}]'
        elif spec.choices:
            limits = f'; one of: {", ".join(spec.choices)}'
        else:
            limits = ''
        lines.append(f'{indent}# {spec.description}{limits}')
        lines.append(f'{indent}{leaf}: {_yaml_value(spec.default)}')
    return '\n'.join(lines) + '\n'


def markdown_table() -> str:
    """Return the parameter table in markdown (docs/node.md embeds it; a test checks it)."""
    lines = ['| name | default | range | description |', '|---|---|---|---|']
    for spec in PARAMETERS:
        if spec.kind in (float, int):
            limits = f'[{spec.minimum:g}, {spec.maximum:g}]'
        elif spec.choices:
            limits = ' / '.join(f'`{c}`' for c in spec.choices)
        else:
            limits = 'text'
        default = f"`'{spec.default}'`" if isinstance(spec.default, str) else f'{spec.default:g}'
        lines.append(f'| `{spec.name}` | {default} | {limits} | {spec.description} |')
    return '\n'.join(lines) + '\n'
