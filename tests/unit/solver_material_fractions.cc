// Mixtures by fraction (-particles_material_fractions): the counts or volumes of each material
// meet their fractions, the assignment is random but fixed by the seed, and bad lists are refused
// with one line naming the option.
#include "PetscTestMain.hh"
#include "solver/scene/MaterialFractions.hh"

#include <cmath>
#include <map>

using namespace compax;
using namespace compax::test;

namespace {

// 101 discs of radii 0.15..0.35 mm, in a fixed order (a bed's sizes, no placement needed).
std::vector<ParticleDesc> Bed()
{
  std::vector<ParticleDesc> p(101);
  for (int i = 0; i < 101; ++i) p[i].radius = 0.15 + 0.2 * std::fmod(0.618034 * i, 1.0);
  return p;
}

const std::vector<MaterialFraction> kBlend = {{"soft_ductile", 0.25}, {"brittle", 0.75}};

}  // namespace

// Requirement: by number, each material gets round(f N) particles (101 × 0.25 = 25.25 → 25; the
// rest, 76, to the other).
TEST(MaterialFractions, NumberBasisCounts)
{
  std::vector<ParticleDesc> p = Bed();
  AssignByFraction(2, kBlend, FractionBasis::Number, 1, p);
  std::map<std::string, int> n;
  for (const auto &q : p) ++n[q.material];
  EXPECT_EQ(n["soft_ductile"], 25);
  EXPECT_EQ(n["brittle"], 76);
  EXPECT_EQ(n.size(), 2u);
}

// Requirement: by volume, each fraction ends within one particle's volume of its target (the
// greedy rule's bound), on discs and on spheres.
TEST(MaterialFractions, VolumeBasisMeetsTheFractions)
{
  for (int dim : {2, 3}) {
    std::vector<ParticleDesc> p = Bed();
    AssignByFraction(dim, kBlend, FractionBasis::Volume, 1, p);
    const auto vol = [&](double r) { return dim == 2 ? M_PI * r * r : 4.0 / 3.0 * M_PI * r * r * r; };
    double total = 0.0, soft = 0.0, largest = 0.0;
    for (const auto &q : p) {
      total += vol(q.radius);
      largest = std::max(largest, vol(q.radius));
      if (q.material == "soft_ductile") soft += vol(q.radius);
      else EXPECT_EQ(q.material, "brittle");
    }
    EXPECT_LE(std::abs(soft - 0.25 * total), largest) << "dim " << dim << ": " << soft / total;
  }
}

// Requirement: the same seed gives the same assignment, another seed another one.
TEST(MaterialFractions, SeedFixesTheAssignment)
{
  std::vector<ParticleDesc> a = Bed(), b = Bed(), c = Bed();
  AssignByFraction(2, kBlend, FractionBasis::Volume, 3, a);
  AssignByFraction(2, kBlend, FractionBasis::Volume, 3, b);
  AssignByFraction(2, kBlend, FractionBasis::Volume, 4, c);
  int same = 0, differ = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    same += a[i].material == b[i].material;
    differ += a[i].material != c[i].material;
  }
  EXPECT_EQ(same, 101);
  EXPECT_GT(differ, 0);
}

namespace {
std::string Refusal(const char *fractions)
{
  std::vector<ParticleDesc> p = Bed();
  PetscOptionsClearValue(nullptr, "-particles_material_fractions");
  PetscOptionsSetValue(nullptr, "-particles_material_fractions", fractions);
  PetscErrorCapture capture;
  bool set;
  const PetscErrorCode ierr = ApplyMaterialFractions(PETSC_COMM_SELF, 2, p, set);
  PetscOptionsClearValue(nullptr, "-particles_material_fractions");
  return ierr ? capture.message() : "";
}
}  // namespace

// Requirement: fractions that do not add up to 1, a malformed item and a material named twice are
// refused with the option named.
TEST(MaterialFractions, BadListsAreRefused)
{
  EXPECT_EQ(Refusal("soft_ductile:0.25,brittle:0.7"), "-particles_material_fractions add up to 0.95, not 1");
  EXPECT_EQ(Refusal("soft_ductile,brittle:1"),
            "-particles_material_fractions: 'soft_ductile' is not name:fraction with a fraction in (0, 1]");
  EXPECT_EQ(Refusal("soft_ductile:0.5,soft_ductile:0.5"), "-particles_material_fractions names 'soft_ductile' twice");
  EXPECT_EQ(Refusal("soft_ductile:0.25,brittle:0.75"), "");
}
