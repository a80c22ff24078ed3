// Die compaction quantities: the relative density of the particles in a die and the die's
// macroscopic stresses, from rigid walls that bound it (`-die_walls`).
//
// The die region is the intersection of the half-planes {x : (x − o_b − u_b(t))·n_b ≥ 0} on the
// particle side of the listed walls (their face lines, not their segments), computed by clipping a
// large box with each half-plane. It must be bounded, non-empty, and every wall must contribute an
// edge to it.
//
// - relative density = Σ ∫ J dV0 over all particle cells / die area (J = det F, or 1 + tr ε at small
//   strain);
// - σ_b = −(f_b·n_b) / L_b for a wall b with force f_b on the particles and edge length L_b on the
//   region (tension positive); σx (σy) is the mean over the walls whose normal is ±x (±y); walls
//   with an oblique normal count for the area only;
// - σz = Σ J w σzz / Σ J w over the Gauss points (volume average of the plane-strain σzz over the
//   current particle volume);
// - p = −(σx+σy+σz)/3 (compression positive), q = von Mises of (σx, σy, σz), q_paper = ½√Σ(σi−m)².
//
// In 3D the walls must be normal to x, y or z: the region is the box between them, the density
// Σ ∫ J dV0 / box volume, and σx, σy, σz are all wall stresses −(f_b·n_b)/A_b over the box faces.
#pragma once

#include <petscvec.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "contact/RigidBody.hh"

namespace compax {

template <int dim>
class Model;

template <int dim>
class DieMeasures {
 public:
  using Point = typename RigidBody<dim>::Vec;

  struct Values {
    double particleArea = 0.0, dieArea = 0.0, relativeDensity = 0.0;
    double sigma[3] = {0.0, 0.0, 0.0};  // σx, σy, σz (MPa, tension positive)
    double p = 0.0, q = 0.0, qPaper = 0.0;
  };
  // The die region at one time: its polygon (2D, counter-clockwise; empty in 3D) and the length of
  // its edge (2D) or the area of its face (3D) on each wall (in the order of the walls given to
  // setup); area is the region's area (2D) or volume (3D).
  struct Region {
    std::vector<Point> vertices;
    std::vector<double> wallLength;
    double area = 0.0;
  };

  // history.csv columns, in order.
  static const std::vector<std::string> &columns();

  // walls: names from -die_walls; bodies: all rigid bodies of the scene (Model::bodies() order).
  // Checks the names and that the walls bound a finite region at time t.
  PetscErrorCode setup(MPI_Comm comm, const std::vector<std::string> &walls,
                       const std::vector<RigidBody<dim>> &bodies, double t);
  PetscErrorCode region(double t, Region &r) const { return region(label_, walls_, t, r); }
  // The region bounded by any walls at time t (label: how messages name the walls).
  static PetscErrorCode region(const std::string &label, const std::vector<RigidBody<dim>> &walls,
                               double t, Region &r);
  // 3D: the box between walls normal to x, y and z (region() in 3D).
  static PetscErrorCode boxRegion(const std::string &label, const std::vector<RigidBody<dim>> &walls, double t,
                                  Region &r);
  // The quantities of the committed state of the model (U: its displacement).
  PetscErrorCode compute(const Model<dim> &model, Vec U, Values &v) const;

 private:
  std::string label_;                  // "-die_walls a,b,c" for messages
  std::vector<RigidBody<dim>> walls_;  // copies of the listed bodies
  std::vector<int> index_;             // position of each wall in the scene's body list
  std::vector<int> axis_;              // 0: normal ±x, 1: normal ±y, -1: oblique
};

}  // namespace compax
