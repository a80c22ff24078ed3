// Scaffolding for the plasticity tests: a thick-walled cylinder (plane strain, a quarter annulus
// a <= r <= b with symmetry conditions u_y = 0 on y = 0 and u_x = 0 on x = 0) of one von Mises
// material, loaded by a prescribed radial displacement δ·e_r of the inner-boundary nodes, and a
// plain Newton loop over displacement increments written on Model::residual / jacobian / commit.
//
// The annulus is a prebuilt particle mesh (AnnulusMesher, hooked in through ParticleDesc::mesh).
// The scene needs a rigid body: one is put far away and never touches the cylinder; the
// regularising springs are off (-solver_regularization 0), so R is the internal force alone.
//
// Include after PetscTestMain.hh (which defines main()).
#pragma once

#include <petscksp.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "PetscTestMain.hh"
#include "meshing/AnnulusMesher.hh"
#include "solver_prism_mesh.hh"
#include "solver/RunSettings.hh"
#include "solver/model/Model.hh"
#include "solver/scene/Scene.hh"

namespace compax::test {

struct CylinderSetup {
  double a = 0.5, b = 1.0;  // mm
  double h = 1.0 / 32;      // uniform element size: (b − a)/16
  int order = 2;
  double E = 2e5, nu = 0.3, yield = 250.0, hardening = 0.0;  // MPa
  // Newton: converged when ‖R_free‖ <= max(rtol·r0, atol), r0 = ‖R_free‖ of the first linear
  // system (the out-of-balance force of the boundary increment alone, after lifting).
  double rtol = 1e-10, atol = 1e-9;
  int maxIterations = 30;
};

// Closed forms (small strain, plane strain; /work/shared/reference/closed-forms.md and Hill 1950).
inline double LimitPressure(const CylinderSetup &s) { return 2.0 / std::sqrt(3.0) * s.yield * std::log(s.b / s.a); }
inline double ElasticLimitPressure(const CylinderSetup &s)
{
  return s.yield / std::sqrt(3.0) * (1.0 - s.a * s.a / (s.b * s.b));
}
// Lamé: inner-boundary displacement per unit internal pressure, plane strain.
inline double ElasticCompliance(const CylinderSetup &s)
{
  const double a = s.a, b = s.b;
  return (1 + s.nu) * a * a / (s.E * (b * b - a * a)) * ((1 - 2 * s.nu) * a + b * b / a);
}

// One displacement increment: iterations (linear solves), and the free-dof residual norms: r0
// (the lifted right-hand side of the first solve), then ‖R_free‖ after each iteration.
struct IncrementStats {
  int iterations = 0;
  bool converged = false;
  std::vector<double> res;
  std::vector<double> du;  // ‖ΔU‖ of each Newton correction (free dofs): the error of the iterate
  // After each iteration: quadrature points flowing (relative to the committed state), and how
  // many of them changed status (elastic <-> plastic) since the previous iterate: the active set.
  std::vector<int> yielded, switched;
  int yieldedPoints = 0;  // quadrature points that flowed in the accepted increment
};

// dim = 2: the quarter annulus in plane strain; dim = 3: the quarter-annulus prism of thickness h
// (solver_prism_mesh.hh) with u_z = 0 on both of its z faces, the same plane-strain problem.
template <int dim>
class ThickCylinderT {
 public:
  explicit ThickCylinderT(const CylinderSetup &s) : setup(s), options_(Options(s).c_str())
  {
    ierr = init();
  }
  ~ThickCylinderT()
  {
    KSPDestroy(&ksp_);
    MatDestroy(&K);
    VecDestroy(&U);
    VecDestroy(&R);
    VecDestroy(&dU_);
    VecDestroy(&B_);
    VecDestroy(&X_);
  }
  ThickCylinderT(const ThickCylinderT &) = delete;
  ThickCylinderT &operator=(const ThickCylinderT &) = delete;

  // Newton from the committed state for the inner displacement δ_n + dd; commits on success (U
  // then holds the new committed state, R the residual there). On failure U is left at the last
  // iterate and nothing is committed.
  PetscErrorCode increment(double dd, IncrementStats &st)
  {
    PetscScalar *x;
    PetscFunctionBeginUser;
    st = IncrementStats();
    double tol = setup.atol;
    std::vector<unsigned char> prev(model.cells().points().yielded.size(), 0);
    for (int it = 0; it < setup.maxIterations; ++it) {
      PetscCall(model.jacobian(U, K));
      if (it == 0) PetscCall(model.residual(U, R));  // later: R from the convergence check
      PetscCall(VecCopy(R, B_));
      PetscCall(VecScale(B_, -1.0));
      // Prescribed dofs: the increment in the first iteration, zero afterwards.
      PetscCall(VecZeroEntries(X_));
      PetscCall(VecGetArray(X_, &x));
      for (size_t k = 0; k < rows.size(); ++k) x[rows[k]] = it == 0 ? dd * unitValue[k] : 0.0;
      PetscCall(VecRestoreArray(X_, &x));
      PetscCall(MatZeroRowsColumns(K, (PetscInt)rows.size(), rows.data(), 1.0, X_, B_));
      if (it == 0) {
        double r0;
        PetscCall(FreeNorm(B_, r0));
        st.res.push_back(r0);
        tol = std::max(setup.rtol * r0, setup.atol);
      }
      PetscCall(KSPSetOperators(ksp_, K, K));
      PetscCall(KSPSolve(ksp_, B_, dU_));
      KSPConvergedReason reason;
      PetscCall(KSPGetConvergedReason(ksp_, &reason));
      PetscCheck(reason > 0, PETSC_COMM_SELF, PETSC_ERR_NOT_CONVERGED, "direct solve failed (%d)", (int)reason);
      double ndu;
      PetscCall(FreeNorm(dU_, ndu));
      st.du.push_back(ndu);
      PetscCall(VecAXPY(U, 1.0, dU_));  // full Newton step, no line search
      PetscCall(model.residual(U, R));
      double r;
      PetscCall(FreeNorm(R, r));
      st.res.push_back(r);
      const std::vector<unsigned char> &yl = model.cells().points().yielded;
      int ny = 0, ns = 0;
      for (size_t q = 0; q < yl.size(); ++q) ny += yl[q], ns += yl[q] != prev[q];
      prev = yl;
      st.yielded.push_back(ny);
      st.switched.push_back(ns);
      st.iterations = it + 1;
      if (r <= tol) {
        st.converged = true;
        break;
      }
    }
    if (!st.converged) PetscFunctionReturn(0);
    PetscCall(model.commit(U));
    for (unsigned char y : model.cells().points().yielded) st.yieldedPoints += y;
    delta += dd;
    PetscFunctionReturn(0);
  }

  // Internal pressure from the reaction: Σ_inner R_a·e_r(X_a) / (length, in 3D area, of the inner
  // boundary).
  PetscErrorCode pressure(double &p) const
  {
    const PetscScalar *r;
    PetscFunctionBeginUser;
    const std::vector<double> &X = model.disc().X();
    PetscCall(VecGetArrayRead(R, &r));
    double s = 0.0;
    for (int n : innerNodes) {
      const double x = X[dim * n], y = X[dim * n + 1], rr = std::hypot(x, y);
      s += (r[dim * n] * x + r[dim * n + 1] * y) / rr;
    }
    PetscCall(VecRestoreArrayRead(R, &r));
    p = s / innerLength;
    PetscFunctionReturn(0);
  }

  // ‖v‖ over the free (unconstrained) dofs.
  PetscErrorCode FreeNorm(Vec v, double &n) const
  {
    const PetscScalar *a;
    PetscFunctionBeginUser;
    PetscCall(VecGetArrayRead(v, &a));
    double s = 0.0;
    for (size_t i = 0; i < fixed.size(); ++i)
      if (!fixed[i]) s += a[i] * a[i];
    PetscCall(VecRestoreArrayRead(v, &a));
    n = std::sqrt(s);
    PetscFunctionReturn(0);
  }

  CylinderSetup setup;

 private:
  ScopedOptions options_;  // before scene, settings and model: they read it

 public:
  Scene scene;
  RunSettings settings;
  Model<dim> model;
  const TemplateMesh *mesh = nullptr;
  PetscErrorCode ierr = 0;
  Mat K = nullptr;
  Vec U = nullptr, R = nullptr;  // current (committed after increment()) state and its residual
  double delta = 0.0;            // committed inner displacement
  std::vector<PetscInt> rows;    // prescribed dofs
  std::vector<double> unitValue; // their value per unit δ (e_r components; 0 on symmetry edges)
  std::vector<char> fixed;       // per dof
  std::vector<int> innerNodes;
  double innerLength = 0.0;      // of the discrete inner boundary (Σ over its faces of ∫ dS; 3D: area)
  double area = 0.0;             // of the discrete domain (3D: volume)

 private:
  static std::string Options(const CylinderSetup &s)
  {
    std::ostringstream o;
    o.precision(17);
    // The particle's radius is the circumscribing one (b): it only sets length scales here.
    o << "-dimension " << dim << " -particles_layout list -particles_centers " << (dim == 2 ? "0,0" : "0,0,0")
      << " -particles_radii " << s.b
      << " -particles_material ductile -mat_ductile_model von_mises -mat_ductile_E " << s.E
      << " -mat_ductile_nu " << s.nu << " -mat_ductile_density 7.9e-9 -mat_ductile_yield_stress "
      << s.yield << " -mat_ductile_hardening_modulus " << s.hardening << " -mesh_h_surface " << s.h
      << " -mesh_h_interior " << s.h << " -mesh_order " << s.order
      << " -kinematics small -solver_regularization 0 -rigid_bodies far";
    const double far = 100 * s.b;
    if (dim == 2) o << " -rigid_far_segment -3," << far << ",3," << far << " -rigid_far_normal 0,-1";
    else o << " -rigid_far_rectangle -3," << far << ",-3,3," << far << ",-3,-3," << far << ",3 -rigid_far_normal 0,-1,0";
    return o.str();
  }

  PetscErrorCode init()
  {
    PetscFunctionBeginUser;
    std::string err;
    if constexpr (dim == 2) {
      mesh = &AnnulusMesher::get({setup.a, setup.b, setup.h, setup.order, true}, err);
    } else {
      prism_ = AnnulusPrismMesh(setup.a, setup.b, setup.h, setup.h, setup.order);
      mesh = &prism_;
    }
    PetscCheck(mesh->numCells() > 0, PETSC_COMM_SELF, PETSC_ERR_LIB, "%s", err.c_str());
    scene.name = "thick_cylinder";
    PetscCall(scene.setFromOptions(PETSC_COMM_SELF));
    PetscCall(settings.setFromOptions(PETSC_COMM_SELF, scene));
    scene.particles[0].mesh = mesh;
    PetscCall(model.setup(PETSC_COMM_SELF, scene, settings.model()));
    const Discretization<dim> &disc = model.disc();
    const std::vector<double> &X = disc.X();
    const int nn = disc.numNodes();
    // Boundary sets by position: the meshers put inner-circle nodes on r = a and symmetry-plane
    // nodes at zero coordinates (to round-off: the prism's x = r cos(π/2)); in 3D the z faces are
    // held in z (plane strain).
    std::map<PetscInt, double> bc;
    std::vector<char> inner(nn, 0);
    const double eps = 1e-12 * setup.b;
    for (int n = 0; n < nn; ++n) {
      const double x = X[dim * n], y = X[dim * n + 1], r = std::hypot(x, y);
      if (std::abs(y) <= eps) bc[dim * n + 1] = 0.0;
      if (std::abs(x) <= eps) bc[dim * n] = 0.0;
      if (dim == 3 && (std::abs(X[dim * n + 2]) <= eps || std::abs(X[dim * n + 2] - setup.h) <= eps))
        bc[dim * n + 2] = 0.0;
      if (std::abs(r - setup.a) < 1e-9 * setup.a) {
        inner[n] = 1;
        innerNodes.push_back(n);
        bc[dim * n] = x / r;
        bc[dim * n + 1] = y / r;
      }
    }
    fixed.assign((size_t)dim * nn, 0);
    for (const auto &[row, v] : bc) {
      rows.push_back(row);
      unitValue.push_back(v);
      fixed[row] = 1;
    }
    const SurfaceMesh &surf = disc.surface();
    for (int f = 0; f < surf.numFaces(); ++f) {
      bool onInner = true;
      for (int k = 0; k < surf.nfn; ++k) onInner = onInner && inner[surf.faceNodes[(size_t)f * surf.nfn + k]];
      if (!onInner) continue;
      for (int q = 0; q < surf.nqp; ++q) innerLength += surf.dS[(size_t)f * surf.nqp + q];
    }
    for (double w : disc.wdetJ()) area += w;
    PetscCall(model.createMatrix(&K));
    PetscCall(model.createVector(&U));
    PetscCall(model.createVector(&R));
    PetscCall(model.createVector(&dU_));
    PetscCall(model.createVector(&B_));
    PetscCall(model.createVector(&X_));
    PC pc;
    PetscCall(KSPCreate(PETSC_COMM_SELF, &ksp_));
    PetscCall(KSPSetType(ksp_, KSPPREONLY));
    PetscCall(KSPGetPC(ksp_, &pc));
    PetscCall(PCSetType(pc, PCLU));
    PetscCall(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
    PetscCall(model.residual(U, R));
    PetscFunctionReturn(0);
  }

  KSP ksp_ = nullptr;
  Vec dU_ = nullptr, B_ = nullptr, X_ = nullptr;
  TemplateMesh prism_;  // 3D: the mesh (2D: AnnulusMesher's cache holds it)
};

using ThickCylinder = ThickCylinderT<2>;

}  // namespace compax::test
