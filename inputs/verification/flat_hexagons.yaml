# Two elastic rounded hexagons (R 0.25 mm to the corner apex, corner radius 0.05 mm; the steel of
# hertz_disc.yaml) stacked flat on flat between rigid frictionless platens, each platen pressing
# 0.004 mm: flat-to-flat contact between particles (issue 25). By symmetry the interface stays
# flat and frictionless, so each hexagon is loaded as one hexagon alone between platens pressing
# 0.002 mm (tests/integration/test_polygon.py compares the two). Small strain.
particles_layout: list
# One corner on +x: the sides at the top and bottom are flat, at the apothem
# (R - r) cos 30° + r = 0.22320508 mm from the centre.
particles_centers: 0,-0.22320508075688777,0,0.22320508075688777
particles_radii: 0.25
particles_shape: polygon
particles_sides: 6
particles_corner_radius: 0.05
particles_material: steel_elastic

mesh_h_surface: 0.01
mesh_h_interior: 0.04
mesh_order: 2

kinematics: small

rigid_bodies: top,bottom
rigid_top_segment: 0.4,0.44641016151377554,-0.4,0.44641016151377554
rigid_top_normal: 0,-1
rigid_top_times: 0,1
rigid_top_uy: 0,-0.004
rigid_bottom_segment: -0.4,-0.44641016151377554,0.4,-0.44641016151377554
rigid_bottom_normal: 0,1
rigid_bottom_times: 0,1
rigid_bottom_uy: 0,0.004
