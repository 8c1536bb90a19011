# Friction and slip estimate of one tire for one estimator cycle (or one tread pass).
# Frame: header.frame_id is the tire frame (x forward along the wheel heading, y left, z up).

uint8 STATUS_OK=0               # every field computed
uint8 STATUS_LOW_SPEED=1        # wheel-centre speed below min_speed: slip undefined, no wrench
uint8 STATUS_STALE_INPUT=2      # velocity or steering older than max_input_age: no wrench
uint8 STATUS_INVALID_INPUT=3    # non-finite, missing or inconsistent input: no wrench
uint8 STATUS_LOW_EXCITATION=4   # tread profile has no sliding part: mu_tread not observable

std_msgs/Header header          # stamp: the wheel-speed (or tread pass) stamp that produced it
uint8 status                    # one of the STATUS_ constants

float64 slip_ratio              # signed longitudinal slip [-]: + traction, - braking
float64 slip_angle              # [rad], atan2(-v_y, |v_x|) of the contact point; + when drifting right
float64 normal_load             # Fz [N]
float64 adhesion_fraction       # adhesion length / patch length [-], 1 = no sliding
float64 mu_utilized             # |F_xy| / Fz [-]
float64 mu_peak                 # friction coefficient the model saturates at [-]
float64 mu_hysteresis           # Heinrich-Kluppel hysteresis friction at the sliding speed [-]
float64 sliding_velocity        # speed of the sliding zone over the road [m/s], >= 0
float64 strain_amplitude        # excitation strain amplitude used for the Payne effect [-]
float64 flash_temperature       # rubber surface temperature in the sliding zone [K]
float64 mu_tread                # friction from the measured tread profile (sliding part) [-]; NaN if not observable
float64 mu_tread_variance       # variance of mu_tread [-^2]; NaN if not observable
