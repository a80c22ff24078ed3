# The Hertz sphere of hertz_sphere_3d.yaml as an eighth model: the planes x = 0, y = 0 and z = 0
# bound the octant x, y, z >= 0, the sphere is meshed as its octant (the one the full sphere is
# mirrored from) and held normal to the planes, and the bottom platen is the mirror image of the
# top one across z = 0. The centre stays at z = 0, so the top platen moves by the approach at one
# contact, d = 0.0025 mm (1% of D between the two platens), as in the full model. history.csv
# reports the whole platen: top_fz is Hertz's F = (4/3) E* sqrt(R) d^1.5 = 18.31 N
# (tests/integration/test_symmetry_planes.py).
dimension: 3
particles_layout: list
particles_centers: 0,0,0
particles_radii: 0.25
particles_material: steel_elastic

symmetry_planes: x=0,y=0,z=0

mesh_h_surface: 0.04
mesh_h_interior: 0.08
mesh_h_pole: 0.008
mesh_pole_radius: 0.04
mesh_order: 2

kinematics: small
load_dt: 0.05

rigid_bodies: top
# The whole square z = R, |x|, |y| <= 0.3: the planes x = 0 and y = 0 cut it, so it is its own
# mirror image about both.
rigid_top_rectangle: -0.3,-0.3,0.25,0.3,-0.3,0.25,-0.3,0.3,0.25
rigid_top_normal: 0,0,-1
rigid_top_times: 0,1
rigid_top_uz: 0,-0.0025
