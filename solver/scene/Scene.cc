#include "solver/scene/Scene.hh"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "solver/scene/BedFile.hh"
#include "solver/scene/MaterialFractions.hh"
#include "solver/scene/MixturePlacement.hh"
#include "solver/scene/ParticleShapes.hh"
#include "solver/scene/RandomPacking.hh"
#include "utils/Format.hh"
#include "utils/Options.hh"

namespace compax {

PetscErrorCode DefinedMaterials(std::vector<std::string> &names)
{
  char *all = nullptr;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetAll(nullptr, &all));
  std::istringstream in(all ? all : "");
  std::string tok;
  names.clear();
  const std::string pre = "-mat_", suf = "_model";
  while (in >> tok) {
    if (tok.size() > pre.size() + suf.size() && tok.compare(0, pre.size(), pre) == 0 &&
        tok.compare(tok.size() - suf.size(), suf.size(), suf) == 0)
      names.push_back(tok.substr(pre.size(), tok.size() - pre.size() - suf.size()));
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  PetscCall(PetscFree(all));
  PetscFunctionReturn(0);
}

namespace {

// The options of -particles_layout random and file, which another layout would silently ignore.
PetscErrorCode CheckNoOptionsOf(MPI_Comm comm, const char *layout, const char *owner,
                                const std::vector<const char *> &names)
{
  PetscFunctionBeginUser;
  for (const char *n : names) {
    PetscBool set;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, (std::string("-particles_") + n).c_str(), &set));
    PetscCheck(!set, comm, PETSC_ERR_USER_INPUT,
               "-particles_%s has no effect with -particles_layout %s (it sets -particles_layout %s)", n, layout,
               owner);
  }
  PetscFunctionReturn(0);
}

}  // namespace

namespace {

// -particles_layout list: one particle per centre.
PetscErrorCode ListParticles(MPI_Comm comm, int dim, const std::vector<double> &centers,
                             const std::vector<double> &radii, std::vector<ParticleDesc> &particles)
{
  PetscFunctionBeginUser;
  PetscCheck(centers.size() % dim == 0, comm, PETSC_ERR_USER_INPUT,
             "-particles_centers has %d numbers, not a multiple of %d", (int)centers.size(), dim);
  const size_t n = centers.size() / dim;
  PetscCheck(radii.size() == 1 || radii.size() == n || n == 0, comm, PETSC_ERR_USER_INPUT,
             "-particles_radii has %d values for %d particles (give one, or one per particle)",
             (int)radii.size(), (int)n);
  PetscCheck(n == 0 || !radii.empty(), comm, PETSC_ERR_USER_INPUT,
             "-particles_radii is required with -particles_layout list");
  for (size_t i = 0; i < n; ++i) {
    ParticleDesc p;
    for (int d = 0; d < dim; ++d) p.center[d] = centers[dim * i + d];
    p.radius = radii.size() == 1 ? radii[0] : radii[i];
    particles.push_back(p);
  }
  PetscFunctionReturn(0);
}

// -particles_layout rect (hex: false) or hex: n[0] per row, n[1] rows, n[2] layers (3D).
PetscErrorCode LatticeParticles(MPI_Comm comm, int dim, bool hex, std::array<int, 3> n, double radius, double gap,
                                const std::vector<double> &origin, std::vector<ParticleDesc> &particles)
{
  PetscFunctionBeginUser;
  PetscCheck(n[0] >= 0 && n[1] >= 0, comm, PETSC_ERR_USER_INPUT,
             "-particles_nx and -particles_ny must be non-negative");
  PetscCheck(n[2] >= 1, comm, PETSC_ERR_USER_INPUT, "-particles_nz = %d must be at least 1", n[2]);
  PetscCheck(origin.size() == (size_t)dim, comm, PETSC_ERR_USER_INPUT,
             "-particles_origin needs %d numbers", dim);
  PetscCall(CheckNonNegative(comm, "-particles_gap", gap));
  const double pitch = 2 * radius + gap;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        ParticleDesc p;
        p.radius = radius;
        if (!hex) {
          // Square packing; in 3D its layers stacked straight above each other (simple cubic,
          // packing density π/6 = 0.524, the paper's "about 52%").
          p.center[0] = origin[0] + radius + i * pitch;
          p.center[1] = origin[1] + radius + j * pitch;
          if (dim == 3) p.center[2] = origin[2] + radius + k * pitch;
        } else {
          // Hexagonal: odd rows shifted by half a pitch, rows √3/2 pitch apart.
          p.center[0] = origin[0] + radius + i * pitch + (j % 2 ? 0.5 * pitch : 0.0);
          p.center[1] = origin[1] + radius + j * pitch * std::sqrt(3.0) / 2;
        }
        particles.push_back(p);
      }
  PetscFunctionReturn(0);
}

// -particles_velocity: one for all, or one per particle.
PetscErrorCode SetVelocities(MPI_Comm comm, int dim, const std::vector<double> &velocity,
                             std::vector<ParticleDesc> &particles)
{
  PetscFunctionBeginUser;
  const size_t n = particles.size();
  PetscCheck(velocity.empty() || velocity.size() == (size_t)dim || velocity.size() == dim * n, comm,
             PETSC_ERR_USER_INPUT,
             "-particles_velocity has %d numbers for %d particles (give %d, or %d per particle)",
             (int)velocity.size(), (int)n, dim, dim);
  for (size_t i = 0; i < n && !velocity.empty(); ++i)
    for (int d = 0; d < dim; ++d) {
      const double v = velocity.size() == (size_t)dim ? velocity[d] : velocity[dim * i + d];
      PetscCheck(std::isfinite(v), comm, PETSC_ERR_USER_INPUT, "-particles_velocity: %s is not finite",
                 FormatReal(v).c_str());
      particles[i].velocity[d] = v;
    }
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode Scene::applyShapes(MPI_Comm comm, const ShapeSettings &shapes)
{
  PetscFunctionBeginUser;
  // A random bed has placed its shapes (RandomPacking): only its density and top are left.
  if (!packing.random) PetscCall(shapes.apply(comm, particles));
  if (packing.random) {
    // From the shapes themselves.
    double solid = 0.0;
    const double up[3] = {0.0, dim == 2 ? 1.0 : 0.0, dim == 3 ? 1.0 : 0.0};
    packing.top = packing.lower[dim - 1];
    for (const ParticleDesc &p : particles) {
      solid += ShapeVolume(dim, p);
      packing.top = std::max(packing.top, p.center[dim - 1] + p.reach(up));
    }
    packing.initialDensity = solid / packing.regionVolume;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Scene::readRandomBed(MPI_Comm comm, double radius, bool hasRadius, const ShapeSettings &shapes)
{
  PackingRequest req;
  RadiusDistribution dist;
  PetscBool hasDistribution = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(req.setFromOptions(comm, dim));
  req.shapes = shapes;
  PetscCall(PetscOptionsHasName(nullptr, nullptr, "-particles_radius_distribution", &hasDistribution));
  if (hasRadius) {
    // One size: the simplest bed, and the one a lattice is compared with.
    PetscCheck(!hasDistribution, comm, PETSC_ERR_USER_INPUT,
               "give either -particles_radius (one size) or -particles_radius_distribution, not both");
    PetscCall(CheckPositive(comm, "-particles_radius", radius));
    PetscCall(dist.set(comm, RadiusDistribution::Kind::Uniform, 0.0, 0.0, radius, radius));
  } else PetscCall(dist.setFromOptions(comm));
  PetscCall(RandomPacking(comm, req, dist, particles));
  packing.random = true;
  packing.seed = req.seed;
  packing.lower = req.lower;
  packing.upper = req.upper;
  packing.regionVolume = req.boxVolume();
  PetscFunctionReturn(0);
}

PetscErrorCode Scene::readParticles(MPI_Comm comm)
{
  const char *layouts[] = {"list", "rect", "hex", "random", "file"};
  PetscInt layout = 0, nx = 0, ny = 0, nz = 1;
  PetscReal radius = 0.0, gap = 0.0;
  std::vector<double> centers, radii, origin, velocity;
  PetscBool hasNz = PETSC_FALSE, hasRadius = PETSC_FALSE, hasRadii = PETSC_FALSE, hasLattice = PETSC_FALSE;
  std::vector<std::string> mats, pattern;
  PetscBool hasMats = PETSC_FALSE, hasPattern = PETSC_FALSE, hasCenters = PETSC_FALSE;
  PetscBool hasNy = PETSC_FALSE, hasGap = PETSC_FALSE, hasOrigin = PETSC_FALSE;
  const char *pre = "particles_";
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, pre, "Particle placement", "scene");
  PetscCall(PetscOptionsEList("-layout", "How particles are placed", nullptr, layouts, 5,
                              layouts[layout], &layout, nullptr));
  PetscCall(OptionsRealArray(comm, pre, "-centers",
                             "layout list: particle centres x0,y0,x1,y1,... (x0,y0,z0,... in 3D) (mm)", nullptr, centers,
                             &hasCenters));
  PetscCall(OptionsRealArray(comm, pre, "-radii",
                             "layout list: radius of each particle, or one for all (mm)", nullptr,
                             radii, &hasRadii));
  PetscCall(OptionsInt(PetscOptionsObject, "-nx", "layout rect/hex: particles per row", nullptr, nx, &nx, &hasLattice));
  PetscCall(OptionsInt(PetscOptionsObject, "-ny", "layout rect/hex: number of rows", nullptr, ny, &ny, &hasNy));
  PetscCall(OptionsInt(PetscOptionsObject, "-nz", "layout rect in 3D: number of layers (a simple-cubic lattice)", nullptr, nz, &nz,
                            &hasNz));
  PetscCall(PetscOptionsReal("-radius", "layout rect/hex/random: particle radius (mm)", nullptr, radius,
                             &radius, &hasRadius));
  PetscCall(PetscOptionsReal("-gap", "layout rect/hex: surface gap between neighbours (mm)", nullptr,
                             gap, &gap, &hasGap));
  PetscCall(OptionsRealArray(comm, pre, "-origin",
                             "layout rect/hex: lower-left corner of the lattice's bounding box (mm; 0 by default)",
                             nullptr, origin, &hasOrigin));
  PetscCall(OptionsStringList(comm, pre, "-material",
                              "Material of each particle, or one material for all", nullptr, mats,
                              &hasMats));
  PetscCall(OptionsRealArray(comm, pre, "-velocity",
                             "Initial velocity vx,vy of each particle, or one for all (mm/s; used by "
                             "explicit runs)", nullptr, velocity, nullptr));
  PetscCall(OptionsStringList(comm, pre, "-material_pattern",
                              "Materials assigned cyclically in particle order", nullptr, pattern,
                              &hasPattern));
  PetscOptionsEnd();

  particles.clear();
  packing = PackingInfo();
  ShapeSettings shapes;
  PetscCall(shapes.setFromOptions(comm, dim));
  if (layout != 3)
    PetscCall(CheckNoOptionsOf(comm, layouts[layout], "random",
                               {"fill", "region", "count", "initial_density", "seed", "clearance", "placement_attempts",
                                "radius_distribution", "radius_mean", "radius_std", "radius_min", "radius_max",
                                "radii_file"}));
  if (layout != 4) PetscCall(CheckNoOptionsOf(comm, layouts[layout], "file", {"file", "file_shrink", "type_materials"}));
  PetscCheck(dim == 2 || layout != 2, comm, PETSC_ERR_USER_INPUT,
             "-particles_layout hex places discs in 2D: use -particles_layout rect (simple cubic) or list with "
             "-dimension 3");
  PetscCheck(dim == 3 || !hasNz, comm, PETSC_ERR_USER_INPUT,
             "-particles_nz stacks layers of spheres: it needs -dimension 3");
  if (origin.empty()) origin.assign(dim, 0.0);
  bool fromFile = false;
  if (layout >= 3) {
    PetscCheck(!hasCenters && !hasRadii && !hasLattice && (layout == 3 || !hasRadius), comm, PETSC_ERR_USER_INPUT,
               "-particles_layout %s places its own particles: -particles_%s has no effect", layouts[layout],
               hasCenters ? "centers" : hasRadii ? "radii" : hasLattice ? "nx" : "radius");
    if (layout == 3) PetscCall(readRandomBed(comm, radius, hasRadius, shapes));
    else PetscCall(ReadBedFile(comm, dim, particles, fromFile));
  } else if (layout == 0) {
    const char *lattice = hasRadius ? "radius" : hasLattice ? "nx" : hasNy ? "ny" : hasNz ? "nz" : hasGap ? "gap"
                          : hasOrigin ? "origin" : nullptr;
    PetscCheck(!lattice, comm, PETSC_ERR_USER_INPUT,
               "-particles_layout list places the particles of -particles_centers and -particles_radii: "
               "-particles_%s has no effect (clear a scene's with -particles_%s '')",
               lattice, lattice);
    PetscCall(ListParticles(comm, dim, centers, radii, particles));
  } else {
    PetscCheck(nx * ny == 0 || (radius > 0.0 && std::isfinite(radius)), comm, PETSC_ERR_USER_INPUT,
               "-particles_radius = %s must be positive and finite (required by -particles_layout %s)",
               FormatReal(radius).c_str(), layouts[layout]);
    PetscCall(LatticeParticles(comm, dim, layout == 2, {(int)nx, (int)ny, (int)nz}, radius, gap, origin, particles));
  }
  PetscCall(SetVelocities(comm, dim, velocity, particles));
  PetscCall(applyShapes(comm, shapes));
  PetscCall(assignMaterials(comm, mats, hasMats, pattern, hasPattern, fromFile));
  PetscFunctionReturn(0);
}

PetscErrorCode Scene::assignMaterials(MPI_Comm comm, const std::vector<std::string> &mats, bool hasMats,
                                      const std::vector<std::string> &pattern, bool hasPattern, bool fromFile)
{
  const size_t n = particles.size();
  PetscFunctionBeginUser;
  PetscCheck(!fromFile || !(hasMats || hasPattern), comm, PETSC_ERR_USER_INPUT,
             "the particles' materials come from -particles_file: -particles_%s has no effect",
             hasMats ? "material" : "material_pattern");
  PetscCheck(!(hasMats && hasPattern), comm, PETSC_ERR_USER_INPUT,
             "give either -particles_material or -particles_material_pattern, not both");
  bool byFraction = false;
  PetscCall(ApplyMaterialFractions(comm, dim, particles, byFraction));
  PetscCheck(!byFraction || !(hasMats || hasPattern), comm, PETSC_ERR_USER_INPUT,
             "give either -particles_material_fractions or -particles_%s, not both",
             hasMats ? "material" : "material_pattern");
  PetscCheck(!fromFile || !byFraction, comm, PETSC_ERR_USER_INPUT,
             "the particles' materials come from -particles_file: -particles_material_fractions has no effect");
  if (byFraction || fromFile) {
    // Assigned above, or by the file.
  } else if (hasPattern) {
    PetscCheck(!pattern.empty(), comm, PETSC_ERR_USER_INPUT, "-particles_material_pattern is empty");
    for (size_t i = 0; i < n; ++i) particles[i].material = pattern[i % pattern.size()];
  } else if (n > 0) {
    PetscCheck(hasMats && !mats.empty(), comm, PETSC_ERR_USER_INPUT,
               "-particles_material is required (one material, or one per particle)");
    PetscCheck(mats.size() == 1 || mats.size() == n, comm, PETSC_ERR_USER_INPUT,
               "-particles_material has %d names for %d particles (give one, or one per particle)",
               (int)mats.size(), (int)n);
    for (size_t i = 0; i < n; ++i) particles[i].material = mats.size() == 1 ? mats[0] : mats[i];
  }
  PetscCall(ApplyMixture(comm, particles));
  PetscFunctionReturn(0);
}

PetscErrorCode Scene::checkParticles(MPI_Comm comm) const
{
  PetscFunctionBeginUser;
  PetscCheck(!particles.empty(), comm, PETSC_ERR_USER_INPUT,
             "the scene has no particles (set -particles_layout with -particles_centers, or "
             "-particles_nx/-particles_ny)");
  for (size_t i = 0; i < particles.size(); ++i) {
    PetscCheck(particles[i].radius > 0.0 && std::isfinite(particles[i].radius), comm,
               PETSC_ERR_USER_INPUT, "particle %d: radius %s must be positive and finite", (int)i,
               FormatReal(particles[i].radius).c_str());
    PetscCheck(std::find(materials.begin(), materials.end(), particles[i].material) != materials.end(),
               comm, PETSC_ERR_USER_INPUT,
               "particle %d: material '%s' is not defined (no -mat_%s_model; defined: %s)", (int)i,
               particles[i].material.c_str(), particles[i].material.c_str(),
               Join(materials, ", ").c_str());
  }
  // Touching is allowed, overlapping is not: a relative tolerance absorbs the round-off of the
  // lattice placement.
  for (size_t i = 0; i < particles.size(); ++i)
    for (size_t j = i + 1; j < particles.size(); ++j) {
      if (!ShapesOverlap(dim, particles[i], particles[j])) continue;
      double d2 = 0.0;
      for (int d = 0; d < dim; ++d) {
        const double dx = particles[i].center[d] - particles[j].center[d];
        d2 += dx * dx;
      }
      const std::string d = FormatReal(std::sqrt(d2));
      static const char *kind[] = {"discs", "ellipses", "polygons", "contours"};
      if (!particles[i].round() || !particles[j].round()) {
        const ParticleShape shape = particles[i].round() ? particles[j].shape : particles[i].shape;
        SETERRQ(comm, PETSC_ERR_USER_INPUT, "particles %d and %d overlap (%s, centre distance %s)", (int)i, (int)j,
                kind[(int)shape], d.c_str());
      }
      SETERRQ(comm, PETSC_ERR_USER_INPUT, "particles %d and %d overlap (centre distance %s < sum of radii %s)", (int)i,
              (int)j, d.c_str(), FormatReal(particles[i].radius + particles[j].radius).c_str());
    }
  PetscFunctionReturn(0);
}

PetscErrorCode Scene::checkRigidBodies(MPI_Comm comm) const
{
  PetscFunctionBeginUser;
  PetscCheck(!rigidBodies.empty(), comm, PETSC_ERR_USER_INPUT,
             "the scene has no rigid bodies (-rigid_bodies): nothing loads the particles");
  for (size_t b = 0; b < rigidBodies.size(); ++b)
    PetscCheck(std::find(rigidBodies.begin(), rigidBodies.begin() + b, rigidBodies[b]) == rigidBodies.begin() + b,
               comm, PETSC_ERR_USER_INPUT, "-rigid_bodies names '%s' twice", rigidBodies[b].c_str());
  PetscFunctionReturn(0);
}

double Scene::smallestRadius() const
{
  double rmin = 0.0;
  for (const auto &p : particles) rmin = rmin == 0.0 ? p.radius : std::min(rmin, p.radius);
  return rmin;
}

PetscErrorCode Scene::setFromOptions(MPI_Comm comm)
{
  PetscInt dimension = dim;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "", "Scene", "scene");
  PetscCall(OptionsInt(PetscOptionsObject, "-dimension", "Space dimension: 2 (discs, plane strain) or 3 (spheres)", nullptr,
                            dimension, &dimension, nullptr));
  PetscCall(OptionsStringList(comm, "", "-rigid_bodies", "Names of the rigid bodies", nullptr, rigidBodies,
                              nullptr));
  PetscOptionsEnd();
  PetscCheck(dimension == 2 || dimension == 3, comm, PETSC_ERR_USER_INPUT, "-dimension = %d must be 2 or 3",
             (int)dimension);
  dim = (int)dimension;
  PetscCall(DefinedMaterials(materials));
  PetscCall(readParticles(comm));
  PetscCall(symmetry.setFromOptions(comm, dim));
  PetscCall(symmetry.cutParticles(comm, particles));
  // The particles first: a scene without them lacks more than its rigid bodies.
  PetscCall(checkParticles(comm));
  PetscCall(checkRigidBodies(comm));
  PetscFunctionReturn(0);
}

}  // namespace compax
