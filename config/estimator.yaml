# rubberfric_ros estimator: every parameter with its default (SI units).
# Generated from rubberfric_ros/node/node_params.py (NODE_PARAMETERS) and rubberfric_ros/core/estimation/params.py
# (PARAMETERS); test_node_params.py checks it.
/**:
  ros__parameters:
    # --- node (with tires set, every parameter below the node group also exists per tire: fl.mu, ...)
    # tire names this node serves, e.g. [fl, fr, rl, rr]: one subscription per input, per-tire parameters prefixed by the name (fl.wheel_joint), outputs in <tire>/...; empty = one tire, unprefixed parameters, outputs unprefixed; read-only; a list of names
    tires: []
    # configure and activate at start (a lifecycle node that runs with one command); false = wait for lifecycle transitions; read-only; true or false
    autostart: true
    # body velocity input: twist (vehicle_velocity, geometry_msgs/TwistStamped) or odometry (odometry, nav_msgs/Odometry, twist in child_frame_id); read-only; one of: twist, odometry
    velocity_source: 'twist'
    # frame the body velocity must be given in (TwistStamped header.frame_id, Odometry child_frame_id); another frame is rejected, an empty frame_id is taken as this one; empty = not checked
    body_frame: 'base_link'
    # an input with no message for this long (wall clock) makes the diagnostics STALE [s]; range [0.01, 3600]
    stale_timeout: 1.0
    # with no input message for this long (wall clock), cycles still waiting for input are completed with what is known [s]; range [0.001, 60]
    flush_timeout: 0.1
    # diagnostics WARN when more than this share of a period's cycles was refused (stale or invalid input); ERROR when all were [-]; range [0, 1]
    refused_warn_share: 0.05
    expected_rate:
      # expected wheel_speed rate; 0 = not checked [Hz]; range [0, 100000]
      wheel_speed: 0.0
      # expected rate of the velocity input (vehicle_velocity or odometry); 0 = not checked [Hz]; range [0, 100000]
      velocity: 0.0
      # expected steering rate; 0 = not checked [Hz]; range [0, 100000]
      steering: 0.0
    # diagnostics WARN when an input rate over a period is below (1 - rate_tolerance) x its expected rate [-]; range [0, 1]
    rate_tolerance: 0.2
    # executor of the estimator command: events (rclpy.experimental EventsExecutor, about half the CPU per message) or single_threaded (SingleThreadedExecutor); read-only; one of: events, single_threaded
    executor: 'events'
    display:
      # publish each tire's friction circle (mu_peak Fz) and force (Fx, Fy) as a visualization_msgs/MarkerArray on <tire>/markers, in the tire frame, at display.rate; read-only; true or false
      markers: false
      # publish body_frame -> tire_frame of every tire on /tf at display.rate (origin the contact-patch centre, turned by the steering angle); needs tf2_msgs (no wheel on PyPI: otherwise a warning and no /tf); read-only; true or false
      tf: false
      # rate of the markers and transforms; read-only [Hz]; range [0.1, 100]
      rate: 10.0
      # length of a newton in the markers (1e-4: 1 kN is 0.1 m) [m/N]; range [1e-07, 1]
      scale: 0.0001
    # vehicle mass m [kg], with tires: the loads add to m g, from which each tire learns its load law; 0 = unknown (that learning is off); ignored by a node that serves one tire; read-only; range [0, 1e+06]
    vehicle_mass: 0.0
    # file ~/save_calibration writes the learned calibration to, a parameters file in the vehicle.yaml layout the node can start from
    calibration_file: 'calibration.yaml'
    # period of the <tire>/calibration messages [s]; range [0.05, 3600]
    calibration_period: 1.0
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
    # longest a wheel-speed cycle waits, in input stamps, for a vehicle_velocity / steering sample at or after its stamp to interpolate between; then it extrapolates, adding the extrapolation's measured variance to the wrench covariance; 0 = no wait [s]; range [0, 1]
    sync_wait: 0.03
    # --- wheel
    # wheel centre x in base_link (+ forward) [m]; range [-20, 20]
    wheel_x: 0.0
    # wheel centre y in base_link (+ left) [m]; range [-20, 20]
    wheel_y: 0.0
    # effective rolling radius R_e, V_c = omega R_e [m]; range [0.01, 5]
    effective_radius: 0.3
    # --- tire
    # normal load Fz [N]: the load when load_source = parameter, else the fallback until a valid tread pass arrives; range [1, 1e+06]
    normal_load: 1962.0
    # contact-patch length l [m]: used with normal_load (and for passes that report no length); range [0.001, 2]
    contact_length: 0.1
    # contact-patch width w [m]; range [0.001, 2]
    contact_width: 0.16
    # undeformed tread thickness L0 [m]; range [0.0005, 0.2]
    tread_thickness: 0.008
    # camber angle gamma [rad]; range [-0.5, 0.5]
    camber: 0.0
    # contact pressure p(u) proportional to 1 - |2u - 1|^n, u = xi / l, normalised to Fz; 2 = the parabola [-]; range [1, 50]
    pressure_exponent: 2.0
    # forward lean k0 of the pressure at rest: p(u) times 1 + k (1 - 2u), k = pressure_tilt + pressure_tilt_speed |V|, u = 0 the leading edge (the centroid leads by k (n + 1) / (6 (n + 3)) l); used by the tread inversion, the brush model stays symmetric; 0 = the symmetric family [-]; range [-0.9, 0.9]
    pressure_tilt: 0.0
    # rise k1 of the pressure's lean with the rolling speed |V| [s/m]; range [-0.05, 0.05]
    pressure_tilt_speed: 0.0
    # prior standard deviation of k0: a state learned from the shape of the passes' sliding-zone stress (mu profiled out), published in the learned calibration; 0 (default) = not learned [-]; range [0, 0.9]
    pressure_tilt_std: 0.0
    # prior standard deviation of k1 when k0 is learned [s/m]; range [0, 0.05]
    pressure_tilt_speed_std: 0.005
    # random-walk rate of the learned k0 (and of the learned pressure_edge) [1/sqrt(s)]; range [0, 1]
    pressure_tilt_walk: 0.005
    # edge exponent q of the sine pressure family sin(pi u)^q (1 + k (1 - 2u)) used by the tread inversion instead of pressure_exponent (the pressure falls like (1 - u)^q at the trailing edge); held within [0.2, 6]; 0 (default) = the family of pressure_exponent [-]; range [0, 6]
    pressure_edge: 0.0
    # prior standard deviation of pressure_edge: with pressure_edge above 0, a state learned with the lean from the shape of the passes' sliding-zone stress (mu profiled out); 0 (default) = not learned [-]; range [0, 3]
    pressure_edge_std: 0.0
    # the largest breakaway (over the patch length) of a pass that teaches the learned pressure_edge and lean: a zone that slides over nearly the whole patch sees the shape that carries the level, a short one only its trailing edge; 1 = every pass [-]; range [0, 1]
    pressure_edge_anchor: 0.25
    # relaxation length sigma of first-order transient slip, d(s_t)/dt = (V / sigma)(s - s_t); 0 = steady state [m]; range [0, 10]
    relaxation_length: 0.0
    # sliding-zone friction of the brush model: constant (mu) or heinrich_kluppel (mu_adhesion + mu_H at the sliding speed); one of: constant, heinrich_kluppel
    sliding_friction: 'constant'
    # sliding friction coefficient when sliding_friction = constant [-]; range [0.01, 10]
    mu: 1.241
    # adhesion part of the friction, added to mu_H when sliding_friction = heinrich_kluppel [-] (illustrative default); range [0, 10]
    mu_adhesion: 1.15
    # --- load
    # where Fz comes from: contact_length (each valid tread pass's contact_length through the tire's vertical stiffness) or parameter (normal_load); one of: contact_length, parameter
    load_source: 'contact_length'
    # tire vertical stiffness k_z, Fz = k_z delta [N/m] (default: Table 1, l = 0.10 m at 1962 N); range [1000, 1e+08]
    vertical_stiffness: 635000.0
    # unloaded tire radius R0, delta = R0 - sqrt(R0^2 - (l/2)^2) [m]; range [0.05, 5]
    unloaded_radius: 0.4064
    # oldest tread pass whose load is used; older: normal_load, and the status says so [s]; range [0.01, 60]
    max_tread_age: 1.0
    # memory tau of the static part of Fz in its Kalman filter: its random-walk variance grows by one pass's measurement variance per tau [s]; range [0.01, 100]
    load_time_constant: 1.0
    # window of the linear fit of the body velocity whose slope is the acceleration of the load-transfer term Fz = c0 + c1 a_x + c2 a_y; 0 = no load-transfer term [s]; range [0, 2]
    load_acceleration_window: 0.15
    # standard deviation of a pass's measured contact length (edge detection), the measurement noise of its Fz [m]; range [1e-06, 0.1]
    contact_length_std: 0.001
    # relative standard deviation of a pass's load beyond its contact-length noise (the quasi-static load law: the load transfer, the chord), in the innovation gate and the load NIS [-]; range [0, 1]
    load_model_error: 0.02
    # relative standard deviation of the one-point load calibration at normal_load (the scales, the sensor's contact length there), added to normal_load_variance; the law's error away from that point is the slope's (load_law_exponent_std) [-]; range [0, 1]
    load_calibration_error: 0.005
    # innovation gate of the load: a pass whose contact length gives a load further than this many standard deviations (filter, pass and load law together) from the filtered load is rejected [-]; range [1, 100]
    load_gate: 5.0
    # consecutive rejected passes that agree with each other and re-initialise the static load (a real change, such as payload) [-]; range [1, 100]
    load_reinit_count: 2
    # slope theta of the load law beyond the one-point calibration at normal_load, Fz = normal_load (F_chord / normal_load)^(1 + theta), at start (a saved calibration); learned from there with vehicle_mass [-]; range [-0.9, 2]
    load_law_exponent: 0.0
    # load transfer c1 of Fz = c0 + c1 a_x + c2 a_y at start (a saved calibration; + when the tire gains load under traction) [N s^2/m]; range [-100000, 100000]
    load_transfer_x: 0.0
    # load transfer c2 at start (+ when the tire gains load as a_y grows, turning left for a right tire) [N s^2/m]; range [-100000, 100000]
    load_transfer_y: 0.0
    # prior standard deviation of the slope theta of the load law beyond the one-point calibration at normal_load, Fz = normal_load (F_chord / normal_load)^(1 + theta), the part the tires of the vehicle share; learned from the sum of the four loads with vehicle_mass, else a consider parameter of normal_load_variance [-]; range [0, 2]
    load_law_exponent_std: 0.15
    # prior standard deviation of the part of that slope that is this tire's own [-]; range [0, 2]
    load_law_tire_std: 0.05
    # --- friction_level
    # where the friction level comes from: tread (fused from the tread passes, mu as the prior) or parameter (mu); one of: tread, parameter
    mu_source: 'tread'
    # standard deviation of the prior friction level (mu, or mu_adhesion with heinrich_kluppel) [-]; range [0.001, 10]
    mu_prior_std: 0.3
    # random-walk rate of the friction level: its standard deviation grows by this times sqrt(time) between passes [1/sqrt(s)]; range [0, 10]
    mu_random_walk: 0.2
    # prior standard deviation of the relative bias the passes' friction shares (pressure shape, tread gain), times each pass's pressure leverage: a state of the friction filter, in mu_estimate_variance as far as the passes leave it unknown [-]; range [0, 1]
    mu_model_error: 0.04
    # how the sliding friction a pass measures at its sliding speed falls from the static friction mu_estimate: none (no fall: the level is the sliding friction), generic (mu_s (1 - f v / (v + mu_fall_speed)), prior f = mu_fall) or heinrich_kluppel (the normalised Heinrich-Klueppel curve of the configured compound, prior f = 1 + mu_fall); used with sliding_friction constant; one of: none, generic, heinrich_kluppel
    mu_fall_shape: 'generic'
    # prior mean of the fall f of the sliding friction beyond the shape's own (generic: 0 = no fall known; heinrich_kluppel: the compound's own fall) [-]; range [-2, 2]
    mu_fall: 0.0
    # prior standard deviation of the fall f (a state of the friction filter, learned from passes at different sliding speeds) [-]; range [0, 5]
    mu_fall_std: 0.3
    # sliding speed v_f of the generic fall, where it reaches half its high-speed value [m/s]; range [0.01, 100]
    mu_fall_speed: 1.0
    # innovation gate: a pass further than this many standard deviations from the fused level is rejected [-]; range [1, 100]
    mu_gate: 3.0
    # consecutive rejected passes that agree with each other and re-initialise the fused level (a real change of the road) [-]; range [1, 100]
    mu_reinit_count: 2
    # --- velocity_bias
    # prior standard deviation of an offset of the wheel-centre velocity (sensor bias), estimated from the tread passes' forces; 0 = no offset estimated [m/s]; range [0, 10]
    velocity_bias_std: 0.05
    # random-walk rate of that offset: its standard deviation grows by this times sqrt(time) [m/s/sqrt(s)]; range [0, 10]
    velocity_bias_walk: 0.005
    # --- tread_gain
    # the tread sensor's gain G (reported / true deformation) at start (a saved calibration); every pass is divided by the learned G before it is used [-]; range [0.5, 2]
    tread_gain: 1.0
    # prior standard deviation of G: a state learned from the adhesion zone's lateral slope against the kinematic slip angle of its cycle (0.05 for a sensor calibrated to some per cent); 0 (default) = G stays tread_gain [-]; range [0, 0.5]
    tread_gain_std: 0.0
    # random-walk rate of G: its standard deviation grows by this times sqrt(time) [1/sqrt(s)]; range [0, 1]
    tread_gain_walk: 0.002
    # prior standard deviation of the rolling radius R_e at normal_load: a state learned from the adhesion zone's longitudinal slope (divided by the gain) against the kinematic slip ratio, published in the learned calibration and used by the cycles with radius_source learned; 0 = not learned [m]; range [0, 0.05]
    effective_radius_std: 0.002
    # random-walk rate of the learned R_e [m/sqrt(s)]; range [0, 0.01]
    effective_radius_walk: 0.0001
    # prior of eta, the share of the vertical deflection (Fz - normal_load) / vertical_stiffness by which the rolling radius falls with load: R_e(Fz) = R_e - eta (Fz - normal_load) / vertical_stiffness, at start (a saved calibration keeps the learned eta and its std); learned with R_e [-]; range [0, 1]
    effective_radius_deflection: 0.0
    # prior standard deviation of eta, learned from the passes near free rolling at the loads of their cycles (0.3: a radius that falls by anything from 0 to about 2/3 of the deflection); 0 = eta stays effective_radius_deflection [-]; range [0, 1]
    effective_radius_deflection_std: 0.3
    # rolling radius the cycles' slip uses: parameter (effective_radius; the learned one is published and kept by a saved calibration) or learned (the learned R_e at each cycle's load, when effective_radius_std is above 0); the reported slip_ratio stays the kinematic one of effective_radius; one of: parameter, learned
    radius_source: 'learned'
    # force standard deviations with the slip's variance: off, or measured (the variance of the velocity offset and, with radius_source learned, of the learned rolling radius, through the brush model's slip derivatives; the cycles then run one by one, not in blocks); one of: off, measured
    slip_variance: 'off'
    # --- relaxation
    # prior standard deviation of the relaxation length: a state learned from the lag of the adhesion zone's lateral slope behind the kinematic slip angle (needs relaxation_length > 0; 0.15 for a nominal value), published in the learned calibration; 0 (default) = not learned [m]; range [0, 2]
    relaxation_length_std: 0.0
    # random-walk rate of the learned relaxation length [m/sqrt(s)]; range [0, 1]
    relaxation_length_walk: 0.01
    # relaxation length the cycles use: parameter (relaxation_length; the learned one is published and kept by a saved calibration) or learned (the learned one at each cycle, when relaxation_length_std is above 0); one of: parameter, learned
    relaxation_source: 'parameter'
    # --- velocity_bias
    # standard deviation of the brush model's force against a tread pass's measured force, relative to Fz; also the floor of force_x_std and force_y_std [-]; range [0.0001, 1]
    force_model_error: 0.015
    # floor of force_x_std and force_y_std: parameter (force_model_error) or measured (per axis, from the passes' tread force against the model's, with force_model_error as its prior) or measured_rate (the default: the same, growing with the square of the force the relaxation holds back, relaxation_length / V times dF/dt; as measured without a relaxation_length); one of: parameter, measured, measured_rate
    force_model_error_source: 'measured_rate'
    # weight of force_model_error as the prior of the measured floor, in passes [-]; range [1, 10000]
    force_model_error_passes: 10.0
    # memory of the measured floor, in passes (the weight of a pass once that many have been seen) [-]; range [2, 100000]
    force_model_error_memory: 200.0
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
