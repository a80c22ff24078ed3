// Scaffolding for the solver unit tests: one elastic disc at the origin, optionally squeezed by
// two flat rigid platens, set up through the options database exactly as a scene file would, and
// small linear-algebra helpers (dense copies of PETSc matrices, residual evaluation into arrays).
//
// Include after PetscTestMain.hh (which defines main()).
#pragma once

#include <petscksp.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "PetscTestMain.hh"
#include "solver/RunSettings.hh"
#include "solver/model/Model.hh"
#include "solver/scene/Scene.hh"
#include "solver/stages/StageController.hh"

namespace compax::test {

constexpr double kE = 2e5, kNu = 0.3;  // MPa, steel-like
const double kLambda = kE * kNu / ((1 + kNu) * (1 - 2 * kNu)), kMu = kE / (2 * (1 + kNu));

struct DiscSetup {
  double radius = 1.0;        // mm
  double h = 0.25;            // h_surface = h_interior (uniform mesh)
  int order = 1;
  const char *kinematics = "small";
  const char *law = "halo";
  double regularization = 0.0;
  // Platens at y = ±radius (touching the disc at one point each at t = 0) that move towards the
  // centre by `squeeze` each at t = tEnd, linearly in t. Without platens a single rigid body is
  // put far away (a scene needs one; it never touches the disc).
  bool platens = false;
  double squeeze = 0.0, tEnd = 1.0;
  std::string extra;  // more options, appended last
};

inline std::string SceneOptions(const DiscSetup &s)
{
  std::ostringstream o;
  o.precision(17);
  o << "-particles_layout list -particles_centers 0,0 -particles_radii " << s.radius
    << " -particles_material steel -mat_steel_model elastic -mat_steel_E " << kE
    << " -mat_steel_nu " << kNu << " -mat_steel_density 7.8e-9"
    << " -mesh_h_surface " << s.h << " -mesh_h_interior " << s.h << " -mesh_order " << s.order
    << " -kinematics " << s.kinematics << " -contact_law " << s.law
    << " -solver_regularization " << s.regularization;
  const double R = s.radius, W = 3 * s.radius;
  if (s.platens) {
    o << " -rigid_bodies top,bottom"
      << " -rigid_top_segment " << -W << "," << R << "," << W << "," << R
      << " -rigid_top_normal 0,-1 -rigid_top_times 0," << s.tEnd << " -rigid_top_uy 0," << -s.squeeze
      << " -rigid_bottom_segment " << -W << "," << -R << "," << W << "," << -R
      << " -rigid_bottom_normal 0,1 -rigid_bottom_times 0," << s.tEnd << " -rigid_bottom_uy 0,"
      << s.squeeze;
  } else {
    o << " -rigid_bodies far -rigid_far_segment " << -W << "," << 100 * R << "," << W << ","
      << 100 * R << " -rigid_far_normal 0,-1";
  }
  o << " " << s.extra;
  return o.str();
}

// Options a mutation check (bench/mutations.py) injects into a test's scene: the environment
// variable COMPAX_MUTATION_OPTIONS, with a leading space, or "" when unset. Appended after the
// test's own options, they override them; the test's reference stays unchanged.
inline std::string MutationOptions()
{
  const char *m = std::getenv("COMPAX_MUTATION_OPTIONS");
  return m ? std::string(" ") + m : std::string();
}

// Reads the scene and its settings from the current options database (see ScopedOptions) and sets
// the model up.
inline PetscErrorCode SetupModel(Model<2> &model, Scene &scene, RunSettings &settings)
{
  PetscFunctionBeginUser;
  scene.name = "unit";
  PetscCall(scene.setFromOptions(PETSC_COMM_SELF));
  PetscCall(settings.setFromOptions(PETSC_COMM_SELF, scene));
  PetscCall(model.setup(PETSC_COMM_SELF, scene, settings.model()));
  PetscFunctionReturn(0);
}

// The disc's mesh, options database and model together, for tests that need only the model.
struct DiscModel {
  explicit DiscModel(const DiscSetup &s) : setup(s), options(SceneOptions(s).c_str())
  {
    ierr = SetupModel(model, scene, settings);
  }
  DiscSetup setup;
  ScopedOptions options;
  Scene scene;
  RunSettings settings;
  Model<2> model;
  PetscErrorCode ierr = 0;
};

// A scene and its settings read from an options string, its model, and the error code of the
// set-up. `prepare` may change the scene (particle meshes) between reading the options and setting
// the model up.
struct SceneModel {
  template <class Prepare>
  SceneModel(const std::string &opts, Prepare &&prepare) : options(opts.c_str())
  {
    scene.name = "unit";
    ierr = scene.setFromOptions(PETSC_COMM_SELF);
    if (!ierr) ierr = settings.setFromOptions(PETSC_COMM_SELF, scene);
    if (!ierr) ierr = prepare(scene);
    if (!ierr) ierr = model.setup(PETSC_COMM_SELF, scene, settings.model());
  }
  explicit SceneModel(const std::string &opts) : SceneModel(opts, [](Scene &) { return PetscErrorCode(0); }) {}
  ScopedOptions options;
  Scene scene;
  RunSettings settings;
  Model<2> model;
  PetscErrorCode ierr = 0;
};

// Column-by-column comparison of a dense tangent K with central differences, fd(e_j) for the unit
// vector e_j. K0 is the same tangent without the term under test (friction, particle contact):
// in the columns where that term is at least a tenth of K, the error is also measured relative to
// the term alone, so the term cannot hide under the bulk stiffness.
struct ColumnCheck {
  double worst = 0.0;      // largest |K e_j − fd| / |K e_j|
  int worstCol = -1;
  double worstPart = 0.0;  // largest |K e_j − fd| / |(K − K0) e_j| where the term is ≥ 10 %
  int partCols = 0;        // columns where it is
};

inline ColumnCheck CompareColumns(const Eigen::MatrixXd &K, const Eigen::MatrixXd &K0,
                                  const std::function<Eigen::VectorXd(const Eigen::VectorXd &)> &fd)
{
  ColumnCheck r;
  const int n = (int)K.cols();
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e(j) = 1.0;
    const Eigen::VectorXd d = fd(e), col = K.col(j);
    const double rel = (col - d).norm() / col.norm();
    if (rel > r.worst) r.worst = rel, r.worstCol = j;
    const double part = (col - K0.col(j)).norm();
    if (part > 0.1 * col.norm()) {
      r.worstPart = std::max(r.worstPart, (col - d).norm() / part);
      r.partCols++;
    }
  }
  return r;
}

inline PetscErrorCode ToDense(Mat A, Eigen::MatrixXd &D)
{
  PetscInt m, n;
  PetscFunctionBeginUser;
  PetscCall(MatGetSize(A, &m, &n));
  D.setZero(m, n);
  for (PetscInt i = 0; i < m; ++i) {
    PetscInt nc;
    const PetscInt *cols;
    const PetscScalar *vals;
    PetscCall(MatGetRow(A, i, &nc, &cols, &vals));
    for (PetscInt k = 0; k < nc; ++k) D(i, cols[k]) = vals[k];
    PetscCall(MatRestoreRow(A, i, &nc, &cols, &vals));
  }
  PetscFunctionReturn(0);
}

inline PetscErrorCode ToEigen(Vec v, Eigen::VectorXd &e)
{
  PetscInt n;
  const PetscScalar *a;
  PetscFunctionBeginUser;
  PetscCall(VecGetSize(v, &n));
  PetscCall(VecGetArrayRead(v, &a));
  e = Eigen::Map<const Eigen::VectorXd>(a, n);
  PetscCall(VecRestoreArrayRead(v, &a));
  PetscFunctionReturn(0);
}

inline PetscErrorCode FromEigen(const Eigen::VectorXd &e, Vec v)
{
  PetscScalar *a;
  PetscFunctionBeginUser;
  PetscCall(VecGetArray(v, &a));
  for (Eigen::Index i = 0; i < e.size(); ++i) a[i] = e(i);
  PetscCall(VecRestoreArray(v, &a));
  PetscFunctionReturn(0);
}

// A smooth displacement field with stretch, shear and translation (1e-3 mm): every node moves,
// differently, and the field is not a rigid motion.
inline Eigen::VectorXd SmoothField(Model<2> &model)
{
  const auto &X = model.disc().X();
  const int n = model.disc().numNodes();
  Eigen::VectorXd u(2 * n);
  for (int k = 0; k < n; ++k) {
    const double x = X[2 * k], y = X[2 * k + 1];
    u(2 * k) = 1e-3 * (0.3 + 0.5 * x + 0.2 * y * y);
    u(2 * k + 1) = 1e-3 * (-0.1 + 0.4 * x * y - 0.3 * y);
  }
  return u;
}

// Commits displacement u at load time t (the model's trial time is set to t first).
template <int dim>
PetscErrorCode Commit(Model<dim> &model, const Eigen::VectorXd &u, double t)
{
  Vec U;
  PetscFunctionBeginUser;
  PetscCall(model.createVector(&U));
  PetscCall(FromEigen(u, U));
  model.setTrialTime(t);
  PetscCall(model.commit(U));
  PetscCall(VecDestroy(&U));
  PetscFunctionReturn(0);
}

// A v for a PETSc matrix A and an Eigen vector v.
inline Eigen::VectorXd Apply(Mat A, const Eigen::VectorXd &v)
{
  Vec x, y;
  Eigen::VectorXd r;
  EXPECT_EQ(MatCreateVecs(A, &x, &y), 0);
  EXPECT_EQ(FromEigen(v, x), 0);
  EXPECT_EQ(MatMult(A, x, y), 0);
  EXPECT_EQ(ToEigen(y, r), 0);
  VecDestroy(&x);
  VecDestroy(&y);
  return r;
}

// Residual R(u) of the model at its trial time, as an Eigen vector.
template <int dim>
PetscErrorCode Residual(Model<dim> &model, const Eigen::VectorXd &u, Eigen::VectorXd &r)
{
  Vec U, R;
  PetscFunctionBeginUser;
  PetscCall(model.createVector(&U));
  PetscCall(model.createVector(&R));
  PetscCall(FromEigen(u, U));
  PetscCall(model.residual(U, R));
  PetscCall(ToEigen(R, r));
  PetscCall(VecDestroy(&U));
  PetscCall(VecDestroy(&R));
  PetscFunctionReturn(0);
}

// Assembled tangent K(u) of the model at its trial time (caller destroys K).
template <int dim>
PetscErrorCode Tangent(Model<dim> &model, const Eigen::VectorXd &u, Mat *K)
{
  Vec U;
  PetscFunctionBeginUser;
  PetscCall(model.createVector(&U));
  PetscCall(FromEigen(u, U));
  PetscCall(model.createMatrix(K));
  PetscCall(model.jacobian(U, *K));
  PetscCall(VecDestroy(&U));
  PetscFunctionReturn(0);
}

// The static load path of a model as a run takes it with -solver_mode implicit (the stage
// controller's implicit stage), calling `fn` after every accepted step.
template <int dim>
class ImplicitRun : public StepObserver<dim> {
 public:
  using StepFn = std::function<PetscErrorCode(const SolverStats &)>;
  PetscErrorCode setup(Model<dim> *model, const LoadSettings &load, double forceScale)
  {
    PetscFunctionBeginUser;
    PetscCall(controller.setFromOptions(PETSC_COMM_SELF));
    controller.setMode(SolverMode::Implicit);
    PetscCall(controller.setup(model, load, StopSettings(), forceScale, nullptr));
    PetscFunctionReturn(0);
  }
  PetscErrorCode run(StepFn fn = nullptr)
  {
    fn_ = std::move(fn);
    return controller.run(*this);
  }
  PetscErrorCode record(const SolverStats &st, const typename StateMeasures<dim>::Values &, bool) override
  {
    return fn_ ? fn_(st) : 0;
  }
  const SolverStats &stats() const { return controller.stats(); }
  StageController<dim> controller;

 private:
  StepFn fn_;
};

}  // namespace compax::test
