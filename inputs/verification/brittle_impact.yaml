# Fragmentation by impact, explicit: a brittle disc (R = 0.25 mm; Table 1's E and density,
# nu = 0.2) launched at 5 m/s onto a fixed frictionless platen. Strength f_t = 20 MPa (a hundred
# times Table 1's, the unit slip the issue suspects) and G_f = 2e-5 N mm/mm^2, so that
# E G_f/f_t^2 = 0.025 mm = D/20, as brittle as the Brazilian disc. The impact stress rho c v =
# 160 MPa is eight times the strength: the disc breaks into tens of pieces that fly apart and touch
# one another and the platens. What must hold (tests/integration/test_brittle_impact.py): the
# fragments never pass through each other or the platens (penetration ratio below 0.1), the
# momentum along the platens stays zero, and the energy balance with D_fracture closes (measured:
# 65 fragments, penetration ratio 0.0036, energy_error <= 0.73%; 20 s).
particles_layout: list
particles_centers: 0,0
particles_radii: 0.25
particles_material: impact_brittle
particles_velocity: 0,-5000

mat_impact_brittle_model: rankine
mat_impact_brittle_E: 5.0e5
mat_impact_brittle_nu: 0.2
mat_impact_brittle_density: 2.0e-9
mat_impact_brittle_tensile_strength: 20.0
mat_impact_brittle_fracture_energy: 2.0e-5

mesh_h_surface: 0.03
mesh_h_interior: 0.06
mesh_order: 1

kinematics: finite

rigid_bodies: top,bottom
rigid_top_segment: 0.4,0.3,-0.4,0.3
rigid_top_normal: 0,-1
rigid_bottom_segment: -0.4,-0.255,0.4,-0.255
rigid_bottom_normal: 0,1

load_t_end: 4e-6
solver_mode: explicit
explicit_output_every: 50
output_fields_every: 20

output_dir: results/brittle_impact
