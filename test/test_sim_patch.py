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
The realistic world's truth tire (sim.patch, sim.rubber) against independent means.

The project's closed-form brush model (core) is used here only as an oracle: at pressure
exponent 2, constant friction, no pressure shift and steady state, the discretised patch must
converge to it (Gim & Nikravesh's closed form, the thesis's modified brush model). Everything
else is checked against invariants and limits that need no model: a fully sliding patch carries
exactly mu Fz, the small-slip stiffness is mu0 w l^2 / (2 L0) whatever the pressure, the carcass
changes the transient but not the steady state, the contact-length law and its inverse.
"""

import math

from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from rubberfric_ros.core.tire.brush import combined_slip, ContactPatch
from rubberfric_ros.core.tire.hyperelastic import LopezPamies
from rubberfric_ros.sim.patch import BrushPatch, TireSpec
from rubberfric_ros.sim.rubber import ShearRubber

RUBBER = ShearRubber(0.8097e6, 53.13, 1.08, 4.40)
MATERIAL = LopezPamies(0.8097e6, 53.13, 1.08, 4.40)
# The closed form's conditions: parabolic pressure, no shift, rigid carcass, constant mu.
CLOSED_FORM = {'pressure_exponent': 2.0, 'pressure_shift': 0.0, 'carcass_stiffness': math.inf,
               'sliding_decay': 0.0}
SPEED = 20.0
FZ = 4000.0
# (slip ratio, slip angle [rad]): traction, pure cornering, combined, full sliding, braking.
CASES = [(0.01, 0.0), (0.03, 0.0), (0.06, 0.0), (0.12, 0.0), (0.0, 0.02), (0.02, 0.02),
         (0.03, 0.03), (0.0, 0.08), (-0.01, 0.0), (-0.03, 0.0), (-0.02, 0.015)]
# Measured convergence (max over CASES of |F - F_closed| / Fz): 5.0e-4 at 32 cells, 1.2e-4 at
# 64 (the world's default), 4.0e-5 at 128, 8.3e-6 at 256; Mz within 4e-5 Fz l at every count.
# The tolerances below are those figures with a margin of about 2.
TOLERANCE = {32: 1e-3, 64: 2.5e-4, 128: 8e-5, 256: 2e-5}


def _inputs(cases):
    """Return wheel-centre velocity and spin speed that realise the cases (A1 conventions)."""
    kappa = np.array([c[0] for c in cases])
    alpha = np.array([c[1] for c in cases])
    v_long = np.full(kappa.size, SPEED)
    # Traction V_c = V / (1 - kappa), braking V_c = V (1 + kappa); v_lat = -V tan(alpha).
    v_c = np.where(kappa > 0, SPEED / (1.0 - kappa), SPEED * (1.0 + kappa))
    return v_long, -SPEED * np.tan(alpha), v_c, kappa, alpha


def _closed_form(cases, length):
    """
    Return the closed-form forces at the bristle slip the world's patch feels.

    The world deforms a bristle by the slip velocity over the belt speed, Pacejka's theoretical
    slip ``(V_c - V_x, -v_y) / V_c``. In traction that is the A1 slip ratio and ``(1 - S)
    tan(alpha)``, as the closed form has it; in braking it is ``S / (1 - S)`` and ``tan(alpha)
    / (1 - S)``, so the closed form gets those (its braking branch uses ``S`` and ``tan``).
    """
    v_long, v_lat, v_c, kappa, alpha = _inputs(cases)
    braking = kappa < 0
    kappa_b = np.where(braking, kappa / (1.0 + kappa), kappa)
    alpha_b = np.where(braking, np.arctan(np.tan(alpha) / (1.0 + kappa)), alpha)
    patch = ContactPatch(FZ, 1.0, 0.16, length, 0.008)
    return combined_slip(MATERIAL, patch, kappa_b, alpha_b)


@pytest.mark.parametrize('cells', sorted(TOLERANCE))
def test_steady_patch_converges_to_the_closed_form_brush(cells):
    """At n = 2, steady, constant mu: forces, Mz and u_b converge to the closed form."""
    tire = TireSpec.contract(cells=cells, **CLOSED_FORM)
    v_long, v_lat, v_c, _, _ = _inputs(CASES)
    patch = BrushPatch(tire, RUBBER, len(CASES))
    state = patch.run_steady(v_long, v_lat, v_c, np.full(len(CASES), FZ),
                             np.ones(len(CASES)))
    length = float(tire.contact_length(FZ))
    ref = _closed_form(CASES, length)
    error = max(np.max(np.abs(state.fx - ref.fx)), np.max(np.abs(state.fy - ref.fy))) / FZ
    assert error < TOLERANCE[cells], error
    assert np.max(np.abs(state.mz - ref.mz)) / (FZ * length) < TOLERANCE[cells]
    # The breakaway is resolved to the cell it lies in.
    assert np.max(np.abs(state.adhesion_fraction - ref.adhesion_fraction)) <= 1.0 / cells


def test_convergence_improves_with_the_number_of_cells():
    """Halving the cell size cuts the error by more than 2 (the kink at breakaway aside)."""
    errors = []
    for cells in (32, 64, 128):
        tire = TireSpec.contract(cells=cells, **CLOSED_FORM)
        v_long, v_lat, v_c, _, _ = _inputs(CASES)
        state = BrushPatch(tire, RUBBER, len(CASES)).run_steady(
            v_long, v_lat, v_c, np.full(len(CASES), FZ), np.ones(len(CASES)))
        ref = _closed_form(CASES, float(tire.contact_length(FZ)))
        errors.append(np.max(np.abs(np.hypot(state.fx - ref.fx, state.fy - ref.fy))) / FZ)
    assert errors[1] < errors[0] / 2.0 and errors[2] < errors[1] / 2.0, errors
    assert errors[2] < errors[0] / 8.0, errors


def test_the_default_patch_differs_from_the_closed_form():
    """The world's own tires (0.2's and today's) are not the closed form: by > 3 % of Fz."""
    for tire in (TireSpec.contract(), TireSpec()):
        _differs_from_the_closed_form(tire)


def _differs_from_the_closed_form(tire):
    cases = [(0.03, 0.0), (0.0, 0.03), (-0.05, 0.0)]
    v_long, v_lat, v_c, _, _ = _inputs(cases)
    state = BrushPatch(tire, RUBBER, len(cases)).run_steady(
        v_long, v_lat, v_c, np.full(len(cases), FZ), np.ones(len(cases)))
    ref = _closed_form(cases, float(tire.contact_length(FZ)))
    assert np.max(np.hypot(state.fx - ref.fx, state.fy - ref.fy)) / FZ > 0.03


@settings(max_examples=25, deadline=None)
@given(exponent=st.floats(1.5, 12.0), fz=st.floats(1000.0, 7000.0), mu=st.floats(0.1, 1.5),
       direction=st.floats(-2.0, 2.0), decay=st.floats(0.0, 0.6))
def test_a_fully_sliding_patch_carries_mu_kinetic_fz(exponent, fz, mu, direction, decay):
    """Whatever the pressure, full sliding gives |F| = mu_k(v_s) Fz against the slip velocity."""
    tire = TireSpec.contract(pressure_exponent=exponent, sliding_decay=decay,
                             carcass_stiffness=math.inf, cells=32)
    # Slip velocity [m/s]: beyond breakaway even for a flat pressure, whose steep leading edge
    # grips longest (at n = 11 the first cell of 32 holds up to a slip of about 0.35).
    slide = 1.5 * SPEED
    v_c = SPEED + slide * math.cos(direction)
    v_lat = -slide * math.sin(direction)
    patch = BrushPatch(tire, RUBBER, 1)
    # A rigid carcass is steady once every bristle entered at today's inputs: one contact
    # length, one cell per step (run_steady's default rolls 12.7 of them).
    state = patch.run_steady([SPEED], [v_lat], [v_c], [fz], [mu], steps=3 * tire.cells)
    mu_k = mu * (1.0 - decay * (1.0 - math.exp(-slide / tire.decay_speed)))
    assert state.adhesion_fraction[0] == 0.0
    assert math.hypot(state.fx[0], state.fy[0]) == pytest.approx(mu_k * fz, rel=1e-6)
    assert math.atan2(state.fy[0], state.fx[0]) == pytest.approx(direction, abs=1e-6)
    assert state.mu_sliding[0] == pytest.approx(mu_k, rel=1e-6)


@settings(max_examples=20, deadline=None)
@given(exponent=st.floats(1.5, 12.0), fz=st.floats(1500.0, 6000.0))
def test_small_slip_stiffness_does_not_depend_on_the_pressure(exponent, fz):
    """At tiny slip nothing slides: F / sigma -> mu0 w l^2 / (2 L0), for any pressure shape."""
    tire = TireSpec.contract(pressure_exponent=exponent, carcass_stiffness=math.inf, cells=128)
    sigma = 1e-5
    patch = BrushPatch(tire, RUBBER, 1)
    state = patch.run_steady([SPEED], [0.0], [SPEED * (1.0 + sigma)], [fz], [1.0],
                             steps=3 * tire.cells)
    theoretical = sigma / (1.0 + sigma)
    stiffness = float(tire.slip_stiffness(RUBBER, fz))
    assert state.fx[0] / theoretical == pytest.approx(stiffness, rel=2e-3)


def test_the_carcass_delays_but_does_not_change_the_steady_state():
    """A compliant carcass reaches the rigid carcass's steady forces (after many sigma)."""
    cases = [(0.02, 0.0), (0.0, 0.01), (0.015, 0.02)]
    v_long, v_lat, v_c, _, _ = _inputs(cases)
    fz = np.full(len(cases), FZ)
    rigid = BrushPatch(TireSpec.contract(carcass_stiffness=math.inf), RUBBER,
                       len(cases)).run_steady(
        v_long, v_lat, v_c, fz, np.ones(len(cases)))
    compliant = BrushPatch(TireSpec.contract(), RUBBER, len(cases)).run_steady(
        v_long, v_lat, v_c, fz, np.ones(len(cases)), steps=6000)
    np.testing.assert_allclose(compliant.fx, rigid.fx, atol=2e-4 * FZ)
    np.testing.assert_allclose(compliant.fy, rigid.fy, atol=2e-4 * FZ)


@pytest.mark.parametrize('dt', [1e-4, 5e-4, 1e-3])
@pytest.mark.parametrize('k_c', [1.0e5, 4.8e5])
def test_a_soft_carcass_on_a_sliding_patch_is_stable_at_any_step(dt, k_c):
    """
    Near and at full sliding the carcass settles on the rigid steady state, without flutter.

    A saturated patch resists a base motion only across its stress; a scheme that ignored that
    turned the force back and forth from step to step on ice with a small step.
    """
    cases = [(-0.01, 0.0054, 0.15), (0.05, 0.03, 1.0), (0.0, 0.05, 0.5)]
    v_long, v_lat, v_c, _, _ = _inputs([c[:2] for c in cases])
    mu = np.array([c[2] for c in cases])
    fz = np.full(len(cases), FZ)
    rigid = BrushPatch(TireSpec.contract(carcass_stiffness=math.inf), RUBBER,
                       len(cases)).run_steady(
        v_long, v_lat, v_c, fz, mu)
    patch = BrushPatch(TireSpec.contract(carcass_stiffness=k_c), RUBBER, len(cases))
    cells = np.broadcast_to(mu[:, None], (len(cases), patch.tire.cells))
    steps = int(round(0.6 / dt))
    history = np.array([[*patch.step(dt, v_long, v_lat, v_c, fz, cells).fx]
                        for _ in range(steps)])
    state = patch.step(dt, v_long, v_lat, v_c, fz, cells)
    np.testing.assert_allclose(state.fx, rigid.fx, atol=2e-3 * FZ)
    np.testing.assert_allclose(state.fy, rigid.fy, atol=2e-3 * FZ)
    assert np.max(np.abs(np.diff(history[-20:], axis=0))) < 1e-3 * FZ


@pytest.mark.parametrize('fz, law', [(2844.0, 'carcass'), (4266.0, 'carcass'), (1300.0, 'mf'),
                                     (2844.0, 'mf'), (4266.0, 'mf'), (7000.0, 'mf')])
def test_relaxation_length_is_what_a_first_order_fit_finds(fz, law):
    """
    After a small slip-angle step, the force builds up over the stated relaxation length.

    For a first-order lag ``sigma dF/ds + F = F_ss`` the area above the normalised response is
    ``sigma``, and 63 % is reached at ``s = sigma``; both within 5 % of
    ``TireSpec.relaxation_length`` (C / k_c + l / 3), which the calibration files report;
    with the MF law that is MF 6.1's sigma(Fz), realised by a load-dependent carcass.
    """
    tire = TireSpec.contract(pressure_shift=0.0, sliding_decay=0.0) if law == 'carcass' \
        else TireSpec(sliding_decay=0.0)
    if law == 'mf':
        r0, fz0 = tire.unloaded_radius, tire.nominal_load
        by_hand = 2.0 * r0 * math.sin(2.0 * math.atan(fz / (1.9 * fz0)))
        assert float(tire.relaxation_length(RUBBER, fz)) == pytest.approx(by_hand, rel=1e-12)
    patch = BrushPatch(tire, RUBBER, 1)
    dt, alpha = 2e-4, 2e-4
    steps = int(3.5 / SPEED / dt)
    mu = np.ones((1, tire.cells))
    force = np.array([patch.step(dt, [SPEED], [-SPEED * math.tan(alpha)], [SPEED], [fz], mu).fy[0]
                      for _ in range(steps)])
    distance = (np.arange(steps) + 1) * SPEED * dt
    response = force / force[-1]
    sigma = float(tire.relaxation_length(RUBBER, fz))
    assert np.trapezoid(1.0 - response, distance) == pytest.approx(sigma, rel=0.05)
    assert distance[np.argmax(response >= 1.0 - math.exp(-1.0))] == pytest.approx(sigma,
                                                                                  rel=0.05)


@settings(max_examples=50, deadline=None)
@given(fz=st.floats(100.0, 20000.0))
def test_contact_length_law_round_trip(fz):
    """l(Fz) = 2 sqrt(delta (2 R0 - delta)) inverts to Fz = k_z (R0 - sqrt(R0^2 - (l/2)^2))."""
    tire = TireSpec.contract()
    length = float(tire.contact_length(fz))
    delta = fz / tire.vertical_stiffness
    r0 = tire.unloaded_radius
    assert (length / 2) ** 2 + (r0 - delta) ** 2 == pytest.approx(r0 ** 2, rel=1e-12)
    assert float(tire.load(length)) == pytest.approx(fz, rel=1e-9)


@settings(max_examples=30, deadline=None)
@given(exponent=st.floats(1.0, 6.0), speed=st.floats(0.0, 60.0), fz=st.floats(500.0, 8000.0))
def test_pressure_carries_fz_and_its_centroid_moves_forward(exponent, speed, fz):
    """Cell pressures add up to Fz; the centroid lies ``pressure_shift * V`` ahead of centre."""
    tire = TireSpec.contract(pressure_exponent=exponent, cells=512)
    patch = BrushPatch(tire, RUBBER, 1)
    length = tire.contact_length([fz])
    pressure = patch.pressure([fz], length, [speed])[0]
    area = tire.width * length[0] / tire.cells
    assert pressure.sum() * area == pytest.approx(fz, rel=1e-12)
    assert np.all(pressure >= 0.0)
    centroid = np.sum(patch.u * pressure) / pressure.sum()
    # u runs from the leading edge: forward is toward u = 0.
    assert 0.5 - centroid == pytest.approx(tire.pressure_shift * speed, abs=1e-3)


def test_parabola_unshifted_is_the_thesis_pressure():
    """The unshifted n = 2 pressure is 4 p_m u (1 - u), p_m = 3 Fz / (2 w l) (cell rule)."""
    tire = TireSpec.contract(pressure_exponent=2.0, pressure_shift=0.0, cells=400)
    patch = BrushPatch(tire, RUBBER, 1)
    length = tire.contact_length([FZ])
    pressure = patch.pressure([FZ], length, [30.0])[0]
    p_m = 3.0 * FZ / (2.0 * tire.width * length[0])
    np.testing.assert_allclose(pressure, 4 * p_m * patch.u * (1 - patch.u), rtol=1e-5)


@settings(max_examples=60, deadline=None)
@given(g=st.floats(0.0, 1.5))
def test_rubber_law_is_lopez_pamies(g):
    """The world's own shear law equals core's (an oracle) and integrates to W (B3)."""
    assert float(RUBBER.stress(g)) == pytest.approx(float(MATERIAL.shear_stress(g)),
                                                    rel=1e-12, abs=1e-9)
    # d W(3 + g^2) / d g = tau(g): central difference of the world's own energy.
    h = 1e-6
    slope = (RUBBER.energy(3 + (g + h) ** 2) - RUBBER.energy(3 + (g - h) ** 2)) / (2 * h) \
        if g > h else float(RUBBER.stress(g))
    assert float(slope) == pytest.approx(float(RUBBER.stress(g)), rel=1e-5, abs=1.0)
    tau = float(RUBBER.stress(g))
    assert float(RUBBER.strain(tau)) == pytest.approx(g, rel=1e-10, abs=1e-12)
    assert float(RUBBER.tangent(g)) == pytest.approx(
        float((RUBBER.stress(g + h) - RUBBER.stress(max(g - h, 0.0))) / (g + h - max(g - h, 0))),
        rel=1e-5)


def test_rubber_linear_limit_and_bad_input():
    """With alpha = 1 and mu2 = 0 the law is Hooke's in shear; softening laws are refused."""
    linear = ShearRubber(1.0e6, 0.0, 1.0, 1.0)
    np.testing.assert_allclose(linear.stress([0.1, 0.5]), [1.0e5, 5.0e5], rtol=1e-14)
    with pytest.raises(ValueError, match='alpha1'):
        ShearRubber(1.0e6, 0.0, 0.8, 1.0)
    with pytest.raises(ValueError, match='mu1'):
        ShearRubber(-1.0, 0.0, 1.0, 1.0)


@pytest.mark.parametrize('field, value', [('width', 0.0), ('pressure_exponent', 0.5),
                                          ('cells', 4), ('carcass_stiffness', -1.0),
                                          ('sliding_decay', 1.0), ('effective_radius', 0.4)])
def test_tire_spec_names_the_bad_field(field, value):
    """Out-of-range tire values raise ValueError naming the field."""
    with pytest.raises(ValueError, match=field):
        TireSpec(**{field: value})
