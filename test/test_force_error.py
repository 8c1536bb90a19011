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
import io
import math

from conftest import REPO_ROOT
from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pyarrow.parquet as pq
from rubberfric_ros.analysis.offline import evaluate_to_bytes
from rubberfric_ros.analysis.paramfile import vehicle_setup
from rubberfric_ros.core.estimation.estimator import EstimatorConfig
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

    The parameter run is the shared one; the floor feeds no filter, so forces, loads and the
    propagated part of the bands are the same, and the difference of the variances is the
    floor's. Its value is checked against the passes' residuals (tread force minus the model
    force of the latest cycle at or before the pass, within 20 ms, over that cycle's Fz)
    computed here from the two tables.
    """
    base = bundled_offline(BAG.name)
    setup = vehicle_setup(BAG / 'vehicle.yaml')
    values = dict(setup.values)
    for tire in setup.tires:
        values[f'{tire}.force_model_error_source'] = 'measured'
        values[f'{tire}.force_model_error_memory'] = 1e5
    setup = type(setup)(setup.path, setup.layout, setup.tires, values, setup.nodes, setup.node)
    measured = evaluate_to_bytes(str(BAG), setup)
    defaults = EstimatorConfig()
    prior = values.get(f'{setup.tires[0]}.force_model_error', defaults.force_model_error)
    weight = defaults.force_model_error_passes
    for tire in setup.tires:
        a = [r for r in _table(base['cycles']) if r['tire'] == tire]
        b = [r for r in _table(measured['cycles']) if r['tire'] == tire]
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
        for r, q in zip(a, b):
            assert (r['fx_n'], r['fy_n'], r['fz_n']) == (q['fx_n'], q['fy_n'], q['fz_n']) \
                or r['status'] != 0
        r, q = ok[-1], [q for q in b if q['status'] == 0][-1]
        for axis, column in ((0, 'force_x_variance'), (1, 'force_y_variance')):
            floor = (q[column] - r[column]) / r['fz_n'] ** 2 + prior ** 2
            n = len(errors)
            expected = (weight * prior ** 2 + sum(e[axis] ** 2 for e in errors)) / (weight + n)
            assert math.isclose(floor, expected, rel_tol=1e-6), (tire, axis, floor, expected)
