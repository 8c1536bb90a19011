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

"""The force bands' floor measured from the passes (I16): the running mean, and on a bag."""

import bisect
from collections import deque
import io
import math

from conftest import REPO_ROOT
from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pyarrow.parquet as pq
from rubberfric_ros.analysis.offline import evaluate_to_bytes
from rubberfric_ros.analysis.paramfile import vehicle_setup
from rubberfric_ros.core.estimation.estimator import _force_rate, _RATE_WINDOW, EstimatorConfig
from rubberfric_ros.core.estimation.force_error import ForceError

BAG = REPO_ROOT / 'bags' / 'slalom'


@settings(max_examples=50, deadline=None)
@given(st.floats(1e-3, 0.1), st.integers(1, 30),
       st.lists(st.tuples(st.floats(-0.2, 0.2), st.floats(-0.2, 0.2)), min_size=1,
                max_size=40))
def test_before_its_memory_the_floor_is_the_mean_with_the_prior_as_passes(prior, weight,
                                                                          errors):
    # Weights 1 / (W0 + n) are the running form of (W0 p^2 + sum e^2) / (W0 + n).
    floor = ForceError(prior, weight, memory=1e9)
    for ex, ey in errors:
        assert floor.update(ex, ey)
    n = len(errors)
    for axis, v in enumerate(floor.variance):
        expected = (weight * prior ** 2 + sum(e[axis] ** 2 for e in errors)) / (weight + n)
        assert math.isclose(v, expected, rel_tol=1e-9, abs_tol=1e-15)


def test_past_its_memory_the_floor_follows_a_change_and_ignores_what_is_not_finite():
    # Past the memory what came before weighs (1 - 1/50)^n: 5e-4 of it after 360 passes.
    floor = ForceError(0.015, 10, memory=50)
    for _ in range(400):
        floor.update(0.01, 0.02)
    assert np.allclose(floor.variance, (0.01 ** 2, 0.02 ** 2), rtol=2e-3)
    for _ in range(400):                      # a new road: the error doubles
        floor.update(0.02, 0.04)
    assert np.allclose(floor.variance, (0.02 ** 2, 0.04 ** 2), rtol=2e-3)
    before = floor.variance
    assert not floor.update(math.nan, 0.01) and floor.variance == before
    floor.reset()
    assert floor.variance == (0.015 ** 2, 0.015 ** 2) and floor.passes == 0


def _table(data):
    return pq.read_table(io.BytesIO(data)).to_pylist()


def test_on_a_bag_the_bands_floor_is_the_measured_error_of_its_passes(bundled_offline):
    """
    The measured floor changes the bands only, by (v - p^2) Fz^2, with v the mean of the passes.

    Against a run with the parameter floor: the floor feeds no filter, so forces, loads and the
    propagated part of the bands are the same (in the shared default run too, whose floor is
    measured_rate), and the difference of the variances is the floor's. Its value is checked
    against the passes' residuals (tread force minus the model force of the latest cycle at or
    before the pass, within 20 ms, over that cycle's Fz) computed here from the two tables.
    """
    default = bundled_offline(BAG.name)
    setup = vehicle_setup(BAG / 'vehicle.yaml')

    def run(source):
        values = dict(setup.values)
        for tire in setup.tires:
            values[f'{tire}.force_model_error_source'] = source
            values[f'{tire}.force_model_error_memory'] = 1e5
        return evaluate_to_bytes(str(BAG), type(setup)(setup.path, setup.layout, setup.tires,
                                                       values, setup.nodes, setup.node))
    base, measured = run('parameter'), run('measured')
    defaults = EstimatorConfig()
    prior = setup.values.get(f'{setup.tires[0]}.force_model_error', defaults.force_model_error)
    weight = defaults.force_model_error_passes
    for tire in setup.tires:
        a = [r for r in _table(base['cycles']) if r['tire'] == tire]
        b = [r for r in _table(measured['cycles']) if r['tire'] == tire]
        shared = [r for r in _table(default['cycles']) if r['tire'] == tire]
        passes = [r for r in _table(base['passes']) if r['tire'] == tire
                  and math.isfinite(r['fx_n'])]
        ok = [r for r in a if r['status'] == 0]
        stamps = [r['stamp_ns'] for r in ok]
        errors = []
        for p in passes:
            k = bisect.bisect_right(stamps, p['stamp_ns'])
            if k and p['stamp_ns'] - stamps[k - 1] <= 20_000_000:
                c = ok[k - 1]
                errors.append(((p['fx_n'] - c['fx_n']) / c['fz_n'],
                               (p['fy_n'] - c['fy_n']) / c['fz_n']))
        assert len(errors) > 20, tire
        for r, q, d in zip(a, b, shared, strict=True):
            assert (r['fx_n'], r['fy_n'], r['fz_n']) == (q['fx_n'], q['fy_n'], q['fz_n']) \
                == (d['fx_n'], d['fy_n'], d['fz_n']) or r['status'] != 0
        r, q = ok[-1], [q for q in b if q['status'] == 0][-1]
        for axis, column in ((0, 'force_x_variance'), (1, 'force_y_variance')):
            floor = (q[column] - r[column]) / r['fz_n'] ** 2 + prior ** 2
            n = len(errors)
            expected = (weight * prior ** 2 + sum(e[axis] ** 2 for e in errors)) / (weight + n)
            assert math.isclose(floor, expected, rel_tol=1e-6), (tire, axis, floor, expected)


def _fit_by_rows(prior, weight, scale, lag_prior, rows):
    """Return (a, b) of e^2 = a + b r^2 by numpy least squares over the prior's and the passes."""
    half = 0.5 * weight
    design = [(math.sqrt(half), 0.0), (math.sqrt(half), math.sqrt(half) * scale ** 2)]
    target = [math.sqrt(half) * prior ** 2,
              math.sqrt(half) * (prior ** 2 + lag_prior * scale ** 2)]
    design += [(1.0, r * r) for _, r in rows]
    target += [e * e for e, _ in rows]
    return np.linalg.lstsq(np.array(design), np.array(target), rcond=None)[0]


@settings(max_examples=50, deadline=None)
@given(st.floats(1e-3, 0.05), st.integers(2, 30), st.floats(1e-3, 0.05), st.floats(0.0, 0.5),
       st.lists(st.tuples(st.floats(-0.1, 0.1), st.floats(-0.1, 0.1)), min_size=1,
                max_size=30))
def test_before_its_memory_the_rate_floor_is_the_least_squares_fit_with_its_prior(
        prior, weight, scale, lag_prior, rows):
    # Running means of the normal equations, weights 1 / (W0 + n), are the batch fit over the
    # prior's W0 rows (half at r = 0, half at r = scale) and the passes: solved here by numpy.
    floor = ForceError(prior, weight, memory=1e9, rate_scale=scale, lag_prior=lag_prior)
    for e, r in rows:
        assert floor.update(e, -e, r, -r)
    a, b = _fit_by_rows(prior, weight, scale, lag_prior, rows)
    if a >= 1e-12 and b >= 1e-9:
        assert math.isclose(floor.variance[0], a, rel_tol=1e-6, abs_tol=1e-12)
        assert math.isclose(floor.lag[0], b, rel_tol=1e-6, abs_tol=1e-9)
    elif a < -1e-9 or b < -1e-6:
        # Not a variance and a mean square: the plain weighted mean of e^2 instead.
        mean = (weight * (prior ** 2 + 0.5 * lag_prior * scale ** 2)
                + sum(e * e for e, _ in rows)) / (weight + len(rows))
        assert math.isclose(floor.variance[0], mean, rel_tol=1e-6) and floor.lag[0] == 0.0
    assert floor.variance[0] == floor.variance[1] and floor.lag[0] == floor.lag[1]
    vx, vy = floor.variance_at(0.03, np.array([0.0, 0.03]))
    assert math.isclose(vx, floor.variance[0] + floor.lag[0] * 9e-4, rel_tol=1e-12)
    assert np.allclose(vy, [floor.variance[1], vx], rtol=1e-12, atol=0.0)


def test_the_rate_floor_starts_at_its_prior_and_learns_a_lag_it_is_shown():
    # Hand values: prior p = 0.015, b0 = 1/9 (a third of sigma), scale 0.015; then passes whose
    # e^2 is exactly 1e-4 + 0.25 r^2 (a relaxation 50 % off): past the memory the fit is that.
    floor = ForceError(0.015, 10, memory=50, rate_scale=0.015, lag_prior=1.0 / 9.0)
    assert floor.variance == (2.25e-4, 2.25e-4) and floor.lag == (1.0 / 9.0, 1.0 / 9.0)
    assert math.isclose(floor.variance_at(0.03, 0.0)[0], 2.25e-4 + 1e-4, rel_tol=1e-12)
    rng = np.random.default_rng(3)
    for r in rng.uniform(-0.05, 0.05, 1500):
        e = math.sqrt(1e-4 + 0.25 * r * r)
        floor.update(e, e, r, r)
    assert np.allclose(floor.variance, 1e-4, rtol=1e-3)
    assert np.allclose(floor.lag, 0.25, rtol=1e-3)
    assert not floor.update(0.01, 0.01, math.inf, 0.0)
    floor.reset()
    assert floor.variance == (2.25e-4, 2.25e-4) and floor.passes == 0
    # Without a rate scale the rate is ignored: the plain mean (its tests above).
    plain = ForceError(0.015, 10, memory=50)
    plain.update(0.02, 0.02, 5.0, 5.0)
    assert plain.variance_at(5.0, 5.0) == plain.variance


def test_the_held_back_force_is_the_lag_times_the_force_rate_of_a_ramp():
    # A force ramp k [N/s] at a load fz: after the window the backward difference is exact,
    # lag k / fz; before it the oldest kept cycle is the reference; a gap restarts it at 0.
    kept = deque(maxlen=128)
    k, fz, lag = 3000.0, 4000.0, 0.02
    out = [_force_rate(kept, 2.0 + 0.002 * i, 100.0 + k * 0.002 * i, -0.5 * k * 0.002 * i, fz,
                       lag) for i in range(100)]
    assert out[0] == (0.0, 0.0)
    for x, y in out[1:]:
        assert math.isclose(x, lag * k / fz, rel_tol=1e-9)
        assert math.isclose(y, -0.5 * lag * k / fz, rel_tol=1e-9)
    last = 2.0 + 0.002 * 99
    assert last - kept[0][0] >= _RATE_WINDOW > last - kept[1][0]
    assert _force_rate(kept, 3.0, 0.0, 0.0, fz, lag) == (0.0, 0.0) and len(kept) == 1
