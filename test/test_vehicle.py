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

"""The channels of a vehicle's tires (core, no ROS): pairing, fan-out, tags, errors, jumps."""

import math

from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from rubberfric_ros.core.estimation.estimator import (EstimatorConfig, Status, SteeringSample,
                                                      TireEstimator, TreadProfile,
                                                      VelocitySample)
from rubberfric_ros.core.estimation.vehicle import (in_stamp_order, tire_parameters, TireChannel,
                                                    TireCycle, VehicleEstimator)

FRONT = EstimatorConfig(wheel_joint='wheel_fl', steering_joint='steer_fl', wheel_x=1.2,
                        wheel_y=0.8, effective_radius=0.4)
REAR = EstimatorConfig(wheel_joint='wheel_rl', wheel_x=-1.4, wheel_y=0.8, effective_radius=0.4)


def test_a_channel_evaluates_each_cycle_at_its_stamp():
    channel = TireChannel(FRONT, 'fl')
    direct = TireEstimator(FRONT)
    velocities = [VelocitySample(0.00, 20.0, 0.1, 0.05), VelocitySample(0.01, 19.9, 0.3, 0.15)]
    channel.steering(SteeringSample(0.0, 0.02))
    channel.steering(SteeringSample(0.01, 0.03))
    channel.velocity(velocities[0])
    # The velocity after the stamp has not arrived: the cycle waits for it.
    assert channel.wheel_speed('t0', 0.004, 49.0) == []
    assert channel.waiting == 1
    first = channel.velocity(velocities[1])
    second = channel.wheel_speed('t1', 0.006, 49.0)
    assert [c.tag for c in first + second] == ['t0', 't1']
    # Linear interpolation between the samples on either side of each stamp (I6).
    at_4 = VelocitySample(0.004, 19.96, 0.18, 0.09)
    at_6 = VelocitySample(0.006, 19.94, 0.22, 0.11)
    expected = [direct.cycle(0.004, 49.0, at_4, SteeringSample(0.004, 0.024)),
                direct.cycle(0.006, 49.0, at_6, SteeringSample(0.006, 0.026))]
    for cycle, want in zip(first + second, expected):
        assert cycle.result.status == Status.OK
        assert cycle.result.friction.slip_ratio == pytest.approx(want.friction.slip_ratio,
                                                                 rel=1e-12)
        assert cycle.result.friction.slip_angle == pytest.approx(want.friction.slip_angle,
                                                                 rel=1e-12)
        assert cycle.result.wrench.fy == pytest.approx(want.wrench.fy, rel=1e-9)


def test_the_vehicle_gives_shared_velocity_to_every_tire_and_steering_to_one():
    vehicle = VehicleEstimator({'fl': FRONT, 'rl': REAR})
    assert vehicle.tires == ('fl', 'rl')
    vehicle.velocity(VelocitySample(1.0, 15.0, 0.0, 0.0))
    vehicle.steering('fl', SteeringSample(1.0, 0.03))
    assert vehicle.wheel_speed('fl', 1, 1.001, 37.5) == []
    assert vehicle.wheel_speed('rl', 1, 1.001, 37.5) == []
    vehicle.steering('fl', SteeringSample(1.01, 0.03))
    done = vehicle.velocity(VelocitySample(1.01, 15.0, 0.0, 0.0))
    front, rear = sorted(done, key=lambda c: c.tire)
    assert front.tire == 'fl' and rear.tire == 'rl'
    # The steered front wheel sees a slip angle from its steering; the rear wheel none.
    assert front.result.friction.slip_angle > 0.02
    assert abs(rear.result.friction.slip_angle) < 1e-12
    with pytest.raises(KeyError):
        vehicle.steering('rr', SteeringSample(1.0, 0.0))


REAR_RIGHT = EstimatorConfig(wheel_joint='wheel_rr', wheel_x=-1.4, wheel_y=-0.8,
                             effective_radius=0.4)
FRONT_RIGHT = EstimatorConfig(wheel_joint='wheel_fr', steering_joint='steer_fr', wheel_x=1.2,
                              wheel_y=-0.8, effective_radius=0.4)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.lists(st.integers(1, 9), min_size=0, max_size=12), min_size=4, max_size=4))
def test_cycles_a_sample_completes_come_in_stamp_order_across_tires(offsets):
    # Each tire's wheel speeds at its own stamps (ms after 1.0 s) between two velocity samples.
    configs = {'fl': FRONT, 'fr': FRONT_RIGHT, 'rl': REAR, 'rr': REAR_RIGHT}
    vehicle = VehicleEstimator(configs)
    alone = {name: TireChannel(config, name) for name, config in configs.items()}
    for target in [vehicle] + list(alone.values()):
        target.velocity(VelocitySample(1.0, 15.0, 0.0, 0.0))
    for name, stamps in zip(configs, offsets):
        for k, ms in enumerate(sorted(stamps)):
            stamp = 1.0 + ms * 1e-3
            assert vehicle.wheel_speed(name, (name, k), stamp, 37.5) == []
            assert alone[name].wheel_speed((name, k), stamp, 37.5) == []
    steering = [(name, SteeringSample(1.01, 0.02)) for name in ('fl', 'fr')]
    # The rear tires complete on the velocity sample, the steered front ones on the steering.
    done = vehicle.velocity(VelocitySample(1.01, 15.0, 0.0, 0.0))
    done += vehicle.steering_message(steering)
    for channel in alone.values():
        channel.velocity(VelocitySample(1.01, 15.0, 0.0, 0.0))
    expected = {name: alone[name].steering(SteeringSample(1.01, 0.02))
                if configs[name].steering_joint else [] for name in configs}
    rear = [c for c in done if c.tire in ('rl', 'rr')]
    front = [c for c in done if c.tire in ('fl', 'fr')]
    assert done == rear + front
    for batch in (rear, front):
        stamps = [c.result.stamp for c in batch]
        assert stamps == sorted(stamps)
    for name in configs:
        mine = [c for c in done if c.tire == name]
        if name in ('rl', 'rr'):
            # Completed by the velocity sample in the separate channel too.
            assert [c.tag for c in mine] == [(name, k) for k in range(len(offsets[
                list(configs).index(name)]))]
        else:
            assert [c.tag for c in mine] == [c.tag for c in expected[name]]
            assert [c.result for c in mine] == [c.result for c in expected[name]]


def test_merging_keeps_each_tires_order_even_with_unordered_or_nan_stamps():
    result = TireEstimator(FRONT).invalid

    def batch(tire, stamps):
        return [TireCycle(tire, (tire, k), result(stamp, 'x')) for k, stamp in enumerate(stamps)]
    a = batch('a', [0.001, math.nan, 0.003, 0.002])
    b = batch('b', [0.0015, 0.0025, 0.0025])
    merged = in_stamp_order([a, b, []])
    assert [c.tag for c in merged if c.tire == 'a'] == [c.tag for c in a]
    assert [c.tag for c in merged if c.tire == 'b'] == [c.tag for c in b]
    # By each tire's running latest stamp: a0 and a1 (NaN: still 1 ms), b0 (1.5 ms), b1 and
    # b2 (2.5 ms), a2 and a3 (3 ms: 2 ms is behind a2, so a3 keeps its place after it).
    assert [c.tag for c in merged] == [('a', 0), ('a', 1), ('b', 0), ('b', 1), ('b', 2),
                                       ('a', 2), ('a', 3)]
    assert in_stamp_order([]) == [] and in_stamp_order([a]) is a


def test_a_bad_config_names_its_tire():
    with pytest.raises(ValueError, match="tire 'rl'"):
        VehicleEstimator({'fl': FRONT, 'rl': EstimatorConfig(normal_load=-1.0)})
    with pytest.raises(ValueError):
        VehicleEstimator({})


def test_an_unreadable_wheel_speed_is_an_invalid_cycle_with_its_reason():
    channel = TireChannel(REAR)
    cycle = channel.wheel_speed('tag', 2.0, math.nan, 'joint missing')[0]
    assert cycle.result.status == Status.INVALID_INPUT
    assert cycle.result.reason == 'joint missing' and cycle.error == ''


def test_a_model_error_is_reported_not_raised(monkeypatch):
    channel = TireChannel(REAR)
    channel.velocity(VelocitySample(3.0, 10.0, 0.0, 0.0))

    def broken(*args, **kwargs):
        raise ZeroDivisionError('corner case')
    monkeypatch.setattr(channel.estimator, 'cycle', broken)
    cycle = channel.wheel_speed('tag', 3.0, 25.0)[0]
    assert cycle.result.status == Status.INVALID_INPUT
    assert cycle.error == 'corner case' and 'model error' in cycle.result.reason
    real_prepare = channel.estimator.prepare_pass
    calls = []

    def prepare_failing_once(stamp, profile):
        calls.append(profile)
        if len(calls) == 1:
            raise OverflowError('profile corner case')
        return real_prepare(stamp, profile)
    monkeypatch.setattr(channel.estimator, 'prepare_pass', prepare_failing_once)
    passed = channel.tread(3.0, TreadProfile(0.1, 0.0, 0.01, [0.0, 0.0]))
    assert passed.error == 'profile corner case'
    assert passed.result.status == Status.INVALID_INPUT and passed.result.wrench is None
    assert passed.result.reason == 'model error: profile corner case'


def test_a_backward_jump_drops_the_old_timeline():
    channel = TireChannel(REAR)
    channel.velocity(VelocitySample(100.0, 10.0, 0.0, 0.0))
    channel.velocity(VelocitySample(100.02, 10.0, 0.0, 0.0))
    assert channel.wheel_speed(0, 100.01, 25.0)[0].result.status == Status.OK
    assert channel.last_time_jump == 0.0
    # A looped bag: the velocity of the old timeline must not look fresh on the new one.
    waiting = channel.wheel_speed(1, 0.01, 25.0)
    assert waiting == [] and channel.waiting == 1
    cycle = channel.flush()[0]
    assert channel.last_time_jump == pytest.approx(100.0)
    assert channel.time_jumps == 1
    assert cycle.result.status == Status.STALE_INPUT


def test_staging_changes_the_pairing_window_at_the_next_cycle():
    # No wait: each cycle takes the samples there are when it arrives.
    channel = TireChannel(REAR.with_parameters({'sync_wait': 0.0}))
    channel.velocity(VelocitySample(0.0, 10.0, 0.0, 0.0))
    assert channel.wheel_speed(0, 0.08, 25.0)[0].result.status == Status.STALE_INPUT
    assert channel.stage(REAR.with_parameters({'max_input_age': 0.1, 'sync_wait': 0.0})) is None
    assert channel.wheel_speed(1, 0.09, 25.0)[0].result.status == Status.OK
    assert channel.stage(REAR.with_parameters({'max_input_age': -1.0})) is not None


def test_tire_parameters_are_shared_defaults_overridden_by_prefixed_names():
    values = {'tires': ['fl', 'rr'], 'mu': 0.9, 'fl.mu': 1.1, 'fl.lopez_pamies.mu1': 7e5,
              'rr.wheel_joint': 'wheel_rr', 'qos_overrides./wheel_speed.depth': 10,
              'autostart': True}
    split = tire_parameters(values, ['fl', 'rr'])
    assert split == {'fl': {'mu': 1.1, 'lopez_pamies.mu1': 7e5},
                     'rr': {'mu': 0.9, 'wheel_joint': 'wheel_rr'}}
    # Without tires, one tire takes the estimator parameters by their own names.
    assert tire_parameters(values) == {'': {'mu': 0.9}}
    vehicle = VehicleEstimator.from_parameters(values, ['fl', 'rr'])
    assert vehicle.channels['fl'].config.mu == 1.1
    assert vehicle.channels['rr'].config.wheel_joint == 'wheel_rr'
    assert vehicle.channels['fl'].config.lopez_pamies_mu1 == 7e5


@pytest.mark.parametrize('tires, values, match', [
    (['fl'], {'fl.mue': 1.0}, "unknown estimator parameter 'fl.mue'"),
    (['fl', 'fl'], {}, 'listed twice'),
    (['payne'], {}, 'tire name'),
    (['1st'], {}, 'tire name'),
])
def test_bad_tire_parameters_are_refused_with_the_name(tires, values, match):
    with pytest.raises(ValueError, match=match):
        tire_parameters(values, tires)


def test_a_bad_value_names_its_tire():
    with pytest.raises(ValueError, match="tire 'rr'"):
        VehicleEstimator.from_parameters({'rr.normal_load': -5.0}, ['fl', 'rr'])


# --- synchronisation at the stamp (I6) -------------------------------------------------------

def linear_velocity(t, a, b):
    """Return the body velocity of a linear signal a + b t (three components) at ``t``."""
    return VelocitySample(t, a[0] + b[0] * t, a[1] + b[1] * t, a[2] + b[2] * t)


@settings(max_examples=40, deadline=None)
@given(a=st.tuples(st.floats(10.0, 30.0), st.floats(-1.0, 1.0), st.floats(-0.3, 0.3)),
       b=st.tuples(st.floats(-8.0, 8.0), st.floats(-2.0, 2.0), st.floats(-1.0, 1.0)),
       jitter=st.lists(st.floats(-0.003, 0.003), min_size=40, max_size=40),
       offsets=st.lists(st.floats(0.0, 0.0099), min_size=30, max_size=30))
def test_interpolation_is_exact_for_linear_signals(a, b, jitter, offsets):
    # Velocity at 100 Hz with jittered stamps, wheel speeds anywhere between two samples: every
    # cycle must see exactly a + b t, whatever the spacing of the samples around it.
    config = REAR.with_parameters({'load_source': 'parameter', 'mu_source': 'parameter',
                                   'velocity_bias_std': 0.0, 'load_acceleration_window': 0.0})
    channel = TireChannel(config)
    direct = TireEstimator(config)
    samples = [linear_velocity(0.01 * k + jitter[k], a, b) for k in range(40)]
    done = []
    queue = sorted(samples, key=lambda s: s.stamp)
    stamps = sorted(0.05 + 0.01 * k + offsets[k] for k in range(30))
    for stamp in stamps:
        while queue and queue[0].stamp <= stamp:
            done.extend(channel.velocity(queue.pop(0)))
        done.extend(channel.wheel_speed(stamp, stamp, 60.0))
    for sample in queue:
        done.extend(channel.velocity(sample))
    assert [c.tag for c in done] == stamps
    for cycle in done:
        want = direct.cycle(cycle.tag, 60.0, linear_velocity(cycle.tag, a, b))
        assert cycle.result.status == Status.OK
        assert cycle.result.friction.slip_ratio == pytest.approx(want.friction.slip_ratio,
                                                                 rel=1e-9, abs=1e-12)
        assert cycle.result.friction.slip_angle == pytest.approx(want.friction.slip_angle,
                                                                 rel=1e-9, abs=1e-12)


def bag_like_stream(seed, seconds=1.0):
    """Return (stamp, kind, payload) messages of one tire: 500 Hz wheel, 100 Hz velocity/steer."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(int(seconds * 500)):
        t = 1.0 + 0.002 * k
        out.append((t, 'wheel', 20.0 / 0.4 * (1.0 - 0.03 * min(1.0, k / 200))))
        if k % 5 == 0:
            out.append((t, 'velocity', VelocitySample(t, 20.0 - 2.0 * (t - 1.0)
                                                      + rng.normal(0, 0.01), 0.1, 0.05)))
            out.append((t, 'steering', SteeringSample(t, 0.02 + rng.normal(0, 1e-4))))
        if k % 43 == 21:
            # A tread pass between wheel-speed stamps: a sliding rear part, a noisy length.
            length = 0.1 + rng.normal(0.0, 1e-3)
            xi = (np.arange(32) + 0.5) * length / 32
            lon = -np.minimum(0.03 * xi, 2e-3 * (1.0 - (2.0 * xi / length - 1.0) ** 2))
            profile = TreadProfile(length, length / 64, length / 32,
                                   lon + rng.normal(0.0, 5e-6, 32), rng.normal(0.0, 5e-6, 32),
                                   2.5e-11)
            out.append((t + 0.0007, 'tread', profile))
    return out


def feed(channel, messages):
    """Feed messages in the given order; return the completed cycles by tag."""
    done = []
    for stamp, kind, payload in messages:
        if kind == 'wheel':
            done.extend(channel.wheel_speed(stamp, stamp, payload))
        elif kind == 'velocity':
            done.extend(channel.velocity(payload))
        elif kind == 'steering':
            done.extend(channel.steering(payload))
        else:
            channel.tread(stamp, payload)
    done.extend(channel.flush())
    return done


@pytest.mark.parametrize('seed', [0, 1, 2])
def test_live_arrival_order_gives_the_cycles_of_stamp_order(seed):
    # Live: each topic in order, but velocity and steering arrive up to 15 ms after the wheel
    # speed of the same stamp (less than sync_wait minus one velocity period), tread passes up
    # to 1 ms late (so they may arrive after the cycles up to their stamp were completed).
    messages = bag_like_stream(seed)
    rng = np.random.default_rng(100 + seed)
    longest = {'wheel': 0.001, 'velocity': 0.015, 'steering': 0.015, 'tread': 0.001}
    latest = dict.fromkeys(longest, 0.0)
    timed = []
    for message in messages:
        kind = message[1]
        # A topic is a queue: a message never overtakes the one before it on the same topic.
        latest[kind] = max(latest[kind], message[0] + rng.uniform(0.0, longest[kind]))
        timed.append((latest[kind], len(timed), message))
    arrival = [message for _, _, message in sorted(timed)]
    for kind in ('wheel', 'velocity', 'steering', 'tread'):
        assert [m[0] for m in arrival if m[1] == kind] == [m[0] for m in messages if m[1] == kind]
    channels = TireChannel(FRONT), TireChannel(FRONT)
    offline = feed(channels[0], messages)
    live = feed(channels[1], arrival)
    assert len(offline) == len(live) == 500
    assert [c.tag for c in live] == [c.tag for c in offline]
    # The passes changed the load and the friction level, the same way in both orders.
    assert channels[0].mu_updates == channels[1].mu_updates
    assert sum(channels[0].mu_updates.values()) >= 5
    same = [a.result == b.result for a, b in zip(offline, live)]
    # A pass that arrives after the cycles just past its stamp were completed misses those
    # (at most a few per pass); the filters' states, and every later cycle, agree.
    assert sum(same) >= len(same) - 3 * 12
    assert offline[-1].result == live[-1].result


def test_the_wait_is_bounded_and_the_last_sample_extrapolated_one_interval():
    config = REAR.with_parameters({'sync_wait': 0.02, 'load_acceleration_window': 0.0,
                                   'velocity_bias_std': 0.0})
    channel = TireChannel(config)
    channel.velocity(VelocitySample(1.00, 20.0, 0.0, 0.0))
    channel.velocity(VelocitySample(1.01, 19.9, 0.0, 0.0))
    # The velocity stops: cycles wait until a wheel-speed stamp is sync_wait past them.
    assert channel.wheel_speed('a', 1.012, 50.0) == []
    assert channel.wheel_speed('b', 1.025, 50.0) == []
    done = channel.wheel_speed('c', 1.032, 50.0)
    assert [c.tag for c in done] == ['a']
    direct = TireEstimator(config)
    # 2 ms past the last sample: extrapolated along the last two (slope -10 m/s^2).
    want = direct.cycle(1.012, 50.0, VelocitySample(1.01, 19.88, 0.0, 0.0))
    assert done[0].result.friction.slip_ratio == pytest.approx(want.friction.slip_ratio,
                                                               rel=1e-12)
    rest = channel.flush()
    assert [c.tag for c in rest] == ['b', 'c'] and channel.waiting == 0
    # 15 and 22 ms past it: extrapolated by one interval (10 ms) only, then held.
    want = direct.cycle(1.025, 50.0, VelocitySample(1.01, 19.8, 0.0, 0.0))
    assert rest[0].result.friction.slip_ratio == pytest.approx(want.friction.slip_ratio,
                                                               rel=1e-12)


def test_stale_and_ahead_samples_keep_their_rules_when_evaluated_at_the_stamp():
    channel = TireChannel(REAR.with_parameters({'velocity_bias_std': 0.0}))
    channel.velocity(VelocitySample(0.0, 10.0, 0.0, 0.0))
    channel.velocity(VelocitySample(0.098, 10.0, 0.0, 0.0))
    # 98 ms between samples (max_input_age 50 ms): a cycle 2 ms before the second uses it.
    ok = channel.wheel_speed(0, 0.096, 25.0)[0]
    assert ok.result.status == Status.OK
    # A cycle far from both: STALE.
    channel.velocity(VelocitySample(0.3, 10.0, 0.0, 0.0))
    stale = channel.wheel_speed(1, 0.2, 25.0)[0]
    assert stale.result.status == Status.STALE_INPUT


def test_reset_returns_the_filters_to_their_priors():
    vehicle = VehicleEstimator({'rl': REAR})
    channel = vehicle.channels['rl']
    lon = np.zeros(32)
    channel.tread(0.5, TreadProfile(0.1, 0.0015, 0.003, lon))
    assert channel.estimator.load_at(0.5)[3] == ''
    vehicle.reset()
    assert 'normal_load' in channel.estimator.load_at(0.5)[3]


@pytest.mark.parametrize('angles, offset', [((-1.7e308, 1.7e308), 0.004),
                                            ((-1.7e308, 1.7e308), -0.004),
                                            ((1.7e308, -1.7e308), 0.004)])
def test_finite_extremes_never_interpolate_or_extrapolate_to_infinity(angles, offset):
    # The difference of two finite extremes overflows; the cycle must still see a finite
    # angle (the nearer or the last sample), never refuse a finite input as 'not finite'.
    config = FRONT.with_parameters({'sync_wait': 0.0})
    channel = TireChannel(config)
    for stamp, angle in zip((1.00, 1.01), angles):
        channel.steering(SteeringSample(stamp, angle))
        channel.velocity(VelocitySample(stamp, 20.0, 0.0, 0.0))
    channel.velocity(VelocitySample(1.02, 20.0, 0.0, 0.0))
    (cycle,) = channel.wheel_speed('x', 1.01 + offset, 50.0) + channel.flush()
    assert 'not finite' not in cycle.result.reason, cycle.result.reason


def test_a_slope_across_a_dropout_is_not_extrapolated():
    # The two latest samples are farther apart than max_input_age: the last one is held.
    config = REAR.with_parameters({'sync_wait': 0.0, 'load_acceleration_window': 0.0,
                                   'velocity_bias_std': 0.0})
    channel = TireChannel(config)
    channel.velocity(VelocitySample(1.00, 30.0, 0.0, 0.0))
    channel.velocity(VelocitySample(1.00 + 2 * config.max_input_age, 20.0, 0.0, 0.0))
    stamp = 1.005 + 2 * config.max_input_age
    (cycle,) = channel.wheel_speed('x', stamp, 50.0) + channel.flush()
    want = TireEstimator(config).cycle(stamp, 50.0,
                                       VelocitySample(1.0 + 2 * config.max_input_age,
                                                      20.0, 0.0, 0.0))
    assert cycle.result.friction.slip_ratio == pytest.approx(want.friction.slip_ratio,
                                                             rel=1e-12)


def test_interpolation_between_finite_extremes_is_the_convex_value_and_nan_stays_nan():
    from rubberfric_ros.core.estimation.sync import Sample
    from rubberfric_ros.core.estimation.vehicle import _extrapolate, _interpolate
    low = Sample(1.00, SteeringSample(1.00, -1.7e308))
    high = Sample(1.01, SteeringSample(1.01, 1.7e308))
    # b - a overflows; 0.4 a + 0.6 b does not.
    assert _interpolate(low, high, 1.006).angle == pytest.approx(0.4 * -1.7e308 + 0.6 * 1.7e308)
    # Past the last sample the slope leaves the float range: the last sample is held.
    assert _extrapolate(low, high, 1.014, 0.05)[0].angle == 1.7e308
    # A NaN sample is not hidden by the overflow fallback: the estimator must see it.
    bad = Sample(1.01, SteeringSample(1.01, math.nan))
    assert math.isnan(_interpolate(low, bad, 1.002).angle)


def test_vehicle_mass_turns_the_load_law_on_for_two_tires_or_more_only():
    from rubberfric_ros.core.estimation.vehicle import VehicleEstimator
    one = VehicleEstimator({'': EstimatorConfig()}, vehicle_mass=1500.0)
    assert one.load_law is None                     # a node serving one tire ignores it
    two = VehicleEstimator({'fl': EstimatorConfig(), 'fr': EstimatorConfig()}, 1500.0)
    assert two.load_law is not None and two.load_law.tires == ('fl', 'fr')
    assert VehicleEstimator({'fl': EstimatorConfig(), 'fr': EstimatorConfig()}).load_law is None
    # The tires' own schedules are the law's: what it learns is what their passes use.
    assert two.load_law.schedules['fl'] is two.channels['fl'].estimator.law_schedule
    for bad in (-1.0, math.nan, math.inf, 'heavy'):
        with pytest.raises(ValueError):
            VehicleEstimator({'fl': EstimatorConfig()}, bad)


def test_a_saved_slope_and_transfer_are_the_priors_of_a_new_drive():
    from rubberfric_ros.core.estimation.vehicle import VehicleEstimator
    config = EstimatorConfig().with_parameters({'load_law_exponent': -0.12,
                                                'load_transfer_x': -150.0})
    vehicle = VehicleEstimator({'fl': config, 'fr': config}, 1500.0)
    assert vehicle.load_law.thetas()['fl'][0] == -0.12
    estimator = vehicle.channels['fl'].estimator
    assert estimator.law_schedule.at(0.0)[0] == -0.12
    # The first pass's static part takes the saved transfer at its acceleration.
    assert estimator._load.prior_coefficients == (-150.0, 0.0)
