# One pass of the piezo-instrumented tread element through the contact patch.
# The profile is sampled along the patch from the leading edge: sample i lies at
# xi_i = x_start + i * x_increment, measured rearwards from the leading edge.

# stamp: when the element left the patch (trailing edge); frame_id: the tire frame
# (x forward along the wheel heading, y left, z up).
std_msgs/Header header

float64 contact_length    # patch length l [m]; 0 = unknown (then taken from the estimator's parameter)
float64 x_start           # position of the first sample [m from the leading edge], >= 0
float64 x_increment       # sample spacing along the patch [m], > 0

# Tread-base-to-road shear deformation of the element at each sample [m]. Positive
# longitudinal: the road contact lies ahead (+x) of the tread base, as in traction; positive
# lateral: to the left (+y). Divide by the tread thickness for the shear strain.
float64[] longitudinal    # [m]
float64[] lateral         # [m]; empty for a one-axis sensor, else the same length as longitudinal

float64 variance          # measurement noise variance of each sample [m^2]; 0 = unknown
