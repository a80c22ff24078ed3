#include "solver/scene/RandomPacking.hh"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>

#include "solver/scene/Deposition.hh"
#include "utils/Format.hh"
#include "utils/Options.hh"

namespace compax {

namespace {

// The particles placed so far, hashed by grid cell.
class CellGrid {
 public:
  CellGrid(int dim, const std::array<double, 3> &lower, double cell) : dim_(dim), lower_(lower), cell_(cell) {}

  void insert(int id, const std::array<double, 3> &c) { cells_[key(c, {0, 0, 0})].push_back(id); }

  // Calls f(id) for every particle in the cells around c (the largest particle's diameter away at
  // most: enough, since a cell is as wide as that diameter plus the clearance).
  template <class F>
  bool none(const std::array<double, 3> &c, F &&overlaps) const
  {
    const int nz = dim_ == 3 ? 1 : 0;
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -nz; k <= nz; ++k) {
          auto it = cells_.find(key(c, {i, j, k}));
          if (it == cells_.end()) continue;
          for (int id : it->second)
            if (overlaps(id)) return false;
        }
    return true;
  }

 private:
  long long key(const std::array<double, 3> &c, const std::array<int, 3> &shift) const
  {
    long long k = 0;
    for (int d = 0; d < 3; ++d) {
      const long long i = d < dim_ ? (long long)std::floor((c[d] - lower_[d]) / cell_) + shift[d] : 0;
      k = k * 2097152 + (i + 1048576);  // 21 bits per axis: a million cells each way
    }
    return k;
  }

  int dim_;
  std::array<double, 3> lower_;
  double cell_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

// One drawn particle: its size and shape.
struct Drawn {
  double radius;
  ParticleShape shape;
};

// The particles of the bed, in drawing order: each radius, then (a palette with fractions) its
// shape from the shapes' own stream.
std::vector<Drawn> DrawParticles(const PackingRequest &req, const RadiusDistribution &dist, SplitMix64 &rng)
{
  SplitMix64 pick(req.shapes.shapeSeed);
  const auto next = [&]() {
    const double r = dist.sample(rng);
    return Drawn{r, req.shapes.fractions.empty() ? req.shapes.kinds[0] : req.shapes.draw(pick)};
  };
  std::vector<Drawn> drawn;
  if (req.count > 0) {
    for (int i = 0; i < req.count; ++i) drawn.push_back(next());
    return drawn;
  }
  // The volume of a drawn particle: its shape's (an ellipse's πab).
  const auto volume = [&](const Drawn &d) {
    ParticleDesc shape;
    shape.radius = d.radius;
    req.shapes.shapeParticle(shape, d.shape);
    return ShapeVolume(req.dim, shape);
  };
  const double target = req.density * req.boxVolume();
  double solid = 0.0;
  while (solid < target) {
    drawn.push_back(next());
    solid += volume(drawn.back());
  }
  // The last draw crossed the target: keep it only if that is closer.
  if (drawn.size() > 1 && solid - target > target - (solid - volume(drawn.back()))) drawn.pop_back();
  return drawn;
}

}  // namespace

double PackingRequest::boxVolume() const
{
  double v = 1.0;
  for (int d = 0; d < dim; ++d) v *= upper[d] - lower[d];
  return v;
}

PetscErrorCode PackingRequest::setFromOptions(MPI_Comm comm, int dimension)
{
  std::vector<double> region;
  PetscInt n = 0, s = 1, tries = attempts;
  PetscReal phi = 0.0, c = 0.0;
  PetscBool hasRegion = PETSC_FALSE, hasCount = PETSC_FALSE, hasDensity = PETSC_FALSE;
  const char *pre = "particles_";
  PetscFunctionBeginUser;
  dim = dimension;
  const char *fills[] = {"rsa", "deposition"};
  PetscInt f = 0;
  PetscOptionsBegin(comm, pre, "Random bed: region, size and seed", "scene");
  PetscCall(PetscOptionsEList("-fill",
                              "layout random: rsa (random sequential addition: a loose fill) or deposition "
                              "(dropped and rolled to rest on the region's floor: a poured bed; 2D)",
                              nullptr, fills, 2, fills[f], &f, nullptr));
  PetscCall(OptionsRealArray(comm, pre, "-region",
                             "layout random: the box filled, lower corner then upper corner: x0,y0,x1,y1 "
                             "(x0,y0,z0,x1,y1,z1 in 3D) (mm)",
                             nullptr, region, &hasRegion));
  PetscCall(OptionsInt(PetscOptionsObject, "-count", "layout random: number of particles (or -particles_initial_density)",
                            nullptr, n, &n, &hasCount));
  PetscCall(PetscOptionsReal("-initial_density",
                             "layout random: solid fraction of the region to fill (or -particles_count)", nullptr,
                             phi, &phi, &hasDensity));
  PetscCall(OptionsInt(PetscOptionsObject, "-seed", "layout random: seed of the bed (splitmix64; the same seed, the same bed)",
                            nullptr, s, &s, nullptr));
  PetscCall(PetscOptionsReal("-clearance",
                             "layout random: smallest surface gap between particles, and to the region's "
                             "sides (mm)",
                             nullptr, c, &c, nullptr));
  PetscCall(OptionsInt(PetscOptionsObject, "-placement_attempts", "layout random: random centres tried per particle", nullptr,
                            tries, &tries, nullptr));
  PetscOptionsEnd();
  PetscCheck(hasRegion, comm, PETSC_ERR_USER_INPUT,
             "-particles_layout random needs -particles_region (the box to fill: %s)",
             dim == 2 ? "x0,y0,x1,y1" : "x0,y0,z0,x1,y1,z1");
  PetscCheck(region.size() == (size_t)(2 * dim), comm, PETSC_ERR_USER_INPUT,
             "-particles_region has %d numbers: give %d (lower corner, then upper corner)", (int)region.size(),
             2 * dim);
  for (int d = 0; d < dim; ++d) {
    lower[d] = region[d];
    upper[d] = region[dim + d];
    PetscCheck(upper[d] > lower[d], comm, PETSC_ERR_USER_INPUT,
               "-particles_region %s: the upper corner must lie above the lower one on every axis",
               FormatReals(region).c_str());
  }
  PetscCheck(hasCount != hasDensity, comm, PETSC_ERR_USER_INPUT,
             "-particles_layout random needs one of -particles_count and -particles_initial_density%s",
             hasCount ? ", not both" : "");
  PetscCheck(!hasCount || n > 0, comm, PETSC_ERR_USER_INPUT, "-particles_count = %d must be positive", (int)n);
  PetscCheck(!hasDensity || (phi > 0.0 && phi < 1.0), comm, PETSC_ERR_USER_INPUT,
             "-particles_initial_density = %s must lie between 0 and 1", FormatReal(phi).c_str());
  PetscCheck(s >= 0, comm, PETSC_ERR_USER_INPUT, "-particles_seed = %d must not be negative", (int)s);
  PetscCall(CheckNonNegative(comm, "-particles_clearance", c));
  PetscCheck(tries > 0, comm, PETSC_ERR_USER_INPUT, "-particles_placement_attempts = %d must be positive",
             (int)tries);
  PetscCheck(f == 0 || dim == 2, comm, PETSC_ERR_USER_INPUT,
             "-particles_fill deposition places discs (2D): use -particles_fill rsa with -dimension 3");
  fill = (Fill)f;
  count = hasCount ? (int)n : 0;
  density = hasDensity ? phi : 0.0;
  seed = (std::uint64_t)s;
  clearance = c;
  attempts = (int)tries;
  PetscFunctionReturn(0);
}

PetscErrorCode RandomPacking(MPI_Comm comm, const PackingRequest &req, const RadiusDistribution &dist,
                             std::vector<ParticleDesc> &particles)
{
  PetscFunctionBeginUser;
  PetscCheck(req.shapes.kinds.size() == 1 || !req.shapes.fractions.empty(), comm, PETSC_ERR_USER_INPUT,
             "-particles_layout random: several -particles_shape need -particles_shape_fractions");
  static const char *plural[] = {"discs", "ellipses", "polygons", "contours"};
  PetscCheck(req.fill != PackingRequest::Fill::Deposition || req.shapes.round(), comm, PETSC_ERR_USER_INPUT,
             "-particles_fill deposition places discs: %s need -particles_fill rsa",
             plural[(int)(req.shapes.kinds[0] == ParticleShape::Round ? req.shapes.kinds.back() : req.shapes.kinds[0])]);
  // A contour's clearance and overlap tests compare sampled outlines point by point: too slow for
  // the many tries of a random fill.
  PetscCheck(!req.shapes.uses(ParticleShape::Contour), comm, PETSC_ERR_USER_INPUT,
             "-particles_layout random places discs, ellipses and polygons: contours need -particles_layout list, "
             "rect, hex or file");
  PetscCheck(req.shapes.orientations.size() <= 1, comm, PETSC_ERR_USER_INPUT,
             "-particles_layout random: give one -particles_orientation for all, or -particles_orientation_random");
  SplitMix64 rng(req.seed);
  std::vector<Drawn> drawn = DrawParticles(req, dist, rng);
  const double c = req.clearance;
  double largest = 0.0, smallestPolygon = INFINITY;
  for (const Drawn &d : drawn) {
    largest = std::max(largest, d.radius);
    if (d.shape == ParticleShape::Polygon) smallestPolygon = std::min(smallestPolygon, d.radius);
  }
  for (int d = 0; d < req.dim; ++d)
    PetscCheck(2 * (largest + c) <= req.upper[d] - req.lower[d], comm, PETSC_ERR_USER_INPUT,
               "-particles_region is %s mm wide along axis %d: the largest particle (radius %s) and its clearance "
               "do not fit",
               FormatReal(req.upper[d] - req.lower[d]).c_str(), d, FormatReal(largest).c_str());
  PetscCheck(smallestPolygon > req.shapes.corner, comm, PETSC_ERR_USER_INPUT,
             "-particles_layout random: a drawn radius %s does not exceed -particles_corner_radius %s (raise "
             "-particles_radius_min)",
             FormatReal(smallestPolygon).c_str(), FormatReal(req.shapes.corner).c_str());
  if (req.fill == PackingRequest::Fill::Deposition) {
    std::vector<double> radii;
    for (const Drawn &d : drawn) radii.push_back(d.radius);
    PetscCall(DepositDiscs(comm, req.lower, req.upper, c, radii, rng, particles));
    PetscFunctionReturn(0);
  }
  // Largest first; equal radii keep their drawing order.
  std::stable_sort(drawn.begin(), drawn.end(), [](const Drawn &a, const Drawn &b) { return a.radius > b.radius; });
  CellGrid grid(req.dim, req.lower, 2 * drawn.front().radius + c);
  SplitMix64 turn(req.shapes.seed);  // the shapes' orientations, a stream of their own
  particles.assign(drawn.size(), ParticleDesc());
  double solid = 0.0;
  for (size_t i = 0; i < drawn.size(); ++i) {
    ParticleDesc &p = particles[i];
    const ParticleShape shape = drawn[i].shape;
    p.radius = drawn[i].radius;
    req.shapes.shapeParticle(p, shape);
    if (shape != ParticleShape::Round && !req.shapes.orientations.empty()) p.orientation = req.shapes.orientations[0];
    const auto apart = [&](int j) {
      if (!p.round() || !particles[j].round()) return ShapesCloserThan(req.dim, p, particles[j], c);
      double d2 = 0.0;
      for (int d = 0; d < req.dim; ++d) d2 += std::pow(p.center[d] - particles[j].center[d], 2);
      const double reach = p.radius + particles[j].radius + c;
      return d2 < reach * reach;
    };
    bool placed = false;
    for (int a = 0; a < req.attempts && !placed; ++a) {
      if (req.shapes.randomOrientation && shape != ParticleShape::Round)
        p.orientation = req.shapes.orientationPeriod(shape) * turn.uniform();
      for (int d = 0; d < req.dim; ++d) {
        // The reach towards each side: an odd polygon reaches further one way than the other.
        const double up[3] = {d == 0 ? 1.0 : 0.0, d == 1 ? 1.0 : 0.0, d == 2 ? 1.0 : 0.0};
        const double down[3] = {-up[0], -up[1], -up[2]};
        const double lo = p.reach(down) + c, hi = p.reach(up) + c, width = req.upper[d] - req.lower[d];
        p.center[d] = req.lower[d] + lo + (lo == hi ? width - 2 * lo : width - lo - hi) * rng.uniform();
      }
      placed = grid.none(p.center, apart);
    }
    PetscCheck(placed, comm, PETSC_ERR_USER_INPUT,
               "-particles_layout random: particle %d of %d (radius %s) found no place in %d attempts at density "
               "%s (random sequential addition jams near 0.55 in 2D and 0.38 in 3D): ask for a lower "
               "-particles_initial_density or -particles_count, or a larger -particles_region",
               (int)i + 1, (int)drawn.size(), FormatReal(p.radius).c_str(), req.attempts,
               FormatReal(solid / req.boxVolume()).c_str());
    grid.insert((int)i, p.center);
    solid += ShapeVolume(req.dim, p);
  }
  PetscFunctionReturn(0);
}

}  // namespace compax
