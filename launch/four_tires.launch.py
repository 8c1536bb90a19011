"""
Launch four tire estimators (namespaces fl, fr, rl, rr) for one vehicle.

ros2 launch rubberfric_ros four_tires.launch.py [tires_file:=bag/params.yaml]

Every node loads config/estimator.yaml, then ``tires_file`` (default config/four_tires.yaml,
the per-tire joints and wheel positions; ``rubberfric synth`` writes the same format beside a
bag). The shared vehicle topics /wheel_speed, /vehicle_velocity and /steering are remapped
into each namespace; tread_deformation and the outputs stay per tire (/fl/friction, ...).

config/four_tires.yaml describes an illustrative vehicle (wheels at x = +-1.3 m, default rolling
radius). To replay a bundled bag, pass its own parameters, ``tires_file:=bags/<name>/params.yaml``
(front axle +1.2 m, rear -1.4 m, R_e 0.4064 m): with the defaults the slips, and so the forces,
would be wrong.
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.substitutions import FindPackageShare

TIRES = ('fl', 'fr', 'rl', 'rr')
SHARED_TOPICS = ('wheel_speed', 'vehicle_velocity', 'steering')


def generate_launch_description() -> LaunchDescription:
    """Return the launch description of the four estimator nodes."""
    share = FindPackageShare('rubberfric_ros')
    arguments = [
        DeclareLaunchArgument(
            'params_file', default_value=PathJoinSubstitution([share, 'config', 'estimator.yaml']),
            description='parameters common to every tire'),
        DeclareLaunchArgument(
            'tires_file', default_value=PathJoinSubstitution([share, 'config', 'four_tires.yaml']),
            description='per-tire parameters keyed /<tire>/estimator'),
    ]
    nodes = [
        Node(package='rubberfric_ros', executable='estimator', name='estimator', namespace=tire,
             parameters=[LaunchConfiguration('params_file'), LaunchConfiguration('tires_file')],
             remappings=[(topic, '/' + topic) for topic in SHARED_TOPICS],
             output='screen')
        for tire in TIRES
    ]
    return LaunchDescription(arguments + nodes)
