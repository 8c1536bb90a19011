"""
Bag I/O without rosbag2: rosbags / mcap writing and reading, replay and record executables.

``msgdefs`` registers the project's ``.msg`` text with a rosbags typestore, ``writer`` writes
deterministic rosbag2 MCAP bags, ``reader`` reads them back with one clear error for a missing,
empty or corrupt bag, ``replay`` and ``record`` are the rclpy executables. Only ``replay`` and
``record`` import rclpy.
"""


class BagError(Exception):
    """A bag that cannot be read or written; the message is one line for the user."""
