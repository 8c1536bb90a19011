# rubberfric_ros estimator: every parameter with its default (SI units).
# Generated from rubberfric_ros/core/params.py (PARAMETERS); test_estimator.py checks it.
# Ranges are enforced at start and on every live set_parameters.
/**:
  ros__parameters:
    # --- inputs
    # joint name of this wheel in the wheel_speed JointState
    wheel_joint: 'wheel'
    # joint name of the road-wheel angle in the steering JointState; empty = a wheel that does not steer (angle 0)
    steering_joint: ''
    # header.frame_id of every output (x along the wheel heading, y left, z up)
    tire_frame: 'tire'
    # QoS of the input subscriptions: sensor_data (best effort) or reliable; read-only after start; one of: sensor_data, reliable
    input_qos: 'sensor_data'
    # oldest vehicle_velocity / steering sample used, relative to the wheel-speed stamp [s]; range [0, 10]
    max_input_age: 0.05
    # wheel-centre speed below which slip is undefined (status LOW_SPEED, no wrench) [m/s]; range [0, 50]
    min_speed: 0.5
    # period of the /diagnostics message [s]; range [0.05, 60]
    diagnostics_period: 1.0
    # --- wheel
    # wheel centre x in base_link (+ forward) [m]; range [-20, 20]
    wheel_x: 0.0
    # wheel centre y in base_link (+ left) [m]; range [-20, 20]
    wheel_y: 0.0
    # effective rolling radius R_e, V_c = omega R_e [m]; range [0.01, 5]
    effective_radius: 0.3
    # --- tire
    # normal load Fz [N]; range [1, 1e+06]
    normal_load: 1962.0
    # contact-patch length l [m]; range [0.001, 2]
    contact_length: 0.1
    # contact-patch width w [m]; range [0.001, 2]
    contact_width: 0.16
    # undeformed tread thickness L0 [m]; range [0.0005, 0.2]
    tread_thickness: 0.008
    # camber angle gamma [rad]; range [-0.5, 0.5]
    camber: 0.0
    # sliding-zone friction of the brush model: constant (mu) or heinrich_kluppel (mu_adhesion + mu_H at the sliding speed); one of: constant, heinrich_kluppel
    sliding_friction: 'constant'
    # sliding friction coefficient when sliding_friction = constant [-]; range [0.01, 10]
    mu: 1.241
    # adhesion part of the friction, added to mu_H when sliding_friction = heinrich_kluppel [-] (illustrative default); range [0, 10]
    mu_adhesion: 1.15
    # --- rubber
    lopez_pamies:
      # Lopez-Pamies modulus mu_1 [Pa]; range [0, 1e+09]
      mu1: 809700.0
      # Lopez-Pamies modulus mu_2 [Pa]; range [0, 1e+09]
      mu2: 53.13
      # Lopez-Pamies exponent alpha_1 [-]; range [0.5001, 50]
      alpha1: 1.08
      # Lopez-Pamies exponent alpha_2 [-]; range [0.5001, 50]
      alpha2: 4.4
    # --- viscoelastic
    payne:
      # relaxed modulus E0 [Pa]; range [1, 1e+11]
      E0: 3000000.0
      # relaxation strength E1 [Pa]; range [1, 1e+11]
      E1: 8000000.0
      # relaxation time tau at the reference temperature [s]; range [1e-12, 1e+06]
      tau: 1.0
      # fractional order alpha [-]; range [0.01, 1]
      alpha: 0.5
      # Payne amplitude coefficient c_p [-]; range [0, 1e+09]
      c: 750.0
      # Payne amplitude exponent m [-]; range [0.01, 10]
      m: 0.9
    # --- surface
    surface:
      # sinusoid wavelength lambda [m]; range [1e-07, 1]
      wavelength: 0.00082
      # sinusoid amplitude h (= <z_p>) [m]; range [1e-08, 0.1]
      amplitude: 0.0002
    # excitation strain amplitude eps0 for the Payne effect [-]; range [0.0001, 1]
    strain_amplitude: 0.08
    # nominal contact pressure sigma0 of the hysteresis friction [Pa]; range [1, 1e+09]
    normal_stress: 200000.0
    # --- thermal
    # background rubber temperature T0 [K]; range [150, 500]
    temperature: 293.15
    # flash temperature: block (heating time d / v), asperity (lambda / (2 v)) or off (mu_H at T0); one of: block, asperity, off
    flash_heating: 'block'
    # sliding distance d of block heating; 0 = the contact length [m]; range [0, 100]
    sliding_distance: 0.0
    thermal:
      # rubber thermal conductivity kappa [W/(m K)]; range [0.001, 100]
      conductivity: 0.25
      # rubber density rho [kg/m^3]; range [1, 100000]
      density: 1100.0
      # rubber heat capacity c_p [J/(kg K)]; range [1, 100000]
      heat_capacity: 1800.0
    wlf:
      # WLF constant C1 about the reference temperature [-]; range [0.01, 1000]
      c1: 6.355254237288136
      # WLF constant C2 about the reference temperature [K]; range [0.01, 1000]
      c2: 141.6
      # DMA reference temperature T_ref of the viscoelastic constants [K]; range [150, 500]
      reference_temperature: 293.15
