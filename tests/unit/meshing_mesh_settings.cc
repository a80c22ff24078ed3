// MeshSettings (meshing/MeshSettings.hh): the automatic element sizes come from the smallest
// particle radius, and values that cannot mesh are refused naming the option.
#include <string>

#include "PetscTestMain.hh"
#include "meshing/MeshSettings.hh"

using namespace compax;
using namespace compax::test;

namespace {

// Requirement: unset sizes are R/25 on the surface and R/4 inside, R the smallest radius.
TEST(MeshSettings, AutomaticSizesFromSmallestRadius)
{
  ScopedOptions options("");
  MeshSettings m;
  ASSERT_EQ(m.setFromOptions(PETSC_COMM_SELF, 2, 0.5), 0);
  EXPECT_DOUBLE_EQ(m.h_surface, 0.5 / 25);
  EXPECT_DOUBLE_EQ(m.h_interior, 0.5 / 4);
  EXPECT_EQ(m.order, 2);
}

// Requirement: the automatic interior size is never below a given surface size.
TEST(MeshSettings, AutomaticInteriorAtLeastSurface)
{
  ScopedOptions options("-mesh_h_surface 0.2");
  MeshSettings m;
  ASSERT_EQ(m.setFromOptions(PETSC_COMM_SELF, 2, 0.5), 0);
  EXPECT_DOUBLE_EQ(m.h_interior, 0.2);
}

// Requirement: the refined pole zone must fit in half the smallest radius.
TEST(MeshSettings, PoleRadiusBoundedBySmallestRadius)
{
  ScopedOptions options("-mesh_h_surface 0.02 -mesh_h_pole 0.01 -mesh_pole_radius 0.2");
  MeshSettings m;
  PetscErrorCapture capture;
  EXPECT_NE(m.setFromOptions(PETSC_COMM_SELF, 3, 0.25), 0);
  EXPECT_EQ(capture.message(),
            "-mesh_pole_radius = 0.2 must be positive and at most half the smallest radius (0.125) with -mesh_h_pole");
}

// Requirement: pole refinement is refused in 2D, where discs have no poles.
TEST(MeshSettings, PoleRefinementNeedsThreeDimensions)
{
  ScopedOptions options("-mesh_h_surface 0.02 -mesh_h_pole 0.01 -mesh_pole_radius 0.05");
  MeshSettings m;
  PetscErrorCapture capture;
  EXPECT_NE(m.setFromOptions(PETSC_COMM_SELF, 2, 0.25), 0);
  EXPECT_EQ(capture.message(), "-mesh_h_pole refines the poles of spheres: it needs -dimension 3");
}

}  // namespace
