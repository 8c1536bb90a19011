# Four estimators, one per tire, in namespaces fl, fr, rl, rr (ROS params-file format, the same
# format `rubberfric synth` writes beside a bag as params.yaml). Loaded after estimator.yaml by
# launch/four_tires.launch.py, so only what differs per tire is here.
# base_link: vehicle centre, x forward, y left [m]; wheelbase 2.6 m, track 1.6 m (illustrative).
/fl/estimator:
  ros__parameters:
    wheel_joint: 'wheel_fl'
    steering_joint: 'steer_fl'   # front wheels steer
    tire_frame: 'tire_fl'
    wheel_x: 1.3                 # [m]
    wheel_y: 0.8                 # [m]
/fr/estimator:
  ros__parameters:
    wheel_joint: 'wheel_fr'
    steering_joint: 'steer_fr'
    tire_frame: 'tire_fr'
    wheel_x: 1.3
    wheel_y: -0.8
/rl/estimator:
  ros__parameters:
    wheel_joint: 'wheel_rl'
    steering_joint: ''           # rear wheels do not steer
    tire_frame: 'tire_rl'
    wheel_x: -1.3
    wheel_y: 0.8
/rr/estimator:
  ros__parameters:
    wheel_joint: 'wheel_rr'
    steering_joint: ''
    tire_frame: 'tire_rr'
    wheel_x: -1.3
    wheel_y: -0.8
