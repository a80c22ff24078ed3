// Particles that nothing can reach: no rigid body and no particle that could load them comes
// within their radius plus the largest travel of any rigid body over the load. Such a particle
// carries no load whatever happens (a mistyped centre, a bed placed beside the die); it is not an
// error (it may be meant), so the run warns on stdout and in summary.json.
#pragma once

#include <petscsys.h>

#include <string>
#include <vector>

#include "solver/scene/Scene.hh"

namespace compax {

// One warning per unreachable particle, naming it and its centre. A particle is reached when a
// rigid body's face comes within r + D of its centre at some time of the body's history (sampled
// 64 times on each linear piece), D the largest travel of any body, or when a reached particle's
// centre is within r_i + r_j + D; particles given an initial velocity count as reached.
template <int dim>
PetscErrorCode UnreachableParticles(MPI_Comm comm, const Scene &scene, std::vector<std::string> &warnings);

}  // namespace compax
