# Four soft ductile discs (R = 0.25 mm) in a square packing inside a rigid die [0,1]x[0,1]:
# walls left, right, bottom fixed, punch moving down 0.1 mm; frictionless. Mirror-symmetric about
# x = 0.5 (scene and meshes): the verification of symmetry, equilibrium and particle contact.
particles_layout: rect
particles_nx: 2
particles_ny: 2
particles_radius: 0.25
particles_material: soft_ductile

mesh_h_surface: 0.02
mesh_h_interior: 0.05
mesh_order: 2

kinematics: finite

rigid_bodies: left,right,bottom,punch
rigid_left_segment: 0,1.2,0,-0.2
rigid_left_normal: 1,0
rigid_right_segment: 1,-0.2,1,1.2
rigid_right_normal: -1,0
rigid_bottom_segment: -0.2,0,1.2,0
rigid_bottom_normal: 0,1
rigid_punch_segment: 1.2,1,-0.2,1
rigid_punch_normal: 0,-1
rigid_punch_times: 0,1
rigid_punch_uy: 0,-0.1
