# The Hertz disc of hertz_disc.yaml as a quarter model: the planes x = 0 and y = 0 bound the quarter
# x, y >= 0, the disc is meshed as its quarter and held normal to the planes, and the bottom platen
# is the mirror image of the top one across y = 0. The centre stays at y = 0, so the top platen
# moves by half the diametral compression, 0.0025 mm for 1% of D. history.csv reports the whole
# platen: top_fy is Hertz's P = 249.2 N/mm at delta = 0.005 mm (../shared/reference/closed-forms.md).
particles_layout: list
particles_centers: 0,0
particles_radii: 0.25
particles_material: steel_elastic

symmetry_planes: x=0,y=0

mesh_h_surface: 0.002
mesh_h_interior: 0.03
mesh_order: 2

kinematics: small

rigid_bodies: top
rigid_top_segment: 0.3,0.25,-0.3,0.25
rigid_top_normal: 0,-1
rigid_top_times: 0,1
rigid_top_uy: 0,-0.0025
