// Particle shapes beyond discs (issue 25, irregular shapes), 2D: -particles_shape, one for all or
// one per particle, from
//  - ellipse: -particles_aspect, semi-major over semi-minor axis;
//  - polygon: a rounded regular polygon (meshing/RoundedPolygon.hh), -particles_sides and
//    -particles_corner_radius (mm, the same for every particle, as the sweeping radius of DEM
//    codes' spheropolygons);
//  - contour: the closed spline through the points of -particles_contour_file
//    (meshing/ClosedSpline.hh), centred on its area centroid and scaled so that its farthest
//    point is at the particle's radius.
// -particles_radius or -particles_radii give each particle's circumscribing radius. Orientation:
// -particles_orientation (degrees from +x, one or per particle) or -particles_orientation_random
// (uniform over the shape's period, from -particles_orientation_seed). Each distinct shape and
// size is meshed once and turned where it is placed.
#pragma once

#include <petscsys.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "solver/scene/Scene.hh"
#include "solver/scene/ShapeGeometry.hh"
#include "utils/SplitMix64.hh"

namespace compax {

// -particles_shape and its options, read before the particles are placed (a random bed places
// the shapes themselves: RandomPacking.hh).
struct ShapeSettings {
  std::vector<ParticleShape> kinds{ParticleShape::Round};  // one for all, or one per particle
  // -particles_shape_fractions: kinds is a palette, each particle's shape drawn from it with these
  // probabilities (number fractions), from -particles_shape_seed, in particle (drawing) order.
  std::vector<double> fractions;
  std::uint64_t shapeSeed = 1;
  double aspect = 1.0;
  int sides = 0;
  double corner = 0.0;
  std::shared_ptr<const ClosedSpline> contour;  // the unit outline
  std::vector<double> orientations;  // radians: none, one for all, or one per particle
  bool randomOrientation = false;    // -particles_orientation_random
  std::uint64_t seed = 1;            // -particles_orientation_seed

  PetscErrorCode setFromOptions(MPI_Comm comm, int dim);
  ParticleShape kind(size_t i) const { return kinds.size() == 1 ? kinds[0] : kinds[i]; }
  // One draw from the palette (fractions given).
  ParticleShape draw(SplitMix64 &rng) const;
  bool uses(ParticleShape s) const;
  bool round() const { return kinds.size() == 1 && kinds[0] == ParticleShape::Round; }
  // Random orientations are uniform over [0, period): π for an ellipse, 2π/n for an n-gon, 2π
  // for a contour.
  double orientationPeriod(ParticleShape s) const;
  // Gives p (its radius set) shape s; an ellipse of aspect 1 stays a disc.
  void shapeParticle(ParticleDesc &p, ParticleShape s) const;
  // Shapes every particle (drawn from the palette with fractions, in particle order) and sets its
  // orientation (random ones drawn in particle order); a polygon's corner radius must be below its
  // radius.
  PetscErrorCode apply(MPI_Comm comm, std::vector<ParticleDesc> &particles) const;

 private:
  PetscErrorCode readFractions(MPI_Comm comm);
};

}  // namespace compax
