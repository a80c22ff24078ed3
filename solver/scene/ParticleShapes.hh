// Particle shapes beyond discs (issue 25, irregular shapes), 2D: -particles_shape ellipse with
// -particles_aspect (semi-major over semi-minor axis; -particles_radius or -particles_radii give
// the semi-major axis) and -particles_orientation (degrees from +x, one or per particle) or
// -particles_orientation_random (uniform, from -particles_orientation_seed). Each
// distinct size is meshed once (meshing/EllipseMesher.hh) and rotated where it is placed.
#pragma once

#include <petscsys.h>

#include <cstdint>
#include <vector>

#include "solver/scene/Scene.hh"

namespace compax {

// -particles_shape and its options, read before the particles are placed (a random bed places
// the shapes themselves: RandomPacking.hh).
struct ShapeSettings {
  bool ellipse = false;
  double aspect = 1.0;
  std::vector<double> orientations;  // radians: none, one for all, or one per particle
  bool randomOrientation = false;    // -particles_orientation_random: uniform in [0, π)
  std::uint64_t seed = 1;            // -particles_orientation_seed

  PetscErrorCode setFromOptions(MPI_Comm comm, int dim);
  // Sets every particle's aspect and orientation (random ones drawn in particle order).
  PetscErrorCode apply(MPI_Comm comm, std::vector<ParticleDesc> &particles) const;
};

// The particle's area (2D) or volume (3D): πab for an ellipse.
double ShapeVolume(int dim, const ParticleDesc &p);

// Whether two particles overlap by more than round-off (1e-9 of their size): exactly for discs
// and spheres; for ellipses whose circumscribing circles overlap, by 720 points on each boundary,
// none of which may lie inside the other (an overlap the sampling misses is below the sagitta of
// a 0.5° arc, 4e-5 of the semi-major axis).
bool ShapesOverlap(int dim, const ParticleDesc &a, const ParticleDesc &b);

// Whether a and b come closer than the clearance c: ShapesOverlap of the two grown by c/2 (an
// ellipse by c/2 on both semi-axes, which the curve at distance c/2 nearly fills: exact at the
// ends of the axes).
bool ShapesCloserThan(int dim, const ParticleDesc &a, const ParticleDesc &b, double c);

}  // namespace compax
