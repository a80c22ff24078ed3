#include "solver/scene/ParticleShapes.hh"

#include <cmath>
#include <utility>

#include "utils/Format.hh"
#include "utils/Options.hh"
#include "utils/SplitMix64.hh"

namespace compax {

double ParticleDesc::reach(const double *n) const
{
  if (!ellipse()) return radius;
  const double c = std::cos(orientation), s = std::sin(orientation), b = radius / aspect;
  const double n1 = n[0] * c + n[1] * s, n2 = -n[0] * s + n[1] * c;
  return std::sqrt(radius * radius * n1 * n1 + b * b * n2 * n2);
}

void ParticleDesc::place(int dim, const double *X, double *x) const
{
  if (dim == 2 && orientation != 0.0) {
    const double c = std::cos(orientation), s = std::sin(orientation);
    x[0] = center[0] + c * X[0] - s * X[1];
    x[1] = center[1] + s * X[0] + c * X[1];
    return;
  }
  for (int d = 0; d < dim; ++d) x[d] = X[d] + center[d];
}

bool ParticleDesc::contains(int dim, const double *x) const
{
  double r2 = 0.0;
  if (!ellipse()) {
    for (int d = 0; d < dim; ++d) r2 += (x[d] - center[d]) * (x[d] - center[d]);
    return r2 < radius * radius;
  }
  const double c = std::cos(orientation), s = std::sin(orientation), b = radius / aspect;
  const double dx = x[0] - center[0], dy = x[1] - center[1];
  const double u = (c * dx + s * dy) / radius, v = (-s * dx + c * dy) / b;
  return u * u + v * v < 1.0;
}

PetscErrorCode ShapeSettings::setFromOptions(MPI_Comm comm, int dim)
{
  const char *shapes[] = {"disc", "ellipse"};
  PetscInt shape = 0, s = 1;
  PetscReal a = 1.0;
  PetscBool hasShape = PETSC_FALSE, hasAspect = PETSC_FALSE, hasOrientation = PETSC_FALSE, random = PETSC_FALSE;
  PetscBool hasRandom = PETSC_FALSE, hasSeed = PETSC_FALSE;
  std::vector<double> degrees;
  const char *pre = "particles_";
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, pre, "Particle shapes", "scene");
  PetscCall(PetscOptionsEList("-shape", "2D particle shape: disc, or ellipse of semi-major axis -particles_radius(i)",
                              nullptr, shapes, 2, shapes[shape], &shape, &hasShape));
  PetscCall(PetscOptionsReal("-aspect", "shape ellipse: semi-major over semi-minor axis (>= 1)", nullptr, a, &a,
                             &hasAspect));
  PetscCall(OptionsRealArray(comm, pre, "-orientation",
                             "shape ellipse: angle of each major axis from +x, or one for all (degrees)", nullptr,
                             degrees, &hasOrientation));
  PetscCall(PetscOptionsBool("-orientation_random", "shape ellipse: orientations uniform in [0, 180) degrees",
                             nullptr, random, &random, &hasRandom));
  PetscCall(PetscOptionsInt("-orientation_seed", "Seed of -particles_orientation_random", nullptr, s, &s, &hasSeed));
  PetscOptionsEnd();
  PetscCheck(dim == 2 || !hasShape, comm, PETSC_ERR_USER_INPUT,
             "-particles_shape sets 2D shapes: 3D particles are spheres");
  const char *extra = hasAspect ? "aspect" : hasOrientation ? "orientation" : hasRandom ? "orientation_random" : "orientation_seed";
  PetscCheck(shape == 1 || !(hasAspect || hasOrientation || hasRandom || hasSeed), comm, PETSC_ERR_USER_INPUT,
             "-particles_%s has no effect without -particles_shape ellipse", extra);
  ellipse = shape == 1;
  if (!ellipse) PetscFunctionReturn(0);
  PetscCheck(hasAspect, comm, PETSC_ERR_USER_INPUT, "-particles_shape ellipse needs -particles_aspect");
  PetscCheck(std::isfinite(a) && a >= 1.0, comm, PETSC_ERR_USER_INPUT,
             "-particles_aspect = %s must be at least 1 (semi-major over semi-minor axis)", FormatReal(a).c_str());
  PetscCheck(!(random && hasOrientation), comm, PETSC_ERR_USER_INPUT,
             "give either -particles_orientation or -particles_orientation_random, not both");
  PetscCheck(random || !hasSeed, comm, PETSC_ERR_USER_INPUT,
             "-particles_orientation_seed has no effect without -particles_orientation_random");
  PetscCheck(s >= 0, comm, PETSC_ERR_USER_INPUT, "-particles_orientation_seed = %d must not be negative", (int)s);
  aspect = a;
  randomOrientation = random;
  seed = (std::uint64_t)s;
  orientations.clear();
  for (double d : degrees) orientations.push_back(d * M_PI / 180.0);
  PetscFunctionReturn(0);
}

PetscErrorCode ShapeSettings::apply(MPI_Comm comm, std::vector<ParticleDesc> &particles) const
{
  PetscFunctionBeginUser;
  if (!ellipse) PetscFunctionReturn(0);
  const size_t n = particles.size();
  PetscCheck(orientations.size() <= 1 || orientations.size() == n, comm, PETSC_ERR_USER_INPUT,
             "-particles_orientation has %d values for %d particles (give one, or one per particle)",
             (int)orientations.size(), (int)n);
  SplitMix64 rng(seed);
  for (size_t i = 0; i < n; ++i) {
    particles[i].aspect = aspect;
    if (randomOrientation) particles[i].orientation = M_PI * rng.uniform();
    else if (!orientations.empty()) particles[i].orientation = orientations.size() == 1 ? orientations[0] : orientations[i];
  }
  PetscFunctionReturn(0);
}

double ShapeVolume(int dim, const ParticleDesc &p)
{
  const double r = p.radius;
  return dim == 2 ? M_PI * r * r / p.aspect : 4.0 / 3.0 * M_PI * r * r * r;
}

bool ShapesOverlap(int dim, const ParticleDesc &a, const ParticleDesc &b)
{
  double d2 = 0.0;
  for (int d = 0; d < dim; ++d) d2 += (a.center[d] - b.center[d]) * (a.center[d] - b.center[d]);
  const double rsum = a.radius + b.radius;
  if (std::sqrt(d2) >= rsum * (1.0 - 1e-9)) return false;
  if (!a.ellipse() && !b.ellipse()) return true;
  // A boundary point of one, pulled in by 1e-9 of its size, inside the other.
  for (const auto &[p, q] : {std::pair(&a, &b), std::pair(&b, &a)})
    for (int k = 0; k < 720; ++k) {
      const double t = 2 * M_PI * k / 720, s = 1.0 - 1e-9;
      const double X[2] = {s * p->radius * std::cos(t), s * p->radius / p->aspect * std::sin(t)};
      double x[2];
      p->place(2, X, x);
      if (q->contains(2, x)) return true;
    }
  return false;
}

bool ShapesCloserThan(int dim, const ParticleDesc &a, const ParticleDesc &b, double c)
{
  if (c == 0.0) return ShapesOverlap(dim, a, b);
  ParticleDesc ga = a, gb = b;
  for (ParticleDesc *g : {&ga, &gb}) {
    const double semiMinor = g->radius / g->aspect;
    g->radius += 0.5 * c;
    g->aspect = g->radius / (semiMinor + 0.5 * c);
  }
  return ShapesOverlap(dim, ga, gb);
}

}  // namespace compax
