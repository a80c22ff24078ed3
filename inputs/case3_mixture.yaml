# Case study 3 (Ransing, Lewis & Gethin 2004, Figs 9-10): 25 discs (R = 0.25 mm) of brittle and
# soft ductile material in a 5 x 5 square packing inside a rigid die [0,2.5] x [0,2.5]. Walls left,
# right and bottom are fixed; the punch moves down and the run stops at relative density 0.92.
# Frictionless. The brittle material is Table 1's as printed (inputs/materials.yaml).
#
# Mixture: all discs are brittle except -n_ductile of them, which are soft ductile
# (-n_ductile_material). Which positions: the first n of a fixed pseudo-random order of the 25
# (splitmix64 from -n_ductile_seed, solver/scene/MixturePlacement.hh), so a larger n keeps the
# ductile discs of every smaller one. With seed 1, counting positions row by row from the
# bottom left (0-24), the order begins 4, 13, 17, 5, 21, 19, 24, 1, 0, 9, 14, 10, ...
# The study over n (0, 3, 6, 9, 12, 25): python/case_study.py case3.
particles_layout: rect
particles_nx: 5
particles_ny: 5
particles_radius: 0.25
particles_material: brittle
n_ductile: 6
n_ductile_material: soft_ductile
n_ductile_seed: 1

# Surface h = R/5, interior 0.1 (P2), as case 2.
mesh_h_surface: 0.05
mesh_h_interior: 0.1
mesh_order: 2

kinematics: finite

# Explicit throughout, as case 2 (case2_brittle_hard.yaml says why), with the mass scaled per node
# to a stable increment of 2e-5 s (the punch history is in physical seconds: 0.5 mm/s).
solver_mode: explicit
explicit_mass_scaling_dt: 2e-5
explicit_mass_scaling_local: true
# The increment from the Gershgorin bound of M^-1 K (the bound the per-node masses are set by), not
# a power iteration: never above the stable limit, and no power iterations (measured on case 2 at
# f_t = 20 together with the links' closed-form forces: 5.5 ms a step against 15 ms).
explicit_dt_estimate: gershgorin

# Local non-viscous damping 0.1, as case 2 (case2_brittle_hard.yaml says why).
explicit_damping_local: 0.1
explicit_output_every: 500

# Link stiffness alpha = 10, as case 2 (case2_brittle_hard.yaml says why).
fracture_stiffness: 10

rigid_bodies: left,right,bottom,punch
rigid_left_segment: 0,2.9,0,-0.2
rigid_left_normal: 1,0
rigid_right_segment: 2.5,-0.2,2.5,2.9
rigid_right_normal: -1,0
rigid_bottom_segment: -0.2,0,2.7,0
rigid_bottom_normal: 0,1
rigid_punch_segment: 2.7,2.5,-0.2,2.5
rigid_punch_normal: 0,-1
# From rest to 0.5 mm/s over the first 0.05 s, then steady, as case 2 (case2_brittle_hard.yaml
# says why). Travel beyond what density 0.92 needs (about 0.37 mm if the particles kept their
# area): the run ends at the density.
rigid_punch_times: 0,0.005,0.01,0.015,0.02,0.025,0.03,0.035,0.04,0.045,0.05,1
rigid_punch_uy: 0,-0.000125,-0.0005,-0.001125,-0.002,-0.003125,-0.0045,-0.006125,-0.008,-0.010125,-0.0125,-0.4875

die_walls: left,right,bottom,punch
stop_relative_density: 0.92

output_fields_every: 10
