"""
The estimator node: rclpy shell around :class:`rubberfric_ros.core.estimator.TireEstimator`.

It converts messages, keeps the latest velocity and steering samples, owns the parameters (every
one declared from :data:`rubberfric_ros.core.params.PARAMETERS` with its range), publishes and
reports diagnostics; the physics is in the core. Topics, QoS and the cycle: ``docs/node.md``.
"""

from __future__ import annotations

from collections import Counter, deque
from dataclasses import replace
import math
import os
import sys
import time
from typing import Optional

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import TwistStamped, WrenchStamped
import numpy as np
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor, ParameterType, \
    SetParametersResult
import rclpy
from rclpy.clock import Clock, ClockType
from rclpy.exceptions import InvalidParameterTypeException, InvalidParameterValueException, \
    ParameterUninitializedException
from rclpy.executors import ExternalShutdownException
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import qos_profile_sensor_data, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from rubberfric_msgs.msg import FrictionEstimate, TreadDeformation

from rubberfric_ros.core.estimator import EstimatorConfig, Status, TireEstimator, TreadProfile
from rubberfric_ros.core.params import PARAMETERS, PARAMETERS_BY_NAME, ParamSpec
from rubberfric_ros.core.sync import LatestSampleSync
from rubberfric_ros.node.conversions import friction_message, read_steering, read_tread, \
    read_velocity, read_wheel_speed, Rejection, stamp_seconds, wrench_message
from sensor_msgs.msg import JointState

__all__ = ['EstimatorNode', 'ConfigError', 'main', 'OUTPUT_QOS']

OUTPUT_QOS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
# Reliable inputs are chosen so that nothing is lost: a queue of 10 overflowed (and dropped
# messages despite "reliable") whenever the node fell 10 ms behind a 1 kHz stream.
_RELIABLE_INPUT_QOS = QoSProfile(depth=200, reliability=ReliabilityPolicy.RELIABLE)
_PARAMETER_TYPES = {float: ParameterType.PARAMETER_DOUBLE, str: ParameterType.PARAMETER_STRING,
                    bool: ParameterType.PARAMETER_BOOL, int: ParameterType.PARAMETER_INTEGER}
# Cycle times kept for the statistics of one diagnostics period (1 kHz for a few seconds).
_TIMING_WINDOW = 10000
_STATUS_KEYS = {status: status.name.lower() for status in Status}


class ConfigError(RuntimeError):
    """The parameters given at start cannot be used; the message says which and why."""


def descriptor(spec: ParamSpec) -> ParameterDescriptor:
    """Return the ROS parameter descriptor of one table entry (description, range)."""
    text = spec.description
    if spec.choices:
        text += f' (one of: {", ".join(spec.choices)})'
    desc = ParameterDescriptor(name=spec.name, type=_PARAMETER_TYPES[spec.kind],
                               description=text, read_only=spec.read_only)
    if spec.kind is float:
        desc.floating_point_range = [FloatingPointRange(
            from_value=float(spec.minimum), to_value=float(spec.maximum), step=0.0)]
    if spec.choices:
        desc.additional_constraints = 'one of: ' + ', '.join(spec.choices)
    return desc


class EstimatorNode(Node):
    """One tire's estimator: subscribes to the four inputs, publishes wrenches and friction."""

    def __init__(self, node_name: str = 'estimator', **kwargs) -> None:
        """Declare the parameters, build the core, create the topics; raise ConfigError."""
        super().__init__(node_name, **kwargs)
        values = {}
        for spec in PARAMETERS:
            try:
                value = self.declare_parameter(spec.name, spec.default, descriptor(spec)).value
            except (InvalidParameterValueException, InvalidParameterTypeException,
                    ParameterUninitializedException) as error:
                raise ConfigError(f'parameter {spec.name}: {error}') from error
            values[spec.name] = value
        try:
            config = EstimatorConfig.from_parameters(values)
        except (TypeError, ValueError) as error:
            raise ConfigError(str(error)) from error
        reason = config.validate()
        if reason is not None:
            raise ConfigError(reason)
        self._estimator = TireEstimator(config)
        self._config = config
        # Samples ahead of a new timeline by more than max_input_age are dropped on a jump.
        self._sync = LatestSampleSync(future_tolerance=config.max_input_age)
        self._rejected: Counter = Counter()
        self._statuses: Counter = Counter()
        self._tread_statuses: Counter = Counter()
        self._last_rejection = ''
        self._cycle_times: deque = deque(maxlen=_TIMING_WINDOW)
        self._last_wheel_stamp = math.nan
        self._last_wheel_wall = math.nan
        self._table_clamped = 0
        self.cycles = 0

        qos = qos_profile_sensor_data if config.input_qos == 'sensor_data' \
            else _RELIABLE_INPUT_QOS
        self.create_subscription(JointState, 'wheel_speed', self._on_wheel_speed, qos)
        self.create_subscription(TwistStamped, 'vehicle_velocity', self._on_velocity, qos)
        self.create_subscription(JointState, 'steering', self._on_steering, qos)
        self.create_subscription(TreadDeformation, 'tread_deformation', self._on_tread, qos)
        self._contact_pub = self.create_publisher(WrenchStamped, 'contact_wrench', OUTPUT_QOS)
        self._tread_pub = self.create_publisher(WrenchStamped, 'tread_wrench', OUTPUT_QOS)
        self._friction_pub = self.create_publisher(FrictionEstimate, 'friction', OUTPUT_QOS)
        # Reused for every cycle (publish serialises at once): no message construction at 1 kHz.
        self._contact_msg = WrenchStamped()
        self._friction_msg = FrictionEstimate()
        self._diagnostics_pub = self.create_publisher(DiagnosticArray, '/diagnostics',
                                                      OUTPUT_QOS)
        self._diagnostics_timer = self._make_diagnostics_timer(config.diagnostics_period)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.get_logger().info(
            f'estimator ready: wheel_joint={config.wheel_joint!r}, '
            f'steering_joint={config.steering_joint!r}, tire_frame={config.tire_frame!r}, '
            f'input_qos={config.input_qos}, sliding_friction={config.sliding_friction}')

    def _make_diagnostics_timer(self, period: float):
        # Steady clock: with use_sim_time a /clock that jumps back (a looped bag) would stall a
        # ROS-time timer until simulated time caught up again.
        return self.create_timer(period, self.publish_diagnostics,
                                 clock=Clock(clock_type=ClockType.STEADY_TIME))

    # Parameters -----------------------------------------------------------------------------

    def _on_set_parameters(self, parameters: list[Parameter]) -> SetParametersResult:
        """Accept a live change only if the whole resulting config is valid."""
        changes = {}
        for parameter in parameters:
            spec = PARAMETERS_BY_NAME.get(parameter.name)
            if spec is None:
                continue
            if spec.read_only:
                return SetParametersResult(
                    successful=False, reason=f'{spec.name} is read-only (set it at start)')
            changes[spec.name] = parameter.value
        if not changes:
            return SetParametersResult(successful=True)
        try:
            config = self._config.with_parameters(changes)
        except (TypeError, ValueError) as error:
            return SetParametersResult(successful=False, reason=str(error))
        # Staged in the core: it applies at the start of the next cycle.
        reason = self._estimator.stage(config)
        if reason is not None:
            self.get_logger().warning(f'parameter change refused: {reason}')
            return SetParametersResult(successful=False, reason=reason)
        if config.diagnostics_period != self._config.diagnostics_period:
            self._diagnostics_timer.cancel()
            self.destroy_timer(self._diagnostics_timer)
            self._diagnostics_timer = self._make_diagnostics_timer(config.diagnostics_period)
        self._sync.future_tolerance = config.max_input_age
        self._config = config
        return SetParametersResult(successful=True)

    # Inputs ---------------------------------------------------------------------------------

    def _reject(self, rejection: Rejection) -> None:
        self._rejected[rejection.key] += 1
        self._last_rejection = rejection.text

    def _on_velocity(self, msg: TwistStamped) -> None:
        sample, rejection = read_velocity(msg)
        if rejection is not None:
            self._reject(rejection)
        self._sync.put('vehicle_velocity', sample.stamp, sample)

    def _on_steering(self, msg: JointState) -> None:
        joint = self._config.steering_joint
        if not joint:
            return
        sample, rejection = read_steering(msg, joint)
        if rejection is not None:
            self._reject(rejection)
        self._sync.put('steering', sample.stamp, sample)

    def input_stamp(self, name: str) -> float:
        """Return the stamp [s] of the latest ``vehicle_velocity`` or ``steering`` (NaN: none)."""
        sample = self._sync.latest(name)
        return math.nan if sample is None else sample.stamp

    def _current_at(self, name: str, stamp: float):
        sample = self._sync.at(name, stamp, self._config.max_input_age)
        return None if sample is None else sample.value

    def _on_wheel_speed(self, msg: JointState) -> None:
        start = time.perf_counter()
        stamp = stamp_seconds(msg.header.stamp)
        jump = self._sync.observe(stamp)
        if jump > 0.0:
            # Once per jump (the stamps then move forward again), not once per message.
            self.get_logger().warning(
                f'wheel_speed stamp jumped backwards by {jump:.3f} s (bag loop or clock '
                f'reset): samples of the old timeline dropped')
        wheel_speed, rejection = read_wheel_speed(msg, self._config.wheel_joint)
        if rejection is not None:
            self._reject(rejection)
            result = self._estimator.invalid(stamp, rejection.text)
        else:
            try:
                result = self._estimator.cycle(stamp, wheel_speed,
                                               self._current_at('vehicle_velocity', stamp),
                                               self._current_at('steering', stamp))
            except (ArithmeticError, ValueError) as error:
                # A message the checks let through but the models cannot digest: report it
                # like any invalid input instead of letting the callback kill the node.
                self._reject(Rejection('wheel_speed: model error', f'model error: {error}'))
                result = self._estimator.invalid(stamp, f'model error: {error}')
        frame = self._config.tire_frame
        if result.wrench is not None:
            self._contact_pub.publish(wrench_message(msg.header.stamp, frame, result.wrench,
                                                     self._contact_msg))
        self._friction_pub.publish(friction_message(msg.header.stamp, frame, result.status,
                                                    result.friction, self._friction_msg))
        self.cycles += 1
        self._statuses[result.status] += 1
        self._table_clamped += int(result.table_clamped)
        self._last_wheel_stamp = stamp
        self._last_wheel_wall = time.monotonic()
        self._cycle_times.append(time.perf_counter() - start)

    def _on_tread(self, msg: TreadDeformation) -> None:
        stamp = stamp_seconds(msg.header.stamp)
        try:
            result = self._estimator.tread(stamp, read_tread(msg))
        except (ArithmeticError, ValueError) as error:
            # As for wheel speed: a bad profile must not kill the node.
            profile = TreadProfile(0.0, 0.0, 0.0, np.zeros(0))
            result = self._estimator.tread(stamp, profile)
            result = replace(result, reason=f'model error: {error}')
        if result.status == Status.INVALID_INPUT:
            self._reject(Rejection('tread_deformation: invalid profile',
                                   f'tread_deformation: {result.reason}'))
        self._tread_statuses[result.status] += 1
        frame = self._config.tire_frame
        if result.wrench is not None:
            self._tread_pub.publish(wrench_message(msg.header.stamp, frame, result.wrench))
        self._friction_pub.publish(
            friction_message(msg.header.stamp, frame, result.status, result.friction))

    # Diagnostics ----------------------------------------------------------------------------

    def diagnostics(self) -> DiagnosticStatus:
        """Return the current diagnostic status (input ages, counters, cycle times)."""
        status = DiagnosticStatus()
        status.name = f'{self.get_fully_qualified_name()}: tire estimator'
        status.hardware_id = self._config.tire_frame
        values: dict[str, str] = {}
        ref = self._last_wheel_stamp
        for name in ('vehicle_velocity', 'steering'):
            sample = self._sync.latest(name)
            age = ref - sample.stamp if sample is not None and math.isfinite(ref) else math.inf
            values[f'input_age.{name} [s]'] = f'{age:.6f}'
        wall = time.monotonic() - self._last_wheel_wall \
            if math.isfinite(self._last_wheel_wall) else math.inf
        values['input_age.wheel_speed (wall clock) [s]'] = f'{wall:.6f}'
        values['cycles'] = str(self.cycles)
        for code, key in _STATUS_KEYS.items():
            if code != Status.LOW_EXCITATION:
                values[f'cycles.{key}'] = str(self._statuses[code])
        for code in (Status.OK, Status.LOW_EXCITATION, Status.INVALID_INPUT):
            values[f'tread_passes.{_STATUS_KEYS[code]}'] = str(self._tread_statuses[code])
        values['rejected'] = str(sum(self._rejected.values()))
        for key in sorted(self._rejected):
            values[f'rejected.{key}'] = str(self._rejected[key])
        values['last_rejection'] = self._last_rejection
        values['friction_table.builds'] = str(self._estimator.table_builds)
        values['friction_table.clamped_cycles'] = str(self._table_clamped)
        values['sync.time_jumps'] = str(self._sync.resets)
        times = np.asarray(self._cycle_times, dtype=float) * 1e6
        if times.size:
            values['cycle_time.median [us]'] = f'{np.median(times):.1f}'
            values['cycle_time.p99 [us]'] = f'{np.percentile(times, 99):.1f}'
            values['cycle_time.max [us]'] = f'{times.max():.1f}'
        values['cycle_time.samples'] = str(times.size)
        self._cycle_times.clear()
        status.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        if not math.isfinite(self._last_wheel_wall):
            status.level = DiagnosticStatus.WARN
            status.message = 'no wheel_speed received yet'
        elif wall > 1.0:
            status.level = DiagnosticStatus.WARN
            status.message = f'no wheel_speed for {wall:.1f} s'
        else:
            bad = sum(self._statuses[s] for s in (Status.STALE_INPUT, Status.INVALID_INPUT))
            status.level = DiagnosticStatus.OK
            status.message = 'running' if not bad else \
                f'running; {bad} cycles with stale or invalid input'
        return status

    def publish_diagnostics(self) -> None:
        """Publish one DiagnosticArray on /diagnostics."""
        msg = DiagnosticArray()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.status = [self.diagnostics()]
        self._diagnostics_pub.publish(msg)


def main(args: Optional[list[str]] = None) -> int:
    """Run the node until SIGINT or SIGTERM; return the process exit code."""
    # From a venv nothing sets the ament prefix; the venv is the prefix of this install.
    if not os.environ.get('AMENT_PREFIX_PATH'):
        os.environ['AMENT_PREFIX_PATH'] = sys.prefix
    # rclpy's handlers (SIGINT and SIGTERM) shut the context down and wake the executor at
    # once: ros2 run forwards no SIGINT, so SIGTERM is how a supervisor stops us.
    try:
        rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.ALL)
    except Exception as error:  # noqa: B902 -- rclpy's argument errors share no public base
        # A bad --ros-args or an unreadable --params-file is a user mistake: one line, exit 2.
        first = str(error).strip().splitlines()[0] if str(error).strip() else repr(error)
        sys.stderr.write(f'estimator: error: bad ROS arguments: {first}\n')
        return 2
    node = None
    code = 0
    try:
        node = EstimatorNode()
        rclpy.spin(node)
    except ConfigError as error:
        rclpy.logging.get_logger('estimator').fatal(f'invalid parameters: {error}')
        code = 1
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except _rclpy.RCLError:
        # A signal can shut the context down between two waits of the executor: that is a
        # normal stop, anything else is a real error.
        if rclpy.ok():
            raise
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return code


if __name__ == '__main__':
    sys.exit(main())
