"""rclpy shell of the estimator (conversions, parameters, QoS, publishing)."""
