// The geometry of particle shapes that placing a bed needs before anything is meshed: volume,
// overlap and clearance (and ParticleDesc's reach and containment, defined with them).
#pragma once

#include "solver/scene/Scene.hh"

namespace compax {

// The particle's area (2D) or volume (3D), exact: πab for an ellipse, Steiner's formula for a
// rounded polygon, the spline's Green integral for a contour.
double ShapeVolume(int dim, const ParticleDesc &p);

// Whether two particles overlap by more than round-off (1e-9 of their size): exactly for discs
// and spheres; otherwise, when the circumscribing circles overlap, by about 720 points on each
// boundary (moved 1e-9 of its radius inwards), none of which may lie inside the other. The
// boundaries of two overlapping shapes cross, so each has points inside the other; what the
// sampling can miss is below the sagitta of one sample spacing (4e-5 of the radius at 0.5°).
bool ShapesOverlap(int dim, const ParticleDesc &a, const ParticleDesc &b);

// Whether a and b come closer than the clearance c: ShapesOverlap of the two grown by c/2 (an
// ellipse by c/2 on both semi-axes, which the curve at distance c/2 nearly fills: exact at the
// ends of the axes; a rounded polygon exactly, by c/2 on its radius and corner radius); for
// contours, overlap or sampled boundaries closer than c.
bool ShapesCloserThan(int dim, const ParticleDesc &a, const ParticleDesc &b, double c);

}  // namespace compax
