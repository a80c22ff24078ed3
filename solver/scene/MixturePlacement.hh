#pragma once
// Mixtures of two materials on one lattice: -n_ductile particles take -n_ductile_material in
// place of the scene's own material (case study 3: soft ductile among brittle discs).
//
// Rule: the positions are visited in a fixed pseudo-random order (a Fisher–Yates shuffle driven
// by splitmix64 from -n_ductile_seed), and the first n get the ductile material. So a run with a
// larger n keeps every ductile particle of a smaller one, and a sweep over n adds particles to
// one mixture instead of drawing a new one each time. The generator is written out (not
// std::shuffle) so the order is the same on every platform.
#include <petscsys.h>

#include <cstdint>
#include <vector>

#include "solver/scene/Scene.hh"

namespace compax {

// The order in which n positions become ductile.
std::vector<int> MixtureOrder(int n, std::uint64_t seed);

// Reads -n_ductile, -n_ductile_material and -n_ductile_seed and, if -n_ductile is set, changes
// the materials of the chosen particles.
PetscErrorCode ApplyMixture(MPI_Comm comm, std::vector<ParticleDesc> &particles);

}  // namespace compax
