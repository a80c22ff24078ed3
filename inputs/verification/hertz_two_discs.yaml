# Two equal elastic discs (R = 0.25 mm, E = 2e5 MPa, nu = 0.3) stacked between rigid platens,
# frictionless, small strain, compressed by 1% of the stack height (2D = 1 mm). Disc-disc contact:
# Hertz with R* = R/2 and E* = E/(2(1-nu^2)) (Johnson, Contact Mechanics, 4.2), which gives the same
# half-width as the platen contacts at equal load; the stack compression is twice one disc's
# (each disc compressed by one platen contact and one disc-disc contact).
particles_layout: list
particles_centers: 0,-0.25,0,0.25
particles_radii: 0.25
particles_material: steel_elastic

mesh_h_surface: 0.002
mesh_h_interior: 0.03
mesh_order: 2

kinematics: small

rigid_bodies: top,bottom
rigid_top_segment: 0.3,0.5,-0.3,0.5
rigid_top_normal: 0,-1
rigid_top_times: 0,1
rigid_top_uy: 0,-0.01
rigid_bottom_segment: -0.3,-0.5,0.3,-0.5
rigid_bottom_normal: 0,1
