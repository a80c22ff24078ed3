# The hard plastic disc of plastic_disc_hard.yaml as a quarter model, as CalculiX and Abaqus users
# build it: the planes x = 0 and y = 0 bound the quarter x, y >= 0, the disc is meshed as its
# quarter (the same mesh the full disc is mirrored from) and held normal to the planes, and the
# bottom platen is the mirror image of the top one across y = 0. The centre stays at y = 0, so each
# platen moves by half the diametral compression: the top one by 0.075 mm for 30% of D, as in the
# full model with the bottom platen moving up by as much (the same force curve as
# plastic_disc_hard.yaml's, where the disc also moves down). history.csv reports the full disc
# (top_fy is the whole platen's force, E_strain the whole disc's); the quarter equals the full
# model as the soft one does (tests/integration/test_symmetry_planes.py, on the soft disc).
particles_layout: list
particles_centers: 0,0
particles_radii: 0.25
particles_material: hard_ductile

symmetry_planes: x=0,y=0

mesh_h_surface: 0.01
mesh_h_interior: 0.03
mesh_order: 2

kinematics: finite

rigid_bodies: top
# The whole platen: a plane cuts it, so it must be its own mirror image about x = 0.
rigid_top_segment: 0.5,0.25,-0.5,0.25
rigid_top_normal: 0,-1
rigid_top_times: 0,1
rigid_top_uy: 0,-0.075
