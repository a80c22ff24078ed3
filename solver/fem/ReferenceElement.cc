#include "solver/fem/ReferenceElement.hh"

#include <vector>

namespace compax {

namespace {
constexpr double a6 = 0.445948490915965, b6 = 0.091576213509771;
constexpr double w6a = 0.223381589678011 / 2, w6b = 0.109951743655322 / 2;
constexpr double a7 = 0.470142064105115, b7 = 0.101286507323456;
constexpr double w7a = 0.132394152788506 / 2, w7b = 0.125939180544827 / 2, w7c = 0.225 / 2;

const QuadraturePoint2 tri1[] = {{{1.0 / 3, 1.0 / 3}, 0.5}};
const QuadraturePoint2 tri3[] = {{{1.0 / 6, 1.0 / 6}, 1.0 / 6},
                                 {{2.0 / 3, 1.0 / 6}, 1.0 / 6},
                                 {{1.0 / 6, 2.0 / 3}, 1.0 / 6}};
const QuadraturePoint2 tri6[] = {{{a6, a6}, w6a},         {{1 - 2 * a6, a6}, w6a},
                                 {{a6, 1 - 2 * a6}, w6a}, {{b6, b6}, w6b},
                                 {{1 - 2 * b6, b6}, w6b}, {{b6, 1 - 2 * b6}, w6b}};
const QuadraturePoint2 tri7[] = {{{1.0 / 3, 1.0 / 3}, w7c}, {{a7, a7}, w7a},
                                 {{1 - 2 * a7, a7}, w7a},   {{a7, 1 - 2 * a7}, w7a},
                                 {{b7, b7}, w7b},           {{1 - 2 * b7, b7}, w7b},
                                 {{b7, 1 - 2 * b7}, w7b}};

const double gx1[] = {0.0}, gw1[] = {2.0};
const double gx2[] = {-0.5773502691896257, 0.5773502691896257}, gw2[] = {1.0, 1.0};
const double gx3[] = {-0.7745966692414834, 0.0, 0.7745966692414834};
const double gw3[] = {0.5555555555555556, 0.8888888888888888, 0.5555555555555556};
const double gx4[] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                      0.8611363115940526};
const double gw4[] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                      0.3478548451374538};
const double gx5[] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                      0.9061798459386640};
const double gw5[] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                      0.4786286704993665, 0.2369268850561891};
const double gx6[] = {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                      0.2386191860831969,  0.6612093864662645,  0.9324695142031521};
const double gw6[] = {0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                      0.4679139345726910, 0.3607615730481386, 0.1713244923791704};
}  // namespace

int TriangleRule(int degree, const QuadraturePoint2 **pts)
{
  if (degree <= 1) return *pts = tri1, 1;
  if (degree == 2) return *pts = tri3, 3;
  if (degree <= 4) return *pts = tri6, 6;
  return *pts = tri7, 7;
}

namespace {
// Collapsed product rule with n Gauss points per direction: (u, v, w) in [0, 1]^3 maps to
// ξ = (u, v (1 - u), w (1 - u)(1 - v)) with Jacobian (1 - u)^2 (1 - v).
std::vector<QuadraturePoint3> CollapsedRule(int n)
{
  const double *x, *w;
  GaussLegendre(n, &x, &w);
  std::vector<QuadraturePoint3> out;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double u = 0.5 * (1 + x[i]), v = 0.5 * (1 + x[j]), t = 0.5 * (1 + x[k]);
        const double jac = (1 - u) * (1 - u) * (1 - v);
        out.push_back({{u, v * (1 - u), t * (1 - u) * (1 - v)}, 0.125 * w[i] * w[j] * w[k] * jac});
      }
  return out;
}

constexpr double t4a = 0.5854101966249685, t4b = 0.1381966011250105;
const QuadraturePoint3 tet1[] = {{{0.25, 0.25, 0.25}, 1.0 / 6}};
const QuadraturePoint3 tet4[] = {{{t4b, t4b, t4b}, 1.0 / 24},
                                 {{t4a, t4b, t4b}, 1.0 / 24},
                                 {{t4b, t4a, t4b}, 1.0 / 24},
                                 {{t4b, t4b, t4a}, 1.0 / 24}};
}  // namespace

int TetrahedronRule(int degree, const QuadraturePoint3 **pts)
{
  if (degree <= 1) return *pts = tet1, 1;
  if (degree == 2) return *pts = tet4, 4;
  // Built once (thread-safe static initialisation): n = 3, 4, 5 for degrees 3, 4-5, 6-7.
  static const std::vector<QuadraturePoint3> c3 = CollapsedRule(3), c4 = CollapsedRule(4), c5 = CollapsedRule(5);
  const std::vector<QuadraturePoint3> &r = degree <= 3 ? c3 : (degree <= 5 ? c4 : c5);
  *pts = r.data();
  return static_cast<int>(r.size());
}

template <>
int SimplexRule<2>(int degree, const QuadraturePoint<2> **pts)
{
  return TriangleRule(degree, pts);
}

template <>
int SimplexRule<3>(int degree, const QuadraturePoint<3> **pts)
{
  return TetrahedronRule(degree, pts);
}

int GaussLegendre(int n, const double **x, const double **w)
{
  switch (n) {
  case 1: *x = gx1, *w = gw1; return 1;
  case 2: *x = gx2, *w = gw2; return 2;
  case 3: *x = gx3, *w = gw3; return 3;
  case 4: *x = gx4, *w = gw4; return 4;
  case 5: *x = gx5, *w = gw5; return 5;
  default: *x = gx6, *w = gw6; return 6;
  }
}

}  // namespace compax
