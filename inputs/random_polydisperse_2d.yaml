# A random polydisperse bed (issue 25): 200 soft ductile discs with lognormal radii (mean 0.25 mm,
# standard deviation 0.05, truncated to ±3σ of ln r: 0.135..0.44 mm) poured into a rigid die
# 7 mm wide by geometric deposition (each disc dropped at a random x and rolled to rest: a
# poured bed, 0.654 of the die's area with seed 1), then pressed by the punch to relative
# density 0.9. Coulomb friction 0.1 between the particles and on every wall.
#
# The die [0,7] x [0,9] is taller than the bed (seed 1: its top at y = 7.99): the punch starts
# at the die's top and its first steps travel empty. The seed fixes the bed (packing.csv); another seed,
# -particles_seed N, gives another bed of the same distribution.
particles_layout: random
particles_fill: deposition
particles_region: 0,0,7,9
particles_count: 200
particles_seed: 1
particles_radius_distribution: lognormal
particles_radius_mean: 0.25
particles_radius_std: 0.05
particles_material: soft_ductile

mesh_h_surface: 0.05
mesh_h_interior: 0.1
mesh_order: 2

kinematics: finite
contact_penalty: 0.1
contact_friction: 0.1

rigid_bodies: left,right,bottom,punch
rigid_left_segment: 0,9.4,0,-0.2
rigid_left_normal: 1,0
rigid_left_friction: 0.1
rigid_right_segment: 7,-0.2,7,9.4
rigid_right_normal: -1,0
rigid_right_friction: 0.1
rigid_bottom_segment: -0.2,0,7.2,0
rigid_bottom_normal: 0,1
rigid_bottom_friction: 0.1
rigid_punch_segment: 7.2,9,-0.2,9
rigid_punch_normal: 0,-1
rigid_punch_friction: 0.1
rigid_punch_times: 0,1
# Density 0.9 at a punch height of about 41.2 mm² / (0.9 x 7 mm) = 6.5 mm: 2.5 mm of travel.
# The run stops at the density; the travel asked for goes beyond it.
rigid_punch_uy: 0,-3

die_walls: left,right,bottom,punch
stop_relative_density: 0.9
output_fields_every: 50
output_dir: out/random_polydisperse_2d
