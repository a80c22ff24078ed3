# Hertz point contact in 3D: an elastic sphere (R = 0.25 mm, E = 2e5 MPa, nu = 0.3) squeezed between
# a fixed bottom platen and a moving top platen, frictionless, to a pole-to-pole compression of 1%
# of D (an approach d = 0.0025 mm at each contact). Small-strain kinematics: Hertz is a linear
# theory (Johnson, Contact Mechanics, sec. 4.2). Reference per contact: F = (4/3) E* sqrt(R) d^1.5,
# a = sqrt(R d), E* = E/(1 - nu^2): F = 18.31 N, a = 0.0250 mm at d = 0.0025 mm
# (../shared/reference/closed-forms.md; tests/integration/test_hertz_sphere.py).
#
# Mesh: 10-node tetrahedra, h 0.04 on the sphere and 0.08 inside, refined to 0.008 within 0.04 mm
# of the poles (0, 0, +-R), where the platens touch (the contact radius reaches 0.025 mm).
dimension: 3
particles_layout: list
particles_centers: 0,0,0
particles_radii: 0.25
particles_material: steel_elastic

mesh_h_surface: 0.04
mesh_h_interior: 0.08
mesh_h_pole: 0.008
mesh_pole_radius: 0.04
mesh_order: 2

kinematics: small
# Hertz is smooth: 20 load steps of 0.05 (the default first step, t_end/1000, is for paths with
# events).
load_dt: 0.05

rigid_bodies: top,bottom
# Top platen: the square z = R, |x|, |y| <= 0.3, normal pointing down to the sphere; it moves down
# by 1% of D.
rigid_top_rectangle: -0.3,-0.3,0.25,0.3,-0.3,0.25,-0.3,0.3,0.25
rigid_top_normal: 0,0,-1
rigid_top_times: 0,1
rigid_top_uz: 0,-0.005
# Bottom platen: the square z = -R, normal pointing up; fixed.
rigid_bottom_rectangle: -0.3,-0.3,-0.25,-0.3,0.3,-0.25,0.3,-0.3,-0.25
rigid_bottom_normal: 0,0,1
