#include "solver/scene/ParticleShapes.hh"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "meshing/ClosedSpline.hh"
#include "utils/Format.hh"
#include "utils/Options.hh"

namespace compax {

namespace {

const std::string kShapeNames[] = {"disc", "ellipse", "polygon", "contour"};

// Refuses each option given for a shape other than its own.
PetscErrorCode CheckShapeOptions(MPI_Comm comm, const ShapeSettings &s, bool aspect, bool sides, bool corner,
                                 bool contour, bool orientation, bool random, bool seed)
{
  PetscFunctionBeginUser;
  const bool ellipse = s.uses(ParticleShape::Ellipse), polygon = s.uses(ParticleShape::Polygon);
  const bool other = !s.round();
  const struct {
    bool given;
    const char *name;
    bool fits;
    const char *needs;
  } rules[] = {{aspect, "aspect", ellipse, "ellipse"},
               {sides, "sides", polygon, "polygon"},
               {corner, "corner_radius", polygon, "polygon"},
               {contour, "contour_file", s.uses(ParticleShape::Contour), "contour"},
               {orientation, "orientation", other, "ellipse, polygon or contour"},
               {random, "orientation_random", other, "ellipse, polygon or contour"},
               {seed, "orientation_seed", other, "ellipse, polygon or contour"}};
  for (const auto &r : rules)
    PetscCheck(!r.given || r.fits, comm, PETSC_ERR_USER_INPUT, "-particles_%s has no effect without -particles_shape %s",
               r.name, r.needs);
  PetscFunctionReturn(0);
}

PetscErrorCode ParseShapes(MPI_Comm comm, const std::vector<std::string> &names, std::vector<ParticleShape> &kinds)
{
  PetscFunctionBeginUser;
  kinds.clear();
  for (const std::string &name : names) {
    const auto it = std::find(std::begin(kShapeNames), std::end(kShapeNames), name);
    PetscCheck(it != std::end(kShapeNames), comm, PETSC_ERR_USER_INPUT,
               "-particles_shape: unknown shape '%s' (disc, ellipse, polygon or contour)", name.c_str());
    kinds.push_back(static_cast<ParticleShape>(it - std::begin(kShapeNames)));
  }
  PetscCheck(!kinds.empty(), comm, PETSC_ERR_USER_INPUT, "-particles_shape is empty");
  PetscFunctionReturn(0);
}

PetscErrorCode ReadContour(MPI_Comm comm, const std::string &path, std::shared_ptr<const ClosedSpline> &contour)
{
  std::vector<ClosedSpline::Point> points;
  std::string error;
  PetscFunctionBeginUser;
  PetscCheck(ReadContourFile(path, points, error), comm, PETSC_ERR_USER_INPUT, "-particles_contour_file %s",
             error.c_str());
  const ClosedSpline spline(points);
  error = spline.invalid();
  PetscCheck(error.empty(), comm, PETSC_ERR_USER_INPUT, "-particles_contour_file %s: %s", path.c_str(), error.c_str());
  contour = std::make_shared<const ClosedSpline>(spline.unitOutline());
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode ShapeSettings::setFromOptions(MPI_Comm comm, int dim)
{
  PetscInt s = 1, n = 0;
  std::vector<std::string> names;
  PetscReal a = 1.0, r = 0.0;
  char file[PETSC_MAX_PATH_LEN] = "";
  PetscBool hasShape = PETSC_FALSE, hasAspect = PETSC_FALSE, hasOrientation = PETSC_FALSE, random = PETSC_FALSE;
  PetscBool hasRandom = PETSC_FALSE, hasSeed = PETSC_FALSE, hasSides = PETSC_FALSE, hasCorner = PETSC_FALSE;
  PetscBool hasFile = PETSC_FALSE;
  std::vector<double> degrees;
  const char *pre = "particles_";
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, pre, "Particle shapes", "scene");
  PetscCall(OptionsStringList(comm, pre, "-shape",
                              "2D particle shape, one for all or one per particle: disc, ellipse, polygon (rounded "
                              "regular) or contour (spline through a file's points), of circumscribing radius "
                              "-particles_radius(i)",
                              nullptr, names, &hasShape));
  PetscCall(PetscOptionsReal("-aspect", "shape ellipse: semi-major over semi-minor axis (>= 1)", nullptr, a, &a,
                             &hasAspect));
  PetscCall(OptionsInt(PetscOptionsObject, "-sides", "shape polygon: number of sides (>= 3)", nullptr, n, &n, &hasSides));
  PetscCall(PetscOptionsReal("-corner_radius", "shape polygon: radius of the rounded corners (mm), below each radius",
                             nullptr, r, &r, &hasCorner));
  PetscCall(PetscOptionsString("-contour_file",
                               "shape contour: file of the contour's points x,y, one per line (centred on its area "
                               "centroid, scaled to the particle's radius)",
                               nullptr, file, file, sizeof(file), &hasFile));
  PetscCall(OptionsRealArray(comm, pre, "-orientation",
                             "non-disc shapes: angle of each shape's axis from +x, or one for all (degrees)", nullptr,
                             degrees, &hasOrientation));
  PetscCall(PetscOptionsBool("-orientation_random",
                             "non-disc shapes: orientations uniform over the shape's period (ellipse 180 degrees, "
                             "n-gon 360/n, contour 360)",
                             nullptr, random, &random, &hasRandom));
  PetscCall(OptionsInt(PetscOptionsObject, "-orientation_seed", "Seed of -particles_orientation_random", nullptr, s, &s, &hasSeed));
  PetscOptionsEnd();
  PetscCheck(dim == 2 || !hasShape, comm, PETSC_ERR_USER_INPUT,
             "-particles_shape sets 2D shapes: 3D particles are spheres");
  kinds.assign(1, ParticleShape::Round);
  if (hasShape) PetscCall(ParseShapes(comm, names, kinds));
  PetscCall(readFractions(comm));
  PetscCall(CheckShapeOptions(comm, *this, hasAspect, hasSides, hasCorner, hasFile, hasOrientation, hasRandom,
                              hasSeed));
  if (round()) PetscFunctionReturn(0);
  if (uses(ParticleShape::Ellipse)) {
    PetscCheck(hasAspect, comm, PETSC_ERR_USER_INPUT, "-particles_shape ellipse needs -particles_aspect");
    PetscCheck(std::isfinite(a) && a >= 1.0, comm, PETSC_ERR_USER_INPUT,
               "-particles_aspect = %s must be at least 1 (semi-major over semi-minor axis)", FormatReal(a).c_str());
    aspect = a;
  }
  if (uses(ParticleShape::Polygon)) {
    PetscCheck(hasSides && hasCorner, comm, PETSC_ERR_USER_INPUT,
               "-particles_shape polygon needs -particles_sides and -particles_corner_radius");
    PetscCheck(n >= 3, comm, PETSC_ERR_USER_INPUT, "-particles_sides = %d must be at least 3", (int)n);
    PetscCheck(std::isfinite(r) && r > 0, comm, PETSC_ERR_USER_INPUT,
               "-particles_corner_radius = %s must be positive (sharp corners have no contact normal: give a small "
               "radius)",
               FormatReal(r).c_str());
    sides = (int)n;
    corner = r;
  }
  if (uses(ParticleShape::Contour)) {
    PetscCheck(hasFile, comm, PETSC_ERR_USER_INPUT, "-particles_shape contour needs -particles_contour_file");
    PetscCall(ReadContour(comm, file, contour));
  }
  PetscCheck(!(random && hasOrientation), comm, PETSC_ERR_USER_INPUT,
             "give either -particles_orientation or -particles_orientation_random, not both");
  PetscCheck(random || !hasSeed, comm, PETSC_ERR_USER_INPUT,
             "-particles_orientation_seed has no effect without -particles_orientation_random");
  PetscCheck(s >= 0, comm, PETSC_ERR_USER_INPUT, "-particles_orientation_seed = %d must not be negative", (int)s);
  randomOrientation = random;
  seed = (std::uint64_t)s;
  orientations.clear();
  for (double d : degrees) orientations.push_back(d * M_PI / 180.0);
  PetscFunctionReturn(0);
}

PetscErrorCode ShapeSettings::readFractions(MPI_Comm comm)
{
  PetscInt s = 1;
  PetscBool has = PETSC_FALSE, hasSeed = PETSC_FALSE;
  const char *pre = "particles_";
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, pre, "Particle shape mixtures", "scene");
  PetscCall(OptionsRealArray(comm, pre, "-shape_fractions",
                             "Number fraction of each -particles_shape (they add up to 1): each particle's shape "
                             "drawn at random",
                             nullptr, fractions, &has));
  PetscCall(OptionsInt(PetscOptionsObject, "-shape_seed", "Seed of the draws of -particles_shape_fractions", nullptr, s, &s, &hasSeed));
  PetscOptionsEnd();
  PetscCheck(has || !hasSeed, comm, PETSC_ERR_USER_INPUT,
             "-particles_shape_seed has no effect without -particles_shape_fractions");
  if (!has) PetscFunctionReturn(0);
  PetscCheck(fractions.size() == kinds.size() && kinds.size() > 1, comm, PETSC_ERR_USER_INPUT,
             "-particles_shape_fractions has %d values for %d shapes (give one per -particles_shape, at least two)",
             (int)fractions.size(), (int)kinds.size());
  double sum = 0.0;
  for (double f : fractions) {
    PetscCheck(f >= 0.0, comm, PETSC_ERR_USER_INPUT, "-particles_shape_fractions: %s must not be negative",
               FormatReal(f).c_str());
    sum += f;
  }
  PetscCheck(std::abs(sum - 1.0) <= 1e-9, comm, PETSC_ERR_USER_INPUT,
             "-particles_shape_fractions add up to %s, not 1", FormatReal(sum).c_str());
  PetscCheck(s >= 0, comm, PETSC_ERR_USER_INPUT, "-particles_shape_seed = %d must not be negative", (int)s);
  shapeSeed = (std::uint64_t)s;
  PetscFunctionReturn(0);
}

ParticleShape ShapeSettings::draw(SplitMix64 &rng) const
{
  const double u = rng.uniform();
  double c = 0.0;
  for (size_t k = 0; k + 1 < kinds.size(); ++k)
    if (u < (c += fractions[k])) return kinds[k];
  return kinds.back();
}

bool ShapeSettings::uses(ParticleShape s) const
{
  return std::find(kinds.begin(), kinds.end(), s) != kinds.end();
}

double ShapeSettings::orientationPeriod(ParticleShape shape) const
{
  if (shape == ParticleShape::Ellipse) return M_PI;
  if (shape == ParticleShape::Polygon) return 2.0 * M_PI / sides;
  return 2.0 * M_PI;
}

void ShapeSettings::shapeParticle(ParticleDesc &p, ParticleShape shape) const
{
  if (shape == ParticleShape::Ellipse) {
    p.aspect = aspect;
    if (aspect != 1.0) p.shape = ParticleShape::Ellipse;
  } else if (shape == ParticleShape::Polygon) {
    p.shape = shape, p.sides = sides, p.corner = corner;
  } else if (shape == ParticleShape::Contour) {
    p.shape = shape, p.contour = contour;
  }
}

PetscErrorCode ShapeSettings::apply(MPI_Comm comm, std::vector<ParticleDesc> &particles) const
{
  PetscFunctionBeginUser;
  if (round()) PetscFunctionReturn(0);
  const size_t n = particles.size();
  PetscCheck(kinds.size() == 1 || kinds.size() == n || !fractions.empty(), comm, PETSC_ERR_USER_INPUT,
             "-particles_shape has %d values for %d particles (give one, or one per particle)", (int)kinds.size(),
             (int)n);
  PetscCheck(orientations.size() <= 1 || orientations.size() == n, comm, PETSC_ERR_USER_INPUT,
             "-particles_orientation has %d values for %d particles (give one, or one per particle)",
             (int)orientations.size(), (int)n);
  SplitMix64 rng(seed), pick(shapeSeed);
  for (size_t i = 0; i < n; ++i) {
    const ParticleShape k = fractions.empty() ? kind(i) : draw(pick);
    PetscCheck(k != ParticleShape::Polygon || particles[i].radius > corner, comm, PETSC_ERR_USER_INPUT,
               "particle %d: radius %s must exceed -particles_corner_radius %s", (int)i,
               FormatReal(particles[i].radius).c_str(), FormatReal(corner).c_str());
    shapeParticle(particles[i], k);
    if (k == ParticleShape::Round) continue;
    if (randomOrientation) particles[i].orientation = orientationPeriod(k) * rng.uniform();
    else if (!orientations.empty()) particles[i].orientation = orientations.size() == 1 ? orientations[0] : orientations[i];
  }
  PetscFunctionReturn(0);
}

}  // namespace compax
