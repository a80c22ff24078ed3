# An elastic disc (R 0.1 mm, the steel of hertz_disc.yaml) pressed by a rigid frictionless platen
# into the 90-degree V notch of a block 1000 times stiffer: a contour particle
# (v_notch_block.csv, the spline through points 0.02 mm apart; tests/integration/catmull_rom.py
# writes it), the concave shape of issue 25. The disc touches both flanks of the notch 0.1 mm
# from its vertex, where the flanks are exactly straight (spans between equally spaced collinear
# points), so the run can be compared with the same disc in a V of two rigid segments
# (tests/integration/test_contour.py). Small strain.
particles_layout: list
# The block's area centroid (its file frame is kept: the notch vertex at (0, 0.3)) and its
# farthest point from it (the corners at the top), from catmull_rom.py; then the disc, touching
# both flanks: centre 0.1·√2 above the vertex.
particles_centers: 0,0.23408462199122942,0,0.44142135623730950
particles_radii: 0.56647922338843992,0.1
particles_shape: contour,disc
# Relative to the working directory, like every file option: run from inputs/verification.
particles_contour_file: v_notch_block.csv
particles_material: stiff_elastic,steel_elastic

mat_stiff_elastic_model: elastic
mat_stiff_elastic_E: 2.0e8
mat_stiff_elastic_nu: 0.3
mat_stiff_elastic_density: 7.9e-9

mesh_h_surface: 0.004
mesh_h_interior: 0.04
mesh_order: 2

kinematics: small

rigid_bodies: top,bottom
rigid_top_segment: 0.3,0.54142135623730950,-0.3,0.54142135623730950
rigid_top_normal: 0,-1
rigid_top_times: 0,1
rigid_top_uy: 0,-0.002
# The spline overshoots the block's corners by 0.00148 mm (2/27 of the point spacing): the
# platen is 2e-8 mm below its lowest point (catmull_rom.py: -0.00148148), and carries the block on
# its two bottom corners. Not at it: the P2 faces dip below their nodes by ~1e-8 mm, which in a
# block of E = 2e8 MPa is a start out of balance by 5e3 N/mm.
rigid_bottom_segment: -0.6,-0.0014815,0.6,-0.0014815
rigid_bottom_normal: 0,1
