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
The per-cycle tire estimator as a plain class: what the ROS node runs, usable without ROS.

One :meth:`TireEstimator.cycle` per wheel-speed sample (docs/node.md, the cycle):

1. checks: finite wheel speed; velocity (and steering, unless ``steering_joint`` is empty)
   present and within ``max_input_age`` of the wheel-speed stamp, older or newer
   -> else STALE_INPUT; non-finite or flagged input -> INVALID_INPUT;
2. kinematics (A1): wheel-frame velocity, slip ratio, slip angle, sliding speed; below
   ``min_speed`` -> LOW_SPEED (no wrench); with a ``relaxation_length`` the brush model sees
   the relaxed slip of first-order transient slip (I3); the model's slip is taken on the
   rolling radius learned at the cycle's load (``radius_source = learned``, I13; the load of
   step 3 is computed first), the reported ``slip_ratio`` on ``effective_radius``;
3. the normal load and contact length: ``normal_load`` and ``contact_length``
   (``load_source = parameter``) or the load filter of the tread passes' contact lengths at
   this stamp (I2, I4), with ``normal_load`` as the fallback while no pass is valid (the
   result says so in ``reason`` and ``load_fallback``);
4. hysteresis friction mu_H and flash temperature from the precomputed FrictionTable at the
   sliding speed (C2, E2-E4);
5. the friction level: ``mu`` (``mu_source = parameter``) or the level fused from the tread
   passes (I4, I9); the brush model saturates at it (``constant``) or at it + mu_H
   (``heinrich_kluppel``, A10), and ``mu_peak`` reports what it used;
6. the combined-slip modified brush model (B8) on the pressure family (I1): Fx, Fy, Mz, the
   adhesion fraction, and the standard deviations of the wrench propagated from the variances
   of Fz and of the friction level through the model's derivatives (I8).

:meth:`TireEstimator.tread` inverts one tread-deformation profile (:mod:`.tread`) and feeds the
load and friction filters. Field values in results that could not be computed (stale or invalid
inputs) are NaN; the status says why.
"""

from __future__ import annotations

import bisect
from collections import Counter, deque
from dataclasses import dataclass, fields, replace
import enum
import math
from operator import attrgetter
from typing import Optional

import numpy as np

from rubberfric_ros.core.estimation.covariance import (ARRAYS, extrapolation_covariance,
                                                       FLOATS, slip_derivatives,
                                                       wrench_covariance,
                                                       wrench_covariance_block,
                                                       WrenchCovariance)
# Intervals of slope changes before the current one whose share of the transient slip is kept
# apart (_memory_step): eight velocity intervals of 10 ms, four relaxation memories of 20 ms
# (with four, folding the rest into the last overstated the variance of noise by 40 %).
from rubberfric_ros.core.estimation.extrapolation import LAGS as _LAGS
from rubberfric_ros.core.estimation.fall import FallShape, STATIC_SPEED
from rubberfric_ros.core.estimation.filters import (contact_length_load, FallingLevelFilter,
                                                    GainFilter, load_contact_length, load_slope,
                                                    LoadFilter, OffsetFilter, Verdict)
from rubberfric_ros.core.estimation.force_error import ForceError
from rubberfric_ros.core.estimation.kinematics import (slip_state, slip_state_floats,
                                                       wheel_frame_velocity,
                                                       wheel_frame_velocity_floats)
from rubberfric_ros.core.estimation.load_law import (corrected_load, corrected_slope,
                                                     law_variance, LawSchedule, LoadMeasurement)
from rubberfric_ros.core.estimation.params import check_value, PARAMETERS, PARAMETERS_BY_NAME
from rubberfric_ros.core.estimation.pressure import EDGE_LIMITS, pass_shape, pass_tilt, \
    ShapeFilter, sliding_zone, tilt_moments, TiltFilter
from rubberfric_ros.core.estimation.relaxation import RelaxationFilter, relaxed_slip
from rubberfric_ros.core.estimation.rolling_radius import RadiusFilter
from rubberfric_ros.core.estimation.tread import (adhesion_centre, adhesion_slopes,
                                                  analyse_profile,
                                                  CorrelationMoments, ProfileResult,
                                                  scaled_profile, TreadProfile, TreadStatus)
from rubberfric_ros.core.friction.flash import ThermalProperties
from rubberfric_ros.core.friction.friction_table import FrictionTable
from rubberfric_ros.core.friction.hysteresis import SinusoidSurface
from rubberfric_ros.core.friction.speed_shape import sliding_speed_shape
from rubberfric_ros.core.friction.viscoelastic import PayneFSLS
from rubberfric_ros.core.friction.wlf import WLF
from rubberfric_ros.core.tire.brush import (combined_slip_block, combined_slip_floats,
                                            ContactPatch, sensitivity, sensitivity_block)
from rubberfric_ros.core.tire.brush import slip_derivatives as brush_slip_derivatives
from rubberfric_ros.core.tire.hyperelastic import LopezPamies

__all__ = ['Status', 'EstimatorConfig', 'VelocitySample', 'SteeringSample', 'Wrench',
           'FrictionFields', 'CycleResult', 'TreadResult', 'PreparedPass', 'TireEstimator',
           'TreadProfile']

# Keep the slip angle inside the brush model's open domain (-pi/2, pi/2) when v_long = 0.
_MAX_SLIP_ANGLE = 0.5 * math.pi - 1e-9
# Transient slip restarts from the steady state after a gap in the cycles longer than this [s]
# (or any refused cycle): the relaxed state is not known across it.
_MAX_TRANSIENT_GAP = 0.5
# The fused friction level is kept inside the brush model's domain (the mu parameter's range).
_MU_RANGE = (0.01, 10.0)
# Passes of memory of the pooled noise correlation of the tread element (its residual
# moments are pooled with this exponential forgetting), and the pooled weight, in passes,
# from which the pooled value replaces each pass's own estimate.
_NOISE_MEMORY = 50.0
_NOISE_MIN_PASSES = 5.0
# Cycles whose body acceleration is kept for the load measurement of a pass (the pass stamp is
# within a cycle or two of the latest cycle; 64 cycles are 0.13 s at 500 Hz).
_ACCELERATION_HISTORY = 64
_NO_ACCELERATION = (0.0, 0.0)
# Inputs of the load filter and of the friction filter: changing one restarts that filter.
_LOAD_INPUTS = ('load_source', 'load_time_constant', 'load_acceleration_window',
                'contact_length_std', 'load_model_error', 'load_calibration_error',
                'vertical_stiffness', 'unloaded_radius',
                'load_gate', 'load_reinit_count', 'normal_load', 'load_law_exponent',
                'load_transfer_x', 'load_transfer_y', 'load_law_exponent_std',
                'load_law_tire_std')
_OFFSET_INPUTS = ('velocity_bias_std', 'velocity_bias_walk')
_FORCE_ERROR_INPUTS = ('force_model_error', 'force_model_error_passes',
                       'force_model_error_memory', 'force_model_error_source',
                       'relaxation_length', 'relaxation_length_std')
# The measured floor's force rate (measured_rate, I16): the model force's backward difference
# over this window [s], of the order of the relaxation's time constant sigma / V (20-50 ms at
# 10-20 m/s), which resolves a brake's release and averages the cycles' noise; no rate across
# a gap longer than _RATE_GAP [s] (a restart).
_RATE_WINDOW = 0.05
_RATE_GAP = 0.5
# The prior of the relaxation length's relative error, when relaxation_length_std is 0: the
# third a nominal value is known to (0.15 m of 0.45 m, relaxation_length_std's advice) [-].
_LAG_PRIOR_SHARE = 1.0 / 3.0
_GAIN_INPUTS = ('tread_gain', 'tread_gain_std', 'tread_gain_walk', 'effective_radius',
                'effective_radius_std', 'effective_radius_walk', 'effective_radius_deflection',
                'effective_radius_deflection_std', 'normal_load', 'vertical_stiffness')
_RELAXATION_INPUTS = ('relaxation_length', 'relaxation_length_std', 'relaxation_length_walk')
_TILT_INPUTS = ('pressure_tilt', 'pressure_tilt_speed', 'pressure_tilt_std',
                'pressure_tilt_speed_std', 'pressure_tilt_walk', 'pressure_exponent',
                'pressure_edge', 'pressure_edge_std')
# The relaxation length's learning (I14): what the lateral slip of a cycle is not known better
# than beyond what the states of the filter take up [rad] (the velocity sensor's noise, some
# mm/s at 10-30 m/s, averaged over the lag), plus a share of the slip (a leading edge that
# slides where the pressure rises slowly, the first-order form of the carcass's lag) [-].
_RELAX_SLIP_NOISE = 5e-4
_RELAX_SLIP_SHARE = 0.03
# The prior standard deviations of the sensor's remaining gain error [-] (a piezo element's
# sensitivity, calibrated to some per cent, after the learned gain of I13) and of the slip-angle
# offset [rad] (a lateral velocity or yaw-rate bias), with their random walks [1/sqrt(s)].
_RELAX_GAIN_STD = 0.05
_RELAX_GAIN_WALK = 0.002
_RELAX_OFFSET_STD = 0.002
_RELAX_OFFSET_WALK = 2e-4
# A pass updates the relaxation length only when it alone would take this share off its prior
# variance (the slip changed enough over the lag to tell it); otherwise gain and offset only.
_RELAX_EXCITATION = 0.1
# The recurrence of a pass starts this many lags before the pass (its start is forgotten to
# exp(-8)); the cycles kept for it (about 4 s at 1 kHz).
_RELAX_WINDOW = 8.0
_RELAX_HISTORY = 4096
# The learned relaxation length stays within these [m], and its carcass part (sigma - l/3,
# the lag of the adhesion zone's slope) above the lower one.
_RELAX_BOUNDS = (0.01, 10.0)
# The rolling radius is learned from passes near free rolling only: up to this slip [-] the
# adhesion zone covers most of the patch and its slope is the slip.
_RADIUS_MAX_SLIP = 0.05
# The learned gain stays within the tread_gain parameter's range [-], the learned radius within
# this share of effective_radius [-] (a tire's rolling radius moves by some per cent with load
# and wear; more is a wrong input, such as a wheel speed of another wheel).
_GAIN_BOUNDS = (0.5, 2.0)
_RADIUS_RANGE = 0.1
# Random walk of the rolling radius's share of the deflection [1/sqrt(s)]: tread wear and the
# inflation pressure change it over hours, a payload not at all (it moves the load, not eta).
_RADIUS_SHARE_WALK = 0.002
# The learned share stays within these [-]: a tire's rolling radius falls with load (it does not
# rise), and by less than the deflection itself (it lies between the unloaded and the loaded
# radius). A learned share driven outside them is another error taken for the radius's (a tread
# sensor's gain fault, whose slip grows with the braking that loads the tire).
_RADIUS_SHARE_BOUNDS = (0.0, 1.0)
# What a pass's kinematic slip angle is not known better than, beyond its velocity: the
# carcass's relaxation lag, the sensor's velocity noise and its offset's error [rad], plus a
# share of the slip (transients, a pressure that lets the leading edge slide) [-].
_GAIN_SLIP_NOISE = 0.002
_GAIN_SLIP_SHARE = 0.1
# Passes whose kinematic slip angle is smaller than this [rad] say little about the gain and
# much about what the slope's noise model misses: not used.
_GAIN_MIN_SLIP = 0.003
# A pass updates the velocity offset only with a cycle at most this old [s] (its model force),
# and the Jacobian is taken by central differences of this velocity step [m/s].
_OFFSET_MAX_AGE = 0.02
_OFFSET_STEP = 0.005
# Random walk of the shared relative bias of the passes' friction [1/sqrt(s)]: a tread that
# warms up changes its modulus by some per cent over minutes.
_BIAS_WALK = 0.002
# Random walk of the fall of the sliding friction with sliding speed, relative to the level
# [1/sqrt(s)]: slow (a tread warming up, a road getting wet), about 0.1 of f in 100 s.
_FALL_WALK = 0.01
# The share of the fall between zero and the passes' sliding speeds by which carrying their
# friction to zero sliding speed may be off when the true fall has another form than the
# basis: the generic basis fitted over 0.05 m/s to 0.3, 1 or 3 m/s to Stribeck (exponents 1/2
# and 2), exponential, tanh, logarithmic and rational falls with characteristic speeds of
# 1.5-15 m/s misses mu_s by up to 0.9 of its fitted fall at the passes' mean basis
# (test/test_fall.py): the extrapolation knows mu_s to about that fall.
_FALL_FORM_ERROR = 1.0
_FRICTION_INPUTS = ('mu_source', 'mu', 'mu_adhesion', 'sliding_friction', 'mu_prior_std',
                    'mu_random_walk', 'mu_model_error', 'mu_gate', 'mu_reinit_count',
                    'mu_fall_shape', 'mu_fall', 'mu_fall_std', 'mu_fall_speed')

_DEFAULTS = {spec.name: spec.default for spec in PARAMETERS}
# Inputs of the friction table: changing one of these rebuilds it, nothing else does.
_TABLE_INPUTS = ('payne_E0', 'payne_E1', 'payne_tau', 'payne_alpha', 'payne_c', 'payne_m',
                 'surface_wavelength', 'surface_amplitude', 'strain_amplitude', 'normal_stress',
                 'temperature', 'flash_heating', 'sliding_distance', 'contact_length',
                 'thermal_conductivity', 'thermal_density', 'thermal_heat_capacity', 'wlf_c1',
                 'wlf_c2', 'wlf_reference_temperature')


class Status(enum.IntEnum):
    """Cycle status; values equal FrictionEstimate's STATUS_ constants."""

    OK = 0
    LOW_SPEED = 1
    STALE_INPUT = 2
    INVALID_INPUT = 3
    LOW_EXCITATION = 4


@dataclass(frozen=True)
class EstimatorConfig:
    """
    Every estimator parameter (SI units); defaults and ranges from :data:`params.PARAMETERS`.

    Attribute names are the ROS names with dots replaced by underscores. Build from ROS-style
    names with :meth:`from_parameters`; check with :meth:`validate`.
    """

    wheel_joint: str = _DEFAULTS['wheel_joint']
    steering_joint: str = _DEFAULTS['steering_joint']
    tire_frame: str = _DEFAULTS['tire_frame']
    input_qos: str = _DEFAULTS['input_qos']
    max_input_age: float = _DEFAULTS['max_input_age']
    min_speed: float = _DEFAULTS['min_speed']
    diagnostics_period: float = _DEFAULTS['diagnostics_period']
    sync_wait: float = _DEFAULTS['sync_wait']
    wheel_x: float = _DEFAULTS['wheel_x']
    wheel_y: float = _DEFAULTS['wheel_y']
    effective_radius: float = _DEFAULTS['effective_radius']
    normal_load: float = _DEFAULTS['normal_load']
    contact_length: float = _DEFAULTS['contact_length']
    contact_width: float = _DEFAULTS['contact_width']
    tread_thickness: float = _DEFAULTS['tread_thickness']
    camber: float = _DEFAULTS['camber']
    pressure_exponent: float = _DEFAULTS['pressure_exponent']
    pressure_tilt: float = _DEFAULTS['pressure_tilt']
    pressure_tilt_speed: float = _DEFAULTS['pressure_tilt_speed']
    pressure_tilt_std: float = _DEFAULTS['pressure_tilt_std']
    pressure_tilt_speed_std: float = _DEFAULTS['pressure_tilt_speed_std']
    pressure_tilt_walk: float = _DEFAULTS['pressure_tilt_walk']
    pressure_edge: float = _DEFAULTS['pressure_edge']
    pressure_edge_std: float = _DEFAULTS['pressure_edge_std']
    pressure_edge_anchor: float = _DEFAULTS['pressure_edge_anchor']
    relaxation_length: float = _DEFAULTS['relaxation_length']
    sliding_friction: str = _DEFAULTS['sliding_friction']
    mu: float = _DEFAULTS['mu']
    mu_adhesion: float = _DEFAULTS['mu_adhesion']
    load_source: str = _DEFAULTS['load_source']
    vertical_stiffness: float = _DEFAULTS['vertical_stiffness']
    unloaded_radius: float = _DEFAULTS['unloaded_radius']
    max_tread_age: float = _DEFAULTS['max_tread_age']
    load_time_constant: float = _DEFAULTS['load_time_constant']
    load_acceleration_window: float = _DEFAULTS['load_acceleration_window']
    contact_length_std: float = _DEFAULTS['contact_length_std']
    load_model_error: float = _DEFAULTS['load_model_error']
    load_calibration_error: float = _DEFAULTS['load_calibration_error']
    load_gate: float = _DEFAULTS['load_gate']
    load_reinit_count: int = _DEFAULTS['load_reinit_count']
    load_law_exponent: float = _DEFAULTS['load_law_exponent']
    load_transfer_x: float = _DEFAULTS['load_transfer_x']
    load_transfer_y: float = _DEFAULTS['load_transfer_y']
    load_law_exponent_std: float = _DEFAULTS['load_law_exponent_std']
    load_law_tire_std: float = _DEFAULTS['load_law_tire_std']
    mu_source: str = _DEFAULTS['mu_source']
    mu_prior_std: float = _DEFAULTS['mu_prior_std']
    mu_random_walk: float = _DEFAULTS['mu_random_walk']
    mu_model_error: float = _DEFAULTS['mu_model_error']
    mu_fall_shape: str = _DEFAULTS['mu_fall_shape']
    mu_fall: float = _DEFAULTS['mu_fall']
    mu_fall_std: float = _DEFAULTS['mu_fall_std']
    mu_fall_speed: float = _DEFAULTS['mu_fall_speed']
    mu_gate: float = _DEFAULTS['mu_gate']
    mu_reinit_count: int = _DEFAULTS['mu_reinit_count']
    velocity_bias_std: float = _DEFAULTS['velocity_bias_std']
    velocity_bias_walk: float = _DEFAULTS['velocity_bias_walk']
    tread_gain: float = _DEFAULTS['tread_gain']
    tread_gain_std: float = _DEFAULTS['tread_gain_std']
    tread_gain_walk: float = _DEFAULTS['tread_gain_walk']
    effective_radius_std: float = _DEFAULTS['effective_radius_std']
    effective_radius_walk: float = _DEFAULTS['effective_radius_walk']
    effective_radius_deflection: float = _DEFAULTS['effective_radius_deflection']
    effective_radius_deflection_std: float = _DEFAULTS['effective_radius_deflection_std']
    radius_source: str = _DEFAULTS['radius_source']
    slip_variance: str = _DEFAULTS['slip_variance']
    relaxation_length_std: float = _DEFAULTS['relaxation_length_std']
    relaxation_length_walk: float = _DEFAULTS['relaxation_length_walk']
    relaxation_source: str = _DEFAULTS['relaxation_source']
    force_model_error: float = _DEFAULTS['force_model_error']
    force_model_error_source: str = _DEFAULTS['force_model_error_source']
    force_model_error_passes: float = _DEFAULTS['force_model_error_passes']
    force_model_error_memory: float = _DEFAULTS['force_model_error_memory']
    lopez_pamies_mu1: float = _DEFAULTS['lopez_pamies.mu1']
    lopez_pamies_mu2: float = _DEFAULTS['lopez_pamies.mu2']
    lopez_pamies_alpha1: float = _DEFAULTS['lopez_pamies.alpha1']
    lopez_pamies_alpha2: float = _DEFAULTS['lopez_pamies.alpha2']
    payne_E0: float = _DEFAULTS['payne.E0']
    payne_E1: float = _DEFAULTS['payne.E1']
    payne_tau: float = _DEFAULTS['payne.tau']
    payne_alpha: float = _DEFAULTS['payne.alpha']
    payne_c: float = _DEFAULTS['payne.c']
    payne_m: float = _DEFAULTS['payne.m']
    surface_wavelength: float = _DEFAULTS['surface.wavelength']
    surface_amplitude: float = _DEFAULTS['surface.amplitude']
    strain_amplitude: float = _DEFAULTS['strain_amplitude']
    normal_stress: float = _DEFAULTS['normal_stress']
    temperature: float = _DEFAULTS['temperature']
    flash_heating: str = _DEFAULTS['flash_heating']
    sliding_distance: float = _DEFAULTS['sliding_distance']
    thermal_conductivity: float = _DEFAULTS['thermal.conductivity']
    thermal_density: float = _DEFAULTS['thermal.density']
    thermal_heat_capacity: float = _DEFAULTS['thermal.heat_capacity']
    wlf_c1: float = _DEFAULTS['wlf.c1']
    wlf_c2: float = _DEFAULTS['wlf.c2']
    wlf_reference_temperature: float = _DEFAULTS['wlf.reference_temperature']

    @classmethod
    def from_parameters(cls, values: dict) -> EstimatorConfig:
        """
        Return a config from ROS-style names (``'lopez_pamies.mu1'``); others keep defaults.

        Unknown names raise ValueError; integers given for float parameters are converted.
        Values are not range-checked here: call :meth:`validate`.
        """
        kwargs = {}
        for name, value in values.items():
            spec = PARAMETERS_BY_NAME.get(name)
            if spec is None:
                raise ValueError(f'unknown estimator parameter {name!r}')
            if spec.kind is float and isinstance(value, int) and not isinstance(value, bool):
                value = float(value)
            kwargs[spec.attribute] = value
        return cls(**kwargs)

    def to_parameters(self) -> dict:
        """Return every value keyed by its ROS parameter name."""
        return {spec.name: getattr(self, spec.attribute) for spec in PARAMETERS}

    def with_parameters(self, values: dict) -> EstimatorConfig:
        """Return a copy with some ROS-named values changed (not validated)."""
        merged = self.to_parameters()
        merged.update(values)
        return EstimatorConfig.from_parameters(merged)

    def validate(self) -> Optional[str]:
        """Return why this config cannot be used (None when it can)."""
        for spec in PARAMETERS:
            reason = check_value(spec, getattr(self, spec.attribute))
            if reason is not None:
                return reason
        try:
            self.material()
            self.viscoelastic()
            self.surface()
            self.thermal()
            self.wlf()
            self.patch()
        except ValueError as error:
            return str(error)
        if self.wlf_reference_temperature <= self.wlf_reference_temperature - self.wlf_c2 or \
                self.temperature <= self.wlf_reference_temperature - self.wlf_c2:
            return (f'temperature = {self.temperature:g} K must be above the WLF singular '
                    f'temperature T_ref - C2 = {self.wlf_reference_temperature - self.wlf_c2:g} K')
        return None

    def material(self) -> LopezPamies:
        """Return the Lopez-Pamies shear law of the tread (B1)."""
        return LopezPamies(self.lopez_pamies_mu1, self.lopez_pamies_mu2,
                           self.lopez_pamies_alpha1, self.lopez_pamies_alpha2)

    def viscoelastic(self) -> PayneFSLS:
        """Return the fractional SLS with the Payne amplitude law (D1, D2)."""
        return PayneFSLS(self.payne_E0, self.payne_E1, self.payne_tau, self.payne_alpha,
                         self.payne_c, self.payne_m)

    def surface(self) -> SinusoidSurface:
        """Return the sinusoidal road of the hysteresis friction, tag C2."""
        return SinusoidSurface(self.surface_wavelength, self.surface_amplitude)

    def thermal(self) -> ThermalProperties:
        """Return the rubber thermal constants (E2)."""
        return ThermalProperties(self.thermal_conductivity, self.thermal_density,
                                 self.thermal_heat_capacity)

    def wlf(self) -> WLF:
        """Return the WLF shift about the DMA reference temperature (E3)."""
        return WLF(self.wlf_c1, self.wlf_c2, self.wlf_reference_temperature)

    def patch(self, mu: Optional[float] = None, normal_load: Optional[float] = None,
              length: Optional[float] = None) -> ContactPatch:
        """
        Return the contact patch; its radius (camber only) is ``effective_radius``.

        ``normal_load`` [N] and ``length`` [m] default to ``normal_load`` and
        ``contact_length``; the pressure has ``pressure_exponent`` (I1).
        """
        return ContactPatch(self.normal_load if normal_load is None else normal_load,
                            self.mu if mu is None else mu, self.contact_width,
                            self.contact_length if length is None else length,
                            self.tread_thickness, self.effective_radius, self.pressure_exponent)

    def mu_prior(self) -> float:
        """Return the prior of the fused friction level: mu, or mu_adhesion (HK) [-]."""
        return self.mu if self.sliding_friction == 'constant' else self.mu_adhesion

    def fall_shape(self) -> FallShape:
        """
        Return the basis of the fall of the sliding friction with sliding speed (I12).

        None with ``sliding_friction = heinrich_kluppel`` (mu_H carries the speed dependence,
        I9) or ``mu_fall_shape = none``; the Heinrich-Klueppel basis is the configured
        compound's normalised curve (adhesion part ``mu_adhesion``, flash temperature as
        ``flash_heating``), normalised at the static speed.
        """
        if self.sliding_friction != 'constant' or self.mu_fall_shape == 'none':
            return FallShape.none()
        if self.mu_fall_shape == 'generic':
            return FallShape.generic(self.mu_fall_speed)
        flash = self.flash_heating != 'off'

        def shape_of(speeds):
            return sliding_speed_shape(
                self.viscoelastic(), self.surface(), speeds, self.strain_amplitude,
                self.normal_stress, STATIC_SPEED, self.mu_adhesion, self.temperature,
                self.wlf(), flash, self.thermal(), self.flash_distance(),
                self.flash_heating if flash else 'block').shape
        return FallShape.heinrich_kluppel(shape_of)

    def flash_distance(self) -> float:
        """Return the sliding distance d of block heating [m] (0 means the contact length)."""
        return self.sliding_distance if self.sliding_distance > 0.0 else self.contact_length

    def build_table(self) -> FrictionTable:
        """
        Return the friction table for this config.

        Strain amplitude and background temperature are single values per config, so the table
        spans only the sliding speed (two nodes a hair apart on the other axes, which the table
        needs); a change of either rebuilds it, in about 2 ms.
        """
        eps = self.strain_amplitude
        t0 = self.temperature
        flash = self.flash_heating != 'off'
        return FrictionTable.build(
            self.viscoelastic(), self.surface(), self.wlf(), self.thermal(), self.normal_stress,
            self.flash_distance(), amplitudes=[eps, eps * (1.0 + 1e-9)],
            temperatures=[t0, t0 + 1e-6], flash=flash,
            heating='block' if not flash else self.flash_heating)


@dataclass(frozen=True)
class VelocitySample:
    """
    Body velocity of base_link at ``stamp`` [s]: vx, vy [m/s], yaw_rate [rad/s].

    ``reason`` non-empty marks a message that could not be converted (kept as the latest sample
    so that cycles report INVALID_INPUT until a good one arrives). ``ax``, ``ay`` [m/s^2] are
    the body acceleration (dv_x/dt - r v_y, dv_y/dt + r v_x) over the recent samples, filled
    in by the channel (NaN: not known; the load-transfer term is then left out).
    ``extrapolation`` is set on a sample extrapolated (or held) to a cycle's stamp rather than
    measured or interpolated there: the covariance that adds, packed (vx vx, vy vy, r r
    [m^2/s^2, m^2/s^2, rad^2/s^2], vx vy, vx r, vy r; :mod:`.extrapolation`); None: none.
    ``horizon`` [s] how far past its last sample it was extrapolated (0.0: not), ``correlation``
    the correlations of the slope changes it was extrapolated with at lags 1 to 8 [-].
    """

    stamp: float
    vx: float
    vy: float
    yaw_rate: float
    reason: str = ''
    ax: float = math.nan
    ay: float = math.nan
    extrapolation: Optional[tuple] = None
    horizon: float = 0.0
    correlation: tuple = (1.0,) * _LAGS


@dataclass(frozen=True)
class SteeringSample:
    """
    Road-wheel angle [rad, + left] at ``stamp`` [s]; ``reason`` as in VelocitySample.

    ``extrapolation`` [rad^2] the variance an extrapolation to a cycle's stamp adds (0.0: none),
    ``horizon`` [s] how far past its last sample it was extrapolated (0.0: not), ``correlation``
    as in VelocitySample.
    """

    stamp: float
    angle: float
    reason: str = ''
    extrapolation: float = 0.0
    horizon: float = 0.0
    correlation: tuple = (1.0,) * _LAGS


@dataclass(frozen=True)
class Wrench:
    """Force [N] and moment [N m] in the tire frame (x heading, y left, z up)."""

    fx: float
    fy: float
    fz: float
    mz: float


@dataclass(frozen=True)
class FrictionFields:
    """The FrictionEstimate fields (same names as the message, without header and status)."""

    slip_ratio: float
    slip_angle: float
    normal_load: float
    adhesion_fraction: float
    mu_utilized: float
    mu_peak: float
    mu_hysteresis: float
    sliding_velocity: float
    strain_amplitude: float
    flash_temperature: float
    mu_tread: float
    mu_tread_variance: float
    mu_estimate: float = math.nan
    mu_estimate_variance: float = math.nan
    normal_load_variance: float = math.nan
    force_x_std: float = math.nan
    force_y_std: float = math.nan
    torque_z_std: float = math.nan
    force_x_variance: float = math.nan
    force_y_variance: float = math.nan
    torque_z_variance: float = math.nan
    slip_ratio_corrected: float = math.nan
    slip_angle_corrected: float = math.nan


FRICTION_FIELD_NAMES = tuple(f.name for f in fields(FrictionFields))
_new = object.__new__


def _built(cls, names: tuple, values) -> object:
    """
    Return the frozen dataclass ``cls`` with ``names`` set to ``values``, bypassing __init__.

    A frozen __init__ sets each field through object.__setattr__ (about 0.15 us a field, some
    3 us of every 1 kHz cycle for its results); filling the instance dict at once gives the
    same object, equal and hashed alike. Only for classes without __post_init__.
    """
    obj = _new(cls)
    obj.__dict__.update(zip(names, values))
    return obj


def _relaxation_step(state: Optional[tuple], stamp: float, speed: float, slip_ratio: float,
                     slip_angle: float, sigma: float, velocity: tuple = (0.0, 0.0),
                     steering: tuple = (0.0, 0.0)) -> tuple:
    """
    Return the transient-slip state after one cycle (I3).

    (stamp, relaxed ratio, relaxed angle, velocity memory, steering memory): ``state`` the
    previous one (None: none); ``speed`` [m/s] the wheel-centre speed, ``sigma`` [m] the
    relaxation length. Restarts at the steady state after a gap. ``velocity`` and ``steering``
    are (horizon [s], stamp of the sample extrapolated from [s]) of this cycle's inputs (horizon
    0: not extrapolated); their memories (:func:`_memory_step`) say how much of each
    interval's extrapolation the relaxed slip holds.
    """
    if state is None or not 0.0 < stamp - state[0] <= _MAX_TRANSIENT_GAP:
        # The steady state: the relaxed slip is this cycle's (k = 1).
        return (stamp, slip_ratio, slip_angle, _memory_step(None, 1.0, *velocity),
                _memory_step(None, 1.0, *steering))
    # Exact update of sigma ds'/dt + |V| s' = |V| s for s held over the step.
    k = -math.expm1(-speed * (stamp - state[0]) / sigma)
    return (stamp, state[1] + (slip_ratio - state[1]) * k,
            state[2] + (slip_angle - state[2]) * k, _memory_step(state[3], k, *velocity),
            _memory_step(state[4], k, *steering))


def _force_rate(kept: deque, stamp: float, fx: float, fy: float, fz: float,
                lag: float) -> tuple:
    """
    Return the force the relaxation holds back over the load (x, y) [-] at an OK cycle.

    ``lag`` [s] the relaxation's time constant sigma / V: ``lag dF/dt / Fz``, about
    ``(F(s) - F(s')) / Fz`` of the kinematic slip s and the relaxed s' (measured_rate, I16).
    ``kept`` holds (stamp, fx, fy, x, y) of the latest OK cycles; dF/dt is the backward
    difference to the latest of them at least _RATE_WINDOW before (the oldest if none is): 0 at
    the first cycle and after a gap or a restart.
    """
    if kept and not 0.0 < stamp - kept[-1][0] <= _RATE_GAP:
        kept.clear()
    while len(kept) > 1 and stamp - kept[1][0] >= _RATE_WINDOW:
        kept.popleft()
    rates = (0.0, 0.0)
    if kept:
        dt = stamp - kept[0][0]
        scale = lag / (dt * fz)
        rates = ((fx - kept[0][1]) * scale, (fy - kept[0][2]) * scale)
    kept.append((stamp, fx, fy) + rates)
    return rates


def _memory_step(memory: Optional[tuple], k: float, horizon: float, base: float) -> tuple:
    """
    Return (base, A_0, ..., A_L): the relaxed weights of the last intervals' slope changes.

    An input extrapolated h past its sample at ``base`` [s] is h q off the interpolated one (q
    that interval's slope change): the relaxed slip, ``s' += (s - s') k``, holds
    sum_i A_i q_i over the current interval (A_0) and the L = :data:`_LAGS` before it. A new
    ``base`` starts a new interval; older ones join A_L, as if they had its slope change (exact
    for a manoeuvre, a slight excess for noise, whose slope changes more than two apart are
    uncorrelated). None while nothing was extrapolated (the interpolated cycles' path).
    """
    if memory is None:
        if horizon == 0.0:
            return None
        memory = (base,) + _NO_WEIGHTS
    weights = memory[1:]
    if base != memory[0]:
        weights = (0.0,) + weights[:-2] + (weights[-2] + weights[-1],)
    older = tuple(a - a * k for a in weights[1:])
    current = weights[0] + (horizon - weights[0]) * k
    if horizon == 0.0 and abs(current) + sum(abs(a) for a in older) < _FORGOTTEN:
        return None
    return (base, current) + older


_NO_WEIGHTS = (0.0,) * (_LAGS + 1)
# Relaxed horizons [s] below which the memory of an extrapolation is dropped: a variance of
# 1e-18 s^2 times the slope changes' (of order 1 m^2/s^4), nothing a float of a force holds.
_FORGOTTEN = 1e-9


def _relaxed_weight(ops, memory, correlation):
    """
    Return sum_ij A_i A_j rho_|i-j| [s^2]: the relaxed slip's share of E[q q^T].

    ``memory`` (A_0, ..., A_L) of :func:`_memory_step`, ``correlation`` (rho_1, ..., rho_L) of
    the slope changes at lags 1 to L (:meth:`~.extrapolation.SlopeMoments.correlations`): the
    variance of sum_i A_i q_i. Floats or a block's arrays; at least 0 (the measured
    correlations need not make a positive definite matrix).
    """
    weight = 0.0
    for i, a in enumerate(memory):
        weight = weight + a * a
        for lag, b in enumerate(memory[i + 1:]):
            weight = weight + 2.0 * correlation[lag] * a * b
    return ops.maximum(weight, 0.0)


def _rate(covariance, horizon: float, correlation) -> Optional[tuple]:
    """
    Return (covariance / h^2, correlation) of an extrapolated sample, or None if it is none.

    ``covariance`` the packed entries of the sample's extrapolation (None or all 0: none),
    ``horizon`` h [s].
    """
    if covariance is None or not horizon > 0.0:
        return None
    h2 = horizon * horizon
    return tuple(v / h2 for v in covariance), correlation


@dataclass(frozen=True)
class CycleResult:
    """
    Outcome of one wheel-speed cycle.

    ``wrench`` is the model's contact wrench, None unless ``status`` is OK; ``friction`` always
    filled; ``reason`` says why for any status but OK, and for an OK cycle notes that the
    normal load is the ``normal_load`` parameter's fallback; ``table_clamped`` is True when
    the sliding speed lay outside the friction table's speed axis; ``load_fallback`` is True
    when ``load_source = contact_length`` but Fz came from ``normal_load`` (no valid tread
    pass yet, or the last one older than ``max_tread_age``).
    """

    stamp: float
    status: Status
    wrench: Optional[Wrench]
    friction: FrictionFields
    reason: str = ''
    table_clamped: bool = False
    load_fallback: bool = False
    covariance: Optional[WrenchCovariance] = None


_CYCLE_FIELD_NAMES = tuple(f.name for f in fields(CycleResult))
_WRENCH_FIELD_NAMES = tuple(f.name for f in fields(Wrench))
_COVARIANCE_FIELD_NAMES = tuple(f.name for f in fields(WrenchCovariance))
_SENSITIVITY_VALUES = attrgetter('fx_mu', 'fy_mu', 'mz_mu', 'fx_fz', 'fy_fz', 'mz_fz')
# The wrench covariance entries an extrapolated input adds to (no Fz: the load does not move
# with the velocity), in the order of covariance.extrapolation_covariance, and their places
# among WrenchCovariance's fields.
_EXTRAPOLATED_ENTRIES = ('fx_fx', 'fy_fy', 'mz_mz', 'fx_fy', 'fx_mz', 'fy_mz')
_EXTRAPOLATED_INDICES = tuple(_COVARIANCE_FIELD_NAMES.index(n) for n in _EXTRAPOLATED_ENTRIES)
_COVARIANCE_VALUES = attrgetter(*_COVARIANCE_FIELD_NAMES)
_NO_VELOCITY_COVARIANCE = (0.0,) * 6


@dataclass(frozen=True)
class TreadResult:
    """
    Outcome of one tread-deformation profile.

    ``wrench`` is the tread wrench (None when the profile is invalid; Fz is the load the
    inversion used); ``friction`` the model fields of the latest cycle with ``mu_tread`` and
    ``mu_tread_variance`` of this profile (NaN unless ``status`` is OK), ``normal_load`` and
    ``normal_load_variance`` of the load the pass was inverted with, and the fused level at the
    pass stamp before this pass; ``profile`` the detailed inversion; ``mu_update``
    what the friction filter did with the pass (``accepted``, ``rejected``,
    ``reinitialised``; empty when the pass gave no friction or ``mu_source = parameter``);
    ``measured_load`` [N] the load this pass's contact length gives (NaN when not measured).
    """

    stamp: float
    status: Status
    wrench: Optional[Wrench]
    friction: FrictionFields
    reason: str
    profile: ProfileResult
    mu_update: str = ''
    measured_load: float = math.nan


@dataclass(frozen=True)
class PreparedPass:
    """
    A tread pass inverted but not yet applied to the filters (:meth:`TireEstimator.apply_pass`).

    ``result`` the pass's outcome, ``measured_variance`` [N^2] the variance of its measured
    load (NaN when it measured none), ``load`` [N] the load it was inverted with,
    ``pressure_variance`` [-] the relative variance of the pressure scale p0 ~ Fz / l it was
    inverted with (of this pass's own contact length, or of the filter's load),
    ``calibrated_load`` [N] the load of its contact length through the calibrated chord before
    the learned load-law slope (NaN when it measured none), ``slopes`` the adhesion zone's
    reported deformation slopes (s_x, s_y, their variances) before the gain is taken out
    (None: not measured), ``lateral`` whether the sensor reported a lateral axis,
    ``adhesion_centre`` [m] the mean position of the samples the slopes are fitted to (NaN:
    not measured; I14).
    """

    result: TreadResult
    measured_variance: float
    load: float
    pressure_variance: float = 0.0
    calibrated_load: float = math.nan
    slopes: Optional[tuple] = None
    lateral: bool = False
    adhesion_centre: float = math.nan
    # (rolling speed [m/s], the tilt k the pass was inverted with and its variance, the
    # sliding zone's TiltMoments or None, the strain noise variance [-]; I15)
    tilt: tuple = (math.nan, 0.0, math.nan, None, 0.0)


class TireEstimator:
    """
    The estimator of one tire: configure, then call :meth:`cycle` and :meth:`tread`.

    Configuration changes are staged (:meth:`stage`) and take effect at the start of the next
    cycle or tread call; the friction table is rebuilt only when one of its inputs changed, the
    load or friction filter restarts only when one of its own parameters changed.
    """

    def __init__(self, config: Optional[EstimatorConfig] = None) -> None:
        """Create the estimator; raise ValueError when ``config`` is invalid."""
        config = EstimatorConfig() if config is None else config
        reason = config.validate()
        if reason is not None:
            raise ValueError(reason)
        self._pending: Optional[tuple[EstimatorConfig, FrictionTable]] = None
        self.table_builds = 0
        # What the load filter's gate did with each pass that measured a load (diagnostics).
        self.load_updates: Counter = Counter()
        # Called as observer(kind, stamp [s], innovation, its variance, gated) after every
        # update of the load ('load' [N], [N^2]) or friction-level ('level') filter: the
        # consistency checks (normalised innovation squared) of whoever attaches one.
        self.innovation_observer = None
        self._config = None
        self._apply(config, config.build_table())
        self.table_builds = 1
        self._mu_tread = math.nan
        self._mu_tread_variance = math.nan
        self._last: Optional[FrictionFields] = None
        self._noise: Optional[CorrelationMoments] = None
        self._noise_weight = 0.0
        # Called with each applied pass's LoadMeasurement (a vehicle's load law listens).
        self.load_listener = None

    @property
    def config(self) -> EstimatorConfig:
        """Return the config in effect (a staged one applies at the next call)."""
        return self._config

    @property
    def staged(self) -> bool:
        """Return whether a staged config waits to apply at the next call."""
        return self._pending is not None

    def stage(self, config: EstimatorConfig) -> Optional[str]:
        """
        Validate ``config`` and stage it for the next cycle; return the reason if refused.

        A friction table is built here when its inputs changed, so a config whose table cannot
        be computed is refused before anything changes.
        """
        reason = config.validate()
        if reason is not None:
            return reason
        base = self._pending[0] if self._pending is not None else self._config
        table = self._pending[1] if self._pending is not None else self._table
        if any(getattr(config, name) != getattr(base, name) for name in _TABLE_INPUTS):
            try:
                table = config.build_table()
            except (ValueError, RuntimeError) as error:
                return f'friction table cannot be built: {error}'
            self.table_builds += 1
        self._pending = (config, table)
        return None

    def _apply(self, config: EstimatorConfig, table: FrictionTable) -> None:
        old = self._config
        self._config = config
        self._table = table
        self._max_table_speed = float(table.speeds[-1])
        self._material = config.material()
        self._patch = config.patch()
        self._needs_steering = config.steering_joint != ''
        if old is None or any(getattr(config, n) != getattr(old, n) for n in _LOAD_INPUTS):
            self._load = LoadFilter(config.load_time_constant, config.load_model_error,
                                    config.load_gate, config.load_reinit_count,
                                    (config.load_transfer_x, config.load_transfer_y),
                                    config.load_calibration_error)
            self._accelerations = deque(maxlen=_ACCELERATION_HISTORY)
            # The load law's slope: the prior here; a vehicle's load law learns it.
            self.law_schedule = LawSchedule(config.load_law_exponent_std ** 2
                                            + config.load_law_tire_std ** 2,
                                            config.load_law_exponent)
        # A Heinrich-Klueppel basis is the compound's curve: the table's inputs shape it too.
        friction_inputs = _FRICTION_INPUTS + _TABLE_INPUTS + ('mu_adhesion',) \
            if 'heinrich_kluppel' in (config.mu_fall_shape, getattr(old, 'mu_fall_shape', '')) \
            else _FRICTION_INPUTS
        if old is None or any(getattr(config, n) != getattr(old, n) for n in friction_inputs):
            # The pressure model's error is a bias the passes share: a consider state of the
            # filter; the fall with sliding speed is a state of its own (I12).
            self._fall_shape = shape = config.fall_shape()
            self._friction = FallingLevelFilter(
                config.mu_prior(), config.mu_prior_std ** 2, config.mu_random_walk ** 2,
                config.mu_model_error, _BIAS_WALK, config.mu_gate, config.mu_reinit_count,
                shape.prior_fall + config.mu_fall if shape.active else 0.0,
                config.mu_fall_std if shape.active else 0.0, _FALL_WALK, _FALL_FORM_ERROR)
        if old is None or any(getattr(config, n) != getattr(old, n) for n in _OFFSET_INPUTS):
            self._offset = OffsetFilter(config.velocity_bias_std, config.velocity_bias_walk)
            self._cycle_inputs = deque(maxlen=_ACCELERATION_HISTORY)
        if old is None or any(getattr(config, n) != getattr(old, n) for n in _FORCE_ERROR_INPUTS):
            self._force_error = ForceError(
                config.force_model_error, config.force_model_error_passes,
                config.force_model_error_memory,
                config.force_model_error if config.force_model_error_source == 'measured_rate'
                else 0.0, (config.relaxation_length_std / config.relaxation_length
                           if config.relaxation_length_std > 0.0 and config.relaxation_length > 0
                           else _LAG_PRIOR_SHARE) ** 2)
            # (stamp, fx, fy, rate x, rate y) of the latest OK cycles (measured_rate only).
            self._force_rates = deque(maxlen=2 * _ACCELERATION_HISTORY)
        self._measured_floor = config.force_model_error_source != 'parameter'
        self._rate_floor = config.force_model_error_source == 'measured_rate'
        if old is None or any(getattr(config, n) != getattr(old, n) for n in _GAIN_INPUTS):
            self._gain = GainFilter(config.tread_gain, config.tread_gain_std,
                                    config.tread_gain_walk, bounds=_GAIN_BOUNDS)
            radius = config.effective_radius
            self._radius = RadiusFilter(radius, config.effective_radius_std,
                                        config.effective_radius_walk,
                                        config.effective_radius_deflection,
                                        config.effective_radius_deflection_std,
                                        _RADIUS_SHARE_WALK, config.normal_load,
                                        config.vertical_stiffness,
                                        bounds=(radius * (1.0 - _RADIUS_RANGE),
                                                radius * (1.0 + _RADIUS_RANGE)),
                                        share_bounds=_RADIUS_SHARE_BOUNDS)
            self.gain_updates: Counter = Counter()
            self.radius_updates: Counter = Counter()
        if old is None or any(getattr(config, n) != getattr(old, n)
                              for n in _RELAXATION_INPUTS):
            # Learned only from a nominal value: the recurrence needs a lag to start from.
            std = config.relaxation_length_std if config.relaxation_length > 0.0 else 0.0
            self._relaxation = RelaxationFilter(
                config.relaxation_length, std, config.relaxation_length_walk, _RELAX_GAIN_STD,
                _RELAX_OFFSET_STD, _RELAX_GAIN_WALK, _RELAX_OFFSET_WALK, bounds=_RELAX_BOUNDS)
            self._slip_history = deque(maxlen=_RELAX_HISTORY)
            self.relaxation_updates: Counter = Counter()
        if old is None or config.relaxation_length != old.relaxation_length \
                or config.relaxation_source != old.relaxation_source:
            self._transient = None
            # The last extrapolation's slope-change covariance per second squared and its
            # correlations, per input (velocity, steering): what the relaxed slip's memory of
            # it is weighed with, on the cycles after it too (None: none yet).
            self._rates = (None, None)
        self._learned_lag = config.relaxation_source == 'learned' and self._relaxation.enabled
        if old is None or any(getattr(config, n) != getattr(old, n) for n in _TILT_INPUTS):
            # The pressure's lean (I15): learned only with a prior width for k0; with the sine
            # family's edge exponent learned too, one filter of (q, k0, k1).
            speed_std = config.pressure_tilt_speed_std if config.pressure_tilt_std > 0.0 \
                else 0.0
            if config.pressure_edge > 0.0 and config.pressure_edge_std > 0.0:
                self._tilt = ShapeFilter((self._edge_prior(config), config.pressure_tilt,
                                          config.pressure_tilt_speed),
                                         (config.pressure_edge_std, config.pressure_tilt_std,
                                          speed_std), config.pressure_tilt_walk)
            else:
                self._tilt = TiltFilter((config.pressure_tilt, config.pressure_tilt_speed),
                                        (config.pressure_tilt_std, speed_std),
                                        config.pressure_tilt_walk)
            self.tilt_updates: Counter = Counter()
        self._learned_radius = config.radius_source == 'learned' and self._radius.enabled
        self._slip_variance = config.slip_variance == 'measured'

    def _apply_pending(self) -> None:
        if self._pending is not None:
            self._apply(*self._pending)
            self._pending = None

    def reset(self) -> None:
        """Return the load and friction filters to their priors and restart transient slip."""
        self._apply_pending()
        self._load.reset()
        self.law_schedule.reset()
        self._friction.reset()
        self._offset.reset()
        self._force_error.reset()
        self._force_rates.clear()
        self._gain.reset()
        self._radius.reset()
        self._relaxation.reset()
        self._tilt.reset()
        self._slip_history.clear()
        self._cycle_inputs.clear()
        self._transient = None
        self._accelerations.clear()

    def _fields(self, **values: float) -> FrictionFields:
        c = self._config
        base = {name: math.nan for name in FRICTION_FIELD_NAMES}
        base.update(normal_load=c.normal_load, strain_amplitude=c.strain_amplitude,
                    mu_tread=self._mu_tread, mu_tread_variance=self._mu_tread_variance)
        if c.mu_source == 'parameter':
            base['mu_estimate'] = c.mu_prior()
            if c.sliding_friction == 'constant':
                base['mu_peak'] = c.mu
        base.update(values)
        return FrictionFields(**base)

    def _refuse(self, stamp: float, status: Status, reason: str) -> CycleResult:
        if math.isfinite(stamp):
            # The load and level the filters hold at the stamp do not depend on the refused
            # input: a consumer keeps seeing the estimate, not a jump to the parameter.
            fz, fz_variance, _, _ = self.load_at(stamp)
            level, level_variance = self.friction_at(stamp)
            fields_ = self._fields(normal_load=fz, normal_load_variance=fz_variance,
                                   mu_estimate=level, mu_estimate_variance=level_variance)
        else:
            fields_ = self._fields()
        # A tread pass reports the model fields of the latest cycle: after a refused cycle
        # those are unknown (NaN), not the values of the last cycle that computed.
        self._last = fields_
        self._transient = None
        return CycleResult(stamp, status, None, fields_, reason)

    def invalid(self, stamp: float, reason: str) -> CycleResult:
        """Return the INVALID_INPUT result of a wheel-speed message that could not be read."""
        self._apply_pending()
        return self._refuse(float(stamp), Status.INVALID_INPUT, reason)

    def _check_input(self, name: str, sample: Optional[VelocitySample | SteeringSample],
                     stamp: float) -> Optional[tuple[Status, str]]:
        if sample is None:
            return Status.STALE_INPUT, f'no {name} received'
        age = stamp - sample.stamp
        if age > self._config.max_input_age:
            return Status.STALE_INPUT, f'{name} is {age:.3f} s old'
        # Symmetric window: a sample further ahead than max_input_age belongs to a later cycle.
        if age < -self._config.max_input_age:
            return Status.STALE_INPUT, f'{name} is {-age:.3f} s ahead of the wheel speed'
        if sample.reason:
            return Status.INVALID_INPUT, sample.reason
        return None

    def load_state(self):
        """Return the load filter's latest :class:`~.filters.LoadState` (None: no pass yet)."""
        self._apply_pending()
        return self._load.state

    def friction_bias(self) -> tuple[float, float]:
        """Return the relative bias b of the friction passes and its variance (NaN: none)."""
        # The bias is a consider parameter (not learned): nothing to report.
        return math.nan, math.nan

    def friction_fall(self, stamp: float = math.inf) -> tuple[float, float, float, float]:
        """
        Return the learned (static level mu_s, its variance, fall f, its variance) at ``stamp``.

        NaN where nothing is learned (``mu_source = parameter``, no pass yet; the fall also
        without a fall basis, I12). ``f`` is the share of mu_s the basis's fall takes:
        ``mu(v) = mu_s (1 - f h(v))``.
        """
        self._apply_pending()
        if self._config.mu_source == 'parameter' or self._friction.state.updates == 0:
            return math.nan, math.nan, math.nan, math.nan
        stamp = min(stamp, self._friction.state.stamp) if math.isinf(stamp) else stamp
        level, variance = self._friction.at(stamp)
        if not (self._fall_shape.active and level > 0.0):
            return level, variance, math.nan, math.nan
        d, d_variance = self._friction.fall_at(stamp)
        # f = d / mu_s to first order; the level's own share of the variance is small.
        return level, variance, d / level, d_variance / (level * level)

    def friction_at_speed(self, stamp: float, speeds) -> tuple:
        """
        Return (level, its variance, sliding friction, its variance) at sliding ``speeds``.

        The level is the static friction mu_s (``friction_at``); the sliding friction the one
        the brush model saturates at with ``sliding_friction = constant``, ``mu_s - d h(v)`` of
        the friction filter at ``stamp`` (I12), without a fall basis the level itself, both
        kept in the level's range; ``mu`` (variances NaN) for ``mu_source = parameter``.
        ``speeds`` [m/s] a float or an array (the sliding friction alike): the one function the
        per-cycle path calls.
        """
        c = self._config
        if c.mu_source == 'parameter':
            return c.mu_prior(), math.nan, c.mu_prior(), math.nan
        level, variance, mu, mu_variance = self._friction.sliding_at(
            stamp, self._fall_shape.basis(speeds))
        level = min(max(level, _MU_RANGE[0]), _MU_RANGE[1])
        if isinstance(mu, float):
            return level, variance, min(max(mu, _MU_RANGE[0]), _MU_RANGE[1]), mu_variance
        return level, variance, np.clip(mu, *_MU_RANGE), mu_variance

    def tread_gain(self, stamp: float = math.inf) -> tuple[float, float]:
        """
        Return the tread sensor's gain G [-] the passes are divided by, and its variance.

        The variance is NaN when G is not learned (``tread_gain_std`` 0: the parameter).
        """
        self._apply_pending()
        gain, variance = self._gain.at(stamp)
        return gain, variance if self._gain.enabled else math.nan

    def rolling_radius(self, stamp: float = math.inf,
                       load: Optional[float] = None) -> tuple[float, float]:
        """
        Return the learned rolling radius R_e [m] and its variance (NaN: not learned).

        At ``load`` [N] (default ``normal_load``: the radius at the reference load, what a
        saved calibration keeps).
        """
        self._apply_pending()
        load = self._config.normal_load if load is None else load
        radius, variance = self._radius.radius_at(stamp, load)
        return radius, variance if self._radius.enabled else math.nan

    def rolling_radius_share(self, stamp: float = math.inf) -> tuple[float, float]:
        """
        Return eta [-], the share of the deflection the rolling radius loses, and its variance.

        NaN variance: not learned (``effective_radius_deflection_std`` 0 or the radius not
        learned).
        """
        self._apply_pending()
        (_, share), (_, _, variance) = self._radius.at(stamp)
        learned = self._radius.enabled and self._radius.prior_variance[1] > 0.0
        return share, variance if learned else math.nan

    def _cycle_radius(self, stamp: float, load: float) -> tuple[float, float]:
        """
        Return the rolling radius the cycles' model slip uses [m] and its variance [m^2].

        ``effective_radius`` (variance 0: what a parameter's error is is not measured) with
        ``radius_source = parameter``, the learned R_e at the cycle's ``load`` [N] with
        ``learned``.
        """
        if not self._learned_radius:
            return self._config.effective_radius, 0.0
        return self._radius.radius_at(stamp, load)

    def relaxation_length(self, stamp: float = math.inf) -> tuple[float, float]:
        """Return the learned relaxation length [m] and its variance (NaN: not learned, I14)."""
        self._apply_pending()
        sigma, variance = self._relaxation.at(stamp)
        return sigma, variance if self._relaxation.enabled else math.nan

    def pressure_tilt(self, stamp: float = math.inf) -> tuple[float, float, float, float]:
        """
        Return the pressure's lean (k0, its variance, k1 [s/m], its variance) at ``stamp`` (I15).

        The variances are NaN when the lean is not learned (``pressure_tilt_std`` 0).
        """
        self._apply_pending()
        x, p = self._tilt.at(stamp)
        # The shape filter's states are (q, k0, k1), the tilt filter's (k0, k1).
        i = 1 if isinstance(self._tilt, ShapeFilter) else 0
        if not self._tilt.enabled or p[i, i] == 0.0:
            return float(x[i]), math.nan, float(x[i + 1]), math.nan
        return float(x[i]), float(p[i, i]), float(x[i + 1]), float(p[i + 1, i + 1])

    def pressure_edge(self, stamp: float = math.inf) -> tuple[float, float]:
        """
        Return the sine family's edge exponent q and its variance at ``stamp`` (I15).

        q is 0 with the family of ``pressure_exponent``; the variance is NaN when q is not
        learned (``pressure_edge_std`` 0).
        """
        self._apply_pending()
        return self._edge_at(stamp)

    def _edge_at(self, stamp: float) -> tuple[float, float]:
        if isinstance(self._tilt, ShapeFilter):
            return self._tilt.edge(stamp)
        return self._edge_prior(self._config), math.nan

    @staticmethod
    def _edge_prior(config) -> float:
        """Return the configured edge exponent held within EDGE_LIMITS (0: not used)."""
        if not config.pressure_edge > 0.0:
            return 0.0
        return min(max(config.pressure_edge, EDGE_LIMITS[0]), EDGE_LIMITS[1])

    def velocity_offset(self, stamp: float = math.inf) -> tuple[float, float]:
        """Return the estimated wheel-velocity offset (v_long, v_lat) [m/s] at ``stamp`` (I10)."""
        return self._offset.at(stamp)

    def acceleration_at(self, stamp: float) -> tuple[float, float]:
        """Return the body acceleration (a_x, a_y) [m/s^2] of the latest cycle at ``stamp``."""
        kept = self._accelerations
        at = bisect.bisect_right(kept, (stamp, math.inf, math.inf))
        if at == 0:
            return _NO_ACCELERATION
        return kept[at - 1][1], kept[at - 1][2]

    def load_at(self, stamp: float,
                acceleration: Optional[tuple] = None) -> tuple[float, float, float, str]:
        """
        Return (Fz [N], its variance [N^2], contact length [m], fallback reason) at ``stamp``.

        ``acceleration`` (a_x, a_y) [m/s^2] of the load-transfer term (default: that of the
        latest cycle at ``stamp``). The variance is NaN for the ``normal_load`` parameter (not
        estimated); the reason is empty unless ``load_source = contact_length`` fell back to
        ``normal_load`` (I2).
        """
        c = self._config
        if c.load_source == 'parameter':
            return c.normal_load, math.nan, c.contact_length, ''
        if acceleration is None:
            acceleration = self.acceleration_at(stamp)
        estimate = self._load.at(stamp, acceleration)
        if estimate is None or estimate[2] < 0.0:
            return c.normal_load, math.nan, c.contact_length, \
                'normal_load used: no valid tread pass yet'
        fz, variance, age = estimate
        if age > c.max_tread_age:
            return c.normal_load, math.nan, c.contact_length, \
                f'normal_load used: last tread pass {age:.3f} s old'
        # A filter extrapolating a noisy rate must not leave the tire's physical range.
        fz = min(max(fz, 1.0), 0.99 * c.vertical_stiffness * c.unloaded_radius)
        # The slope of the load law is not known better than its (learned) variance: a
        # consider parameter, zero at the calibration load and growing away from it.
        theta, theta_variance = self.law_schedule.at(stamp)
        variance += law_variance(fz, c.normal_load, theta, theta_variance)
        # The patch length of this load: the corrected law inverted, then the chord's.
        calibrated = fz if theta == 0.0 else corrected_load(fz, c.normal_load,
                                                            1.0 / (1.0 + theta) - 1.0)
        length = load_contact_length(calibrated, c.vertical_stiffness, c.unloaded_radius)
        return fz, variance, length, ''

    def friction_at(self, stamp: float) -> tuple[float, float]:
        """
        Return the friction level [-] and its variance (NaN when not estimated) at ``stamp``.

        The level is the fused estimate of the tread passes (I4), or ``mu`` (``mu_adhesion``
        with heinrich_kluppel) for ``mu_source = parameter``.
        """
        c = self._config
        if c.mu_source == 'parameter':
            return c.mu_prior(), math.nan
        level, variance = self._friction.at(stamp)
        level = min(max(level, _MU_RANGE[0]), _MU_RANGE[1])
        # The marginal variance of the level: what the shared bias leaves unknown is in it.
        return level, variance

    def _relaxed(self, stamp: float, speed: float, slip_ratio: float, slip_angle: float,
                 inputs: tuple = ((0.0, 0.0), (0.0, 0.0))) -> tuple[float, float]:
        """Return the relaxed (slip ratio, slip angle) of first-order transient slip (I3)."""
        sigma = self._relaxation.at(stamp)[0] if self._learned_lag \
            else self._config.relaxation_length
        if sigma <= 0.0:
            return slip_ratio, slip_angle
        self._transient = state = _relaxation_step(self._transient, stamp, speed, slip_ratio,
                                                   slip_angle, sigma, *inputs)
        return state[1], state[2]

    def cycle(self, stamp: float, wheel_speed: float, velocity: Optional[VelocitySample],
              steering: Optional[SteeringSample] = None) -> CycleResult:
        """
        Run one cycle at ``stamp`` [s] for the wheel spin rate ``wheel_speed`` [rad/s].

        ``velocity`` and ``steering`` are the samples to use (None: none yet), checked for age
        against ``stamp``; ``steering`` is ignored when ``steering_joint`` is empty.
        """
        self._apply_pending()
        c = self._config
        stamp = float(stamp)
        if not math.isfinite(stamp):
            return self._refuse(stamp, Status.INVALID_INPUT, 'stamp is not finite')
        if not math.isfinite(wheel_speed):
            return self._refuse(stamp, Status.INVALID_INPUT,
                                f'wheel speed is not finite ({wheel_speed!r})')
        problem = self._check_input('vehicle_velocity', velocity, stamp)
        if problem is None and self._needs_steering:
            problem = self._check_input('steering', steering, stamp)
        if problem is not None:
            return self._refuse(stamp, problem[0], problem[1])
        assert velocity is not None
        angle = steering.angle if self._needs_steering and steering is not None else 0.0
        if not (math.isfinite(velocity.vx) and math.isfinite(velocity.vy)
                and math.isfinite(velocity.yaw_rate)):
            return self._refuse(stamp, Status.INVALID_INPUT, 'vehicle_velocity is not finite')
        if not math.isfinite(angle):
            return self._refuse(stamp, Status.INVALID_INPUT, 'steering angle is not finite')
        raw = v_long, v_lat = wheel_frame_velocity_floats(
            velocity.vx, velocity.vy, velocity.yaw_rate, c.wheel_x, c.wheel_y, angle)
        # The reported slip is the kinematic one of the measured velocity; the model runs on
        # the slip corrected by the estimated velocity offset, reported beside it.
        slip_ratio, slip_angle, sliding, low_speed, centre_speed, _ = slip_state_floats(
            v_long, v_lat, wheel_speed, c.effective_radius, c.min_speed)
        slip_angle = max(-_MAX_SLIP_ANGLE, min(_MAX_SLIP_ANGLE, slip_angle))
        kinematic_ratio, kinematic_angle = slip_ratio, slip_angle
        if c.load_acceleration_window > 0.0 and math.isfinite(velocity.ax) \
                and math.isfinite(velocity.ay):
            acceleration = (velocity.ax, velocity.ay)
        else:
            acceleration = _NO_ACCELERATION
        # The load first: the learned rolling radius the model's slip uses is this load's.
        fz, fz_variance, length, note = self.load_at(stamp, acceleration)
        radius, radius_variance = self._cycle_radius(stamp, fz)
        corrected = raw
        offset = self._offset.at(stamp) if self._offset.enabled else (0.0, 0.0)
        if offset[0] != 0.0 or offset[1] != 0.0 or radius != c.effective_radius:
            corrected = (raw[0] + offset[0], raw[1] + offset[1])
            slip_ratio, slip_angle, sliding, low_speed, centre_speed, _ = slip_state_floats(
                raw[0] + offset[0], raw[1] + offset[1], wheel_speed, radius, c.min_speed)
            slip_angle = max(-_MAX_SLIP_ANGLE, min(_MAX_SLIP_ANGLE, slip_angle))
        if not (math.isfinite(sliding) and math.isfinite(centre_speed)):
            # Finite inputs near the float limit (1e308 m/s) overflow: nothing finite to report.
            return self._refuse(stamp, Status.INVALID_INPUT,
                                'speeds too large: the slip kinematics overflow')
        turn = steering.extrapolation if self._needs_steering and steering is not None else 0.0
        moved = velocity.extrapolation
        inputs = ((velocity.horizon, velocity.stamp),
                  (steering.horizon, steering.stamp) if self._needs_steering
                  and steering is not None else (0.0, 0.0))
        model_ratio, model_angle = self._relaxed(stamp, centre_speed, slip_ratio, slip_angle,
                                                 inputs)
        if c.relaxation_length > 0.0:
            moved, turn = self._relaxed_inputs(velocity, steering, moved, turn)
        extrapolated = moved is not None or turn
        if self._relaxation.enabled:
            history = self._slip_history
            if history and stamp <= history[-1][0]:
                history.clear()
            history.append((stamp, centre_speed, raw[1], wheel_speed))
        kept = self._accelerations
        if kept and stamp <= kept[-1][0]:
            kept.clear()
        kept.append((stamp, acceleration[0], acceleration[1]))
        # The published level is the static friction; the brush model saturates at the
        # friction of this cycle's sliding speed (I12), and its variance is that one's.
        level, level_variance, mu_slide, slide_variance = self.friction_at_speed(stamp, sliding)
        looked_up = self._table.lookup(sliding, c.strain_amplitude, c.temperature)
        mu_h = looked_up.mu_hysteresis
        mu_slide = self.saturation_friction(level, mu_h, mu_slide)
        # Below the speed axis mu_H is flat (the quasi-static limit): only speeds above it count.
        clamped = looked_up.clamped and sliding > self._max_table_speed
        fallback = bool(note)
        if low_speed:
            fields_ = self._fields(slip_ratio=kinematic_ratio, slip_angle=kinematic_angle,
                                   slip_ratio_corrected=slip_ratio,
                                   slip_angle_corrected=slip_angle, mu_peak=mu_slide,
                                   mu_hysteresis=mu_h,
                                   sliding_velocity=sliding,
                                   flash_temperature=looked_up.flash_temperature,
                                   normal_load=fz, normal_load_variance=fz_variance,
                                   mu_estimate=level, mu_estimate_variance=level_variance)
            self._last = fields_
            why = (f'wheel-centre speed {centre_speed:.3f} m/s is below min_speed '
                   f'{c.min_speed:g} m/s')
            return CycleResult(stamp, Status.LOW_SPEED, None, fields_,
                               f'{why}; {note}' if note else why, clamped, fallback)
        if fz == self._patch.normal_load and length == self._patch.length:
            patch = self._patch
        else:
            # Fz is clamped to (1 N, 0.99 k_z R0) and the length follows from it: in range.
            patch = ContactPatch.trusted(fz, c.mu, c.contact_width, length, c.tread_thickness,
                                         c.effective_radius, c.pressure_exponent)
        fx, fy, mz, adhesion, _, _ = combined_slip_floats(
            self._material, patch, model_ratio, model_angle, camber=c.camber, mu=mu_slide,
            strain_cap=False)
        d = sensitivity(self._material, patch, model_ratio, model_angle, c.camber, mu_slide,
                        adhesion)
        # The model's own force error (pressure shape, speed-dependent sliding, carcass
        # transients, slip noise), the one a tread pass measures, adds in quadrature.
        rates = None
        if self._rate_floor:
            sigma = self._relaxation.at(stamp)[0] if self._learned_lag else c.relaxation_length
            rates = _force_rate(self._force_rates, stamp, fx, fy, fz, sigma / centre_speed)
        var_model = self._model_variance(fz, rates)
        # With load and level both parameters nothing propagates: Fx and Fy keep the model
        # error floor and Mz has no variance (NaN).
        cov = wrench_covariance(d, fz_variance, slide_variance, *var_model)
        sources = self._slip_sources(stamp, wheel_speed * wheel_speed * radius_variance) \
            if self._slip_variance else None
        if extrapolated or sources is not None:
            def wrench_at(ratio, angle_):
                return combined_slip_floats(self._material, patch, ratio, angle_, camber=c.camber,
                                            mu=mu_slide, strain_cap=False)[:3]
            derivatives = self._slip_derivatives(
                wrench_at, (fx, fy, mz), patch.normal_load, patch.length, mu_slide, model_ratio,
                model_angle, adhesion, FLOATS)
            added = self._extrapolation_added(derivatives, moved, turn, angle, corrected,
                                              wheel_speed * radius, FLOATS, sources)
            entries = list(_COVARIANCE_VALUES(cov))
            for index, value in zip(_EXTRAPOLATED_INDICES, added):
                entries[index] += value
            cov = _built(WrenchCovariance, _COVARIANCE_FIELD_NAMES, entries)
        stds = (math.sqrt(cov.fx_fx), math.sqrt(cov.fy_fy), math.sqrt(cov.mz_mz))
        # Every field known: built directly (this is the 1 kHz path).
        fields_ = _built(FrictionFields, FRICTION_FIELD_NAMES, (
            kinematic_ratio, kinematic_angle, fz, adhesion, math.hypot(fx, fy) / fz, mu_slide,
            mu_h, sliding, c.strain_amplitude, looked_up.flash_temperature, self._mu_tread,
            self._mu_tread_variance, level, level_variance, fz_variance, stds[0], stds[1],
            stds[2], cov.fx_fx, cov.fy_fy, cov.mz_mz, slip_ratio, slip_angle))
        self._last = fields_
        kept = self._cycle_inputs
        if kept and stamp <= kept[-1][0]:
            kept.clear()
        kept.append((stamp, raw, wheel_speed, patch, mu_slide, fx, fy, mu_h, sliding, radius))
        wrench = _built(Wrench, _WRENCH_FIELD_NAMES, (fx, fy, fz, mz))
        return _built(CycleResult, _CYCLE_FIELD_NAMES,
                      (stamp, Status.OK, wrench, fields_, note, clamped, fallback, cov))

    def _relaxed_inputs(self, velocity, steering, moved, turn) -> tuple:
        """
        Return the (velocity covariance, steering variance) the relaxed slip holds this cycle.

        With transient slip the model's slip holds sum_i A_i q_i of the extrapolations of the
        last intervals (:func:`_memory_step`), also on a cycle that is not extrapolated itself
        (one at a velocity sample's stamp): their variance is :func:`_relaxed_weight` times the
        slope changes' covariance of the last extrapolation (``moved``, ``turn``: this cycle's,
        None and 0.0 when not extrapolated).
        """
        v_rate, s_rate = self._rates
        v_rate = _rate(moved, velocity.horizon, velocity.correlation) or v_rate
        if turn:
            s_rate = _rate((turn,), steering.horizon, steering.correlation) or s_rate
        self._rates = v_rate, s_rate
        memory = self._transient
        moved, turn = None, 0.0
        if memory[3] is not None and v_rate is not None:
            weight = _relaxed_weight(FLOATS, memory[3][1:], v_rate[1])
            moved = tuple(weight * v for v in v_rate[0])
        if memory[4] is not None and s_rate is not None:
            turn = _relaxed_weight(FLOATS, memory[4][1:], s_rate[1]) * s_rate[0][0]
        return moved, turn

    def _slip_derivatives(self, wrench, base, fz, length, mu, model_ratio, model_angle,
                          adhesion, ops) -> tuple:
        """
        Return the model's slip derivatives at the cycle's slip (:func:`brush.slip_derivatives`).

        In closed form from the cycle's load ``fz`` [N], contact length ``length`` [m],
        friction ``mu`` [-], model slip and breakaway ``adhesion`` [-]; with camber, whose
        thrust the closed form leaves out, forward differences of ``wrench(ratio, angle)``,
        the model's (Fx, Fy, Mz) at this cycle's load and friction, from ``base``, its value at
        the cycle's slip: floats for one cycle (``ops`` FLOATS), arrays for a block (ARRAYS).
        """
        c = self._config
        if c.camber != 0.0:
            return slip_derivatives(wrench, model_ratio, model_angle, base, ops)
        return brush_slip_derivatives(self._material, fz, length, c.contact_width,
                                      c.tread_thickness, model_ratio, model_angle, mu, adhesion,
                                      c.pressure_exponent)

    def _extrapolation_added(self, derivatives, velocity, steering, angle, corrected,
                             circumferential_speed, ops, sources=None) -> tuple:
        """
        Return what an uncertain slip adds to the wrench covariance, in _EXTRAPOLATED_ENTRIES.

        ``derivatives`` the model's at the cycle's slip (:meth:`_slip_derivatives`);
        ``velocity`` the body velocity's packed covariance of an extrapolation (None: zeros),
        ``steering`` the angle's variance [rad^2]; ``corrected`` the wheel-frame velocity the
        model's slip is taken at [m/s] and ``circumferential_speed`` omega R_e of the radius it
        is taken with [m/s]; ``sources`` (wheel-frame velocity covariance or None,
        circumferential speed variance) of :meth:`_slip_sources` (None: none): floats for one
        cycle (``ops`` FLOATS), arrays for a block (ARRAYS, :meth:`cycle_block`), the one place
        both paths compute it
        (:func:`~.covariance.extrapolation_covariance`).
        """
        c = self._config
        velocity = _NO_VELOCITY_COVARIANCE if velocity is None else velocity
        wheel, speed_variance = (None, 0.0) if sources is None else sources
        return extrapolation_covariance(
            velocity, steering, c.wheel_x, c.wheel_y, angle, corrected[0], corrected[1],
            circumferential_speed, derivatives, ops, wheel, speed_variance)

    def _slip_sources(self, stamp, speed_variance) -> Optional[tuple]:
        """
        Return the measured uncertainty of the model's slip (``slip_variance = measured``).

        (the velocity offset's covariance (P_ll, P_tt, P_lt) [m^2/s^2] at ``stamp`` [s], None
        without an offset filter; ``speed_variance`` [m^2/s^2], the circumferential speed's
        from the rolling radius): both are slow biases, which the relaxed slip holds in full.
        None when neither is uncertain. ``stamp`` a float, or a list for a block (then the
        covariance entries are arrays).
        """
        wheel = None
        if self._offset.enabled:
            if isinstance(stamp, float):
                wheel = self._offset.covariance_at(stamp)
            else:
                wheel = tuple(np.array(column) for column in
                              zip(*(self._offset.covariance_at(t) for t in stamp)))
        if wheel is None and not np.any(speed_variance):
            return None
        return wheel, speed_variance

    def saturation_friction(self, level, mu_hysteresis, sliding_friction):
        """
        Return the friction the brush model saturates at (``mu_peak``) [-], cycle by cycle.

        ``level`` the friction level at each cycle's stamp [-], ``mu_hysteresis`` mu_H [-] and
        ``sliding_friction`` the level's friction at the cycle's sliding speed [-] (I12,
        :meth:`friction_at_speed`): floats for one cycle, arrays for a block
        (:meth:`cycle_block`); the one place both paths compute it. The friction at the sliding
        speed with ``constant``, level + mu_H with ``heinrich_kluppel`` (A10).
        """
        if self._config.sliding_friction == 'constant':
            return sliding_friction
        return level + mu_hysteresis

    def cycle_block(self, stamps, wheel_speeds, velocities,
                    steerings=None) -> Optional[list[CycleResult]]:
        """
        Run a block of cycles at once: the results :meth:`cycle` would give one after another.

        For cycles between two events that read or change the estimator (a tread pass
        prepared or applied, a staged configuration, a reset): the cycles then depend on the
        state only through the transient-slip recurrence and the filters' values at their
        stamps. Kinematics, friction table, saturation friction, brush model, sensitivities and
        covariance run as numpy over the block, the transient slip as a scan, the filters'
        load and level stamp by stamp. Equal to the per-cycle results within 1e-12 relative
        (numpy's vector functions against libm's).

        Returns None, changing nothing, for a block with a cycle off the common path (fewer
        than two cycles, a refused or low-speed cycle, a model error), and for every block with
        ``slip_variance = measured`` and camber: the caller then runs :meth:`cycle` for each,
        which reports each cycle's own status. (The slip's variance needs the model's slip
        derivatives on every cycle; with camber they are forward differences, and the block's
        and the float path's wrench differ in the last bit, which the difference divides by
        the step: 3e-12 of the band, more than the block's 1e-12. Without camber they are in
        closed form, and the block's equal the float path's within 1e-12.)
        """
        self._apply_pending()
        count = len(stamps)
        if steerings is None:
            steerings = (None,) * count
        if count < 2 or (self._slip_variance and self._config.camber != 0.0) \
                or not self._block_inputs_usable(
                stamps, wheel_speeds, velocities, steerings):
            return None
        try:
            with np.errstate(all='ignore'):
                return self._block(stamps, wheel_speeds, velocities, steerings)
        except (ArithmeticError, ValueError):
            return None

    def _block_inputs_usable(self, stamps, wheel_speeds, velocities, steerings) -> bool:
        previous = -math.inf
        for stamp, wheel_speed, velocity, steering in zip(stamps, wheel_speeds, velocities,
                                                          steerings):
            stamp = float(stamp)
            if not (math.isfinite(stamp) and stamp > previous and math.isfinite(wheel_speed)):
                return False
            previous = stamp
            if self._check_input('vehicle_velocity', velocity, stamp) is not None:
                return False
            if not (math.isfinite(velocity.vx) and math.isfinite(velocity.vy)
                    and math.isfinite(velocity.yaw_rate)):
                return False
            if self._needs_steering and (
                    self._check_input('steering', steering, stamp) is not None
                    or not math.isfinite(steering.angle)):
                return False
        return True

    def _block(self, stamps, wheel_speeds, velocities, steerings) -> Optional[list]:
        c = self._config
        count = len(stamps)
        stamps = [float(t) for t in stamps]
        columns = np.array([(v.vx, v.vy, v.yaw_rate, v.ax, v.ay) for v in velocities]).T
        vx, vy, yaw_rate, ax, ay = columns
        angle = np.array([s.angle for s in steerings]) if self._needs_steering \
            else np.zeros(count)
        wheel = np.array(wheel_speeds, dtype=float)
        v_long, v_lat = wheel_frame_velocity(vx, vy, yaw_rate, c.wheel_x, c.wheel_y, angle)
        state = slip_state(v_long, v_lat, wheel, c.effective_radius, c.min_speed)
        kinematic_ratio = state.slip_ratio
        kinematic_angle = np.maximum(np.minimum(state.slip_angle, _MAX_SLIP_ANGLE),
                                     -_MAX_SLIP_ANGLE)
        slip_ratio, slip_angle = kinematic_ratio, kinematic_angle
        sliding, low_speed, centre_speed = (state.sliding_velocity, state.low_speed,
                                            state.wheel_centre_speed)
        if c.load_acceleration_window > 0.0:
            usable = np.isfinite(ax) & np.isfinite(ay)
            accelerations = list(zip(np.where(usable, ax, 0.0).tolist(),
                                     np.where(usable, ay, 0.0).tolist()))
        else:
            accelerations = [_NO_ACCELERATION] * count
        # The loads first: the learned rolling radius of each cycle is its load's.
        loads = [self.load_at(t, a) for t, a in zip(stamps, accelerations)]
        radii = [self._cycle_radius(t, load[0]) for t, load in zip(stamps, loads)]
        radius, radius_variance = (np.array(col, dtype=float) for col in zip(*radii))
        if self._offset.enabled or self._learned_radius:
            if self._offset.enabled:
                bx, by = np.array([self._offset.at(t) for t in stamps]).reshape(count, 2).T
            else:
                bx, by = np.zeros(count), np.zeros(count)
            shifted = (bx != 0.0) | (by != 0.0) | (radius != c.effective_radius)
            if np.any(shifted):
                moved = slip_state(v_long + bx, v_lat + by, wheel, radius, c.min_speed)
                slip_ratio = np.where(shifted, moved.slip_ratio, slip_ratio)
                slip_angle = np.where(shifted, np.maximum(np.minimum(
                    moved.slip_angle, _MAX_SLIP_ANGLE), -_MAX_SLIP_ANGLE), slip_angle)
                sliding = np.where(shifted, moved.sliding_velocity, sliding)
                low_speed = np.where(shifted, moved.low_speed, low_speed)
                centre_speed = np.where(shifted, moved.wheel_centre_speed, centre_speed)
        if np.any(low_speed) or not (np.all(np.isfinite(sliding))
                                     and np.all(np.isfinite(centre_speed))):
            return None
        model_ratio, model_angle = slip_ratio, slip_angle
        transient = self._transient
        sigma = c.relaxation_length
        steered = self._needs_steering
        moved = [v.extrapolation for v in velocities]
        turns = [s.extrapolation if steered else 0.0 for s in steerings]
        if sigma > 0.0:
            # The recurrence is sequential; each step is the per-cycle one (a float scan), and
            # so is what the relaxed slip holds of the extrapolations (_relaxed_inputs).
            relaxed = []
            learned = self._relaxation.at if self._learned_lag else None
            v_rate, s_rate = self._rates
            for index, row in enumerate(zip(stamps, centre_speed.tolist(), slip_ratio.tolist(),
                                            slip_angle.tolist(), velocities, steerings)):
                v, st = row[4], row[5]
                transient = _relaxation_step(
                    transient, *row[:4], learned(row[0])[0] if learned else sigma,
                    (v.horizon, v.stamp), (st.horizon, st.stamp) if steered else (0.0, 0.0))
                relaxed.append(transient[1:3])
                v_rate = _rate(moved[index], v.horizon, v.correlation) or v_rate
                if turns[index]:
                    s_rate = _rate((turns[index],), st.horizon, st.correlation) or s_rate
                moved[index] = None
                turns[index] = 0.0
                if transient[3] is not None and v_rate is not None:
                    weight = _relaxed_weight(FLOATS, transient[3][1:], v_rate[1])
                    moved[index] = tuple(weight * x for x in v_rate[0])
                if transient[4] is not None and s_rate is not None:
                    turns[index] = _relaxed_weight(FLOATS, transient[4][1:],
                                                   s_rate[1]) * s_rate[0][0]
            self._rates = v_rate, s_rate
            model_ratio, model_angle = np.array(relaxed).T
        extrapolated = [i for i, (m, t) in enumerate(zip(moved, turns)) if m is not None or t]
        # Each cycle's level and its friction at its own sliding speed, as cycle() asks (floats).
        levels = [self.friction_at_speed(t, v) for t, v in zip(stamps, sliding.tolist())]
        fz, fz_variance, length = (np.array(col, dtype=float) for col in list(zip(*loads))[:3])
        notes = [load[3] for load in loads]
        level, level_variance, mu_speed, slide_variance = np.array(levels, dtype=float).T
        mu_h, flash, clamped = self._table.lookup_many(sliding, c.strain_amplitude,
                                                       c.temperature)
        clamped = clamped & (sliding > self._max_table_speed)
        mu_slide = self.saturation_friction(level, mu_h, mu_speed)
        fx, fy, mz, adhesion = combined_slip_block(
            self._material, fz, length, c.contact_width, c.tread_thickness, model_ratio,
            model_angle, mu_slide, c.pressure_exponent, c.camber, c.effective_radius)
        if c.camber != 0.0:
            d = np.array([_SENSITIVITY_VALUES(sensitivity(
                self._material, self._cycle_patch(a, b), x, y, c.camber, z, u))
                for a, b, x, y, z, u in zip(fz.tolist(), length.tolist(), model_ratio.tolist(),
                                            model_angle.tolist(), mu_slide.tolist(),
                                            adhesion.tolist())]).T
            d = (d[0], d[1], d[2], d[3], d[4], d[5])
        else:
            d = sensitivity_block(fz, length, model_ratio, model_angle, mu_slide, adhesion,
                                  c.pressure_exponent)
        rates = None
        if self._rate_floor:
            # On a copy: a block that returns None changes nothing.
            kept_rates = deque(self._force_rates, maxlen=self._force_rates.maxlen)
            learned = self._relaxation.at if self._learned_lag else None
            rates = [_force_rate(kept_rates, t, x, y, z, (learned(t)[0] if learned else sigma) / v)
                     for t, x, y, z, v in zip(stamps, fx.tolist(), fy.tolist(), fz.tolist(),
                                              centre_speed.tolist())]
            rates = tuple(np.array(column, dtype=float) for column in zip(*rates))
        cov = wrench_covariance_block(d, fz_variance, slide_variance,
                                      *self._model_variance(fz, rates))
        sources = self._slip_sources(stamps, wheel * wheel * radius_variance) \
            if self._slip_variance else None
        if extrapolated or sources is not None:
            shift = self._offset.enabled or self._learned_radius
            cov = self._block_extrapolation(
                cov, extrapolated if sources is None else list(range(count)), moved, turns, fz,
                length, mu_slide, angle, v_long, v_lat, wheel, model_ratio, model_angle,
                bx if shift else None, by if shift else None, (fx, fy, mz), adhesion, radius,
                sources)
        if not (np.all(np.isfinite(fx)) and np.all(np.isfinite(fy))):
            return None
        utilized = np.hypot(fx, fy) / fz
        stds = np.sqrt(cov[0]), np.sqrt(cov[1]), np.sqrt(cov[3])
        columns = [kinematic_ratio, kinematic_angle, fz, adhesion, utilized, mu_slide, mu_h,
                   sliding, np.full(count, c.strain_amplitude), flash,
                   np.full(count, self._mu_tread), np.full(count, self._mu_tread_variance),
                   level, level_variance, fz_variance, stds[0], stds[1], stds[2], cov[0],
                   cov[1], cov[3], slip_ratio, slip_angle]
        rows = zip(*(np.asarray(col, dtype=float).tolist() for col in columns))
        wrenches = zip(fx.tolist(), fy.tolist(), fz.tolist(), mz.tolist())
        covariances = zip(*(np.asarray(col, dtype=float).tolist() for col in cov))
        raws = zip(v_long.tolist(), v_lat.tolist())
        out = []
        for stamp, row, wrench, entries, note, flag in zip(
                stamps, rows, wrenches, covariances, notes, clamped.tolist()):
            out.append(_built(CycleResult, _CYCLE_FIELD_NAMES, (
                stamp, Status.OK, _built(Wrench, _WRENCH_FIELD_NAMES, wrench),
                _built(FrictionFields, FRICTION_FIELD_NAMES, row), note, flag, bool(note),
                _built(WrenchCovariance, _COVARIANCE_FIELD_NAMES, entries))))
        # The stamps rise through the block, so only its first can clear what is kept, and
        # only the last maxlen cycles stay.
        kept = self._cycle_inputs
        if kept and stamps[0] <= kept[-1][0]:
            kept.clear()
        kept_accelerations = self._accelerations
        if kept_accelerations and stamps[0] <= kept_accelerations[-1][0]:
            kept_accelerations.clear()
        tail = slice(max(0, count - kept.maxlen), count)
        kept_accelerations.extend((t, a[0], a[1])
                                  for t, a in zip(stamps[tail], accelerations[tail]))
        kept.extend((t, raw, w, self._cycle_patch(r.wrench.fz, patch_length), mu, r.wrench.fx,
                     r.wrench.fy, mu_hysteresis, speed, rolling)
                    for t, raw, w, r, patch_length, mu, mu_hysteresis, speed, rolling in zip(
                        stamps[tail], list(raws)[tail], wheel.tolist()[tail], out[tail],
                        length.tolist()[tail], mu_slide.tolist()[tail], mu_h.tolist()[tail],
                        sliding.tolist()[tail], radius.tolist()[tail]))
        self._last = out[-1].friction
        if self._rate_floor:
            self._force_rates = kept_rates
        if sigma > 0.0:
            self._transient = transient
        if self._relaxation.enabled:
            # Kept only once the block stands (a block that returns None changes nothing).
            history = self._slip_history
            if history and stamps[0] <= history[-1][0]:
                history.clear()
            history.extend(zip(stamps, centre_speed.tolist(), v_lat.tolist(), wheel.tolist()))
        return out

    def _block_extrapolation(self, cov, rows, moved, turns, fz, length, mu_slide, angle,
                             v_long, v_lat, wheel, model_ratio, model_angle, bx, by,
                             wrench, adhesion, radius, sources=None) -> tuple:
        """
        Return the block's covariance entries with the uncertain slip of ``rows`` added.

        ``moved`` and ``turns`` the velocity covariance (None: none) and the steering variance
        of each cycle, as the relaxed slip holds them; ``radius`` the rolling radius of each
        cycle [m]; ``sources`` the block's :meth:`_slip_sources` (None: none; then ``rows``
        are all the block's).
        """
        c = self._config
        at = np.array(rows)
        velocity = np.array([moved[i] or _NO_VELOCITY_COVARIANCE for i in rows], dtype=float).T
        turn = np.array([turns[i] for i in rows], dtype=float)
        corrected = (v_long[at], v_lat[at]) if bx is None \
            else (v_long[at] + bx[at], v_lat[at] + by[at])
        fz_, length_, mu_ = fz[at], length[at], mu_slide[at]

        def wrench_at(ratio, angle_):
            return combined_slip_block(self._material, fz_, length_, c.contact_width,
                                       c.tread_thickness, ratio, angle_, mu_,
                                       c.pressure_exponent, c.camber, c.effective_radius)[:3]
        if sources is not None:
            sources = (None if sources[0] is None else tuple(p[at] for p in sources[0]),
                       sources[1][at])
        derivatives = self._slip_derivatives(
            wrench_at, tuple(w[at] for w in wrench), fz_, length_, mu_, model_ratio[at],
            model_angle[at], adhesion[at], ARRAYS)
        added = self._extrapolation_added(derivatives, tuple(velocity), turn, angle[at],
                                          corrected, wheel[at] * radius[at], ARRAYS, sources)
        cov = list(cov)
        for index, value in zip(_EXTRAPOLATED_INDICES, added):
            entry = np.array(cov[index], dtype=float)
            entry[at] = entry[at] + value
            cov[index] = entry
        return tuple(cov)

    def _cycle_patch(self, fz: float, length: float) -> ContactPatch:
        """Return the contact patch of a cycle's load [N] and length [m] (as :meth:`cycle`)."""
        if fz == self._patch.normal_load and length == self._patch.length:
            return self._patch
        c = self._config
        return ContactPatch.trusted(fz, c.mu, c.contact_width, length, c.tread_thickness,
                                    c.effective_radius, c.pressure_exponent)

    def _noise_correlation(self) -> Optional[float]:
        """Return the pooled AR(1) coefficient of the tread noise, or None while too few."""
        if self._noise is None or self._noise_weight < _NOISE_MIN_PASSES:
            return None
        return self._noise.estimate()

    def _pool_noise(self, moments: Optional[CorrelationMoments]) -> None:
        if moments is None or not moments.finite():
            # Non-finite moments (an extreme but legal profile) would make the pool NaN for
            # good, and every later pass would be whitened with rho stuck at a bound.
            return
        keep = 1.0 - 1.0 / _NOISE_MEMORY
        if self._noise is None:
            self._noise, self._noise_weight = moments, 1.0
        else:
            self._noise = self._noise.scaled(keep) + moments
            self._noise_weight = keep * self._noise_weight + 1.0

    def tread(self, stamp: float, profile: TreadProfile) -> TreadResult:
        """
        Invert one tread-deformation profile received at ``stamp`` [s] and apply it at once.

        :meth:`prepare_pass` then :meth:`apply_pass`; a caller that completes cycles later than
        it receives passes (:class:`~.vehicle.TireChannel`) calls the two separately.
        """
        prepared = self.prepare_pass(stamp, profile)
        return replace(prepared.result, mu_update=self.apply_pass(prepared))

    def prepare_pass(self, stamp: float, profile: TreadProfile) -> 'PreparedPass':
        """
        Invert one profile (:mod:`.tread`) without changing any filter.

        The inversion uses the load of the pass's own contact length (the filter's at
        ``stamp`` when the pass reports none) and the pooled noise correlation of the passes
        applied so far. The result's friction fields are the model fields of the latest
        cycle, this pass's ``mu_tread`` and the load it was inverted with, and the fused level
        at ``stamp`` before this pass.
        """
        self._apply_pending()
        c = self._config
        stamp = float(stamp)
        measured = math.nan
        measured_variance = math.nan
        calibrated = math.nan
        if c.load_source == 'contact_length' and math.isfinite(profile.contact_length) \
                and 0.0 < profile.contact_length < 2.0 * c.unloaded_radius:
            calibrated = contact_length_load(profile.contact_length, c.vertical_stiffness,
                                             c.unloaded_radius)
            slope = load_slope(profile.contact_length, c.vertical_stiffness, c.unloaded_radius)
            theta, _ = self.law_schedule.at(stamp)
            if calibrated > 0.0 and theta != 0.0:
                measured = corrected_load(calibrated, c.normal_load, theta)
                slope *= corrected_slope(calibrated, c.normal_load, theta)
            else:
                measured = calibrated
            measured_variance = (slope * c.contact_length_std) ** 2
        if math.isfinite(measured):
            fz, fz_variance, length = measured, measured_variance, profile.contact_length
            # The pressure scale p0 ~ Fz(l) / l: one contact-length error moves both, so its
            # relative error is the total derivative (dFz/dl / Fz - 1 / l) times std(l).
            pressure_variance = 0.0
            if measured > 0.0:
                relative = (slope / measured - 1.0 / length) * c.contact_length_std
                pressure_variance = relative * relative
        else:
            fz, fz_variance, length, _ = self.load_at(stamp)
            # The filter's load and the parameter length are independent of this pass.
            pressure_variance = fz_variance / (fz * fz) if fz_variance == fz_variance \
                and fz > 0.0 else 0.0
        # The sensor reports G times the deformation: taken out before anything uses it.
        gain = self._gain.at(stamp)[0]
        scaled = scaled_profile(profile, gain)
        tilt, tilt_variance, speed = 0.0, math.nan, math.nan
        if self._tilt.enabled or c.pressure_tilt != 0.0 or c.pressure_tilt_speed != 0.0:
            # The lean at the rolling speed of the pass's cycle (I15).
            inputs = self._cycle_at(stamp)
            speed = abs(inputs[1][0]) if inputs is not None else 0.0
            tilt, tilt_variance = self._tilt.tilt(stamp, speed)
        edge = self._edge_at(stamp)[0]
        result = analyse_profile(self._material, scaled, c.tread_thickness, c.contact_width,
                                 fz, length, c.pressure_exponent, self._noise_correlation(),
                                 2.0 * c.unloaded_radius, tilt, edge)
        moments = None
        if self._tilt.enabled and result.status == TreadStatus.OK:
            moments = self._tilt_moments(scaled, result, edge)
        slopes = None
        centre = math.nan
        if (self._gain.enabled or self._radius.enabled or self._relaxation.enabled) \
                and result.status != TreadStatus.INVALID_INPUT:
            # The reported slopes, before the gain: what the gain filter measures.
            slopes = adhesion_slopes(profile, result.contact_length, result.breakaway,
                                     result.noise_correlation)
            if self._relaxation.enabled:
                centre = adhesion_centre(profile, result.contact_length, result.breakaway)
        wrench = None
        if result.status != TreadStatus.INVALID_INPUT:
            wrench = Wrench(float(result.fx), float(result.fy), fz, float(result.mz))
        base = self._last if self._last is not None else self._fields()
        level, level_variance = self.friction_at(stamp)
        friction = replace(base, normal_load=fz, normal_load_variance=fz_variance,
                           strain_amplitude=c.strain_amplitude, mu_tread=result.mu,
                           mu_tread_variance=result.mu_variance, mu_estimate=level,
                           mu_estimate_variance=level_variance)
        return PreparedPass(TreadResult(stamp, Status(int(result.status)), wrench, friction,
                                        result.reason, result, '', measured),
                            measured_variance, fz, pressure_variance, calibrated, slopes,
                            bool(np.any(np.asarray(profile.lateral, dtype=float) != 0.0)),
                            centre, (speed, tilt, tilt_variance, moments,
                                     scaled.variance / c.tread_thickness ** 2))

    def apply_pass(self, prepared: 'PreparedPass') -> str:
        """
        Feed a prepared pass to the filters; return what the friction filter did.

        A valid pass with a contact length updates the load filter (I2, I5) at the body
        acceleration of the latest cycle at its stamp; its residual moments join the pooled
        noise correlation (I7); a pass with a sliding part updates the friction filter (its
        adhesion part with heinrich_kluppel, I9) and the velocity offset (I10); a pass without
        one only lets the friction variance grow. It also becomes the ``mu_tread`` of later
        cycles.
        """
        result = prepared.result
        if result.status == TreadStatus.INVALID_INPUT:
            return ''
        stamp, profile = result.stamp, result.profile
        # The last valid profile sets mu_tread: NaN when it had no sliding part.
        self._mu_tread = profile.mu
        self._mu_tread_variance = profile.mu_variance
        if math.isfinite(result.measured_load):
            acceleration = self.acceleration_at(stamp)
            load = self._load.update(stamp, result.measured_load, prepared.measured_variance,
                                     acceleration)
            self.load_updates[load.verdict.value] += 1
            self._observe('load', stamp, self._load)
            if self.load_listener is not None and load.verdict != Verdict.REJECTED \
                    and prepared.calibrated_load > 0.0:
                self.load_listener(LoadMeasurement(
                    stamp, prepared.calibrated_load, prepared.measured_variance, acceleration,
                    load.coefficients[1:]))
        self._pool_noise(profile.moments)
        share = 1.0
        if self._tilt.enabled and math.isfinite(prepared.tilt[0]):
            share = self._tilt.remaining(stamp, prepared.tilt[0])
        update = self._update_friction(stamp, profile, prepared.pressure_variance, share)
        if update:
            self._observe('level', stamp, self._friction)
        self._update_force_error(stamp, profile)
        self._update_offset(stamp, profile)
        self._update_gain(stamp, prepared)
        self._update_relaxation(stamp, prepared)
        self._update_tilt(stamp, prepared)
        return update

    def _observe(self, kind: str, stamp: float, filter_) -> None:
        observer = self.innovation_observer
        if observer is not None:
            # A filter that records nothing (NaN) is not judged, rather than an error.
            observer(kind, stamp, getattr(filter_, 'last_innovation', math.nan),
                     getattr(filter_, 'last_innovation_variance', math.nan),
                     getattr(filter_, 'last_gated', False))

    def _model_force(self, raw: tuple, wheel_speed: float, patch: ContactPatch, mu: float,
                     offset: tuple, radius: float) -> tuple[float, float]:
        c = self._config
        # The radius the cycle's slip was taken with: the offset explains what it leaves.
        slip = slip_state_floats(raw[0] + offset[0], raw[1] + offset[1], wheel_speed,
                                 radius, c.min_speed)
        angle = max(-_MAX_SLIP_ANGLE, min(_MAX_SLIP_ANGLE, slip[1]))
        fx, fy = combined_slip_floats(self._material, patch, slip[0], angle, camber=c.camber,
                                      mu=mu, strain_cap=False)[:2]
        return fx, fy

    def _cycle_at(self, stamp: float) -> Optional[tuple]:
        """
        Return the inputs and forces of the latest OK cycle stamped at or before ``stamp``.

        By stamp, not by arrival: a pass that arrives after later cycles (live topics) is
        compared with the cycle of its own time, as when the bag is processed in stamp order.
        """
        kept = self._cycle_inputs
        at = bisect.bisect_right([entry[0] for entry in kept], stamp) if kept else 0
        return kept[at - 1] if at > 0 else None

    def _model_variance(self, fz, rates=None):
        """
        Return the model force error's variance (Fx, Fy) [N^2] at the load ``fz`` [N] (I16).

        ``force_model_error`` of Fz with ``force_model_error_source: parameter``, the measured
        relative variance per axis with ``measured``, and at the cycle's force ``rates``
        [1/s] with ``measured_rate``; floats or a block's arrays.
        """
        if self._measured_floor:
            vx, vy = self._force_error.variance if rates is None \
                else self._force_error.variance_at(*rates)
            return vx * fz * fz, vy * fz * fz
        var = (self._config.force_model_error * fz) ** 2
        return var, var

    def _update_force_error(self, stamp: float, result: ProfileResult) -> None:
        """
        Take this pass's tread force against the model force of its cycle (I16).

        The same pair the velocity offset's innovation is (I10), before the offset moves, and
        relative to the cycle's load: the model error a cycle's force carries.
        """
        inputs = self._cycle_at(stamp)
        if inputs is None or result.fx is None or not 0.0 <= stamp - inputs[0] <= _OFFSET_MAX_AGE:
            return
        fz = inputs[3].normal_load
        rates = (0.0, 0.0)
        if self._rate_floor:
            kept = self._force_rates
            at = bisect.bisect_right([entry[0] for entry in kept], inputs[0])
            if at and kept[at - 1][0] == inputs[0]:
                rates = kept[at - 1][3:5]
        self._force_error.update((result.fx - inputs[5]) / fz, (result.fy - inputs[6]) / fz,
                                 *rates)

    def _update_offset(self, stamp: float, result: ProfileResult) -> None:
        """
        Update the wheel-velocity offset from this pass's measured force (tag I10).

        The innovation is the tread force minus the model force of the latest cycle; the
        Jacobian dF/db comes from central differences of the steady-state model at that
        cycle's inputs (four model calls per pass, at the pass rate only).
        """
        inputs = self._cycle_at(stamp)
        if not self._offset.enabled or inputs is None or result.fx is None:
            return
        cycle_stamp, raw, wheel_speed, patch, mu, fx, fy = inputs[:7]
        radius = inputs[9]
        if not 0.0 <= stamp - cycle_stamp <= _OFFSET_MAX_AGE:
            return
        b = self._offset.at(cycle_stamp)
        h = _OFFSET_STEP
        columns = []
        for axis in (0, 1):
            up = (b[0] + h, b[1]) if axis == 0 else (b[0], b[1] + h)
            down = (b[0] - h, b[1]) if axis == 0 else (b[0], b[1] - h)
            f_up = self._model_force(raw, wheel_speed, patch, mu, up, radius)
            f_down = self._model_force(raw, wheel_speed, patch, mu, down, radius)
            columns.append(((f_up[0] - f_down[0]) / (2.0 * h), (f_up[1] - f_down[1]) / (2.0 * h)))
        jacobian = ((columns[0][0], columns[1][0]), (columns[0][1], columns[1][1]))
        noise = (self._config.force_model_error * patch.normal_load) ** 2
        self._offset.update(stamp, (result.fx - fx, result.fy - fy), jacobian, noise)

    def _update_gain(self, stamp: float, prepared: 'PreparedPass') -> None:
        """
        Update the tread sensor's gain from this pass's adhesion slope (tread_gain).

        A sticking bristle's deformation grows with the distance from the leading edge at the
        theoretical slip (Pacejka sec. 3.2): laterally ``-v_y / V_c`` with ``V_c = omega R_e``
        the circumferential speed, known from the wheel speed and the measured velocity of the
        pass's cycle. The reported slope is G times that. The lateral
        axis is used: its slip does not depend on the rolling radius, whose error would
        dominate a longitudinal slip near free rolling.
        """
        if prepared.slopes is None:
            return
        inputs = self._cycle_at(stamp)
        if inputs is None or not 0.0 <= stamp - inputs[0] <= _OFFSET_MAX_AGE:
            return
        raw, wheel_speed = inputs[1:3]
        load = inputs[3].normal_load
        radius = self._radius.radius_at(stamp, load)[0]
        vc = wheel_speed * radius
        if not abs(vc) > self._config.min_speed:
            return
        gain, gain_variance = self._gain.at(stamp)
        self._update_radius(stamp, prepared.slopes, raw[0], wheel_speed, radius, load, gain,
                            gain_variance)
        # The measured velocity, without the offset of I10: that offset is fitted to the
        # passes' forces, which carry the gain and the level's bias (a sustained turn's passes
        # slide), and would feed them back into the gain.
        slip = -raw[1] / abs(vc)
        if not (prepared.lateral and abs(slip) >= _GAIN_MIN_SLIP):
            return
        slope, slope_variance = prepared.slopes[1], prepared.slopes[3]
        variance = slope_variance + gain * gain * (
            _GAIN_SLIP_NOISE ** 2 + (_GAIN_SLIP_SHARE * slip) ** 2)
        verdict = self._gain.update(stamp, slope, slip, variance)
        self.gain_updates[verdict.value] += 1

    def _update_relaxation(self, stamp: float, prepared: 'PreparedPass') -> None:
        """
        Update the relaxation length from the lag of this pass's lateral slope (I14).

        The slope (divided by the gain of I13) is the slip the bristles' bases saw when the
        element crossed the middle of the fitted samples, ``(l - x_m) / V_c`` before the
        stamp: the kinematic slip of the cycles (measured velocity, without the offset of
        I10, as for the gain) through the recurrence at the carcass's lag ``sigma - l/3``.
        """
        if not self._relaxation.enabled or prepared.slopes is None or not prepared.lateral:
            return
        inputs = self._cycle_at(stamp)
        if inputs is None or not 0.0 <= stamp - inputs[0] <= _OFFSET_MAX_AGE:
            return
        radius = self._radius.radius_at(stamp, inputs[3].normal_load)[0]
        vc = abs(inputs[2] * radius)
        length = prepared.result.profile.contact_length
        centre = prepared.adhesion_centre
        if not (vc > self._config.min_speed and 0.0 < length < math.inf
                and 0.0 <= centre <= length):
            return
        sigma = self._relaxation.at(stamp)[0]
        # A sliding trailing edge softens the brush: the carcass deflects by the tangent
        # stiffness, C_t / C = lambda^2 with lambda the adhesion share (Fiala's parabola), so
        # its lag shrinks by that (the small-slip sigma is what is learned).
        breakaway = prepared.result.profile.breakaway
        share = min(max(breakaway / length, 0.0), 1.0) if math.isfinite(breakaway) else 1.0
        tangent = share * share
        lag = max((sigma - length / 3.0) * tangent, _RELAX_BOUNDS[0])
        until = stamp - (length - centre) / vc
        start = until - _RELAX_WINDOW * lag / vc
        rows = []
        for row in reversed(self._slip_history):
            rows.append(row)
            if row[0] <= start:
                break
        else:
            return  # the kept cycles do not reach back over the window
        rows.reverse()
        slips = [(t, speed, -v_lat / abs(wheel * radius) if wheel != 0.0 else 0.0)
                 for t, speed, v_lat, wheel in rows]
        relaxed = relaxed_slip(slips, lag, until, _MAX_TRANSIENT_GAP)
        gain = self._gain.at(stamp)[0]
        if relaxed is None or not gain > 0.0:
            return
        slip, derivative = relaxed
        derivative *= tangent
        variance = prepared.slopes[3] / (gain * gain) + _RELAX_SLIP_NOISE ** 2 \
            + (_RELAX_SLIP_SHARE * slip) ** 2
        verdict = self._relaxation.update(stamp, prepared.slopes[1] / gain, slip, derivative,
                                          variance, _RELAX_EXCITATION)
        self.relaxation_updates[verdict.value] += 1

    def _update_radius(self, stamp: float, slopes: tuple, v_long: float, wheel_speed: float,
                       radius: float, load: float, gain: float, gain_variance: float) -> None:
        """
        Update the rolling radius from the longitudinal adhesion slope (effective_radius_std).

        The slope divided by the gain is the theoretical slip ``1 - v_x / (omega R_e)``
        (Pacejka sec. 3.2): near free rolling it pins R_e, whose error of dR moves the slip by
        ``v_x dR / (omega R_e^2)``, about dR / R_e. ``radius`` [m] is the current R_e at the
        cycle's ``load`` [N], where the pass measures R_e (the radius at the reference load and
        its fall with load, :class:`~.rolling_radius.RadiusFilter`); linearised there (an
        extended Kalman step). The measured velocity is used without the estimated offset of
        I10: that offset is learned from the same forces and would absorb what the radius
        explains.
        """
        if not self._radius.enabled or gain <= 0.0:
            return
        slip = slopes[0] / gain
        predicted = 1.0 - v_long / (wheel_speed * radius)
        if not (abs(slip) <= _RADIUS_MAX_SLIP and abs(predicted) <= _RADIUS_MAX_SLIP):
            return
        h = v_long / (wheel_speed * radius * radius)
        gain_share = slip * slip * gain_variance / (gain * gain) if gain_variance > 0.0 else 0.0
        variance = slopes[2] / (gain * gain) + gain_share + _GAIN_SLIP_NOISE ** 2 \
            + (_GAIN_SLIP_SHARE * slip) ** 2
        verdict = self._radius.update(stamp, slip - predicted + h * radius, h, load, variance)
        self.radius_updates[verdict.value] += 1

    def _tilt_moments(self, profile: TreadProfile, result: ProfileResult, edge: float = 0.0):
        """
        Return the sliding zone's moments of I15 for ``profile`` (gain taken out).

        A :class:`SlidingZone` where the edge exponent is learned (the shape filter), else the
        :class:`TiltMoments` of the family in use (the sine family's at ``edge`` above 0).
        """
        c = self._config
        lon = np.asarray(profile.longitudinal, dtype=float)
        lat = np.asarray(profile.lateral, dtype=float)
        if lat.size == 0:
            lat = np.zeros_like(lon)
        xi = profile.x_start + profile.x_increment * np.arange(lon.size)
        gx, gy = lon / c.tread_thickness, lat / c.tread_thickness
        secant = 2.0 * self._material.energy_derivative(3.0 + gx * gx + gy * gy)
        tangent = self._material.shear_tangent(np.hypot(gx, gy))
        tau = np.stack((secant * gx, secant * gy))
        if isinstance(self._tilt, ShapeFilter):
            return sliding_zone(xi, result.contact_length, tau, tangent, result.breakaway)
        return tilt_moments(xi, result.contact_length, c.pressure_exponent, tau, tangent,
                            result.breakaway, edge)

    def _update_tilt(self, stamp: float, prepared: 'PreparedPass') -> None:
        """Feed one pass's sliding zone to the pressure's lean (I15)."""
        speed, tilt, _, moments, noise = prepared.tilt
        if moments is None or not self._tilt.enabled:
            return
        result = prepared.result.profile
        shape = isinstance(self._tilt, ShapeFilter)
        if shape and not moments.start <= self._config.pressure_edge_anchor:
            # A zone behind the anchor sees only the trailing edge's fall, which a family
            # fitted to it extrapolates to the front wrongly (docs/accuracy.md measures it).
            self.tilt_updates['short'] += 1
            return
        if not noise > 0.0:
            # Unknown sample noise: the residual scale of the fit at the current shape.
            dof = moments.samples * 2 - (4 if shape else 2)
            chi = moments.chi2(self._tilt.edge(stamp)[0], tilt) if shape \
                else moments.chi2(tilt)
            noise = chi / dof if dof > 0 else math.nan
        if shape:
            estimate = pass_shape(moments, noise, result.noise_correlation)
        else:
            estimate = pass_tilt(moments, noise, result.noise_correlation)
        if estimate is None:
            self.tilt_updates['rejected'] += 1
            return
        verdict = self._tilt.update(stamp, speed, estimate[0], estimate[1])
        self.tilt_updates[verdict.value] += 1

    def _update_friction(self, stamp: float, result: ProfileResult,
                         pressure_variance: float, shape_share: float = 1.0) -> str:
        """
        Feed one valid pass to the friction filter; return what the filter did.

        ``pressure_variance`` [-] is the relative variance of the pass's pressure scale p0,
        from the load and contact length it was inverted with (mu = stress / pressure);
        ``shape_share`` [-] what is left of the pressure shape's prior uncertainty where its
        lean is learned (I15): the pass's leverage on the shared bias is scaled by it.
        """
        c = self._config
        if c.mu_source == 'parameter':
            return ''
        if result.status != TreadStatus.OK:
            self._friction.predict(stamp)
            return ''
        z = result.mu
        mu_h = 0.0
        basis = 0.0
        if self._fall_shape.active:
            # The pass measures the sliding friction at the sliding speed of its cycle (I12).
            inputs = self._cycle_at(stamp)
            if inputs is None:
                self._friction.predict(stamp)
                return ''
            basis = self._fall_shape.basis(inputs[8])
        if c.sliding_friction == 'heinrich_kluppel':
            inputs = self._cycle_at(stamp)
            mu_h = inputs[7] if inputs is not None else math.nan
            if not math.isfinite(mu_h):
                # No sliding speed known yet: the adhesion part cannot be separated.
                self._friction.predict(stamp)
                return ''
            z -= mu_h
        variance = result.mu_variance
        if pressure_variance > 0.0:
            # mu = stress / pressure: this pass's pressure error enters in ratio.
            variance += result.mu * result.mu * pressure_variance
        # A pressure-shape error of a fraction of p0 biases mu by that times the leverage:
        # the bias state of the filter, shared by the passes, not noise of each.
        leverage = result.pressure_leverage if math.isfinite(result.pressure_leverage) else 1.0
        return self._friction.update(stamp, z, variance, leverage * shape_share, basis).value
