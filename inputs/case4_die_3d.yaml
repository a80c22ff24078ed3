# Case study 4, die compaction in 3D: 2 x 2 x 2 ductile spheres (R = 0.25 mm) in the simple-cubic
# lattice (packing density pi/6 = 0.524, the paper's 3D "about 52%") inside a cubic die [0, 1]^3,
# compacted by the punch to relative density 0.8. Frictionless walls and contacts.
#
# Materials: a soft/hard checkerboard (every sphere's six neighbours are of the other kind), the 3D
# counterpart of case study 2's ductile mixture. With one material for all
# (-particles_material soft_ductile) the frictionless walls are mirror planes and each sphere
# deforms as the unit cell of inputs/case4_die_cell_3d.yaml (tests/study/test_case4_die.py).
#
# Die quantities: density = particle volume / box volume; sigma_x, sigma_y, sigma_z = wall forces
# over the box faces (solver/model/DieMeasures.hh).
dimension: 3
particles_layout: rect
particles_nx: 2
particles_ny: 2
particles_nz: 2
particles_radius: 0.25
# Lattice order: x fastest, then y, then z.
particles_material: soft_ductile,hard_ductile,hard_ductile,soft_ductile,hard_ductile,soft_ductile,soft_ductile,hard_ductile

# 10-node tetrahedra, h 0.1 on the surface (R/2.5) and 0.12 inside: 8 spheres of 2900 dofs each
# (the mesh on which the die with one material matches the unit cell to 0.4%,
# tests/study/test_case4.py).
mesh_h_surface: 0.1
mesh_h_interior: 0.12
mesh_order: 2

kinematics: finite

# Walls: the faces of the cube [0, 1]^3 (extended by 0.2 beyond it), normals pointing inwards; the
# punch (z = 1) moves down.
rigid_bodies: left,right,front,back,bottom,punch
rigid_left_rectangle: 0,-0.2,-0.2,0,1.2,-0.2,0,-0.2,1.2
rigid_left_normal: 1,0,0
rigid_right_rectangle: 1,-0.2,-0.2,1,-0.2,1.2,1,1.2,-0.2
rigid_right_normal: -1,0,0
rigid_front_rectangle: -0.2,0,-0.2,-0.2,0,1.2,1.2,0,-0.2
rigid_front_normal: 0,1,0
rigid_back_rectangle: -0.2,1,-0.2,1.2,1,-0.2,-0.2,1,1.2
rigid_back_normal: 0,-1,0
rigid_bottom_rectangle: -0.2,-0.2,0,1.2,-0.2,0,-0.2,1.2,0
rigid_bottom_normal: 0,0,1
rigid_punch_rectangle: -0.2,-0.2,1,-0.2,1.2,1,1.2,-0.2,1
rigid_punch_normal: 0,0,-1
rigid_punch_times: 0,1
# Travel beyond what density 0.8 needs (0.345 mm at constant volume): the run ends at the density.
rigid_punch_uz: 0,-0.5
die_walls: left,right,front,back,bottom,punch
stop_relative_density: 0.8

output_fields_every: 10
