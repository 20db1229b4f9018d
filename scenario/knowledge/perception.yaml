# Simulated perception (thesis 6.2.1, 6.3.1, Appendix A.2): what the head camera can see and
# how the results are perturbed. Units: metres, radians.
camera: head_camera
# objects nearer or farther than this are not detected
range: [0.25, 3.5]
# the camera image aspect ratio (width / height); vertical field of view from the model
aspect: 1.3333
# line of sight: rays to sample points on the object's collision boxes (centre + corners at
# 80%); the object is seen when at least this fraction of the rays reaches it unobstructed
rays-per-box: 9
min-visible-fraction: 0.2
# a visible object is missed with this probability (seeded, reproducible)
false-negative-rate: 0.05
# Gaussian noise on the reported horizontal position (std. dev.)
position-noise: 0.005
# ... on its height (objects on a support are fitted onto the support's plane)
height-noise: 0.001
yaw-noise: 0.03
# dimensions are reported with this relative noise (std. dev.)
dimension-noise: 0.03
