// ContactSettings (contact/ContactSettings.hh): Coulomb friction between particles per pair of the
// materials passed in, and the checks of the contact options.
#include <string>
#include <vector>

#include "PetscTestMain.hh"
#include "contact/ContactSettings.hh"

using namespace compax;
using namespace compax::test;

namespace {

// Requirement: -contact_friction_<a>_<b> sets the friction of that pair in both orders; the other
// pairs keep -contact_friction.
TEST(ContactSettings, PairFrictionOverridesCommonValueSymmetrically)
{
  ScopedOptions options("-contact_friction 0.2 -contact_friction_iron_wax 0.5");
  ContactSettings c;
  ASSERT_EQ(c.setFromOptions(PETSC_COMM_SELF, {"iron", "wax"}), 0);
  EXPECT_EQ(c.particleFriction, std::vector<double>({0.2, 0.5, 0.5, 0.2}));
}

// Requirement: without materials the friction table is empty and the defaults hold.
TEST(ContactSettings, DefaultsWithoutMaterials)
{
  ScopedOptions options("");
  ContactSettings c;
  ASSERT_EQ(c.setFromOptions(PETSC_COMM_SELF, {}), 0);
  EXPECT_TRUE(c.particleFriction.empty());
  EXPECT_EQ(c.law, ContactLawType::Halo);
  EXPECT_EQ(c.penalty, 1.0);
  EXPECT_EQ(c.halo, 0.1);
  EXPECT_FALSE(c.unbiased);
}

// Requirement: a negative pair friction is refused naming the pair's option.
TEST(ContactSettings, NegativePairFrictionIsRefused)
{
  ScopedOptions options("-contact_friction_iron_iron -0.5");
  ContactSettings c;
  PetscErrorCapture capture;
  EXPECT_NE(c.setFromOptions(PETSC_COMM_SELF, {"iron"}), 0);
  EXPECT_EQ(capture.message(), "-contact_friction_iron_iron = -0.5 must be non-negative");
}

// Requirement: a non-positive penalty is refused naming the option.
TEST(ContactSettings, NonPositivePenaltyIsRefused)
{
  ScopedOptions options("-contact_penalty 0");
  ContactSettings c;
  PetscErrorCapture capture;
  EXPECT_NE(c.setFromOptions(PETSC_COMM_SELF, {}), 0);
  EXPECT_EQ(capture.message(), "-contact_penalty = 0 must be positive and finite");
}

}  // namespace
