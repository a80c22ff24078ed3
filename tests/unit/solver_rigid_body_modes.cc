// The near-null space Model attaches for algebraic multigrid (-solver_linear iterative): each
// particle's rigid-body modes, orthonormal, and in the kernel of the small-strain elastic stiffness
// of particles that touch nothing (regularisation off).
#include "PetscTestMain.hh"
#include "solver/RunSettings.hh"
#include "solver/model/Model.hh"
#include "solver/scene/Scene.hh"

#include <cmath>
#include <cstdio>

using namespace compax;
using namespace compax::test;

namespace {

const char *kMaterial = " -particles_material steel -mat_steel_model elastic -mat_steel_E 2e5 -mat_steel_nu 0.3"
                        " -mat_steel_density 7.8e-9 -kinematics small -solver_regularization 0 -mesh_order 2";

template <int dim>
void CheckModes(const std::string &options, int particles)
{
  ScopedOptions scoped((options + kMaterial).c_str());
  Scene scene;
  scene.name = "unit";
  ASSERT_EQ(scene.setFromOptions(PETSC_COMM_SELF), 0);
  ASSERT_EQ(scene.dim, dim);
  RunSettings settings;
  ASSERT_EQ(settings.setFromOptions(PETSC_COMM_SELF, scene), 0);
  Model<dim> model;
  ASSERT_EQ(model.setup(PETSC_COMM_SELF, scene, settings.model()), 0);
  model.sparsity().setNearNullSpace(true);
  Mat K;
  Vec U;
  ASSERT_EQ(model.createMatrix(&K), 0);
  ASSERT_EQ(model.createVector(&U), 0);
  ASSERT_EQ(model.jacobian(U, K), 0);
  MatNullSpace ns;
  ASSERT_EQ(MatGetNearNullSpace(K, &ns), 0);
  ASSERT_NE(ns, nullptr);
  PetscBool hasConst;
  PetscInt n;
  const Vec *v;
  ASSERT_EQ(MatNullSpaceGetVecs(ns, &hasConst, &n, &v), 0);
  EXPECT_EQ(n, particles * dim * (dim + 1) / 2);
  PetscReal knorm;
  ASSERT_EQ(MatNorm(K, NORM_FROBENIUS, &knorm), 0);
  Vec Kv;
  ASSERT_EQ(VecDuplicate(U, &Kv), 0);
  double worstKernel = 0.0, worstOrtho = 0.0;
  for (PetscInt i = 0; i < n; ++i) {
    ASSERT_EQ(MatMult(K, v[i], Kv), 0);
    PetscReal r;
    ASSERT_EQ(VecNorm(Kv, NORM_2, &r), 0);
    worstKernel = std::max(worstKernel, (double)(r / knorm));
    for (PetscInt j = 0; j <= i; ++j) {
      PetscScalar dot;
      ASSERT_EQ(VecDot(v[i], v[j], &dot), 0);
      worstOrtho = std::max(worstOrtho, std::abs(dot - (i == j ? 1.0 : 0.0)));
    }
  }
  std::printf("  %dD, %d particles: %d modes, |K v| / |K| <= %.2e, orthonormal to %.2e\n", dim, particles, (int)n,
              worstKernel, worstOrtho);
  // A rigid motion strains nothing: K v vanishes to the round-off of the assembled entries
  // (~1e-16 |K| per entry, summed over a row's few hundred entries); 1e-12 is far below any mode
  // error (a wrong sign or a rotation about the wrong point strains the particle: |K v| ~ 1e-2 |K|).
  EXPECT_LT(worstKernel, 1e-12);
  EXPECT_LT(worstOrtho, 1e-12);
  MatDestroy(&K);
  VecDestroy(&U);
  VecDestroy(&Kv);
}

}  // namespace

// Requirement: two separate discs get 3 rigid-body modes each, in the kernel of their stiffness.
TEST(RigidBodyModes, TwoDiscs)
{
  CheckModes<2>("-particles_layout list -particles_centers 0,0,3,0.5 -particles_radii 1 -mesh_h_surface 0.4 "
                "-mesh_h_interior 0.4 -rigid_bodies far -rigid_far_segment -5,100,5,100 -rigid_far_normal 0,-1",
                2);
}

// Requirement: a sphere off the origin gets 6 rigid-body modes (rotations about its own centre).
TEST(RigidBodyModes, Sphere)
{
  CheckModes<3>("-dimension 3 -particles_layout list -particles_centers 0.3,-0.2,0.5 -particles_radii 1 "
                "-mesh_h_surface 0.5 -mesh_h_interior 0.5 -rigid_bodies far "
                "-rigid_far_rectangle -5,-5,100,5,-5,100,-5,5,100 -rigid_far_normal 0,0,-1",
                1);
}
