#include "solver/scene/MixturePlacement.hh"

#include <numeric>
#include <string>
#include <utility>

#include "utils/Options.hh"
#include "utils/SplitMix64.hh"

namespace compax {

std::vector<int> MixtureOrder(int n, std::uint64_t seed)
{
  std::vector<int> order(n > 0 ? n : 0);
  std::iota(order.begin(), order.end(), 0);
  SplitMix64 rng(seed);
  // The modulo's bias is below n/2^64: immaterial for lattices of any size.
  for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng.next() % (std::uint64_t)(i + 1)]);
  return order;
}

PetscErrorCode ApplyMixture(MPI_Comm comm, std::vector<ParticleDesc> &particles)
{
  PetscInt count = -1, seed = 1;
  char material[256] = "soft_ductile";
  PetscBool set = PETSC_FALSE, hasMaterial = PETSC_FALSE, hasSeed = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, nullptr, "Mixture on the particle lattice", "scene");
  PetscCall(OptionsInt(PetscOptionsObject, "-n_ductile",
                            "Number of particles that take -n_ductile_material, chosen in a fixed "
                            "pseudo-random order of the positions (-1: the scene's materials)",
                            nullptr, count, &count, &set));
  PetscCall(PetscOptionsString("-n_ductile_material", "Material of the -n_ductile particles", nullptr,
                               material, material, sizeof(material), &hasMaterial));
  PetscCall(OptionsInt(PetscOptionsObject, "-n_ductile_seed",
                            "Seed of the order in which positions become ductile (splitmix64)", nullptr,
                            seed, &seed, &hasSeed));
  PetscOptionsEnd();
  PetscCheck(set || !(hasMaterial || hasSeed), comm, PETSC_ERR_USER_INPUT, "-n_ductile_%s has no effect without -n_ductile",
             hasSeed ? "seed" : "material");
  if (!set) PetscFunctionReturn(0);
  PetscCheck(count >= 0 && count <= (PetscInt)particles.size(), comm, PETSC_ERR_USER_INPUT,
             "-n_ductile = %d must be between 0 and the number of particles (%d)", (int)count,
             (int)particles.size());
  const std::vector<int> order = MixtureOrder((int)particles.size(), (std::uint64_t)seed);
  for (PetscInt k = 0; k < count; ++k) particles[order[k]].material = material;
  PetscFunctionReturn(0);
}

}  // namespace compax
