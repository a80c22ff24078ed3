// Consistent-tangent verification for every registered material model (materials/
// MaterialRegistry.cc), built from its representative parameters: the returned A against central
// finite differences of P, in elastic and plastic states, small and finite strain, dim = 2 and 3,
// including the undeformed state (three equal eigenvalues), states with two equal and nearly equal
// eigenvalues, non-coaxial plastic history and large deformation. Also checks the major symmetry
// each material claims through symmetricTangent(). A newly registered model is tested here with
// no edit. Every model is run in both kinematics because -kinematics is a scene option that
// applies to whichever materials the scene uses.
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "PetscTestMain.hh"
#include "materials_support.hh"

using namespace compax;
using namespace compax::test;

namespace {

// FD step on H. Truncation error is ~(h/s)² with s the smallest strain scale on which P bends:
// O(1) for a hyperelastic law (the stretches themselves), and in plastic states the elastic
// deviatoric strain, ~σy/G ≈ 4e-3 for von_mises' representative values: ≤ 1e-9. Round-off is
// ~1e-16 |P|/h ≤ 1e-11 |A|. Both are far below the 1e-6
// requirement, which still catches a wrong term in a tangent: such an error is O(1) relative
// wherever that term matters, and the states below make every term matter somewhere.
constexpr double kStep = 1e-7;
constexpr double kTolerance = 1e-6;
// Major symmetry is exact in exact arithmetic; the returned matrix is built column by column
// from rotated products, so it is symmetric to round-off, ~1e-15.
constexpr double kSymmetryTolerance = 1e-12;

struct State {
  std::string label;
  Matrix3d H;
  std::vector<double> hist;
  bool plastic;  // expected branch, so the test knows it exercises what it claims
};

Matrix3d direction(int which) {
  Matrix3d d;
  if (which == 0)
    d << 0.2, 0.8, -0.3, 0.1, -0.4, 0.5, 0.6, -0.2, 0.3;
  else if (which == 1)
    d << -0.5, -0.3, 0.4, 0.7, 0.9, -0.1, 0.2, 0.3, -0.6;
  else
    d << 0.3, -0.1, 0.0, 0.4, 0.1, 0.2, -0.2, 0.5, -0.4;
  return d / d.norm();
}

// The states every material is checked in: the elastic ones, then either large elastic
// deformations or, for a material that yields, plastic ones carrying their committed history.
template <int dim>
std::vector<State> states(const Material<dim> &mat, Kinematics kin, bool plasticMaterial) {
  std::vector<State> out;
  MaterialPoint<dim> virgin(mat, kin);
  const auto add = [&](const std::string &label, const Matrix3d &H, const std::vector<double> &hist, bool plastic) {
    out.push_back({label, inPlane<dim>(H), hist, plastic});
  };
  add("undeformed (three equal eigenvalues)", Matrix3d::Zero(), virgin.hist, false);
  add("uniaxial elastic (two equal eigenvalues)", Matrix3d(Vector3d(5e-4, 0, 0).asDiagonal()), virgin.hist, false);
  add("nearly equal eigenvalues, elastic", Matrix3d(Vector3d(4e-4, 4e-4 + 1e-11, 0).asDiagonal()), virgin.hist, false);
  add("general elastic", 3e-4 * direction(0), virgin.hist, false);
  if (!plasticMaterial) {
    add("large deformation", 0.35 * direction(1), virgin.hist, false);
    add("large compression", Matrix3d(Vector3d(-0.4, 0.1, 0.15).asDiagonal()) + 0.1 * direction(2), virgin.hist, false);
    return out;
  }
  add("plastic, uniaxial (two equal eigenvalues)", Matrix3d(Vector3d(0.03, 0, 0).asDiagonal()), virgin.hist, true);
  add("plastic, nearly equal eigenvalues", Matrix3d(Vector3d(0.03, 1e-9, 0).asDiagonal()), virgin.hist, true);
  add("plastic from virgin, general", 0.05 * direction(0), virgin.hist, true);
  // Build non-coaxial history: load along one direction, then turn.
  MaterialPoint<dim> loaded(mat, kin);
  Matrix3d H = Matrix3d::Zero();
  for (int n = 1; n <= 5; ++n) {
    H = inPlane<dim>(0.04 * n * direction(0));
    loaded.step(H);
  }
  add("plastic with non-coaxial history", H + 0.02 * direction(1), loaded.hist, true);
  add("elastic unloading after plastic flow", H - 2e-4 * direction(0), loaded.hist, false);
  for (int n = 1; n <= 8; ++n) {
    H = inPlane<dim>(0.05 * n * direction(2) + 0.02 * n * direction(1));
    loaded.step(H);
  }
  add("plastic at large deformation", H + 0.02 * direction(1), loaded.hist, true);
  return out;
}

struct Summary {
  double fd = 0.0, symmetry = 0.0;  // worst over all states
  int plasticStates = 0, plasticCases = 0;
  std::string models;
};

// Whether the material yields from its virgin state under uniaxial strain 0.03 (about twenty times
// the yield strain of von_mises' representative values): decides which states it is checked in.
template <int dim>
bool yields(const Material<dim> &mat, Kinematics kin) {
  MaterialPoint<dim> virgin(mat, kin);
  return virgin.evaluate(inPlane<dim>(Matrix3d(Vector3d(0.03, 0, 0).asDiagonal())), false).yielded;
}

template <int dim>
void checkMaterial(const Material<dim> &mat, Kinematics kin, bool plasticMaterial, Summary &sum) {
  for (const State &s : states(mat, kin, plasticMaterial)) {
    PointResponse<dim> r;
    std::vector<double> scratch(s.hist.size());
    mat.evaluate(kin, s.H, s.hist.data(), scratch.data(), r, true);
    const std::string where = describe(mat, kin) + ": " + s.label;
    EXPECT_EQ(r.yielded, s.plastic) << where;
    sum.plasticStates += r.yielded;
    const auto fd = fdTangent(mat, kin, s.H, s.hist.data(), kStep);
    const double diff = relDiff(r.A, fd);
    EXPECT_LT(diff, kTolerance) << where;
    sum.fd = std::max(sum.fd, diff);
    if (mat.symmetricTangent(kin)) {
      const double asym = relDiff(r.A.transpose(), r.A);
      EXPECT_LT(asym, kSymmetryTolerance) << where;
      sum.symmetry = std::max(sum.symmetry, asym);
    }
  }
}

template <int dim>
void checkAll() {
  Summary sum;
  for (const auto &mat : representativeMaterials<dim>()) {
    sum.models += (sum.models.empty() ? "" : ", ") + mat->model();
    for (Kinematics kin : {Kinematics::Small, Kinematics::Finite}) {
      const bool plastic = yields(*mat, kin);
      sum.plasticCases += plastic;
      checkMaterial<dim>(*mat, kin, plastic, sum);
    }
  }
  std::cout << "[ measured ] dim=" << dim << " (" << sum.models << "): worst FD relative difference " << sum.fd
            << ", worst asymmetry " << sum.symmetry << " (" << sum.plasticStates << " plastic states)\n";
  // Five plastic states per yielding model and kinematics, and the plastic branch is exercised at
  // all: von_mises yields in both kinematics.
  EXPECT_EQ(sum.plasticStates, 5 * sum.plasticCases);
  EXPECT_GE(sum.plasticCases, 2);
}

}  // namespace

// Requirement: for every registered model the consistent tangent equals a central FD of P to
// relative 1e-6 (Frobenius) in every state listed in states(), and is major-symmetric wherever
// symmetricTangent() says so.
TEST(MaterialTangent, MatchesFiniteDifferences2D) { checkAll<2>(); }
TEST(MaterialTangent, MatchesFiniteDifferences3D) { checkAll<3>(); }

// Requirement: for every registered model, at the undeformed state (b = I, three equal
// eigenvalues) the finite-strain tangent is exactly the small-strain one: small kinematics is the
// linearisation of the finite law at F = I. Tolerance 1e-15: only the rounding of the moduli
// remains.
template <int dim>
void checkUndeformed() {
  for (const auto &mat : representativeMaterials<dim>()) {
    MaterialPoint<dim> small(*mat, Kinematics::Small), finite(*mat, Kinematics::Finite);
    EXPECT_LT(relDiff(finite.evaluate(Matrix3d::Zero()).A, small.evaluate(Matrix3d::Zero()).A), 1e-15)
        << mat->model() << " dim=" << dim;
  }
}
TEST(MaterialTangent, UndeformedFiniteEqualsSmall) {
  checkUndeformed<2>();
  checkUndeformed<3>();
}
