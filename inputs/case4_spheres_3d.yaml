# Case study 4 (Ransing, Lewis & Gethin 2004, Fig. 11): a soft and a hard ductile sphere of identical
# size (D = 0.5 mm), side by side and touching, compressed between two flat platens to a 20% height
# reduction. The paper reports the higher platen contact stress on the harder particle, and a 3D
# run 20-30 times costlier than a 2D one (bench/case4_cost.py measures ours).
#
# Soft sphere (particle 0) at x = -R, hard sphere (particle 1) at x = +R, touching at the origin;
# platens at z = +-R. The top platen moves down by 0.1 mm (20% of D), the bottom one is fixed.
# Frictionless, as the paper's ductile case studies; finite-strain von Mises (Table 1).
dimension: 3
particles_layout: list
particles_centers: -0.25,0,0,0.25,0,0
particles_radii: 0.25
particles_material: soft_ductile,hard_ductile

# 10-node tetrahedra, h 0.056 on the surface (R/4.5) and 0.1 inside: 21k dofs, about 2 minutes,
# the platen force curve within 1.75% (RMS) of the one at h 0.04 and the end force within 0.7%
# (bench/case4_spheres.py, docs/benchmarks.md; h 0.1 gives 3.9% in 17 s).
mesh_h_surface: 0.056
mesh_h_interior: 0.1
mesh_order: 2

kinematics: finite

rigid_bodies: top,bottom
# Top platen: z = R over |x| <= 0.7, |y| <= 0.5, normal down; it moves down by 20% of D.
rigid_top_rectangle: -0.7,-0.5,0.25,0.7,-0.5,0.25,-0.7,0.5,0.25
rigid_top_normal: 0,0,-1
rigid_top_times: 0,1
rigid_top_uz: 0,-0.1
# Bottom platen: z = -R, normal up; fixed.
rigid_bottom_rectangle: -0.7,-0.5,-0.25,-0.7,0.5,-0.25,0.7,-0.5,-0.25
rigid_bottom_normal: 0,0,1

output_fields_every: 10
