# Explicit dynamics, energy conservation: an elastic steel disc (R = 0.25 mm, E = 2e5 MPa,
# nu = 0.3, rho = 7.9e-9 t/mm^3) launched at 5000 mm/s (5 m/s) downwards between two fixed
# frictionless platens, no damping, no gravity. It bounces back and forth: with a gap of 0.005 mm on
# each side the flight between the platens takes 2e-6 s, each contact ~0.7e-6 s, so the 3.5e-5 s
# give 15 impacts (7 top, 8 bottom). Nothing dissipates, so E_kin + E_strain + E_contact stays at
# the initial 1/2 m v^2 = 1/2 rho pi R^2 v^2 = 0.019390 N.mm/mm (measured within 0.07%); the
# platens are fixed (W_ext = 0). P2 with curved edges exercises the HRZ lumping; h_surface = 0.03
# keeps the run at ~10 s (~27k steps at the stable increment ~1.3e-9 s, 0.8 of 2/omega_max).
# Record every 20 steps: a contact lasts ~25 rows, so every impact is resolved in history.csv.
# Test: tests/integration/test_explicit.py.
particles_layout: list
particles_centers: 0,0
particles_radii: 0.25
particles_material: steel_elastic
particles_velocity: 0,-5000

mesh_h_surface: 0.03
mesh_h_interior: 0.06
mesh_order: 2

kinematics: finite

rigid_bodies: top,bottom
# Platen faces 0.005 mm beyond the disc's top and bottom, normals towards the disc; both fixed.
rigid_top_segment: 0.3,0.255,-0.3,0.255
rigid_top_normal: 0,-1
rigid_bottom_segment: -0.3,-0.255,0.3,-0.255
rigid_bottom_normal: 0,1

load_t_end: 3.5e-5
solver_mode: explicit
explicit_output_every: 20
# Fields every 100 recorded rows (and the last): ~18 frames.
output_fields_every: 100
