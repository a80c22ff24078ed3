# Brazilian disc of D = 1 mm: the split of inputs/verification/brazilian_disc.yaml at another size
# and strength. One brittle disc (f_t = 10 MPa) between a fixed bottom platen and a top platen
# moving down, frictionless; elasticity gives the splitting load P = pi D f_t / 2 = 15.7 N per mm
# of thickness. The mesh and the bearing strips scale with D, and the fracture energy keeps the
# characteristic length E G_f / f_t^2 at D/20 (0.05 mm), as in the smaller disc.
particles_layout: list
particles_centers: 0,0
particles_radii: 0.5
particles_material: brazilian_d1

mat_brazilian_d1_model: rankine
mat_brazilian_d1_E: 5.0e5
mat_brazilian_d1_nu: 0.2
mat_brazilian_d1_density: 2.0e-9
mat_brazilian_d1_tensile_strength: 10.0
mat_brazilian_d1_fracture_energy: 1.0e-5

mesh_h_surface: 0.02
mesh_h_interior: 0.04
mesh_order: 1

# Bearing strips: the soft contact of the smaller disc (k = 1.5e-4 E over a halo of one surface
# element); at 50 times the strength the strips' penetration at the peak is 0.64 of the halo.
contact_penalty: 1.5e-4
contact_halo: 1.0

kinematics: small

rigid_bodies: top,bottom
rigid_top_segment: 0.6,0.5,-0.6,0.5
rigid_top_normal: 0,-1
rigid_top_times: 0,1
rigid_top_uy: 0,-0.03
rigid_bottom_segment: -0.6,-0.5,0.6,-0.5
rigid_bottom_normal: 0,1

# The splitting load is reached at t = 0.87 (top travel 0.026 mm). Past it the crack runs in a
# dynamic stage at the physical mass, and the run ends when the disc is in two pieces.
hybrid_lost_path: dynamic
load_dt_min: 1.0e-9
stop_fragments: 2

output_dir: results/brazilian_disc_d1
