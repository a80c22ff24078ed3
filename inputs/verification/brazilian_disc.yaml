# Brazilian disc: one brittle disc (D = 0.5 mm) split between a fixed bottom platen and a top
# platen moving down, frictionless. Elasticity gives a uniform tension sigma_xx = 2P/(pi D) across
# the loaded diameter, so the disc splits along it at P = pi D f_t / 2 = 0.157 N per mm of
# thickness (f_t = 0.2 MPa).
#
# Material: Table 1's brittle E, f_t and density, nu = 0.2, and a fracture energy that makes the
# disc brittle: the characteristic length E G_f/f_t^2 must be small beside D for the elastic peak
# to be the failure load. With Table 1's G_f = 0.002 N mm/mm^2 it is 25 m (the crack holds f_t
# while opening by 2 G_f/f_t = 0.02 mm, 4% of D, and the disc carries ever more load); here
# G_f = 2e-9 gives 0.025 mm = D/20.
particles_layout: list
particles_centers: 0,0
particles_radii: 0.25
particles_material: brazilian_brittle

mat_brazilian_brittle_model: rankine
mat_brazilian_brittle_E: 5.0e5
mat_brazilian_brittle_nu: 0.2
mat_brazilian_brittle_density: 2.0e-9
mat_brazilian_brittle_tensile_strength: 0.2
mat_brazilian_brittle_fracture_energy: 2.0e-9

# Symmetric meshes put element edges along the loaded diameter, where the crack runs.
mesh_h_surface: 0.01
mesh_h_interior: 0.02
mesh_order: 1

# Bearing strips: a soft contact (k = 1.5e-4 E over a halo of one surface element) spreads the
# load over an arc of about 9 degrees (contact width 0.039 mm at the peak), as ISRM and ASTM D3967
# prescribe with loading jaws or cushions. Why: a rigid platen on a stiff disc loads a width of
# ~3e-4 mm, 1/30 of an element, with ~300 MPa (1500 f_t), and links next to the contact fail at a
# sixth of the splitting load (measured with k = E: damage from P = 0.026 N/mm).
contact_penalty: 1.5e-4
contact_halo: 1.0

kinematics: small

rigid_bodies: top,bottom
rigid_top_segment: 0.3,0.25,-0.3,0.25
rigid_top_normal: 0,-1
rigid_top_times: 0,1
rigid_top_uy: 0,-1.6e-3
rigid_bottom_segment: -0.3,-0.25,0.3,-0.25
rigid_bottom_normal: 0,1

# The splitting load is reached at t = 0.99 (top travel 1.58e-3 mm). Newton then loses the static
# path, and the crack runs in a dynamic stage (backward Euler) at the physical mass: its steps
# follow the crack, about 1e-9 s against the disc's wave transit D/c = 3e-8 s, so the step floor
# is below that. The run ends when the disc is in two pieces, as the laboratory test ends at the
# split. (A mass-scaled explicit stage lags its load here and never splits the disc:
# docs/design.md, "When a mass-scaled explicit stage is not quasi-static".)
hybrid_lost_path: dynamic
load_dt_min: 1.0e-9
stop_fragments: 2
hybrid_settle_damping: 0.05
explicit_output_every: 100

output_dir: results/brazilian_disc
