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
The health figures without ground truth, against independent means.

NIS of a consistent filter is chi-square with one degree of freedom: simulated innovations drawn
with the variance the filter states must give a mean near 1 and 5 % outside the 95 % bounds; an
overconfident filter (innovations twice as wide as stated) must not. The bounds themselves are
checked against printed chi-square tables and a Monte Carlo run.
"""

import math

from hypothesis import given, settings, strategies as st
import numpy as np
import pytest
from rubberfric_ros.core.estimation.health import (calibration_values, MODEL_MAX_AGE, nis_bounds,
                                                   TireHealth)


def test_nis_bounds_match_the_chi_square_tables():
    # Tables (e.g. Abramowitz and Stegun 26.8): chi2_1(0.025) = 0.000982, chi2_1(0.975) = 5.024;
    # chi2_10: 3.247 and 20.483.
    low, high = nis_bounds(1)
    assert low == pytest.approx(0.000982, abs=1e-6) and high == pytest.approx(5.024, abs=1e-3)
    low, high = nis_bounds(10)
    assert 10 * low == pytest.approx(3.247, abs=1e-3)
    assert 10 * high == pytest.approx(20.483, abs=1e-3)


def test_nis_bounds_hold_95_percent_of_simulated_means():
    rng = np.random.default_rng(7)
    n = 40
    means = np.mean(rng.standard_normal((20000, n)) ** 2, axis=1)
    low, high = nis_bounds(n)
    inside = np.mean((means >= low) & (means <= high))
    assert inside == pytest.approx(0.95, abs=0.01)


def _fed(scale: float, count: int = 4000, seed: int = 1) -> TireHealth:
    rng = np.random.default_rng(seed)
    health = TireHealth()
    variances = rng.uniform(10.0, 1000.0, count)
    for k, s in enumerate(variances):
        health.innovation('load', 0.1 * k, scale * math.sqrt(s) * rng.standard_normal(), s,
                          False)
        health.innovation('level', 0.1 * k, scale * math.sqrt(s / 1e6) * rng.standard_normal(),
                          s / 1e6, False)
    return health


def test_a_consistent_filter_has_nis_near_one_and_five_percent_outside():
    f = _fed(1.0).figures()
    for mean, low, high, outside, above in (
            (f.load_nis_mean, f.load_nis_low, f.load_nis_high, f.load_nis_outside,
             f.load_nis_above),
            (f.mu_nis_mean, f.mu_nis_low, f.mu_nis_high, f.mu_nis_outside, f.mu_nis_above)):
        assert low <= mean <= high
        # 4000 draws: the binomial standard deviation of a 5 % share is 0.0034.
        assert outside == pytest.approx(0.05, abs=0.012)
        assert above == pytest.approx(0.025, abs=0.008)
    assert f.load_updates == f.mu_updates == 4000


def test_an_overconfident_filter_is_seen():
    f = _fed(2.0).figures()
    assert f.load_nis_mean == pytest.approx(4.0, rel=0.1) and f.load_nis_mean > f.load_nis_high
    assert f.load_nis_above > 0.2
    cautious = _fed(0.3).figures()
    assert cautious.mu_nis_mean < cautious.mu_nis_low


def test_updates_without_a_prediction_are_not_judged_and_gated_passes_count_once():
    health = TireHealth()
    health.innovation('load', 0.0, math.nan, math.nan, False)
    health.innovation('load', 0.1, 1.0, 0.0, False)
    assert health.figures().load_updates == 0
    health.tread_pass(0.2, 0)
    health.innovation('load', 0.2, 30.0, 1.0, True)
    health.innovation('level', 0.2, 0.5, 0.01, True)
    health.tread_pass(0.3, 0)
    health.innovation('level', 0.3, 0.01, 0.01, False)
    f = health.figures()
    assert f.passes == 2 and f.passes_gated == 0.5
    assert f.load_gated == 1.0 and f.mu_gated == 0.5 and f.load_updates == 1


def test_load_law_rounds_have_figures_of_their_own_and_gate_no_pass():
    """A rejected round of the vehicle's load law is not a gated pass of the tire."""
    health = TireHealth()
    assert health.figures().load_law_rounds == 0
    assert math.isnan(health.figures().load_law_gated)
    health.tread_pass(0.2, 0)
    health.innovation('load', 0.2, 0.1, 1.0, False)
    # NIS 9 (gated at 2 sigma, say) and 1: mean 5, half gated; 0.2 shares the pass's stamp.
    health.innovation('law', 0.2, 300.0, 1e4, True)
    health.innovation('law', 0.4, 100.0, 1e4, False)
    f = health.figures()
    assert f.passes_gated == 0.0 and f.load_updates == 1
    assert f.load_law_rounds == 2 and f.load_law_gated == 0.5
    assert f.load_law_nis_mean == pytest.approx(5.0, rel=1e-12)
    assert (f.load_law_nis_low, f.load_law_nis_high) == pytest.approx(nis_bounds(2), rel=1e-12)
    assert f.load_law_nis_above == 0.5


def test_tread_force_against_the_model_cycle_at_the_pass():
    health = TireHealth()
    health.cycle(1.000, 0, 100.0, 0.0, 4000.0)
    health.cycle(1.002, 0, 110.0, 0.0, 4000.0)
    health.cycle(1.004, 2)                              # refused: no model force
    # A pass at 1.003 is compared with the cycle at 1.002: error (30, 40) N, 50 N.
    health.tread_pass(1.003, 0, 140.0, 40.0)
    # Too far from any OK cycle (and a refused pass): not compared.
    health.tread_pass(1.002 + 2 * MODEL_MAX_AGE, 0, 0.0, 0.0)
    health.tread_pass(1.01, 3)
    f = health.figures()
    assert f.tread_force_passes == 1
    assert f.tread_force_rms_percent == pytest.approx(100.0 * 50.0 / 4000.0, rel=1e-12)
    assert f.cycles == 3 and f.cycles_refused == pytest.approx(1 / 3)
    assert f.passes == 3 and f.passes_refused == pytest.approx(1 / 3)


def test_a_window_starts_empty_and_calibration_drift_waits_for_a_calibration():
    health = _fed(1.0, count=50)
    assert math.isnan(health.figures().calibration_drift)
    health.calibration({'tread_gain': 1.0, 'rolling_radius': 0.30})
    health.calibration({'tread_gain': 1.1, 'rolling_radius': 0.30})
    assert health.figures().calibration_drift == pytest.approx(0.1, rel=1e-12)
    health.reset()
    f = health.figures()
    assert f.load_updates == 0 and math.isnan(f.load_nis_mean)
    assert math.isnan(f.calibration_drift) and f.passes == 0


@settings(max_examples=50, deadline=None)
@given(st.lists(st.tuples(st.floats(-1e6, 1e6), st.floats(1e-6, 1e9), st.booleans()),
                max_size=40))
def test_shares_are_shares(updates):
    health = TireHealth()
    for k, (nu, s, gated) in enumerate(updates):
        health.tread_pass(float(k), 0)
        health.innovation('load', float(k), nu, s, gated)
    f = health.figures()
    assert f.load_updates == len(updates)
    for share in (f.load_nis_outside, f.load_nis_above, f.load_gated, f.passes_gated):
        assert (not updates and math.isnan(share)) or 0.0 <= share <= 1.0
    if updates:
        assert f.load_nis_above <= f.load_nis_outside and f.load_nis_mean >= 0.0


def test_a_calibration_record_feeds_the_drift_without_its_deviations():
    from dataclasses import asdict, dataclass

    @dataclass(frozen=True)
    class Record:
        tire: str
        stamp: float
        passes: int
        static_load: float
        static_load_std: float
        load_transfer_x: float = math.nan

        def as_dict(self):
            return asdict(self)
    first = Record('fl', 1.0, 10, 4000.0, 50.0)
    later = Record('fl', 9.0, 90, 4400.0, 20.0, 150.0)
    assert calibration_values(first) == {'static_load': 4000.0}
    health = TireHealth()
    health.calibration(calibration_values(first))
    health.calibration(calibration_values(later))
    # Only what was learned at both times is compared: 400 N on 4000 N.
    assert health.figures().calibration_drift == pytest.approx(0.1, rel=1e-12)
