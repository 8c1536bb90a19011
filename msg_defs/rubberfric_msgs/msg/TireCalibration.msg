# What the estimator has learned about one tire from the drive (version 0.3), with standard
# deviations: published at a low rate on <tire>/calibration and saved by ~/save_calibration.
# NaN means "not learned" (the quantity is not estimated, or its constraint is off, such as
# the vehicle constraints while vehicle_mass is 0); the value is then the configured one.

std_msgs/Header header          # stamp: the latest input stamp the values hold at
string tire                     # the tire's name ('' for a node that serves one tire)
uint32 passes                   # tread passes that measured a load since the filters started

float64 vehicle_mass            # learned vehicle mass [kg] (the four loads add to m g)
float64 vehicle_mass_std        # [kg]
float64 static_load             # static part c0 of Fz = c0 + c1 a_x + c2 a_y [N]
float64 static_load_std         # [N]
float64 load_transfer_x         # c1 [N s^2/m] (+: the tire gains load under traction)
float64 load_transfer_x_std     # [N s^2/m]
float64 load_transfer_y         # c2 [N s^2/m] (+: the tire gains load turning right)
float64 load_transfer_y_std     # [N s^2/m]
float64 load_law_exponent       # theta of Fz = F_ref (F_cal(l) / F_ref)^(1 + theta) [-]
float64 load_law_exponent_std   # [-]
float64 load_reference          # F_ref: the load of the one-point calibration [N]
float64 tread_gain              # measured / true tread deformation [-]
float64 tread_gain_std          # [-]
float64 effective_radius        # rolling radius R_e learned in free rolling [m]
float64 effective_radius_std    # [m]
# R_e(Fz) = effective_radius - eta (Fz - load_reference) / vertical_stiffness (I13)
float64 effective_radius_deflection      # eta: share of the vertical deflection R_e loses [-]
float64 effective_radius_deflection_std  # [-]
float64 relaxation_length       # relaxation length of transient slip [m]
float64 relaxation_length_std   # [m]
float64 static_friction         # friction level mu_s: the road's at zero sliding speed [-]
float64 static_friction_std     # [-]
# mu(v) = mu_s (1 - (f0 + sliding_fall) h(v)): h and f0 of mu_fall_shape (docs/models.md I12)
float64 sliding_fall            # fall with sliding speed beyond f0, as mu_fall reads it [-]
float64 sliding_fall_std        # [-]
# p ~ (1 - |2u - 1|^n)(1 + k (1 - 2u)), k = pressure_tilt + pressure_tilt_speed |V| (I15)
float64 pressure_tilt           # forward lean k0 of the contact pressure at rest [-]
float64 pressure_tilt_std       # [-]
float64 pressure_tilt_speed     # rise k1 of the lean with the rolling speed [s/m]
float64 pressure_tilt_speed_std # [s/m]
# p ~ sin(pi u)^q (1 + k (1 - 2u)) with pressure_edge q above 0 (I15); NaN: not learned
float64 pressure_edge           # edge exponent q of the sine pressure family [-]
float64 pressure_edge_std       # [-]
