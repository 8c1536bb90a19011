"""
Launch one tire estimator.

ros2 launch rubberfric_ros estimator.launch.py namespace:=fl params_file:=my.yaml

Arguments: ``namespace`` (default empty), ``params_file`` (default the installed
config/estimator.yaml), and the input topics ``wheel_speed``, ``vehicle_velocity``,
``steering`` (defaults: the relative names, i.e. no remapping).
"""

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution
from launch_ros.actions import Node
from launch_ros.substitutions import FindPackageShare


def generate_launch_description() -> LaunchDescription:
    """Return the launch description of one estimator node."""
    default_params = PathJoinSubstitution(
        [FindPackageShare('rubberfric_ros'), 'config', 'estimator.yaml'])
    arguments = [
        DeclareLaunchArgument('namespace', default_value='', description='tire namespace'),
        DeclareLaunchArgument('params_file', default_value=default_params,
                              description='ROS parameters file of the estimator'),
        DeclareLaunchArgument('wheel_speed', default_value='wheel_speed',
                              description='sensor_msgs/JointState of wheel spin rates'),
        DeclareLaunchArgument('vehicle_velocity', default_value='vehicle_velocity',
                              description='geometry_msgs/TwistStamped body velocity'),
        DeclareLaunchArgument('steering', default_value='steering',
                              description='sensor_msgs/JointState of road-wheel angles'),
    ]
    node = Node(
        package='rubberfric_ros', executable='estimator', name='estimator',
        namespace=LaunchConfiguration('namespace'),
        parameters=[LaunchConfiguration('params_file')],
        remappings=[(topic, LaunchConfiguration(topic))
                    for topic in ('wheel_speed', 'vehicle_velocity', 'steering')],
        output='screen')
    return LaunchDescription(arguments + [node])
