#include "solver/scene/MaterialFractions.hh"

#include <cmath>
#include <numeric>

#include "solver/scene/ParticleShapes.hh"
#include "utils/Format.hh"
#include "utils/Options.hh"
#include "utils/SplitMix64.hh"

namespace compax {

namespace {

std::vector<int> RandomOrder(int n, std::uint64_t seed)
{
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  SplitMix64 rng(seed);
  for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng.next() % (std::uint64_t)(i + 1)]);
  return order;
}

// Counts round(f_k n) that add up to n: floors, then one more to the largest remainders.
std::vector<int> Counts(const std::vector<MaterialFraction> &f, int n)
{
  std::vector<int> c(f.size());
  std::vector<double> rest(f.size());
  int total = 0;
  for (size_t k = 0; k < f.size(); ++k) {
    c[k] = (int)std::floor(f[k].fraction * n);
    rest[k] = f[k].fraction * n - c[k];
    total += c[k];
  }
  for (; total < n; ++total) {
    size_t best = 0;
    for (size_t k = 1; k < f.size(); ++k)
      if (rest[k] > rest[best]) best = k;
    ++c[best];
    rest[best] = -1.0;
  }
  return c;
}

}  // namespace

void AssignByFraction(int dim, const std::vector<MaterialFraction> &fractions, FractionBasis basis,
                      std::uint64_t seed, std::vector<ParticleDesc> &particles)
{
  const int n = (int)particles.size();
  const std::vector<int> order = RandomOrder(n, seed);
  if (basis == FractionBasis::Number) {
    const std::vector<int> counts = Counts(fractions, n);
    size_t k = 0;
    int dealt = 0;
    for (int i : order) {
      while (dealt == counts[k]) {
        ++k;
        dealt = 0;
      }
      particles[i].material = fractions[k].material;
      ++dealt;
    }
    return;
  }
  double total = 0.0;
  for (const ParticleDesc &p : particles) total += ShapeVolume(dim, p);
  std::vector<double> have(fractions.size(), 0.0);
  for (int i : order) {
    size_t best = 0;
    for (size_t k = 1; k < fractions.size(); ++k)
      if (fractions[k].fraction * total - have[k] > fractions[best].fraction * total - have[best]) best = k;
    particles[i].material = fractions[best].material;
    have[best] += ShapeVolume(dim, particles[i]);
  }
}

PetscErrorCode ApplyMaterialFractions(MPI_Comm comm, int dim, std::vector<ParticleDesc> &particles, bool &set)
{
  std::vector<std::string> items;
  const char *bases[] = {"volume", "number"};
  PetscInt basis = 0, seed = 1;
  PetscBool has = PETSC_FALSE, hasBasis = PETSC_FALSE, hasSeed = PETSC_FALSE;
  const char *pre = "particles_";
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, pre, "Mixture by fraction", "scene");
  PetscCall(OptionsStringList(comm, pre, "-material_fractions",
                              "Materials by fraction, name:fraction,... (fractions add up to 1), assigned at random",
                              nullptr, items, &has));
  PetscCall(PetscOptionsEList("-material_basis", "What -particles_material_fractions are fractions of", nullptr,
                              bases, 2, bases[basis], &basis, &hasBasis));
  PetscCall(OptionsInt(PetscOptionsObject, "-material_seed", "Seed of the random assignment of -particles_material_fractions",
                            nullptr, seed, &seed, &hasSeed));
  PetscOptionsEnd();
  set = has;
  PetscCheck(has || !(hasBasis || hasSeed), comm, PETSC_ERR_USER_INPUT,
             "-particles_material_%s has no effect without -particles_material_fractions", hasBasis ? "basis" : "seed");
  if (!has) PetscFunctionReturn(0);
  std::vector<MaterialFraction> fractions;
  double sum = 0.0;
  for (const std::string &item : items) {
    const size_t colon = item.rfind(':');
    char *end = nullptr;
    const double f = colon == std::string::npos ? NAN : std::strtod(item.c_str() + colon + 1, &end);
    PetscCheck(colon != std::string::npos && colon > 0 && end && *end == '\0' && f > 0.0 && f <= 1.0, comm,
               PETSC_ERR_USER_INPUT,
               "-particles_material_fractions: '%s' is not name:fraction with a fraction in (0, 1]", item.c_str());
    for (const MaterialFraction &m : fractions)
      PetscCheck(m.material != item.substr(0, colon), comm, PETSC_ERR_USER_INPUT,
                 "-particles_material_fractions names '%s' twice", m.material.c_str());
    fractions.push_back({item.substr(0, colon), f});
    sum += f;
  }
  PetscCheck(std::abs(sum - 1.0) <= 1e-9, comm, PETSC_ERR_USER_INPUT,
             "-particles_material_fractions add up to %s, not 1", FormatReal(sum).c_str());
  PetscCheck(seed >= 0, comm, PETSC_ERR_USER_INPUT, "-particles_material_seed = %d must not be negative", (int)seed);
  AssignByFraction(dim, fractions, (FractionBasis)basis, (std::uint64_t)seed, particles);
  PetscFunctionReturn(0);
}

}  // namespace compax
