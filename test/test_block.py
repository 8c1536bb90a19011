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
The tire cycle over a block against one call per cycle: the same results within 1e-12.

The block path (``TireEstimator.cycle_block`` and the brush, sensitivity and covariance
functions over arrays) must give what the per-cycle path gives, cycle by cycle: the per-cycle
path is the reference here (it is checked against independent means in test_brush,
test_estimator and test_accuracy). numpy's vector functions may differ from libm's in the last
bit, so floats are compared to 1e-12 relative, with an absolute floor of 1e-12 of each
column's scale for values that are zero to round-off on one side.
"""

import io
import math
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pyarrow.parquet as pq
import pytest
from rubberfric_ros.analysis import offline
from rubberfric_ros.analysis.paramfile import default_parameter_file, vehicle_setup
from rubberfric_ros.core.estimation.covariance import (wrench_covariance,
                                                       wrench_covariance_block)
from rubberfric_ros.core.estimation.estimator import (EstimatorConfig, SteeringSample,
                                                      TireEstimator, VelocitySample)
from rubberfric_ros.core.estimation.vehicle import TireChannel, VehicleEstimator
from rubberfric_ros.core.tire import brush
from rubberfric_ros.core.tire.gim import ContactPatch
from rubberfric_ros.core.tire.hyperelastic import LopezPamies

BAGS = sorted(p for p in (Path(__file__).resolve().parent.parent / 'bags').iterdir()
              if (p / 'metadata.yaml').is_file())
FILLED = LopezPamies(0.8097e6, 53.13, 1.08, 4.40)
RTOL = 1e-12


def _close(block, cycles, name=''):
    block = np.asarray(block, dtype=float)
    cycles = np.asarray(cycles, dtype=float)
    finite = np.isfinite(cycles)
    scale = np.max(np.abs(cycles[finite])) if finite.any() else 0.0
    np.testing.assert_allclose(block, cycles, rtol=RTOL, atol=RTOL * scale, err_msg=name)


blocks = st.integers(1, 30).flatmap(lambda n: st.tuples(
    st.lists(st.floats(300.0, 9000.0), min_size=n, max_size=n),
    st.lists(st.floats(0.05, 0.2), min_size=n, max_size=n),
    st.lists(st.floats(-1.0, 1.0), min_size=n, max_size=n),
    st.lists(st.floats(-1.5, 1.5), min_size=n, max_size=n),
    st.lists(st.floats(0.05, 3.0), min_size=n, max_size=n)))


@settings(max_examples=150, deadline=None)
@given(block=blocks, n=st.sampled_from([2.0, 2.0, 4.0]),
       camber=st.sampled_from([0.0, 0.0, 0.03]))
def test_brush_block_equals_the_float_path(block, n, camber):
    fz, length, s, alpha, mu = block
    fx, fy, mz, u = brush.combined_slip_block(FILLED, fz, length, 0.16, 0.008, s, alpha, mu,
                                              n, camber, 0.3)
    rows = [brush.combined_slip_floats(
        FILLED, ContactPatch(a, 1.0, 0.16, b, 0.008, 0.3, n), x, y, camber, z,
        strain_cap=False) for a, b, x, y, z in zip(fz, length, s, alpha, mu)]
    want = np.array(rows).reshape(-1, 6)
    for k, name in enumerate(('fx', 'fy', 'mz', 'u')):
        _close((fx, fy, mz, u)[k], want[:, k], name)
    d = brush.sensitivity_block(fz, length, s, alpha, mu, u, n)
    if camber == 0.0:
        for k, name in enumerate(('fx_mu', 'fy_mu', 'mz_mu', 'fx_fz', 'fy_fz', 'mz_fz')):
            per = [getattr(brush.sensitivity(FILLED, ContactPatch(a, 1.0, 0.16, b, 0.008, 0.3,
                                                                  n), x, y, 0.0, z, w), name)
                   for a, b, x, y, z, w in zip(fz, length, s, alpha, mu, want[:, 3])]
            _close(d[k], per, name)


def test_brush_block_refuses_what_the_float_path_refuses():
    with pytest.raises(ValueError):
        brush.combined_slip_block(FILLED, [3000.0, 3000.0], [0.12, 0.12], 0.16, 0.008,
                                  [0.1, 1.5], [0.0, 0.0], [1.0, 1.0])
    with pytest.raises(ValueError):
        brush.combined_slip_block(FILLED, [3000.0], [0.12], 0.16, 0.008, [0.1], [0.0], [0.0])


@settings(max_examples=100, deadline=None)
@given(values=st.lists(st.tuples(st.floats(-1e4, 1e4), st.floats(-1e4, 1e4),
                                 st.floats(-1e3, 1e3), st.floats(-1.0, 1.0),
                                 st.floats(-1.0, 1.0), st.floats(-0.1, 0.1),
                                 st.one_of(st.just(math.nan), st.floats(0.0, 1e6)),
                                 st.one_of(st.just(math.nan), st.floats(0.0, 0.1)),
                                 st.floats(0.0, 1e5)), min_size=1, max_size=20))
def test_covariance_block_equals_the_per_cycle_one(values):
    columns = [np.array(c) for c in zip(*values)]
    block = wrench_covariance_block(columns[:6], columns[6], columns[7], columns[8])
    for k, row in enumerate(values):
        d = brush.Sensitivity(*row[:6])
        cov = wrench_covariance(d, row[6], row[7], row[8])
        for entry, name in zip(block, ('fx_fx', 'fy_fy', 'fz_fz', 'mz_mz', 'fx_fy', 'fx_fz',
                                       'fy_fz', 'fx_mz', 'fy_mz', 'fz_mz')):
            want = getattr(cov, name)
            assert (math.isnan(want) and math.isnan(entry[k])) or entry[k] == pytest.approx(
                want, rel=RTOL, abs=1e-300), name


def _stream(count, seed=5, speed=20.0):
    rng = np.random.default_rng(seed)
    t = 2.0 + np.arange(count) * 0.002
    v = speed + rng.normal(0, 0.02, count)
    yaw = rng.normal(0.1, 0.01, count)
    wheel = v * (1.0 + rng.normal(-0.03, 0.02, count)) / 0.3
    velocities = [VelocitySample(a, b, rng.normal(0.2, 0.05), c, '', rng.normal(-2, 0.1), 1.0)
                  for a, b, c in zip(t.tolist(), v.tolist(), yaw.tolist())]
    steerings = [SteeringSample(a, 0.03) for a in t.tolist()]
    return t.tolist(), wheel.tolist(), velocities, steerings


CONFIGS = {
    'parameters': {'load_source': 'parameter', 'mu_source': 'parameter'},
    'defaults, steered': {'steering_joint': 'steer', 'relaxation_length': 0.45},
    'heinrich_kluppel, family': {'sliding_friction': 'heinrich_kluppel',
                                 'pressure_exponent': 4.0, 'relaxation_length': 0.3},
    'camber': {'camber': 0.02, 'load_source': 'parameter'},
    'learned radius, steered': {'steering_joint': 'steer', 'relaxation_length': 0.3,
                                'effective_radius_std': 0.01},
    'slip variance, learned radius': {'steering_joint': 'steer', 'relaxation_length': 0.3,
                                      'effective_radius_std': 0.01,
                                      'slip_variance': 'measured'},
    # The floor's force rate is a scan over the block, carried into the next one.
    'rate floor, steered': {'steering_joint': 'steer', 'relaxation_length': 0.3,
                            'force_model_error_source': 'measured_rate'},
}


@pytest.mark.parametrize('name', sorted(CONFIGS))
def test_cycle_block_equals_cycles(name):
    config = EstimatorConfig().with_parameters(CONFIGS[name])
    stamps, wheel, velocities, steerings = _stream(120)
    one = TireEstimator(config)
    expected = [one.cycle(*row) for row in zip(stamps, wheel, velocities, steerings)]
    other = TireEstimator(config)
    got = []
    for part in (slice(0, 7), slice(7, 60), slice(60, 120)):
        results = other.cycle_block(stamps[part], wheel[part], velocities[part],
                                    steerings[part])
        assert results is not None
        got.extend(results)
    for a, b in zip(got, expected):
        assert (a.stamp, a.status, a.reason, a.table_clamped, a.load_fallback) == \
            (b.stamp, b.status, b.reason, b.table_clamped, b.load_fallback)
    for field in ('fx', 'fy', 'fz', 'mz'):
        _close([getattr(r.wrench, field) for r in got],
               [getattr(r.wrench, field) for r in expected], field)
    for field in type(expected[0].friction).__dataclass_fields__:
        _close([getattr(r.friction, field) for r in got],
               [getattr(r.friction, field) for r in expected], field)
    for field in type(expected[0].covariance).__dataclass_fields__:
        _close([getattr(r.covariance, field) for r in got],
               [getattr(r.covariance, field) for r in expected], field)
    # The state the next cycle starts from (transient slip, kept inputs) is the same.
    later = stamps[-1] + 0.002
    velocity = VelocitySample(later, 19.0, 0.1, 0.1)
    a = other.cycle(later, wheel[0], velocity, SteeringSample(later, 0.03))
    b = one.cycle(later, wheel[0], velocity, SteeringSample(later, 0.03))
    _close([a.wrench.fx, a.wrench.fy], [b.wrench.fx, b.wrench.fy], 'next cycle')


def test_the_block_path_is_declined_with_the_slip_variance_and_camber():
    # With camber the slip derivatives are forward differences, which would differ from the
    # float path's beyond 1e-12; without it they are in closed form (the configs above).
    config = EstimatorConfig().with_parameters({'slip_variance': 'measured', 'camber': 0.02})
    stamps, wheel, velocities, steerings = _stream(10)
    assert TireEstimator(config).cycle_block(stamps, wheel, velocities, steerings) is None
    assert TireEstimator(config.with_parameters({'slip_variance': 'off'})).cycle_block(
        stamps, wheel, velocities, steerings) is not None
    assert TireEstimator(config.with_parameters({'camber': 0.0})).cycle_block(
        stamps, wheel, velocities, steerings) is not None


def test_cycle_block_declines_blocks_off_the_common_path():
    config = EstimatorConfig()
    stamps, wheel, velocities, steerings = _stream(10)
    estimator = TireEstimator(config)
    slow = [VelocitySample(v.stamp, 0.1, 0.0, 0.0) for v in velocities]
    assert estimator.cycle_block(stamps, wheel, slow) is None              # low speed
    stale = [VelocitySample(v.stamp - 1.0, v.vx, v.vy, v.yaw_rate) for v in velocities]
    assert estimator.cycle_block(stamps, wheel, stale) is None             # stale input
    assert estimator.cycle_block(stamps[:1], wheel[:1], velocities[:1]) is None
    assert estimator.cycle_block(stamps[::-1], wheel, velocities) is None  # not in order
    # Declining changed nothing: the per-cycle path then starts from the prior state.
    fresh = TireEstimator(config)
    for row in zip(stamps, wheel, velocities):
        assert estimator.cycle(*row).wrench == fresh.cycle(*row).wrench


def _evaluate(bag, monkeypatch, deferred, block_min=TireChannel.block_min):
    monkeypatch.setattr(TireChannel, 'block_min', block_min)
    monkeypatch.setattr(offline, 'DEFERRED', deferred)
    cycles, passes = io.BytesIO(), io.BytesIO()
    offline.evaluate_bag(bag, vehicle_setup(default_parameter_file(bag)), cycles, passes)
    return (pq.read_table(io.BytesIO(cycles.getvalue())),
            pq.read_table(io.BytesIO(passes.getvalue())))


def _same_tables(reference, other):
    for want, got in zip(reference, other):
        assert want.column_names == got.column_names and want.num_rows == got.num_rows
        for name in want.column_names:
            a = want.column(name).to_numpy(zero_copy_only=False)
            b = got.column(name).to_numpy(zero_copy_only=False)
            if a.dtype.kind == 'f':
                _close(b, a, name)
            else:
                assert list(a) == list(b), name       # rows in the same order


@pytest.mark.slow
@pytest.mark.parametrize('bag', BAGS, ids=[b.name for b in BAGS])
def test_deferred_blocks_equal_cycles_on_the_bundled_bags(bag, monkeypatch, bundled_offline):
    # What rubberfric evaluate runs (ready cycles deferred, blocks between tread passes; the
    # session's shared run of the bag, which the other bundled-bag tests judge) against one
    # cycle at a time as the node runs them: every row, every column.
    assert offline.DEFERRED and TireChannel.block_min < math.inf
    shared = bundled_offline(bag.name)
    deferred = (pq.read_table(io.BytesIO(shared['cycles'])),
                pq.read_table(io.BytesIO(shared['passes'])))
    _same_tables(_evaluate(bag, monkeypatch, False, math.inf), deferred)


@pytest.mark.slow
def test_channel_blocks_equal_cycles_on_a_bag(monkeypatch):
    # Without deferral, every run of two or more ready cycles as a block (the node's path
    # when one velocity sample completes many cycles).
    bag = BAGS[0]
    per_cycle = _evaluate(bag, monkeypatch, False, math.inf)
    _same_tables(per_cycle, _evaluate(bag, monkeypatch, False, 2))


def _drive(vehicle, events):
    """Feed (kind, ...) events to a vehicle estimator; return every cycle it returned."""
    out = []
    for event in events:
        kind = event[0]
        if kind == 'wheel':
            for tire in vehicle.tires:
                out.extend(vehicle.wheel_speed(tire, event[1], event[1], event[2]))
        elif kind == 'velocity':
            out.extend(vehicle.velocity(VelocitySample(event[1], event[2], 0.2, 0.05)))
        elif kind == 'stage':
            for channel in vehicle.channels.values():
                assert channel.stage(channel.config.with_parameters(event[1])) is None
        elif kind == 'reset':
            vehicle.reset()
    out.extend(vehicle.flush())
    return out


def test_deferred_vehicle_equals_immediate_through_stage_and_reset(monkeypatch):
    # Cycles deferred across a staged config, a reset and a low-speed stretch (declined
    # blocks) come back in the same order with the same values.
    monkeypatch.setattr(TireChannel, 'block_min', 2)
    config = EstimatorConfig().with_parameters({'load_source': 'parameter',
                                                'relaxation_length': 0.4})
    events = []
    for k in range(1500):
        t = 1.0 + 0.002 * k
        speed = 0.2 if 900 <= k < 1000 else 20.0 + 0.001 * k
        if k % 5 == 0:
            events.append(('velocity', t, speed))
        events.append(('wheel', t, speed * 1.03 / 0.3))
        if k == 400:
            events.append(('stage', {'mu': 0.8}))
        if k == 700:
            events.append(('reset',))
    results = {}
    for deferred in (False, True):
        vehicle = VehicleEstimator({'fl': config, 'rr': config})
        vehicle.deferred = deferred
        results[deferred] = _drive(vehicle, events)
        assert not vehicle.held_tags()
    immediate, later = results[False], results[True]
    assert [(c.tire, c.tag, c.result.status) for c in later] == \
        [(c.tire, c.tag, c.result.status) for c in immediate]
    assert {c.result.status for c in immediate} >= {0, 1}      # OK and LOW_SPEED both seen
    ok = [k for k, c in enumerate(immediate) if c.result.wrench is not None]
    for field in ('fx', 'fy', 'mz'):
        _close([getattr(later[k].result.wrench, field) for k in ok],
               [getattr(immediate[k].result.wrench, field) for k in ok], field)
    _close([later[k].result.friction.mu_peak for k in ok],
           [immediate[k].result.friction.mu_peak for k in ok], 'mu_peak')
