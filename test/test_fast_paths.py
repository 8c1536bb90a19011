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
The per-cycle float paths against the general code they stand in for, bit for bit.

The node's cycle takes shortcuts that must not change a single output: scipy's Gauss function
called without its ufunc, results built without their dataclass __init__, and the slip
kinematics as plain floats. Each is compared with the code it replaces on generated inputs and
on the inputs of a real bag's cycles. The breakaway solve has one Newton kernel for a cycle and
for a block of cycles: the block is compared with the cycle's floats (1e-12 relative).
"""

import dataclasses
import io
import math
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from rubberfric_ros.analysis import offline
from rubberfric_ros.analysis.paramfile import default_parameter_file, vehicle_setup
from rubberfric_ros.core.estimation import estimator, kinematics
from rubberfric_ros.core.tire import brush, gim
from rubberfric_ros.core.tire.gim import ContactPatch
from rubberfric_ros.core.tire.hyperelastic import LopezPamies
from scipy.special import hyp2f1

BAG = Path(__file__).resolve().parent.parent / 'bags' / 'braking_in_turn'
FILLED = LopezPamies(0.8097e6, 53.13, 1.08, 4.40)

materials = st.builds(LopezPamies, st.floats(1e4, 2e6), st.floats(1.0, 5e5),
                      st.floats(0.55, 12.0), st.floats(0.55, 12.0))


def _same(a, b) -> bool:
    """Return whether two floats are identical (NaN equal to NaN)."""
    return a == b or (a != a and b != b)


@pytest.fixture(scope='module')
def bag_calls():
    """Return the arguments of every brush call that the cycles of a real bag made."""
    calls = []
    original = estimator.combined_slip_floats

    def recording(*args, **kwargs):
        calls.append((args, kwargs))
        return original(*args, **kwargs)
    estimator.combined_slip_floats = recording
    # One cycle at a time: the calls the node makes (deferred blocks call the block path).
    deferred, offline.DEFERRED = offline.DEFERRED, False
    try:
        setup = vehicle_setup(default_parameter_file(BAG))
        offline.evaluate_bag(BAG, setup, io.BytesIO(), io.BytesIO())
    finally:
        estimator.combined_slip_floats = original
        offline.DEFERRED = deferred
    assert len(calls) > 10000
    return calls


def _breakaway_arguments(call):
    """Return (material, c, q of the parabola) of one recorded brush call."""
    (material, patch, s, alpha), kwargs = call
    sa = math.tan(alpha) * (1.0 - s if s > 0 else 1.0)
    c = math.hypot(s, sa) * patch.length / patch.tread_thickness
    return material, c, 4.0 * kwargs['mu'] * patch.peak_pressure


def test_block_breakaway_equals_the_float_solve_on_a_bag(bag_calls):
    # The block's iteration stops each element where its own float solve stops; numpy's
    # vector pow may differ from libm's in the last bit, so equality is within a tolerance:
    # 1e-12 relative, and the solve's own 1e-15 absolute near full sliding (u -> 0).
    by_material = {}
    for call in bag_calls:
        material, c, q = _breakaway_arguments(call)
        by_material.setdefault(material, []).append((c, q))
    checked = 0
    for material, pairs in by_material.items():
        c, q = np.array(pairs).T
        block = brush._solve_u_newton(material, c, q)
        floats = [brush._solve_u_scalar(material, a, b) for a, b in pairs]
        np.testing.assert_allclose(block, floats, rtol=1e-12, atol=1e-15)
        checked += len(pairs)
    assert checked > 10000


def test_gauss_function_equals_the_ufunc_on_a_bag(bag_calls):
    for (material, patch, s, alpha), kwargs in bag_calls[::7]:
        sa = math.tan(alpha) * (1.0 - s if s > 0 else 1.0)
        c = math.hypot(s, sa) * patch.length / patch.tread_thickness
        x = (0.5 * c) ** 2 / 3.0
        for _, a in material._terms():
            assert brush._hyp2f1_f(1.0 - a, 1.5, 2.5, -x) == float(hyp2f1(1.0 - a, 1.5, 2.5, -x))


def test_float_result_equals_the_array_path_on_a_bag(bag_calls):
    # combined_slip of plain numbers is the float path itself: the independent reference is
    # its array path (one-element arrays), whose breakaway and shares are numpy code.
    for (material, patch, s, alpha), kwargs in bag_calls[::5]:
        floats = brush.combined_slip_floats(material, patch, s, alpha, **kwargs)
        array_kwargs = {k: (np.array([v]) if k in ('camber', 'mu') else v)
                        for k, v in kwargs.items() if k != 'strain_cap'}
        result = brush.combined_slip(material, patch, np.array([s]), np.array([alpha]),
                                     **array_kwargs)
        for value, field in zip(floats, dataclasses.fields(result)):
            if field.name == 'g_max' and kwargs.get('strain_cap') is False:
                continue                           # not computed on the float path then
            want = float(getattr(result, field.name)[0])
            assert value == pytest.approx(want, rel=1e-12, abs=1e-9), field.name


@settings(max_examples=200, deadline=None)
@given(mat=materials, slips=st.lists(st.floats(0.0, 1.0), min_size=1, max_size=40),
       mus=st.lists(st.floats(0.05, 3.0), min_size=1, max_size=40))
def test_block_breakaway_equals_the_float_solve(mat, slips, mus):
    # Stiffening, softening and mixed laws; zero slip and full sliding included.
    size = min(len(slips), len(mus))
    patch = ContactPatch(3000.0, 1.0, 0.16, 0.12, 0.008, 0.3)
    c = np.array(slips[:size]) * patch.length / patch.tread_thickness
    q = 4.0 * np.array(mus[:size]) * patch.peak_pressure
    block = brush._solve_u_newton(mat, c, q)
    floats = [brush._solve_u_scalar(mat, a, b) for a, b in zip(c.tolist(), q.tolist())]
    np.testing.assert_allclose(block, floats, rtol=1e-12, atol=1e-15)


@settings(max_examples=100, deadline=None)
@given(mat=materials, slip=st.floats(1e-6, 1.0), mu=st.floats(0.05, 3.0),
       n=st.sampled_from([2.5, 3.0, 4.0, 6.0, 10.0]))
def test_family_breakaway_is_a_root_in_its_bracket(mat, slip, mu, n):
    # The family's solve through the shared kernel: h changes sign at u_b, checked with the
    # material's own stress and gim's pressure ratio (not the kernel's). Stiffening laws have
    # one root; the softening ones' first crossing is test_brush's (dense scan and brentq).
    if not mat.is_stiffening:
        return
    patch = ContactPatch(3000.0, mu, 0.16, 0.12, 0.008, 0.3, n)
    c = slip * patch.length / patch.tread_thickness
    q = mu * patch.peak_pressure
    u = brush._solve_u_scalar_n(mat, c, q, n)
    if u in (0.0, 1.0):
        return
    h_lo = c * float(mat.shear_stress(c * u * (1 - 1e-9))) / (c * u * (1 - 1e-9)) \
        - q * float(gim.pressure_ratio(u * (1 - 1e-9), n))
    h_hi = c * float(mat.shear_stress(c * u * (1 + 1e-9))) / (c * u * (1 + 1e-9)) \
        - q * float(gim.pressure_ratio(min(u * (1 + 1e-9), 1.0), n))
    assert h_lo <= 1e-6 * q * 2 * n and h_hi >= -1e-6 * q * 2 * n


@settings(max_examples=300, deadline=None)
@given(alpha=st.floats(0.55, 50.0), x=st.one_of(st.floats(0.0, 1.0), st.floats(0.0, 1e8)))
def test_gauss_function_equals_the_ufunc(alpha, x):
    assert _same(brush._hyp2f1_f(1.0 - alpha, 1.5, 2.5, -x),
                 float(hyp2f1(1.0 - alpha, 1.5, 2.5, -x)))


@settings(max_examples=300, deadline=None)
@given(v_long=st.floats(-80.0, 80.0), v_lat=st.floats(-20.0, 20.0),
       wheel_speed=st.floats(-300.0, 300.0), radius=st.floats(0.2, 0.5),
       min_speed=st.floats(0.0, 2.0))
def test_slip_floats_equal_the_array_path(v_long, v_lat, wheel_speed, radius, min_speed):
    floats = kinematics.slip_state_floats(v_long, v_lat, wheel_speed, radius, min_speed)
    arrays = kinematics.slip_state(np.array([v_long]), np.array([v_lat]),
                                   np.array([wheel_speed]), radius, min_speed)
    for value, field in zip(floats, dataclasses.fields(arrays)):
        reference = getattr(arrays, field.name)[0]
        assert value == pytest.approx(float(reference), rel=1e-15, abs=1e-15), field.name


@settings(max_examples=200, deadline=None)
@given(vx=st.floats(-60.0, 60.0), vy=st.floats(-10.0, 10.0), r=st.floats(-2.0, 2.0),
       x=st.floats(-2.0, 2.0), y=st.floats(-1.0, 1.0), steer=st.floats(-0.6, 0.6))
def test_wheel_frame_floats_equal_the_array_path(vx, vy, r, x, y, steer):
    floats = kinematics.wheel_frame_velocity_floats(vx, vy, r, x, y, steer)
    arrays = kinematics.wheel_frame_velocity(np.array([vx]), vy, r, x, y, steer)
    for value, reference in zip(floats, arrays):
        assert value == pytest.approx(float(reference[0]), rel=1e-15, abs=1e-15)


def test_built_results_equal_constructed_ones():
    est = estimator.TireEstimator(estimator.EstimatorConfig(steering_joint=''))
    velocity = estimator.VelocitySample(0.0, 20.0, 0.3, 0.05)
    for k in range(20):
        stamp = 0.002 * k
        result = est.cycle(stamp, 20.6 / est.config.effective_radius,
                           dataclasses.replace(velocity, stamp=stamp))
        assert result.status == estimator.Status.OK
        for built in (result, result.friction, result.wrench):
            again = type(built)(**{f.name: getattr(built, f.name)
                                   for f in dataclasses.fields(built)})
            assert again == built and hash(again) == hash(built)
            assert dataclasses.asdict(again) == dataclasses.asdict(built)
            with pytest.raises(dataclasses.FrozenInstanceError):
                built.stamp = 1.0


def test_built_sensitivity_and_interpolated_velocity_equal_constructed_ones():
    from rubberfric_ros.core.estimation import vehicle
    from rubberfric_ros.core.estimation.sync import Sample
    patch = ContactPatch(3000.0, 1.1, 0.16, 0.12, 0.008, 0.3, 4.0)
    d = brush.sensitivity(FILLED, patch, 0.03, 0.02, 0.0, 1.1, 0.6)
    again = brush.Sensitivity(*(getattr(d, f.name) for f in dataclasses.fields(d)))
    assert again == d and hash(again) == hash(d) and repr(again) == repr(d)
    a = estimator.VelocitySample(1.0, 20.0, 0.5, 0.1, '', 0.3, -0.2)
    b = estimator.VelocitySample(1.01, 20.2, 0.4, 0.12, '', 0.1, -0.1)
    mid = vehicle._interpolate(Sample(1.0, a, 1), Sample(1.01, b, 2), 1.004)
    again = estimator.VelocitySample(*(getattr(mid, f.name) for f in dataclasses.fields(mid)))
    assert again == mid and hash(again) == hash(mid) and repr(again) == repr(mid)


def test_material_keeps_its_terms_after_replace():
    stiff = dataclasses.replace(FILLED, alpha1=0.7)
    assert stiff._terms() == ((0.8097e6, 0.7), (53.13, 4.40))
    assert not stiff.is_stiffening and FILLED.is_stiffening
    assert stiff.mu0 == 0.8097e6 + 53.13
