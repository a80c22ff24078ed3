# Case study 2 (ductile half; Ransing, Lewis & Gethin 2004, Figs 7-8): 8 hard + 8 soft ductile discs
# (R = 0.25 mm) in a 4 x 4 square packing inside a rigid die [0,2] x [0,2]. Walls left, right and
# bottom are fixed; the punch moves down and the run stops at relative density 0.92. Frictionless.
#
# Arrangement: a checkerboard (row by row from the bottom: H S H S / S H S H / ...), the reading of
# Fig. 7 in which every hard particle is surrounded by soft ones that "extrude about the harder
# counterpart". The figure cannot be read more exactly.
particles_layout: rect
particles_nx: 4
particles_ny: 4
particles_radius: 0.25
particles_material: hard_ductile,soft_ductile,hard_ductile,soft_ductile,soft_ductile,hard_ductile,soft_ductile,hard_ductile,hard_ductile,soft_ductile,hard_ductile,soft_ductile,soft_ductile,hard_ductile,soft_ductile,hard_ductile

# Surface h = R/5, interior 0.1 (P2): the mesh on which the mixture's explicit settings below are
# checked to be quasi-static (tests/integration/test_case2.py: the soft assembly run with them
# stays within 3% of its quasi-static curve). Finer meshes need a smaller mass-scaling increment
# (case 1 "fine", h = R/12.5: at 2e-5 s the kinetic energy reached a third of the work) and so
# far more steps; the mesh sensitivity itself is case 1's subject.
mesh_h_surface: 0.05
mesh_h_interior: 0.1
mesh_order: 2

kinematics: finite

# The mixture loses the quasi-static path near relative density 0.80 (README, "Case studies": the
# frictionless hard discs seated in yielding soft ones), and the hybrid controller's stages are
# still slow on it; so the mixture runs explicitly throughout, as the paper's ELFEN did, with the
# mass scaled to a stable increment of 2e-5 s (the punch history is then in physical seconds:
# 0.5 mm/s, about 42000 steps to density 0.92).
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
