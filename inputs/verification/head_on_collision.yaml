# Explicit dynamics, momentum conservation: two equal elastic steel discs (R = 0.25 mm, E = 2e5
# MPa, nu = 0.3, rho = 7.9e-9 t/mm^3) on the x axis, centres at x = -/+0.26 mm (gap 0.02 mm),
# moving towards each other at +/-5000 mm/s, frictionless, no damping. They touch at t = 2e-6 s,
# the contact lasts ~0.4e-6 s, and they fly apart (elastic impact: a few per cent of the energy
# stays in the discs' vibrations). The total momentum is 0 throughout (symmetric +/-v; nothing
# external acts). compax requires at least one rigid body (-rigid_bodies cannot be empty), so two
# platens lie at y = +/-1 mm, 0.75 mm beyond the discs, never touched (their forces stay 0).
# 1e-5 s: ~7.6k steps, ~5 s. Test: tests/integration/test_explicit.py.
particles_layout: list
particles_centers: -0.26,0,0.26,0
particles_radii: 0.25
particles_material: steel_elastic
particles_velocity: 5000,0,-5000,0

mesh_h_surface: 0.03
mesh_h_interior: 0.06
mesh_order: 2

kinematics: finite

rigid_bodies: top,bottom
rigid_top_segment: 0.6,1,-0.6,1
rigid_top_normal: 0,-1
rigid_bottom_segment: -0.6,-1,0.6,-1
rigid_bottom_normal: 0,1

load_t_end: 1e-5
solver_mode: explicit
explicit_output_every: 20
# Fields at the end only (the test reads the final positions of the discs).
output_fields_every: 1000000
