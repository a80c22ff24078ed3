# The two-disc stack of two_disc_stack.yaml as a half model: the plane x = 0 cuts both discs through
# their centres, and history.csv reports the whole stack (top_fy the whole platen's force). A half
# model holds the stack symmetric: it cannot buckle sideways, as the full stack may.
#
# Two discs stacked, soft under hard (R = 0.25 mm each, Table 1's ductile materials), compressed
# between a fixed bottom platen and a top platen moving down by 30% of the stack height (1 mm).
# Friction 0.1 on both platens and between the discs: real platens have friction, and a
# frictionless stack is a mechanism (the hard disc slides off the soft one, an unstable column).
#
# What it exercises: the soft disc flattens under the hard one, which indents it, and the stack
# may buckle sideways; every reported row must still balance the platens' forces when marked
# quasi-static (tests/integration/test_robust_paths.py; the half model: test_symmetry_planes.py).
particles_layout: list
particles_centers: 0,0.25, 0,0.75
particles_radii: 0.25
particles_material: soft_ductile,hard_ductile

symmetry_planes: x=0

mesh_h_surface: 0.05
mesh_h_interior: 0.1
mesh_order: 2

kinematics: finite

contact_friction: 0.1

rigid_bodies: top,bottom
rigid_top_segment: 0.6,1.0,-0.6,1.0
rigid_top_normal: 0,-1
rigid_top_friction: 0.1
rigid_top_times: 0,1
rigid_top_uy: 0,-0.3
rigid_bottom_segment: -0.6,0,0.6,0
rigid_bottom_normal: 0,1
rigid_bottom_friction: 0.1

output_fields_every: 10
output_dir: results/two_disc_stack_half
