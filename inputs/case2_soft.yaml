# Case study 2, reference (Fig. 8): 16 soft ductile discs, otherwise as case2_hard_soft.yaml.
particles_layout: rect
particles_nx: 4
particles_ny: 4
particles_radius: 0.25
particles_material: soft_ductile

# Surface h = R/5, interior 0.1 (P2): the mesh on which the mixture's explicit settings below are
# checked to be quasi-static (tests/integration/test_case2.py: the soft assembly run with them
# stays within 3% of its quasi-static curve). Finer meshes need a smaller mass-scaling increment
# (case 1 "fine", h = R/12.5: at 2e-5 s the kinetic energy reached a third of the work) and so
# far more steps; the mesh sensitivity itself is case 1's subject.
mesh_h_surface: 0.05
mesh_h_interior: 0.1
mesh_order: 2

kinematics: finite

rigid_bodies: left,right,bottom,punch
rigid_left_segment: 0,2.4,0,-0.2
rigid_left_normal: 1,0
rigid_right_segment: 2,-0.2,2,2.4
rigid_right_normal: -1,0
rigid_bottom_segment: -0.2,0,2.2,0
rigid_bottom_normal: 0,1
rigid_punch_segment: 2.2,2,-0.2,2
rigid_punch_normal: 0,-1
rigid_punch_times: 0,1
# Travel beyond what density 0.92 needs (about 0.3 mm if the particles kept their area): the run
# ends at the density.
rigid_punch_uy: 0,-0.5

die_walls: left,right,bottom,punch
stop_relative_density: 0.92

output_fields_every: 10
