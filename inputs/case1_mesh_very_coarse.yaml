# Case study 1, mesh sensitivity (Ransing, Lewis & Gethin 2004, Figs 3-4), mesh level very_coarse.
# very coarse: h 0.08 = R/3 everywhere (about 20 P2 edges per circle).
# A hard/soft ductile mixture: 8 hard + 8 soft discs (R = 0.25 mm) in a 4 x 4 square packing in the
# rigid die [0,2] x [0,2]; left, right and bottom fixed, the punch moves down; frictionless; the
# run stops at relative density 0.92. Every particle of a type is meshed identically (one template
# mesh per radius and size), as in the paper's Figs 3a-b.
#
# Arrangement, rows from the bottom: H S S H / S H H S / H S S H / S H H S. The paper does not give
# it; this one is mirror-symmetric about x = 1, so the symmetry the paper expected ("such a problem
# should demonstrate a symmetrical result") can be checked.
particles_layout: rect
particles_nx: 4
particles_ny: 4
particles_radius: 0.25
particles_material: hard_ductile,soft_ductile,soft_ductile,hard_ductile,soft_ductile,hard_ductile,hard_ductile,soft_ductile,hard_ductile,soft_ductile,soft_ductile,hard_ductile,soft_ductile,hard_ductile,hard_ductile,soft_ductile

mesh_h_surface: 0.08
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

# Contact modulus 0.1 E, not the default E: the work-precision study of case 1 fine
# (bench/work_precision_case1.py, docs/benchmarks.md) found it within the same 1% of the
# Richardson reference (0.62% against 0.60%) in 1.6x less time, with no explicit stage (the
# softer contacts keep Newton's path). The four levels share it so that they differ only in mesh.
contact_penalty: 0.1

die_walls: left,right,bottom,punch
stop_relative_density: 0.92

output_fields_every: 10
