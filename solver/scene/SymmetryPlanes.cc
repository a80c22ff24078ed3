#include "solver/scene/SymmetryPlanes.hh"

#include <cmath>
#include <cstdlib>

#include "solver/scene/Scene.hh"
#include "utils/Format.hh"
#include "utils/Options.hh"

namespace compax {

namespace {
const char kAxes[] = "xyz";
}  // namespace

std::string SymmetryPlane::text() const { return std::string(1, kAxes[axis]) + " = " + FormatReal(offset); }

PetscErrorCode SymmetryPlanes::setFromOptions(MPI_Comm comm, int dim)
{
  std::vector<std::string> items;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "", "Symmetry planes", "scene");
  PetscCall(OptionsStringList(comm, "", "-symmetry_planes",
                              "Planes of mirror symmetry bounding a reduced model, as x=c,y=c (z=c in 3D): the "
                              "model is the part on their positive side; discs and spheres they cut through "
                              "the centre are meshed as that part and held normal to the plane; history.csv "
                              "reports the full model",
                              nullptr, items, nullptr));
  PetscOptionsEnd();
  planes_.clear();
  for (const std::string &item : items) {
    const size_t eq = item.find('=');
    const std::string name = eq == std::string::npos ? item : item.substr(0, eq);
    const std::string value = eq == std::string::npos ? std::string() : item.substr(eq + 1);
    const char *end = nullptr;
    const double c = value.empty() ? NAN : std::strtod(value.c_str(), const_cast<char **>(&end));
    const bool axisOk = name == "x" || name == "y" || (name == "z" && dim == 3);
    PetscCheck(axisOk && !value.empty() && end && *end == '\0' && std::isfinite(c), comm, PETSC_ERR_USER_INPUT,
               "-symmetry_planes: '%s' is not a plane: give x=c, y=c%s with c a finite number", item.c_str(),
               dim == 3 ? " or z=c" : " (z=c in 3D only)");
    SymmetryPlane p;
    p.axis = name[0] - 'x';
    p.offset = c;
    for (const SymmetryPlane &q : planes_)
      PetscCheck(q.axis != p.axis, comm, PETSC_ERR_USER_INPUT, "-symmetry_planes: two planes normal to %c (%s and %s)",
                 kAxes[p.axis], q.text().c_str(), p.text().c_str());
    planes_.push_back(p);
  }
  PetscFunctionReturn(0);
}

PetscErrorCode SymmetryPlanes::cutParticles(MPI_Comm comm, std::vector<ParticleDesc> &particles) const
{
  PetscFunctionBeginUser;
  for (size_t k = 0; k < particles.size(); ++k) {
    ParticleDesc &p = particles[k];
    p.cut = 0;
    for (const SymmetryPlane &s : planes_) {
      const double d = p.center[s.axis] - s.offset;
      double down[3] = {0.0, 0.0, 0.0}, up[3] = {0.0, 0.0, 0.0};
      down[s.axis] = -1.0, up[s.axis] = 1.0;
      // Round-off of a centre given on the plane (0.1 + 0.2) is a cut; a clear gap is not.
      const double tol = 1e-9 * p.radius;
      if (std::abs(d) <= tol) {
        PetscCheck(p.round(), comm, PETSC_ERR_USER_INPUT,
                   "particle %d: the symmetry plane %s cuts a non-round particle: planes may cut discs and "
                   "spheres only, through their centres", (int)k, s.text().c_str());
        PetscCheck(p.velocity[s.axis] == 0.0, comm, PETSC_ERR_USER_INPUT,
                   "particle %d: cut by the symmetry plane %s, it cannot have an initial velocity across it (%s)",
                   (int)k, s.text().c_str(), FormatReal(p.velocity[s.axis]).c_str());
        p.center[s.axis] = s.offset;
        p.orientation = 0.0;  // a disc's orientation only turns its mesh: keep the cut on the plane
        p.cut |= 1 << s.axis;
        continue;
      }
      PetscCheck(d > -p.reach(up) + tol, comm, PETSC_ERR_USER_INPUT,
                 "particle %d lies on the far side of the symmetry plane %s: a reduced model holds the particles "
                 "on the positive side of its planes", (int)k, s.text().c_str());
      PetscCheck(d >= p.reach(down) - tol, comm, PETSC_ERR_USER_INPUT,
                 "particle %d: the symmetry plane %s cuts it off its centre: planes may cut discs and spheres "
                 "only through their centres", (int)k, s.text().c_str());
    }
  }
  PetscFunctionReturn(0);
}

}  // namespace compax
