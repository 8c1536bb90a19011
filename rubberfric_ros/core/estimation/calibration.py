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
The calibration a vehicle's estimators learned from the drive, and the parameters to keep it.

:func:`learned_calibration` reads, per tire, what the filters hold now (each value with its
standard deviation; NaN for what is not learned): the vehicle mass and each tire's load-law
slope (:mod:`.load_law`, with ``vehicle_mass``), the static load and the load transfer of the
load filter, the static friction level and the fall of the sliding friction with sliding
speed (I12), the tread sensor's gain (with ``tread_gain_std`` above 0), the rolling radius
and its fall with load, eta (I13, with ``effective_radius_std`` and
``effective_radius_deflection_std`` above 0), the relaxation length (I14, with its ``_std``
above 0), the pressure's forward lean (I15, with ``pressure_tilt_std`` above 0), and the
relative bias of the friction passes. :func:`calibrated_parameters`
turns it into the parameters a node starts from (the slope, the transfer, the fall and the
mass as the new priors, their standard deviations as the new prior widths), which
:func:`rubberfric_ros.support.calibration_file.parameters_document` writes as a parameters
file in the ``vehicle.yaml`` layout. The node's ``~/save_calibration`` and ``rubberfric
calibrate`` both call these, so a calibration saved live and one computed offline from the
same drive are the same file.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
import math
from typing import Any, Iterable, Mapping, Optional

__all__ = ['TireCalibration', 'learned_calibration', 'calibrated_parameters']

_NAN = math.nan


@dataclass(frozen=True)
class TireCalibration:
    """
    What one tire learned, SI units, each value with its standard deviation (NaN: not learned).

    Field names are those of the TireCalibration message.
    """

    tire: str
    stamp: float
    passes: int
    vehicle_mass: float = _NAN
    vehicle_mass_std: float = _NAN
    static_load: float = _NAN
    static_load_std: float = _NAN
    load_transfer_x: float = _NAN
    load_transfer_x_std: float = _NAN
    load_transfer_y: float = _NAN
    load_transfer_y_std: float = _NAN
    load_law_exponent: float = _NAN
    load_law_exponent_std: float = _NAN
    load_reference: float = _NAN
    tread_gain: float = _NAN
    tread_gain_std: float = _NAN
    effective_radius: float = _NAN
    effective_radius_std: float = _NAN
    effective_radius_deflection: float = _NAN
    effective_radius_deflection_std: float = _NAN
    relaxation_length: float = _NAN
    relaxation_length_std: float = _NAN
    static_friction: float = _NAN
    static_friction_std: float = _NAN
    sliding_fall: float = _NAN
    sliding_fall_std: float = _NAN
    pressure_tilt: float = _NAN
    pressure_tilt_std: float = _NAN
    pressure_tilt_speed: float = _NAN
    pressure_tilt_speed_std: float = _NAN
    pressure_edge: float = _NAN
    pressure_edge_std: float = _NAN

    def as_dict(self) -> dict:
        """Return the fields as a plain dict."""
        return asdict(self)


def _std(variance: float) -> float:
    return math.sqrt(variance) if variance >= 0.0 else _NAN


def learned_calibration(vehicle: Any, tires: Optional[Iterable[str]] = None
                        ) -> dict[str, TireCalibration]:
    """Return ``{tire: TireCalibration}`` of a :class:`~.vehicle.VehicleEstimator` now."""
    law = vehicle.load_law
    mass, mass_std = law.mass_estimate() if law is not None else (_NAN, _NAN)
    out = {}
    wanted = None if tires is None else set(tires)
    for name, channel in vehicle.channels.items():
        if wanted is not None and name not in wanted:
            continue
        estimator = channel.estimator
        config = estimator.config
        state = estimator.load_state()
        values: dict = {'vehicle_mass': mass, 'vehicle_mass_std': mass_std,
                        'load_reference': config.normal_load}
        stamp = -math.inf
        passes = 0
        if state is not None:
            (p00, _, _), (_, p11, _), (_, _, p22) = state.covariance
            c0, c1, c2 = state.coefficients
            values.update(static_load=c0, static_load_std=_std(p00), load_transfer_x=c1,
                          load_transfer_x_std=_std(p11), load_transfer_y=c2,
                          load_transfer_y_std=_std(p22))
            stamp = state.stamp
            passes = state.passes
        if law is not None:
            theta, variance = law.thetas()[name]
            values.update(load_law_exponent=theta, load_law_exponent_std=_std(variance))
        gain, gain_variance = estimator.tread_gain()
        bias, bias_variance = estimator.friction_bias()
        if math.isfinite(gain_variance):
            # The sensor's gain, a state of its own (learned from the adhesion slopes).
            values.update(tread_gain=gain, tread_gain_std=_std(gain_variance))
        elif math.isfinite(bias):
            # The friction passes read (1 + L b) too high: b is the tread's gain error as far
            # as it is one (the pressure shape's share is not told apart from it); a learned
            # gain, a state of its own, is the better figure.
            values.update(tread_gain=1.0 + bias, tread_gain_std=_std(bias_variance))
        radius, radius_variance = estimator.rolling_radius()
        if math.isfinite(radius_variance):
            values.update(effective_radius=radius, effective_radius_std=_std(radius_variance))
            share, share_variance = estimator.rolling_radius_share()
            if math.isfinite(share_variance):
                # Its fall with load: without it a restart learns it again from its prior.
                values.update(effective_radius_deflection=share,
                              effective_radius_deflection_std=_std(share_variance))
        sigma, sigma_variance = estimator.relaxation_length()
        if math.isfinite(sigma_variance):
            # The lag of the adhesion slope behind the kinematic slip (I14).
            values.update(relaxation_length=sigma, relaxation_length_std=_std(sigma_variance))
        level, level_variance, fall, fall_variance = estimator.friction_fall()
        if math.isfinite(level):
            values.update(static_friction=level, static_friction_std=_std(level_variance))
        if math.isfinite(fall):
            # Beyond the basis's own prior, as the parameter mu_fall reads it.
            values.update(sliding_fall=fall - config.fall_shape().prior_fall,
                          sliding_fall_std=_std(fall_variance))
        k0, k0_variance, k1, k1_variance = estimator.pressure_tilt()
        if math.isfinite(k0_variance):
            # The pressure's forward lean and its rise with speed (I15).
            values.update(pressure_tilt=k0, pressure_tilt_std=_std(k0_variance),
                          pressure_tilt_speed=k1, pressure_tilt_speed_std=_std(k1_variance))
        edge, edge_variance = estimator.pressure_edge()
        if math.isfinite(edge_variance):
            # The sine family's edge exponent, learned with the lean (I15).
            values.update(pressure_edge=edge, pressure_edge_std=_std(edge_variance))
        out[name] = TireCalibration(name, stamp, passes, **values)
    return out


def calibrated_parameters(learned: Mapping[str, TireCalibration]) -> dict[str, dict]:
    """
    Return ``{tire: {parameter: value}}`` to start from this calibration ('' for one tire).

    Only learned values are written: the load-law slope (and its standard deviation, all of
    it the tire's own now: ``load_law_tire_std`` 0), the load transfer as the load filter's
    prior, the fall of the sliding friction with sliding speed (``mu_fall``, ``mu_fall_std``:
    the tread's; the static level is the road's and is not kept), the tread sensor's gain
    (``tread_gain``, ``tread_gain_std``), the rolling radius (``effective_radius``,
    ``effective_radius_std``) and its fall with load (``effective_radius_deflection``,
    ``effective_radius_deflection_std``), the relaxation length (``relaxation_length``,
    ``relaxation_length_std``), the pressure's lean (``pressure_tilt``,
    ``pressure_tilt_speed`` and their ``_std``), the sine family's edge exponent
    (``pressure_edge``, ``pressure_edge_std``), and ``vehicle_mass`` under
    the node (key ``None``) when it was learned.
    """
    out: dict = {}
    for name, cal in learned.items():
        own: dict = {}
        if math.isfinite(cal.load_law_exponent):
            own['load_law_exponent'] = float(cal.load_law_exponent)
            own['load_law_exponent_std'] = float(max(cal.load_law_exponent_std, 1e-4))
            own['load_law_tire_std'] = 0.0
        if math.isfinite(cal.load_transfer_x):
            own['load_transfer_x'] = float(cal.load_transfer_x)
            own['load_transfer_y'] = float(cal.load_transfer_y)
        if math.isfinite(cal.tread_gain) and math.isfinite(cal.tread_gain_std):
            # The gain is the sensor's: it restarts where it was, as sure as it was.
            own['tread_gain'] = float(min(max(cal.tread_gain, 0.5), 2.0))
            own['tread_gain_std'] = float(min(max(cal.tread_gain_std, 1e-4), 0.5))
        if math.isfinite(cal.effective_radius) and math.isfinite(cal.effective_radius_std):
            own['effective_radius'] = float(min(max(cal.effective_radius, 0.01), 5.0))
            own['effective_radius_std'] = float(min(max(cal.effective_radius_std, 1e-5), 0.05))
        if math.isfinite(cal.effective_radius_deflection) \
                and math.isfinite(cal.effective_radius_deflection_std):
            # eta restarts where it was, as sure as it was (a std of 0 would fix it for good).
            own['effective_radius_deflection'] = float(
                min(max(cal.effective_radius_deflection, 0.0), 1.0))
            own['effective_radius_deflection_std'] = float(
                min(max(cal.effective_radius_deflection_std, 1e-4), 1.0))
        if math.isfinite(cal.relaxation_length) and math.isfinite(cal.relaxation_length_std):
            # The carcass's: it restarts where it was, as sure as it was.
            own['relaxation_length'] = float(min(max(cal.relaxation_length, 0.01), 10.0))
            own['relaxation_length_std'] = float(min(max(cal.relaxation_length_std, 1e-4), 2.0))
        if math.isfinite(cal.sliding_fall):
            # The fall is the tread's (the road's level is not: it is not kept).
            own['mu_fall'] = float(min(max(cal.sliding_fall, -2.0), 2.0))
            own['mu_fall_std'] = float(min(max(cal.sliding_fall_std, 1e-4), 5.0))
        if math.isfinite(cal.pressure_tilt) and math.isfinite(cal.pressure_tilt_std):
            # The tire's pressure lean: it restarts where it was, as sure as it was.
            own['pressure_tilt'] = float(min(max(cal.pressure_tilt, -0.9), 0.9))
            own['pressure_tilt_std'] = float(min(max(cal.pressure_tilt_std, 1e-4), 0.9))
            own['pressure_tilt_speed'] = float(min(max(cal.pressure_tilt_speed, -0.05), 0.05))
            own['pressure_tilt_speed_std'] = float(min(max(cal.pressure_tilt_speed_std, 1e-6),
                                                       0.05))
        if math.isfinite(cal.pressure_edge) and math.isfinite(cal.pressure_edge_std):
            # The learned shape restarts where it was: the family with it, so pressure_edge.
            own['pressure_edge'] = float(min(max(cal.pressure_edge, 0.2), 6.0))
            own['pressure_edge_std'] = float(min(max(cal.pressure_edge_std, 1e-4), 3.0))
        out[name] = own
        if math.isfinite(cal.vehicle_mass):
            out[None] = {'vehicle_mass': float(cal.vehicle_mass)}
    return out
