# Case study 2 (brittle half; Ransing, Lewis & Gethin 2004, Figs 5-6): 8 hard ductile + 8 brittle
# discs (R = 0.25 mm) in a 4 x 4 square packing inside a rigid die [0,2] x [0,2]. Walls left, right
# and bottom are fixed; the punch moves down and the run stops at relative density 0.92.
# Frictionless. The brittle material is Table 1's as printed (inputs/materials.yaml: f_t = 0.2 MPa,
# G_f = 0.002 N mm/mm^2; override -mat_brittle_tensile_strength for the strength study).
#
# Arrangement: a checkerboard (row by row from the bottom: H B H B / B H B H / ...), as the ductile
# half of the case (case2_hard_soft.yaml); Fig. 5 cannot be read more exactly.
particles_layout: rect
particles_nx: 4
particles_ny: 4
particles_radius: 0.25
particles_material: hard_ductile,brittle,hard_ductile,brittle,brittle,hard_ductile,brittle,hard_ductile,hard_ductile,brittle,hard_ductile,brittle,brittle,hard_ductile,brittle,hard_ductile

# Surface h = R/5, interior 0.1 (P2), as the ductile half.
mesh_h_surface: 0.05
mesh_h_interior: 0.1
mesh_order: 2

kinematics: finite

# Explicit throughout, as the ductile half (case2_hard_soft.yaml says why) and the paper's ELFEN,
# with the mass scaled to a stable increment of 2e-5 s.
solver_mode: explicit
explicit_mass_scaling_dt: 2e-5
explicit_output_every: 500

rigid_bodies: left,right,bottom,punch
rigid_left_segment: 0,2.4,0,-0.2
rigid_left_normal: 1,0
rigid_right_segment: 2,-0.2,2,2.4
rigid_right_normal: -1,0
rigid_bottom_segment: -0.2,0,2.2,0
rigid_bottom_normal: 0,1
rigid_punch_segment: 2.2,2,-0.2,2
rigid_punch_normal: 0,-1
rigid_punch_times: 0,1
# Travel beyond what density 0.92 needs (about 0.3 mm if the particles kept their area): the run
# ends at the density.
rigid_punch_uy: 0,-0.5

die_walls: left,right,bottom,punch
stop_relative_density: 0.92

output_fields_every: 10
