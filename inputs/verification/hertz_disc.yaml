# Hertz line contact: an elastic disc (R = 0.25 mm, E = 2e5 MPa, nu = 0.3) squeezed between a
# fixed bottom platen and a moving top platen, frictionless, to a diametral compression of 1% of D.
# Small-strain kinematics: Hertz is a linear theory (Johnson, Contact Mechanics, ch. 4-5).
# Reference: P = 249.2 N/mm at delta = 0.005 mm, a = 0.0190 mm, p0 = 8351 MPa
# (../shared/reference/closed-forms.md).
particles_layout: list
particles_centers: 0,0
particles_radii: 0.25
particles_material: steel_elastic

mesh_h_surface: 0.002
mesh_h_interior: 0.03
mesh_order: 2

kinematics: small

rigid_bodies: top,bottom
# Top platen face at y = R, normal pointing down to the disc; it moves down by 1% of D.
rigid_top_segment: 0.3,0.25,-0.3,0.25
rigid_top_normal: 0,-1
rigid_top_times: 0,1
rigid_top_uy: 0,-0.005
# Bottom platen face at y = -R, normal pointing up; fixed.
rigid_bottom_segment: -0.3,-0.25,0.3,-0.25
rigid_bottom_normal: 0,1

