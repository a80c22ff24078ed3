# Case study 2 (brittle half; Ransing, Lewis & Gethin 2004, Figs 5-6): 8 hard ductile + 8 brittle
# discs (R = 0.25 mm) in a 4 x 4 square packing inside a rigid die [0,2] x [0,2]. Walls left, right
# and bottom are fixed; the punch moves down and the run stops at relative density 0.92.
# Frictionless. The brittle material is Table 1's as printed (inputs/materials.yaml: f_t = 0.2 MPa,
# G_f = 0.002 N mm/mm^2; override -mat_brittle_tensile_strength for the strength study).
#
# Arrangement: a checkerboard (row by row from the bottom: H B H B / B H B H / ...), as the ductile
# half of the case (case2_hard_soft.yaml); Fig. 5 cannot be read more exactly.
particles_layout: rect
particles_nx: 4
particles_ny: 4
particles_radius: 0.25
particles_material: hard_ductile,brittle,hard_ductile,brittle,brittle,hard_ductile,brittle,hard_ductile,hard_ductile,brittle,hard_ductile,brittle,brittle,hard_ductile,brittle,hard_ductile

# Surface h = R/5, interior 0.1 (P2), as the ductile half.
mesh_h_surface: 0.05
mesh_h_interior: 0.1
mesh_order: 2

kinematics: finite

# Explicit throughout, as the ductile half (case2_hard_soft.yaml says why) and the paper's ELFEN,
# with the mass scaled to a stable increment of 2e-5 s, per node (a brittle particle's cohesive
# links are stiffer than its elements and would, with one factor for all, make every particle
# as heavy as they need; docs/fracture.md).
solver_mode: explicit
explicit_mass_scaling_dt: 2e-5
explicit_mass_scaling_local: true
# The increment from the Gershgorin bound of M^-1 K (the bound the per-node masses are set by), not
# a power iteration: never above the stable limit, and no power iterations (measured on case 2 at
# f_t = 20 together with the links' closed-form forces: 5.5 ms a step against 15 ms).
explicit_dt_estimate: gershgorin

# Local non-viscous damping 0.1 (its work is D_damping). Undamped, the run diverged at t = 0.1975 s
# (density 0.82) as fragments came loose; with it the energy balance closed within 1.1% to
# density 0.848, where it still diverged (docs/fracture.md, "Not done yet").
explicit_damping_local: 0.1
explicit_output_every: 500

# Link stiffness alpha = 10 instead of the default 50: the links then add about 10% to the
# brittle particles' compliance, and their nodes get a fifth of the scaled mass. Measured over the
# first 0.028 mm of travel at f_t = 20: kinetic energy 0.42 against 1.46 N mm/mm at alpha = 50
# (0.10 with the brittle particles elastic and unsplit); the punch force, averaged over windows of
# 0.004 mm, is within 19% of the elastic control's at alpha = 10 and up to 98% above it at 50.
fracture_stiffness: 10

rigid_bodies: left,right,bottom,punch
rigid_left_segment: 0,2.4,0,-0.2
rigid_left_normal: 1,0
rigid_right_segment: 2,-0.2,2,2.4
rigid_right_normal: -1,0
rigid_bottom_segment: -0.2,0,2.2,0
rigid_bottom_normal: 0,1
rigid_punch_segment: 2.2,2,-0.2,2
rigid_punch_normal: 0,-1
# The punch speeds up from rest to 0.5 mm/s over the first 0.05 s (constant acceleration,
# tabulated in ten pieces), then keeps the speed. A punch started at full speed hits the
# mass-scaled particles: measured at f_t = 20, the impact alone gave a force peak of 640 N/mm at
# 0.003 mm of travel, and the particles shattered by it (the same peak and a 60% drop appear with
# the brittle particles elastic). Travel beyond what density 0.92 needs (about 0.3 mm if the
# particles kept their area): the run ends at the density.
rigid_punch_times: 0,0.005,0.01,0.015,0.02,0.025,0.03,0.035,0.04,0.045,0.05,1
rigid_punch_uy: 0,-0.000125,-0.0005,-0.001125,-0.002,-0.003125,-0.0045,-0.006125,-0.008,-0.010125,-0.0125,-0.4875

die_walls: left,right,bottom,punch
stop_relative_density: 0.92

output_fields_every: 10
