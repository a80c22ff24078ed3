# An elastic ellipse (semi-axes 0.375 and 0.25 mm, aspect 1.5; the steel of hertz_disc.yaml)
# between rigid frictionless platens, its major axis along x: the platens touch the ends of the
# minor axis, where the radius of curvature is a²/b = 0.5625 mm, and press 0.005 mm each. Small
# strain. Near the contact the ellipse is a cylinder of that radius, so the contact half-width
# follows Hertz's a = sqrt(4 P ρ / (π E*)) (tests/integration/test_ellipse.py; with
# -particles_orientation 90 and the platens at y = ±0.375, ρ = b²/a = 0.1667 mm).
particles_layout: list
particles_centers: 0,0
particles_radii: 0.375
particles_shape: ellipse
particles_aspect: 1.5
particles_material: steel_elastic

mesh_h_surface: 0.0023
mesh_h_interior: 0.03
mesh_order: 2

kinematics: small

rigid_bodies: top,bottom
rigid_top_segment: 0.45,0.25,-0.45,0.25
rigid_top_normal: 0,-1
rigid_top_times: 0,1
rigid_top_uy: 0,-0.005
rigid_bottom_segment: -0.45,-0.25,0.45,-0.25
rigid_bottom_normal: 0,1
