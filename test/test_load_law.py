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
The load law beyond the one-point calibration, learned from the four loads' sum.

Hand-derived cases: the corrected law is exact at the calibration load and its own inverse
with 1 / (1 + theta); its slope and variance against finite differences. Four synthetic tires
whose sensor-side law has a known slope error (a contact length that grows faster with load
than the chord's) and loads that add to a known m g: the learned slope converges to the
hand-derived one within its reported 2 sigma, for any such error (hypothesis); a shared slope
error is not seen without load swings (second order) and the filter says so by keeping its
variance; rounds do not depend on the order the tires' passes arrive in.
"""

import math

from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from rubberfric_ros.core.estimation.load_law import (corrected_load, corrected_slope, GRAVITY,
                                                     law_variance, LawSchedule, LoadMeasurement,
                                                     VehicleLoadLaw)

REFERENCES = (4200.0, 4100.0, 3600.0, 3500.0)
TIRES = ('fl', 'fr', 'rl', 'rr')
MASS = sum(REFERENCES) / GRAVITY
# Load transfer per m/s^2 [N s^2/m], fl fr rl rr: front gains braking (a_x < 0), left gains
# turning right (a_y < 0): m h / (2 L) and m h / (2 t) for h = 0.6 m, L = 2.7 m, t = 1.6 m.
C1 = np.array([-1.0, -1.0, 1.0, 1.0]) * MASS * 0.6 / (2 * 2.7)
C2 = np.array([-1.0, 1.0, -1.0, 1.0]) * MASS * 0.6 / (2 * 1.6)


def test_the_corrected_law_is_exact_at_the_calibration_and_inverts():
    assert corrected_load(4000.0, 4000.0, 0.3) == pytest.approx(4000.0, rel=1e-15)
    for theta in (-0.3, -0.1, 0.0, 0.2):
        f = corrected_load(2500.0, 4000.0, theta)
        back = corrected_load(f, 4000.0, 1.0 / (1.0 + theta) - 1.0)
        assert back == pytest.approx(2500.0, rel=1e-12)
        h = 1e-3
        numeric = (corrected_load(2500.0 + h, 4000.0, theta)
                   - corrected_load(2500.0 - h, 4000.0, theta)) / (2 * h)
        assert corrected_slope(2500.0, 4000.0, theta) == pytest.approx(numeric, rel=1e-7)
        d_theta = (corrected_load(2500.0, 4000.0, theta + 1e-6)
                   - corrected_load(2500.0, 4000.0, theta - 1e-6)) / 2e-6
        # var = (dF/dtheta)^2 var(theta), dF/dtheta = F ln(F_cal / F_ref).
        assert law_variance(f, 4000.0, theta, 0.01) == pytest.approx(d_theta ** 2 * 0.01,
                                                                     rel=1e-6)
    assert law_variance(4000.0, 4000.0, 0.0, 0.01) == 0.0


def test_a_schedule_answers_by_stamp():
    s = LawSchedule(0.02)
    assert s.at(5.0) == (0.0, 0.02)
    s.put(1.0, -0.1, 0.01)
    s.put(2.0, -0.12, 0.005)
    assert s.at(0.5) == (0.0, 0.02) and s.at(1.5) == (-0.1, 0.01) and s.at(9.0)[0] == -0.12
    s.put(0.5, 0.0, 0.02)            # back in time: starts again
    assert s.at(9.0) == (0.0, 0.02)


def drive(law, error, seconds=30.0, swing=1.0, seed=0, noise=0.01, order=None,
          mass_factor=1.0, change_at=math.inf):
    """
    Feed ``law`` the passes of four tires whose measured law has slope error ``error``.

    True loads: static + C1 a_x + C2 a_y, the accelerations sinusoids of amplitude 6 ``swing``
    and 5 ``swing`` m/s^2; each tire's chord gives F_cal = F_ref (F / F_ref)^(1 + error) with
    a relative noise ``noise``; passes every 0.1 s, the tires 0.025 s apart. The true slope of
    the correction is 1 / (1 + error) - 1. ``mass_factor`` scales the true static loads from
    ``change_at`` [s] on (a payload).
    """
    rng = np.random.default_rng(seed)
    references = np.array(REFERENCES)

    def acceleration(t):
        return (6.0 * swing * math.sin(0.9 * t), 5.0 * swing * math.sin(0.55 * t + 1.0))

    events = []
    for k in range(int(seconds / 0.1)):
        for i in range(4):
            events.append((0.1 * k + 0.025 * i + 1e-4 * rng.random(), i, rng.normal()))
    if order == 'shuffled':
        # Live arrival: each pass late by up to 0.15 s (a tire whose cycles wait), each tire's
        # own passes still in its stamp order; the tires interleave differently.
        delay = np.random.default_rng(seed + 1).uniform(0.0, 0.15, len(events))
        latest = {}
        arrivals = []
        for (t, i, draw), d in zip(events, delay):
            latest[i] = max(latest.get(i, -math.inf), t + d)
            arrivals.append((latest[i], t, i, draw))
        events = [(t, i, draw) for _, t, i, draw in sorted(arrivals)]
    for t, i, draw in events:
        ax, ay = acceleration(t)
        static = references[i] * (mass_factor if t >= change_at else 1.0)
        true = static + C1[i] * ax + C2[i] * ay
        calibrated = references[i] * (true / references[i]) ** (1.0 + error)
        calibrated *= 1.0 + noise * draw
        variance = (noise * true) ** 2
        law.observe(TIRES[i], LoadMeasurement(t, calibrated, variance, (ax, ay),
                                              (C1[i], C2[i])), acceleration)


def test_four_loads_of_known_sum_teach_a_known_slope_within_two_sigma():
    law = VehicleLoadLaw(TIRES, REFERENCES, MASS)
    error = 0.17                                   # chord: -11 % at half load, as in the issue
    drive(law, error)
    truth = 1.0 / (1.0 + error) - 1.0
    for tire, (theta, variance) in law.thetas().items():
        assert abs(theta - truth) <= 2.0 * math.sqrt(variance), (tire, theta, truth)
        assert math.sqrt(variance) < 0.3 * law.prior_std       # it did learn
    mass, mass_std = law.mass_estimate()
    assert abs(mass - MASS) <= 2.0 * mass_std
    assert law.rounds['accepted'] > 100


@settings(max_examples=12, deadline=None)
@given(error=st.floats(-0.2, 0.25), seed=st.integers(0, 1000))
def test_the_learned_slope_covers_the_truth(error, seed):
    law = VehicleLoadLaw(TIRES, REFERENCES, MASS)
    drive(law, error, seconds=20.0, seed=seed)
    truth = 1.0 / (1.0 + error) - 1.0
    thetas = law.thetas()
    inside = sum(abs(theta - truth) <= 2.0 * math.sqrt(var) for theta, var in thetas.values())
    assert inside >= 3, (thetas, truth)


def test_without_load_swings_the_slope_stays_at_its_prior_uncertainty():
    # Small swings: the shared slope error shows at second order only; the filter keeps
    # most of its prior variance rather than claiming to know.
    law = VehicleLoadLaw(TIRES, REFERENCES, MASS)
    drive(law, 0.17, seconds=10.0, swing=0.05)
    for theta, variance in law.thetas().values():
        assert math.sqrt(variance) > 0.5 * law.prior_std
        assert abs(theta - (1 / 1.17 - 1)) <= 2.0 * math.sqrt(variance)


def test_rounds_do_not_depend_on_the_order_the_tires_arrive_in():
    a = VehicleLoadLaw(TIRES, REFERENCES, MASS)
    b = VehicleLoadLaw(TIRES, REFERENCES, MASS)
    drive(a, 0.1, seconds=8.0, seed=3)
    drive(b, 0.1, seconds=8.0, seed=3, order='shuffled')
    np.testing.assert_allclose(a.x, b.x, rtol=1e-9, atol=1e-12)


def test_every_judged_round_is_reported_and_a_wrong_mass_is_rejected_round_after_round():
    """
    The observer sees each round (innovation, its variance, gated) as the filter judged it.

    With the right mass the rounds are accepted and their NIS is near or below 1 (the heave
    noise is measured from them); configured 1.5 times the car's, every round is rejected
    (the loads sum to 2/3 of the m g expected) and nothing is learned: only the reported
    rounds say so.
    """
    for factor in (1.0, 1.5):
        law = VehicleLoadLaw(TIRES, REFERENCES, MASS * factor)
        seen = []
        law.innovation_observer = lambda *round_: seen.append(round_)
        drive(law, 0.1, seconds=10.0)
        assert len(seen) == law.rounds['accepted'] + law.rounds['rejected'] > 40
        stamps = [r[0] for r in seen]
        assert stamps == sorted(stamps)
        assert all(variance > 0.0 for _, _, variance, _ in seen)
        # Gated exactly when |innovation| exceeds the gate in standard deviations.
        for _, innovation, variance, gated in seen:
            assert gated == (innovation * innovation > law.gate ** 2 * variance)
        nis = np.array([i * i / v for _, i, v, _ in seen])
        if factor == 1.0:
            assert law.rounds['rejected'] == 0 and nis.mean() < 2.0
        else:
            assert law.rounds['accepted'] == 0 and np.all(nis > law.gate ** 2)
            # The innovation is the missing third of the configured weight, m g / 3 of it.
            weight = MASS * factor * GRAVITY
            median = np.median([i for _, i, _, _ in seen])
            assert median == pytest.approx(weight / 3.0, rel=0.05)
            assert law.mass_estimate()[0] == MASS * factor


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError):
        VehicleLoadLaw(TIRES, REFERENCES, 0.0)
    with pytest.raises(ValueError):
        VehicleLoadLaw(TIRES, REFERENCES[:3], MASS)
