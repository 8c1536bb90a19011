"""
Launch files and the per-tire parameters they load.

launch and launch_ros are not published on PyPI (ros-from-pypi.md), so the launch descriptions
are checked only where they are installed (an apt ROS 2 Jazzy); the four-tire parameters file
is checked everywhere, through the same rcl params-file parser the launched nodes use.
"""

import importlib.util

from conftest import REPO_ROOT
import pytest
import rclpy
from rubberfric_ros.core.estimator import EstimatorConfig
from rubberfric_ros.core.params import check_value, PARAMETERS_BY_NAME
from rubberfric_ros.node.estimator_node import EstimatorNode
import yaml

TIRES = ('fl', 'fr', 'rl', 'rr')
LAUNCH_SKIP = 'launch_ros is not installable from PyPI here; tested where ROS 2 Jazzy is installed'


def tires_yaml():
    return yaml.safe_load((REPO_ROOT / 'config' / 'four_tires.yaml').read_text())


def test_four_tires_file_holds_valid_parameters_for_each_namespace():
    data = tires_yaml()
    assert sorted(data) == sorted(f'/{t}/estimator' for t in TIRES)
    for tire in TIRES:
        values = data[f'/{tire}/estimator']['ros__parameters']
        for name, value in values.items():
            assert name in PARAMETERS_BY_NAME, name
            assert check_value(PARAMETERS_BY_NAME[name], value) is None, (tire, name)
        assert EstimatorConfig().with_parameters(values).validate() is None
        assert values['wheel_joint'] == f'wheel_{tire}'
        # Front left is ahead and to the left of base_link; rear wheels do not steer.
        assert (values['wheel_x'] > 0) == tire.startswith('f')
        assert (values['wheel_y'] > 0) == tire.endswith('l')
        assert (values['steering_joint'] != '') == tire.startswith('f')


def test_four_tires_file_reaches_the_node_through_rcl(tmp_path):
    context = rclpy.Context()
    rclpy.init(context=context)
    try:
        args = ['--ros-args', '--params-file', str(REPO_ROOT / 'config' / 'estimator.yaml'),
                '--params-file', str(REPO_ROOT / 'config' / 'four_tires.yaml')]
        node = EstimatorNode(context=context, namespace='/rl', cli_args=args)
        try:
            assert node.get_parameter('wheel_joint').value == 'wheel_rl'
            assert node.get_parameter('steering_joint').value == ''
            assert node.get_parameter('wheel_x').value == -1.3
            assert node.get_parameter('mu').value == 1.241
        finally:
            node.destroy_node()
    finally:
        rclpy.shutdown(context=context)


def load(name):
    pytest.importorskip('launch_ros', reason=LAUNCH_SKIP)
    pytest.importorskip('launch.actions', reason=LAUNCH_SKIP)
    spec = importlib.util.spec_from_file_location(name, REPO_ROOT / 'launch' / f'{name}.py')
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.generate_launch_description()


def test_one_tire_launch_description():
    description = load('estimator.launch')
    from launch_ros.actions import Node
    nodes = [e for e in description.entities if isinstance(e, Node)]
    assert len(nodes) == 1


def test_four_tires_launch_description():
    description = load('four_tires.launch')
    from launch_ros.actions import Node
    nodes = [e for e in description.entities if isinstance(e, Node)]
    assert len(nodes) == 4
