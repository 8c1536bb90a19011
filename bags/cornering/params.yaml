# Estimator parameters matching the bag beside this file (scenario cornering, seed 0).
# Written by rubberfric synth; use with --params-file, one node per tire in namespaces /fl, /fr, /rl, /rr.
/fl/estimator:
  ros__parameters:
    wheel_joint: wheel_fl
    steering_joint: steer_fl
    tire_frame: tire_fl
    wheel_x: 1.2
    wheel_y: 0.8
    effective_radius: 0.4064
    normal_load: 1962.0
    contact_length: 0.1
    contact_width: 0.16
    tread_thickness: 0.008
    camber: 0.0
    sliding_friction: constant
    mu: 1.241
    lopez_pamies:
      mu1: 809700.0
      mu2: 53.13
      alpha1: 1.08
      alpha2: 4.4
/fr/estimator:
  ros__parameters:
    wheel_joint: wheel_fr
    steering_joint: steer_fr
    tire_frame: tire_fr
    wheel_x: 1.2
    wheel_y: -0.8
    effective_radius: 0.4064
    normal_load: 1962.0
    contact_length: 0.1
    contact_width: 0.16
    tread_thickness: 0.008
    camber: 0.0
    sliding_friction: constant
    mu: 1.241
    lopez_pamies:
      mu1: 809700.0
      mu2: 53.13
      alpha1: 1.08
      alpha2: 4.4
/rl/estimator:
  ros__parameters:
    wheel_joint: wheel_rl
    steering_joint: ''
    tire_frame: tire_rl
    wheel_x: -1.4
    wheel_y: 0.8
    effective_radius: 0.4064
    normal_load: 1962.0
    contact_length: 0.1
    contact_width: 0.16
    tread_thickness: 0.008
    camber: 0.0
    sliding_friction: constant
    mu: 1.241
    lopez_pamies:
      mu1: 809700.0
      mu2: 53.13
      alpha1: 1.08
      alpha2: 4.4
/rr/estimator:
  ros__parameters:
    wheel_joint: wheel_rr
    steering_joint: ''
    tire_frame: tire_rr
    wheel_x: -1.4
    wheel_y: -0.8
    effective_radius: 0.4064
    normal_load: 1962.0
    contact_length: 0.1
    contact_width: 0.16
    tread_thickness: 0.008
    camber: 0.0
    sliding_friction: constant
    mu: 1.241
    lopez_pamies:
      mu1: 809700.0
      mu2: 53.13
      alpha1: 1.08
      alpha2: 4.4
