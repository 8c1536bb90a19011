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
The node's health diagnostics: the figures offline re-estimation gives, over each period.

One node serves the four tires of a bundled bag, driven through its callbacks in bag order (as
in test_node_tires.py); its ``health.*`` diagnostic keys over the whole bag must equal the
figures ``rubberfric evaluate`` computes for the same bag, and start again with each period.
"""

import math

from conftest import flat_parameters, REPO_ROOT
from geometry_msgs.msg import TwistStamped
from node_helpers import Captured
import pytest
from rclpy.serialization import deserialize_message
from rubberfric_msgs.msg import TreadDeformation
from rubberfric_ros.analysis.health import bag_figures
from rubberfric_ros.bag.reader import iter_raw
from sensor_msgs.msg import JointState
import yaml

pytestmark = pytest.mark.ros

TIRES = ('fl', 'fr', 'rl', 'rr')
BAG = REPO_ROOT / 'bags' / 'braking'
TYPES = {'/wheel_speed': JointState, '/steering': JointState,
         '/vehicle_velocity': TwistStamped}
TYPES.update({f'/{t}/tread_deformation': TreadDeformation for t in TIRES})


def _shown(value: float, digits: int) -> str:
    return f'{value:.{digits}f}' if math.isfinite(value) else 'nan'


def test_health_diagnostics_equal_the_offline_figures_and_restart_each_period(bundled_offline):
    parameters = flat_parameters(yaml.safe_load((BAG / 'vehicle.yaml').read_text())
                                 ['/**/estimator']['ros__parameters'])
    # The offline run with the bag's default parameters file, vehicle.yaml (shared per session).
    result = bundled_offline(BAG.name)
    offline = bag_figures(result['cycles'], result['passes'], result['run'].health)
    node = Captured(parameters)
    try:
        for topic, _, _, data in iter_raw(BAG, list(TYPES)):
            node.send(topic, deserialize_message(data, TYPES[topic]))
        node.node.flush()
        for tire in TIRES:
            values = {kv.key: kv.value for kv in node.node.diagnostics(tire).values}
            h = offline[tire].health
            assert h.load_updates > 50 and h.mu_updates > 20
            assert values['health.load_nis.updates'] == str(h.load_updates)
            assert values['health.mu_nis.updates'] == str(h.mu_updates)
            for key, figure in (('load_nis.mean', h.load_nis_mean),
                                ('load_nis.bound_high', h.load_nis_high),
                                ('load_nis.outside_share', h.load_nis_outside),
                                ('mu_nis.mean', h.mu_nis_mean),
                                ('passes.gated_share', h.passes_gated),
                                ('passes.refused_share', h.passes_refused)):
                assert values[f'health.{key}'] == _shown(figure, 3), (tire, key)
            assert values['health.cycles.refused_share'] == _shown(h.cycles_refused, 4)
            # Live, a pass may arrive before the cycle of its own stamp is published: it waits
            # for it, so it is compared with the same cycle as offline.
            assert values['health.tread_force_rms [% of Fz]'] == \
                _shown(h.tread_force_rms_percent, 2), tire
            # The learned calibration's drift over the period (here the whole bag), as offline.
            assert math.isfinite(h.calibration_drift), tire
            assert values['health.calibration_drift'] == _shown(h.calibration_drift, 4), tire
            # The vehicle's load law (vehicle_mass is set in vehicle.yaml): rounds as offline.
            assert h.load_law_rounds > 10 and values['health.load_law_nis.rounds'] == \
                str(h.load_law_rounds), tire
            assert values['health.load_law_nis.mean'] == _shown(h.load_law_nis_mean, 3), tire
            assert values['health.load_law_nis.gated_share'] == _shown(h.load_law_gated, 3)
        node.node.publish_diagnostics()
        values = {kv.key: kv.value for kv in node.node.diagnostics('fl').values}
        assert values['health.load_nis.updates'] == '0'
        assert values['health.load_nis.mean'] == 'nan'
    finally:
        node.close()
