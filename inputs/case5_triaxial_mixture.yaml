# Case study 5 on a mixture (issue 7, item 4): the triaxial cell of case5_triaxial.yaml with two
# iron-powder discs (Table 2) and two brittle discs (Table 1 as printed: inputs/materials.yaml) on
# the diagonals, so the cell keeps the mirror symmetry about x = y. python/yield_sweep.py runs it
# with --scene inputs/case5_triaxial_mixture.yaml; its hardening modulus acts on the iron powder.
# Everything else (walls, punches, paths, target density) is case5_triaxial.yaml's; see there.
particles_layout: rect
particles_nx: 2
particles_ny: 2
particles_radius: 0.25
particles_material: iron_powder,brittle,brittle,iron_powder

# Brittle strength 200 MPa, not Table 1's 0.2 MPa (as case 2's and case 3's strength studies;
# docs/fracture.md). At 0.2 MPa the links soften from the first contacts on (density 0.7855), the
# closed-die path is lost at t = 0.0013 (density 0.786), Newton fails with the dashpots on as well,
# and the explicit stage needs increments of 7e-8 s: t = 0.016 of 1 after 690 s (measured). A yield
# point is a balanced state of the powder, and softened particles that cannot come apart give none.
mat_brittle_tensile_strength: 200
# The stabilised stages (as case5_triaxial.yaml has by default): the frictionless square packing
# rearranges as soon as its stiff brittle and plastic iron discs deform differently (the
# closed-die path loses its static path at density 0.7925, with the brittle discs elastic as well),
# and the dashpots carry the rearrangement in Newton steps. A scene with brittle particles gets them
# only when asked (-hybrid_stabilization): without them that path went explicit at 1.9e-7 s per
# step and had reached t = 0.025 of 1 after 21000 steps; with them it reaches density 0.85 in 60 s.
# A failed link still requests an explicit stage.
hybrid_stabilization: 1e-6

# Fine surface, coarse interior (the paper: "a large number of finite elements, particularly at the
# surface").
mesh_h_surface: 0.025
mesh_h_interior: 0.08
mesh_order: 2
# Each disc mesh also mirrored about its diagonal: the cell then has the square packing's 8-fold
# symmetry exactly, so a path and its mirror (theta, 90 - theta) give mirrored stresses and the
# isostatic path gives sigma_x = sigma_y (with the quarter-mirrored meshes alone they differed by
# 0.4% at density 0.83, 14% at the small early stresses).
mesh_diagonal_symmetry: true

kinematics: finite

rigid_bodies: left,bottom,right,top
rigid_left_segment: 0,1.2,0,-0.2
rigid_left_normal: 1,0
rigid_bottom_segment: -0.2,0,1.2,0
rigid_bottom_normal: 0,1
rigid_right_segment: 1,-0.2,1,1.2
rigid_right_normal: -1,0
rigid_top_segment: 1.2,1,-0.2,1
rigid_top_normal: 0,-1
# Closed die: the top punch travels up to 0.4 mm (density 0.785 -> 1 needs 0.215 if the particles
# kept their area); the run ends at the target density.
rigid_top_times: 0,1
rigid_top_uy: 0,-0.4

die_walls: left,bottom,right,top
stop_relative_density: 0.9

output_fields_every: 1000
