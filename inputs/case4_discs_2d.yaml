# The 2D counterpart of case study 4 (inputs/case4_spheres_3d.yaml): the section through the two
# spheres' centres, a soft and a hard ductile disc (R = 0.25 mm) side by side and touching,
# compressed between platens to a 20% height reduction, plane strain. Same materials, mesh sizes,
# element order and kinematics as the 3D scene, so bench/case4_spheres.py compares the cost of the
# two at matched surface resolution (the paper: 3D costs 20-30 times 2D).
particles_layout: list
particles_centers: -0.25,0,0.25,0
particles_radii: 0.25
particles_material: soft_ductile,hard_ductile

mesh_h_surface: 0.04
mesh_h_interior: 0.1
mesh_order: 2

kinematics: finite

rigid_bodies: top,bottom
rigid_top_segment: 0.7,0.25,-0.7,0.25
rigid_top_normal: 0,-1
rigid_top_times: 0,1
rigid_top_uy: 0,-0.1
rigid_bottom_segment: -0.7,-0.25,0.7,-0.25
rigid_bottom_normal: 0,1

output_fields_every: 10
