"""
ROS-free physics and estimation core (numpy and scipy only).

Nothing under this package may import rclpy or a message package: it is used and tested without
ROS. Each module is named for what it computes; equation tags (A1 ... E4) refer to docs/models.md.
"""
