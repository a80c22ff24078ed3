# One hard ductile disc (D = 0.5 mm, Table 1 of Ransing et al. 2004) squeezed between frictionless
# rigid platens 'top' and 'bottom' to a 30% reduction of its diameter (finite strain, J2 plasticity
# with linear hardening). Mesh convergence of the force curve: tests/integration/test_plastic_disc.py.
particles_layout: list
particles_centers: 0,0
particles_radii: 0.25
particles_material: hard_ductile

mesh_h_surface: 0.01
mesh_h_interior: 0.03
mesh_order: 2

kinematics: finite

rigid_bodies: top,bottom
rigid_top_segment: 0.5,0.25,-0.5,0.25
rigid_top_normal: 0,-1
rigid_top_times: 0,1
rigid_top_uy: 0,-0.15
rigid_bottom_segment: -0.5,-0.25,0.5,-0.25
rigid_bottom_normal: 0,1
