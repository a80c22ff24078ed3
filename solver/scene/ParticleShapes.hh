// Particle shapes beyond discs (issue 25, irregular shapes), 2D: -particles_shape ellipse with
// -particles_aspect (semi-major over semi-minor axis; -particles_radius or -particles_radii give
// the semi-major axis) and -particles_orientation (degrees from +x, one or per particle). Each
// distinct size is meshed once (meshing/EllipseMesher.hh) and rotated where it is placed.
#pragma once

#include <petscsys.h>

#include <vector>

#include "solver/scene/Scene.hh"

namespace compax {

// Reads the shape options and sets every particle's aspect and orientation.
PetscErrorCode ApplyShapes(MPI_Comm comm, int dim, std::vector<ParticleDesc> &particles);

// The particle's area (2D) or volume (3D): πab for an ellipse.
double ShapeVolume(int dim, const ParticleDesc &p);

// Whether two particles overlap by more than round-off (1e-9 of their size): exactly for discs
// and spheres; for ellipses whose circumscribing circles overlap, by 720 points on each boundary,
// none of which may lie inside the other (an overlap the sampling misses is below the sagitta of
// a 0.5° arc, 4e-5 of the semi-major axis).
bool ShapesOverlap(int dim, const ParticleDesc &a, const ParticleDesc &b);

}  // namespace compax
