// Consistent-tangent verification for every material: the returned A against central finite
// differences of P, in elastic and plastic states, small and finite strain, dim = 2 and 3, including
// the undeformed state (three equal eigenvalues), states with two equal and nearly equal
// eigenvalues, non-coaxial plastic history and large deformation. Also checks the major symmetry
// each material claims through symmetricTangent().
#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "PetscTestMain.hh"
#include "materials/LinearElastic.hh"
#include "materials/VonMises.hh"
#include "materials_support.hh"

using namespace compax;
using namespace compax::test;

namespace {

// FD step on H. Truncation error is ~(h/s)² with s the smallest strain scale on which P bends
// (the elastic deviatoric strain ~σy/G ≈ 4e-3 in plastic states): ≤ 1e-9. Round-off is
// ~1e-16 |P|/h ≤ 1e-11 |A|. Both are far below the 1e-6 requirement.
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

// The states every material is checked in. The plastic ones carry their committed history.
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

struct Worst {
  double fd = 0.0, symmetry = 0.0;
  int plasticStates = 0;
};

template <int dim>
void checkMaterial(const Material<dim> &mat, Kinematics kin, bool plasticMaterial, Worst &worst) {
  for (const State &s : states(mat, kin, plasticMaterial)) {
    PointResponse<dim> r;
    std::vector<double> scratch(s.hist.size());
    mat.evaluate(kin, s.H, s.hist.data(), scratch.data(), r, true);
    const std::string where = mat.model() + " dim=" + std::to_string(dim) +
                              (kin == Kinematics::Small ? " small: " : " finite: ") + s.label;
    EXPECT_EQ(r.yielded, s.plastic) << where;
    worst.plasticStates += r.yielded;
    const auto fd = fdTangent(mat, kin, s.H, s.hist.data(), kStep);
    const double diff = relDiff(r.A, fd);
    EXPECT_LT(diff, kTolerance) << where;
    worst.fd = std::max(worst.fd, diff);
    if (mat.symmetricTangent(kin)) {
      const double asym = relDiff(r.A.transpose(), r.A);
      EXPECT_LT(asym, kSymmetryTolerance) << where;
      worst.symmetry = std::max(worst.symmetry, asym);
    }
  }
}

template <int dim>
void checkAll(Worst &worst) {
  const LinearElastic<dim> elastic("e", 10000.0, 0.3, 1e-9);
  const VonMises<dim> plastic("p", 70000.0, 0.33, 2.7e-9, 100.0, 500.0);
  for (Kinematics kin : {Kinematics::Small, Kinematics::Finite}) {
    checkMaterial<dim>(elastic, kin, false, worst);
    checkMaterial<dim>(plastic, kin, true, worst);
  }
}

}  // namespace

// Requirement: the consistent tangent equals a central FD of P to relative 1e-6 (Frobenius) in
// every state listed in states(), and is major-symmetric wherever symmetricTangent() says so.
TEST(MaterialTangent, MatchesFiniteDifferences2D) {
  Worst worst;
  checkAll<2>(worst);
  std::cout << "[ measured ] dim=2 worst FD relative difference " << worst.fd << ", worst asymmetry "
            << worst.symmetry << " (" << worst.plasticStates << " plastic states)\n";
  EXPECT_EQ(worst.plasticStates, 2 * 5);
}
TEST(MaterialTangent, MatchesFiniteDifferences3D) {
  Worst worst;
  checkAll<3>(worst);
  std::cout << "[ measured ] dim=3 worst FD relative difference " << worst.fd << ", worst asymmetry "
            << worst.symmetry << " (" << worst.plasticStates << " plastic states)\n";
  EXPECT_EQ(worst.plasticStates, 2 * 5);
}

// Requirement: at the undeformed state (b = I, three equal eigenvalues) the finite-strain tangent
// of both materials is exactly the small-strain elasticity tensor. Tolerance 1e-15: only the
// rounding of the moduli remains.
TEST(MaterialTangent, UndeformedFiniteEqualsSmall) {
  const VonMises<3> plastic("p", 70000.0, 0.33, 2.7e-9, 100.0, 500.0);
  MaterialPoint<3> small(plastic, Kinematics::Small), finite(plastic, Kinematics::Finite);
  EXPECT_LT(relDiff(finite.evaluate(Matrix3d::Zero()).A, small.evaluate(Matrix3d::Zero()).A), 1e-15);
}
