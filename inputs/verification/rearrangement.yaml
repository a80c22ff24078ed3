# Rearrangement under the punch: the scene where the quasi-static path is lost (issue 5, item 4;
# bench/hybrid.py). Measured: -solver_mode implicit stops at t = 7.27e-5 s (2.5 s); the default
# hybrid completes in 296 s with 111 stage switches, most of its time in Newton steps that stall
# at the contact kinks of the mechanism.
#
# What it is. A column of three soft ductile discs (R = 0.25 mm) stands in the right part of a die,
# its middle disc offset by 0.05 mm towards a large soft disc (R = 0.75 mm) that fills the left part
# and carries the punch load from t = 0. All contacts frictionless. The column is 0.005 mm shorter
# than the large disc (the offset tilts its contacts), so the punch meets its top disc at a travel
# of 0.005 mm, when the large disc already carries about 20 N/mm. From then on the tilted contacts
# push the middle disc sideways with nothing to hold it: a frictionless mechanism, the column
# buckles, the middle disc squeezes out towards the large disc (gap 0.05 mm) and the column
# rearranges into a zigzag leaning on it, which then carries load again. Newton cannot follow the
# mechanism: `-solver_mode implicit` stops at the first contact of the top disc (the tangent is
# singular in the middle disc's sideways motion).
#
# Why these numbers.
# - The large disc: a lone frictionless column buckles at zero load (measured: the discs then fly
#   apart with nothing stored, and no settling criterion relative to the stored energy can be met);
#   a second column of three small discs beside it, aligned, was itself unstable (in explicit runs
#   its force dropped suddenly at 0.040 or 0.047 mm of travel, or not at all, depending on the mass
#   scaling). A disc between flat faces is stable.
# - Offset 0.05 mm (10% of a diameter) and gap 0.05 mm: the rearrangement takes the travel from
#   0.005 to about 0.02 mm, where the zigzag carries load again (a step of 15% in the punch force),
#   well inside the 0.05 mm the punch moves.
# - Mesh h_surface R/4 = 0.0625, h_interior 0.125, P2 (824 cells): coarse, so that the always-explicit
#   reference (stable increment 1.7e-9 s) costs minutes, not hours; every run it is compared with
#   uses the same mesh.
# - Physical time: the punch history is in seconds. 100 mm/s, reached over the first 4e-5 s by a
#   piecewise-linear velocity ramp (25 mm/s per 1e-5 s) so that the explicit run does not start
#   with an impact; 0.05 mm of travel in 5.2e-4 s. 100 mm/s is slow against the elastic wave speed
#   sqrt(E/rho) = 5e6 mm/s. It is slow enough for the explicit reference (2.9e5 steps) to be
#   quasi-static within about 1% also where the top disc is struck and the column re-engages: at
#   200 mm/s, the force means over 0.0025 mm of travel there moved by 8% when the mass was scaled
#   by 3.8 (an inertial error of the unscaled run of about 3%, growing as the speed squared).
particles_layout: list
particles_centers: 0.75,0.75, 1.85,0.25, 1.8,0.7475, 1.85,1.245
particles_radii: 0.75,0.25,0.25,0.25
particles_material: soft_ductile

mesh_h_surface: 0.0625
mesh_h_interior: 0.125
mesh_order: 2

kinematics: finite

rigid_bodies: left,right,bottom,punch
rigid_left_segment: 0,1.8,0,-0.2
rigid_left_normal: 1,0
rigid_right_segment: 2.1,-0.2,2.1,1.8
rigid_right_normal: -1,0
rigid_bottom_segment: -0.2,0,2.3,0
rigid_bottom_normal: 0,1
rigid_punch_segment: 2.3,1.5,-0.2,1.5
rigid_punch_normal: 0,-1
rigid_punch_times: 0,1e-5,2e-5,3e-5,4e-5,5.2e-4
rigid_punch_uy: 0,-0.000125,-0.0005,-0.001125,-0.002,-0.05
# The walls' histories default to times 0,1: the end of load time must be given.
load_t_end: 5.2e-4

die_walls: left,right,bottom,punch

output_fields_every: 100
