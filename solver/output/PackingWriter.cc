#include "solver/output/PackingWriter.hh"

#include <cstdio>

#include "solver/output/AtomicFileWriter.hh"

namespace compax {

namespace {
std::string Exact(double v)
{
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}
}  // namespace

std::string PackingTable(const Scene &scene)
{
  const char *xyz[] = {"x", "y", "z"};
  std::string s = "id";
  for (int d = 0; d < scene.dim; ++d) s += std::string(",") + xyz[d];
  s += ",shape,radius,aspect,orientation,sides,corner_radius,material\n";
  for (size_t i = 0; i < scene.particles.size(); ++i) {
    const ParticleDesc &p = scene.particles[i];
    s += std::to_string(i);
    for (int d = 0; d < scene.dim; ++d) s += "," + Exact(p.center[d]);
    // A prebuilt mesh (the shape hook) has no analytic shape to name.
    static const char *names[] = {"disc", "ellipse", "polygon", "contour"};
    const char *shape = p.mesh ? "mesh" : scene.dim == 3 ? "sphere" : names[(int)p.shape];
    s += std::string(",") + shape + "," + Exact(p.radius) + "," + Exact(p.aspect) + "," + Exact(p.orientation) + "," +
         std::to_string(p.sides) + "," + Exact(p.corner) + "," + p.material + "\n";
  }
  return s;
}

PetscErrorCode WritePacking(const std::string &dir, const Scene &scene)
{
  PetscFunctionBeginUser;
  PetscCall(WriteFileAtomically(dir + "/packing.csv", PackingTable(scene)));
  PetscFunctionReturn(0);
}

}  // namespace compax
