# Case study 4, die compaction in 3D, as its unit cell: one soft ductile sphere (R = 0.25 mm) in a
# cubic die of side 2R, compacted by the punch from the simple-cubic packing density pi/6 = 0.524
# (the paper's 3D packing, about 0.52) to relative density 0.8. Frictionless walls are mirror
# planes, so for identical spheres this cell is the 2 x 2 x 2 simple-cubic die of the issue (each
# sphere deforms alike; the punch travel of the cell is half that of the stack):
# tests/study/test_case4.py compares it with inputs/case4_die_3d.yaml run with one material.
#
# Die quantities in 3D: density = particle volume / box volume, sigma_x, sigma_y, sigma_z = wall
# forces over the box faces (solver/model/DieMeasures.hh).
dimension: 3
particles_layout: list
particles_centers: 0.25,0.25,0.25
particles_radii: 0.25
particles_material: soft_ductile

mesh_h_surface: 0.05
mesh_h_interior: 0.1
mesh_order: 2

kinematics: finite

# Walls: the faces of the cube [0, 0.5]^3 (extended by 0.1 beyond it), normals pointing inwards;
# the punch (z = 0.5) moves down.
rigid_bodies: left,right,front,back,bottom,punch
rigid_left_rectangle: 0,-0.1,-0.1,0,0.6,-0.1,0,-0.1,0.6
rigid_left_normal: 1,0,0
rigid_right_rectangle: 0.5,-0.1,-0.1,0.5,-0.1,0.6,0.5,0.6,-0.1
rigid_right_normal: -1,0,0
rigid_front_rectangle: -0.1,0,-0.1,-0.1,0,0.6,0.6,0,-0.1
rigid_front_normal: 0,1,0
rigid_back_rectangle: -0.1,0.5,-0.1,0.6,0.5,-0.1,-0.1,0.5,0.6
rigid_back_normal: 0,-1,0
rigid_bottom_rectangle: -0.1,-0.1,0,0.6,-0.1,0,-0.1,0.6,0
rigid_bottom_normal: 0,0,1
rigid_punch_rectangle: -0.1,-0.1,0.5,-0.1,0.6,0.5,0.6,-0.1,0.5
rigid_punch_normal: 0,0,-1
rigid_punch_times: 0,1
# Travel beyond what density 0.8 needs (0.173 mm at constant volume): the run ends at the density.
rigid_punch_uz: 0,-0.3
die_walls: left,right,front,back,bottom,punch
stop_relative_density: 0.8

output_fields_every: 10
