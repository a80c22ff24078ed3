// A scene as plain data, read from the PETSc options database and validated before anything is
// built: its dimension, particles and their materials, and the names of its rigid bodies. How it is
// meshed, loaded and recorded, and how its contacts act, are its components' own settings
// (solver/RunSettings.hh).
#pragma once

#include <petscsys.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "solver/scene/SymmetryPlanes.hh"

namespace compax {

struct TemplateMesh;
struct ShapeSettings;
class ClosedSpline;

// The particle shapes (2D beyond discs: ParticleShapes.hh).
enum class ParticleShape { Round, Ellipse, Polygon, Contour };

struct ParticleDesc {
  std::array<double, 3> center{0.0, 0.0, 0.0};
  // A disc's or sphere's; otherwise the circumscribing radius about the centre: an ellipse's
  // semi-major axis, a rounded polygon's corner apex, a contour's farthest point.
  double radius = 0.0;
  ParticleShape shape = ParticleShape::Round;
  double aspect = 1.0;  // ellipses: semi-major over semi-minor axis
  int sides = 0;        // rounded polygons: number of sides
  double corner = 0.0;  // rounded polygons: corner radius (mm)
  // Contours: the unit outline (centroid at 0, farthest point at 1: ClosedSpline::unitOutline),
  // scaled by radius; shared by every particle of the same contour.
  std::shared_ptr<const ClosedSpline> contour;
  // 2D: angle of the shape's reference axis from +x (radians): an ellipse's semi-major axis, a
  // polygon's first corner, a contour's x axis.
  double orientation = 0.0;
  std::array<double, 3> velocity{0.0, 0.0, 0.0};  // initial velocity (mm/s; explicit stages)
  std::string material;
  // Hook for non-disc particle shapes: when set, the particle is this prebuilt mesh (in particle
  // coordinates, translated by center; its order must equal -mesh_order) instead of a gmsh disc of
  // the given radius. Not read from options; the pointee must outlive the Discretization. radius
  // still sets the particle's length scale (regularisation, overlap checks): give a circumscribing
  // radius.
  const TemplateMesh *mesh = nullptr;
  // Symmetry planes through the centre (bit k: the plane normal to e_k; SymmetryPlanes.hh): the
  // particle is the part on their positive side.
  int cut = 0;

  bool ellipse() const { return shape == ParticleShape::Ellipse; }
  bool round() const { return shape == ParticleShape::Round; }
  // Distance from the centre to the particle's supporting line (plane) of outward normal n (unit):
  // how far the particle reaches along n. An ellipse of semi-axes a, b along (cos θ, sin θ) and its
  // normal reaches sqrt(a² (n·e1)² + b² (n·e2)²); a rounded polygon max_k v_k·n + r; a contour the
  // largest projection of its outline (sampled 64 times per span).
  double reach(const double *n) const;
  // The particle's point at reference coordinates X (particle frame, centred at 0): rotated by the
  // orientation (2D), then moved to the centre.
  void place(int dim, const double *X, double *x) const;
  // Whether a point (global coordinates) lies strictly inside.
  bool contains(int dim, const double *x) const;
};

// How a random bed was made (-particles_layout random): summary.json reports it, and packing.csv
// lets anyone recompute the density.
struct PackingInfo {
  bool random = false;
  std::uint64_t seed = 0;
  std::array<double, 3> lower{0.0, 0.0, 0.0}, upper{0.0, 0.0, 0.0};  // the region filled
  double regionVolume = 0.0;   // area in 2D
  double initialDensity = 0.0;  // Σ exact particle volumes / regionVolume
  double top = 0.0;             // highest particle surface along the last axis (where a punch meets it)
};

struct Scene {
  std::string name;
  int dim = 2;
  std::vector<ParticleDesc> particles;
  std::vector<std::string> materials;  // every material defined in the options database
  std::vector<std::string> rigidBodies;
  PackingInfo packing;
  SymmetryPlanes symmetry;  // -symmetry_planes (empty: the full model)

  // Reads and validates the scene; the material parameters and the rigid bodies' geometry and
  // motion are read by their own components (materials/, contact/RigidBody).
  PetscErrorCode setFromOptions(MPI_Comm comm);

  // The radius of the smallest particle (0 without particles): the scale of the automatic mesh
  // sizes.
  double smallestRadius() const;

 private:
  PetscErrorCode readParticles(MPI_Comm comm);
  // -particles_layout random: the bed (RandomPacking.hh); radius: -particles_radius if set (one size).
  PetscErrorCode readRandomBed(MPI_Comm comm, double radius, bool hasRadius, const ShapeSettings &shapes);
  // The shapes (ParticleShapes.hh) on a layout that did not place them; a random bed's density and
  // top from them.
  PetscErrorCode applyShapes(MPI_Comm comm, const ShapeSettings &shapes);
  // The file's materials (fromFile), or one material for all, one per particle, a pattern, or fractions (MaterialFractions.hh); then
  // the -n_ductile mixture (MixturePlacement.hh).
  PetscErrorCode assignMaterials(MPI_Comm comm, const std::vector<std::string> &mats, bool hasMats,
                                 const std::vector<std::string> &pattern, bool hasPattern, bool fromFile);
  PetscErrorCode checkParticles(MPI_Comm comm) const;
  PetscErrorCode checkRigidBodies(MPI_Comm comm) const;
};

// Names <m> for which -mat_<m>_model is set in the options database.
PetscErrorCode DefinedMaterials(std::vector<std::string> &names);

}  // namespace compax
