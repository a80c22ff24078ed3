// Mixture placement (case study 3, -n_ductile): the order in which lattice positions become
// ductile is a fixed permutation, the same on every platform, and a larger n keeps the smaller
// n's ductile particles; bad counts are refused with a message naming the option.
#include "PetscTestMain.hh"
#include "solver/scene/MixturePlacement.hh"

#include <algorithm>

using namespace compax;
using namespace compax::test;

// Requirement: the order is a permutation of the positions.
TEST(MixturePlacement, OrderIsAPermutation)
{
  for (int n : {1, 2, 16, 25, 100}) {
    std::vector<int> o = MixtureOrder(n, 7);
    std::sort(o.begin(), o.end());
    for (int i = 0; i < n; ++i) EXPECT_EQ(o[i], i) << "n = " << n;
  }
}

// Requirement: seed 1 on 25 positions gives the order documented in inputs/case3_mixture.yaml.
// The reference is an independent Python transcription of splitmix64 and the Fisher–Yates loop.
TEST(MixturePlacement, OrderIsReproducible)
{
  const std::vector<int> expected = {4, 13, 17, 5, 21, 19, 24, 1, 0, 9, 14, 10, 11,
                                     16, 20, 6, 18, 3, 2, 8, 12, 23, 22, 7, 15};
  EXPECT_EQ(MixtureOrder(25, 1), expected);
  EXPECT_NE(MixtureOrder(25, 2), expected);
}

namespace {
PetscErrorCode Apply(const char *n, std::vector<ParticleDesc> &p)
{
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsClearValue(nullptr, "-n_ductile"));
  PetscCall(PetscOptionsSetValue(nullptr, "-n_ductile", n));
  PetscCall(ApplyMixture(PETSC_COMM_SELF, p));
  PetscFunctionReturn(0);
}

std::vector<ParticleDesc> Lattice(int n)
{
  std::vector<ParticleDesc> p(n);
  for (auto &q : p) q.material = "brittle";
  return p;
}
}  // namespace

// Requirement: -n_ductile k makes exactly k particles soft ductile, the first k of the order, so
// the ductile set grows with k.
TEST(MixturePlacement, CountAndNesting)
{
  std::vector<int> previous;
  for (int k : {0, 3, 6, 9, 12, 25}) {
    std::vector<ParticleDesc> p = Lattice(25);
    ASSERT_EQ(Apply(std::to_string(k).c_str(), p), 0);
    std::vector<int> ductile;
    for (int i = 0; i < 25; ++i)
      if (p[i].material == "soft_ductile") ductile.push_back(i);
    EXPECT_EQ((int)ductile.size(), k);
    EXPECT_TRUE(std::includes(ductile.begin(), ductile.end(), previous.begin(), previous.end()));
    previous = ductile;
  }
  PetscOptionsClearValue(nullptr, "-n_ductile");
}

// Requirement: a count outside [0, number of particles] is an input error naming the option.
TEST(MixturePlacement, RejectsBadCount)
{
  for (const char *bad : {"26", "-1"}) {
    std::vector<ParticleDesc> p = Lattice(25);
    PetscErrorCapture capture;
    EXPECT_NE(Apply(bad, p), 0);
    EXPECT_EQ(capture.message(), std::string("-n_ductile = ") + bad +
                                     " must be between 0 and the number of particles (25)");
  }
  PetscOptionsClearValue(nullptr, "-n_ductile");
}
