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

# Fine surface, coarse interior (the paper's recommendation, case 1 "fine").
mesh_h_surface: 0.02
mesh_h_interior: 0.08
mesh_order: 2

kinematics: finite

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
