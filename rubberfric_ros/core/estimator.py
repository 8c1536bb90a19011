"""
The per-cycle tire estimator as a plain class: what the ROS node runs, usable without ROS.

One :meth:`TireEstimator.cycle` per wheel-speed sample (design.md, Cycle):

1. checks: finite wheel speed; latest velocity (and steering, unless ``steering_joint`` is
   empty) present and within ``max_input_age`` of the wheel-speed stamp, older or newer
   -> else STALE_INPUT; non-finite or flagged input -> INVALID_INPUT;
2. kinematics (A1): wheel-frame velocity, slip ratio, slip angle, sliding speed; below
   ``min_speed`` -> LOW_SPEED (no wrench);
3. hysteresis friction mu_H and flash temperature from the precomputed FrictionTable at the
   sliding speed (C2, E2-E4);
4. the sliding friction of the brush model: ``mu`` (constant) or ``mu_adhesion + mu_H``
   (heinrich_kluppel, A10);
5. the combined-slip modified brush model (B8): Fx, Fy, Mz, adhesion fraction.

:meth:`TireEstimator.tread` inverts one tread-deformation profile (:mod:`.tread`). Field values
in results that could not be computed (stale or invalid inputs) are NaN; the status says why.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace
import enum
import math
import time
from typing import Optional

from rubberfric_ros.core.brush import combined_slip, ContactPatch
from rubberfric_ros.core.flash import ThermalProperties
from rubberfric_ros.core.friction_table import FrictionTable
from rubberfric_ros.core.hyperelastic import LopezPamies
from rubberfric_ros.core.hysteresis import SinusoidSurface
from rubberfric_ros.core.kinematics import slip_state, wheel_frame_velocity
from rubberfric_ros.core.params import check_value, PARAMETERS, PARAMETERS_BY_NAME
from rubberfric_ros.core.tread import analyse_profile, ProfileResult, TreadProfile, TreadStatus
from rubberfric_ros.core.viscoelastic import PayneFSLS
from rubberfric_ros.core.wlf import WLF

__all__ = ['Status', 'EstimatorConfig', 'VelocitySample', 'SteeringSample', 'Wrench',
           'FrictionFields', 'CycleResult', 'TreadResult', 'TireEstimator',
           'TreadProfile']

# Keep the slip angle inside the brush model's open domain (-pi/2, pi/2) when v_long = 0.
_MAX_SLIP_ANGLE = 0.5 * math.pi - 1e-9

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
    wheel_x: float = _DEFAULTS['wheel_x']
    wheel_y: float = _DEFAULTS['wheel_y']
    effective_radius: float = _DEFAULTS['effective_radius']
    normal_load: float = _DEFAULTS['normal_load']
    contact_length: float = _DEFAULTS['contact_length']
    contact_width: float = _DEFAULTS['contact_width']
    tread_thickness: float = _DEFAULTS['tread_thickness']
    camber: float = _DEFAULTS['camber']
    sliding_friction: str = _DEFAULTS['sliding_friction']
    mu: float = _DEFAULTS['mu']
    mu_adhesion: float = _DEFAULTS['mu_adhesion']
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

    def patch(self, mu: Optional[float] = None) -> ContactPatch:
        """Return the contact patch; its radius (camber only) is ``effective_radius``."""
        return ContactPatch(self.normal_load, self.mu if mu is None else mu, self.contact_width,
                            self.contact_length, self.tread_thickness, self.effective_radius)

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
    so that cycles report INVALID_INPUT until a good one arrives).
    """

    stamp: float
    vx: float
    vy: float
    yaw_rate: float
    reason: str = ''


@dataclass(frozen=True)
class SteeringSample:
    """Road-wheel angle [rad, + left] at ``stamp`` [s]; ``reason`` as in VelocitySample."""

    stamp: float
    angle: float
    reason: str = ''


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


FRICTION_FIELD_NAMES = tuple(f.name for f in fields(FrictionFields))


@dataclass(frozen=True)
class CycleResult:
    """
    Outcome of one wheel-speed cycle.

    ``wrench`` is the model's contact wrench, None unless ``status`` is OK; ``friction`` always
    filled; ``reason`` says why for any status but OK; ``table_clamped`` is True when the
    sliding speed lay outside the friction table's speed axis; ``compute_time`` [s] the time
    spent in :meth:`TireEstimator.cycle`.
    """

    stamp: float
    status: Status
    wrench: Optional[Wrench]
    friction: FrictionFields
    reason: str = ''
    table_clamped: bool = False
    compute_time: float = 0.0


@dataclass(frozen=True)
class TreadResult:
    """
    Outcome of one tread-deformation profile.

    ``wrench`` is the tread wrench (None when the profile is invalid; Fz is the configured
    normal load); ``friction`` the model fields of the latest cycle with ``mu_tread`` and
    ``mu_tread_variance`` of this profile (NaN unless ``status`` is OK); ``profile`` the
    detailed inversion.
    """

    stamp: float
    status: Status
    wrench: Optional[Wrench]
    friction: FrictionFields
    reason: str
    profile: ProfileResult


class TireEstimator:
    """
    The estimator of one tire: configure, then call :meth:`cycle` and :meth:`tread`.

    Configuration changes are staged (:meth:`stage`) and take effect at the start of the next
    cycle or tread call; the friction table is rebuilt only when one of its inputs changed.
    """

    def __init__(self, config: Optional[EstimatorConfig] = None) -> None:
        """Create the estimator; raise ValueError when ``config`` is invalid."""
        config = EstimatorConfig() if config is None else config
        reason = config.validate()
        if reason is not None:
            raise ValueError(reason)
        self._pending: Optional[tuple[EstimatorConfig, FrictionTable]] = None
        self.table_builds = 0
        self._apply(config, config.build_table())
        self.table_builds = 1
        self._mu_tread = math.nan
        self._mu_tread_variance = math.nan
        self._last: Optional[FrictionFields] = None

    @property
    def config(self) -> EstimatorConfig:
        """Return the config in effect (a staged one applies at the next call)."""
        return self._config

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
        self._config = config
        self._table = table
        self._max_table_speed = float(table.speeds[-1])
        self._material = config.material()
        self._patch = config.patch()
        self._needs_steering = config.steering_joint != ''

    def _apply_pending(self) -> None:
        if self._pending is not None:
            self._apply(*self._pending)
            self._pending = None

    def _fields(self, **values: float) -> FrictionFields:
        c = self._config
        base = {name: math.nan for name in FRICTION_FIELD_NAMES}
        base.update(normal_load=c.normal_load, strain_amplitude=c.strain_amplitude,
                    mu_tread=self._mu_tread, mu_tread_variance=self._mu_tread_variance)
        if c.sliding_friction == 'constant':
            base['mu_peak'] = c.mu
        base.update(values)
        return FrictionFields(**base)

    def _refuse(self, stamp: float, status: Status, reason: str, start: float) -> CycleResult:
        fields_ = self._fields()
        # A tread pass reports the model fields of the latest cycle: after a refused cycle
        # those are unknown (NaN), not the values of the last cycle that computed.
        self._last = fields_
        return CycleResult(stamp, status, None, fields_, reason,
                           compute_time=time.perf_counter() - start)

    def invalid(self, stamp: float, reason: str) -> CycleResult:
        """Return the INVALID_INPUT result of a wheel-speed message that could not be read."""
        self._apply_pending()
        return self._refuse(float(stamp), Status.INVALID_INPUT, reason, time.perf_counter())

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

    def cycle(self, stamp: float, wheel_speed: float, velocity: Optional[VelocitySample],
              steering: Optional[SteeringSample] = None) -> CycleResult:
        """
        Run one cycle at ``stamp`` [s] for the wheel spin rate ``wheel_speed`` [rad/s].

        ``velocity`` and ``steering`` are the latest samples received (None: none yet);
        ``steering`` is ignored when ``steering_joint`` is empty (the wheel does not steer).
        """
        start = time.perf_counter()
        self._apply_pending()
        c = self._config
        stamp = float(stamp)
        if not math.isfinite(stamp):
            return self._refuse(stamp, Status.INVALID_INPUT, 'stamp is not finite', start)
        if not math.isfinite(wheel_speed):
            return self._refuse(stamp, Status.INVALID_INPUT,
                                f'wheel speed is not finite ({wheel_speed!r})', start)
        problem = self._check_input('vehicle_velocity', velocity, stamp)
        if problem is None and self._needs_steering:
            problem = self._check_input('steering', steering, stamp)
        if problem is not None:
            return self._refuse(stamp, problem[0], problem[1], start)
        assert velocity is not None
        angle = steering.angle if self._needs_steering and steering is not None else 0.0
        if not (math.isfinite(velocity.vx) and math.isfinite(velocity.vy)
                and math.isfinite(velocity.yaw_rate)):
            return self._refuse(stamp, Status.INVALID_INPUT, 'vehicle_velocity is not finite',
                                start)
        if not math.isfinite(angle):
            return self._refuse(stamp, Status.INVALID_INPUT, 'steering angle is not finite',
                                start)
        v_long, v_lat = wheel_frame_velocity(velocity.vx, velocity.vy, velocity.yaw_rate,
                                             c.wheel_x, c.wheel_y, angle)
        slip = slip_state(v_long, v_lat, wheel_speed, c.effective_radius, c.min_speed)
        slip_ratio = float(slip.slip_ratio)
        slip_angle = max(-_MAX_SLIP_ANGLE, min(_MAX_SLIP_ANGLE, float(slip.slip_angle)))
        sliding = float(slip.sliding_velocity)
        if not (math.isfinite(sliding) and math.isfinite(float(slip.wheel_centre_speed))):
            # Finite inputs near the float limit (1e308 m/s) overflow: nothing finite to report.
            return self._refuse(stamp, Status.INVALID_INPUT,
                                'speeds too large: the slip kinematics overflow', start)
        looked_up = self._table.lookup(sliding, c.strain_amplitude, c.temperature)
        mu_h = looked_up.mu_hysteresis
        mu_slide = c.mu if c.sliding_friction == 'constant' else c.mu_adhesion + mu_h
        # Below the speed axis mu_H is flat (the quasi-static limit): only speeds above it count.
        clamped = looked_up.clamped and sliding > self._max_table_speed
        common = {'slip_ratio': slip_ratio, 'slip_angle': slip_angle, 'mu_peak': mu_slide,
                  'mu_hysteresis': mu_h, 'sliding_velocity': sliding,
                  'flash_temperature': looked_up.flash_temperature}
        if bool(slip.low_speed):
            fields_ = self._fields(**common)
            self._last = fields_
            return CycleResult(stamp, Status.LOW_SPEED, None, fields_,
                               f'wheel-centre speed {float(slip.wheel_centre_speed):.3f} m/s '
                               f'is below min_speed {c.min_speed:g} m/s', clamped,
                               time.perf_counter() - start)
        result = combined_slip(self._material, self._patch, slip_ratio, slip_angle,
                               camber=c.camber, mu=mu_slide)
        fx, fy, mz = float(result.fx), float(result.fy), float(result.mz)
        # Every field known: built directly (this is the 1 kHz path).
        fields_ = FrictionFields(slip_ratio, slip_angle, c.normal_load,
                                 float(result.adhesion_fraction),
                                 math.hypot(fx, fy) / c.normal_load, mu_slide, mu_h, sliding,
                                 c.strain_amplitude, looked_up.flash_temperature,
                                 self._mu_tread, self._mu_tread_variance)
        self._last = fields_
        return CycleResult(stamp, Status.OK, Wrench(fx, fy, c.normal_load, mz), fields_, '',
                           clamped, time.perf_counter() - start)

    def tread(self, stamp: float, profile: TreadProfile) -> TreadResult:
        """Invert one tread-deformation profile received at ``stamp`` [s] (:mod:`.tread`)."""
        self._apply_pending()
        c = self._config
        result = analyse_profile(self._material, profile, c.tread_thickness, c.contact_width,
                                 c.normal_load, c.contact_length)
        if result.status == TreadStatus.INVALID_INPUT:
            wrench = None
        else:
            # The last valid profile sets mu_tread: NaN when it had no sliding part.
            self._mu_tread = result.mu
            self._mu_tread_variance = result.mu_variance
            wrench = Wrench(float(result.fx), float(result.fy), c.normal_load, float(result.mz))
        base = self._last if self._last is not None else self._fields()
        friction = replace(base, normal_load=c.normal_load, strain_amplitude=c.strain_amplitude,
                           mu_tread=result.mu, mu_tread_variance=result.mu_variance)
        return TreadResult(float(stamp), Status(int(result.status)), wrench, friction,
                           result.reason, result)
