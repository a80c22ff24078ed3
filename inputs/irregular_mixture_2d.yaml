# An irregular mixture (issue 25): 100 particles, half ellipses of aspect 1.5 and half rounded
# hexagons (corner radius 0.04 mm), by number, drawn at random, each of circumscribing radius from
# a lognormal distribution (mean 0.25 mm, standard deviation 0.04, truncated to ±3σ of ln r),
# 50/50 hard and soft ductile by volume, orientations random. Random sequential addition fills a
# rigid die 5 mm wide (a loose fill: 0.50 of the die's area below its top), then the punch presses
# the bed to relative density 0.9. Coulomb friction 0.1 between the particles and on every wall.
particles_layout: random
particles_fill: rsa
particles_region: 0,0,5,6
particles_count: 100
particles_seed: 1
particles_radius_distribution: lognormal
particles_radius_mean: 0.25
particles_radius_std: 0.04
particles_shape: ellipse,polygon
particles_shape_fractions: 0.5,0.5
particles_aspect: 1.5
particles_sides: 6
particles_corner_radius: 0.04
particles_orientation_random: true
particles_clearance: 0.005
particles_material_fractions: hard_ductile:0.5,soft_ductile:0.5

mesh_h_surface: 0.04
mesh_h_interior: 0.1
mesh_order: 2

kinematics: finite
contact_penalty: 0.1
contact_friction: 0.1

rigid_bodies: left,right,bottom,punch
rigid_left_segment: 0,6.4,0,-0.2
rigid_left_normal: 1,0
rigid_left_friction: 0.1
rigid_right_segment: 5,-0.2,5,6.4
rigid_right_normal: -1,0
rigid_right_friction: 0.1
rigid_bottom_segment: -0.2,0,5.2,0
rigid_bottom_normal: 0,1
rigid_bottom_friction: 0.1
rigid_punch_segment: 5.2,6,-0.2,6
rigid_punch_normal: 0,-1
rigid_punch_friction: 0.1
rigid_punch_times: 0,1
rigid_punch_uy: 0,-3

die_walls: left,right,bottom,punch
stop_relative_density: 0.9
output_fields_every: 50
output_dir: out/irregular_mixture_2d
