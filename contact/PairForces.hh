// What the 2D and 3D pair evaluations (ContactPair.hh, TriangleContactPair.hh) share around their
// face geometry: the dual numbers of the two faces' nodes and of the slave point, and the residual
// and tangent rows of the force the slave receives at its point and the master at the projection.
#pragma once

namespace compax {

// Xs, Xm: the slave and master face nodes xs, xm as dual numbers T, seeded in the slots
// dim·a + d (slave node a) and dim·(nfn + b) + d (master node b); x: the slave point Σ Ns_a Xs_a.
template <int dim, int nfn, class T>
void SeedPairNodes(const double *const *xs, const double *const *xm, const double *Ns, T (*Xs)[dim],
                   T (*Xm)[dim], T *x)
{
  using Der = typename T::DerType;
  for (int a = 0; a < nfn; ++a)
    for (int d = 0; d < dim; ++d) {
      Xs[a][d] = T(xs[a][d], Der::Unit(dim * a + d));
      Xm[a][d] = T(xm[a][d], Der::Unit(dim * nfn + dim * a + d));
    }
  for (int d = 0; d < dim; ++d) {
    x[d] = T(0.0);
    for (int a = 0; a < nfn; ++a) x[d] += Ns[a] * Xs[a][d];
  }
}

// The rows of the slave nodes (−w Ns_a F) and of the master nodes (+w N_b(ξ) F) in out.f and,
// with wantK, their derivatives in out.K, in SeedPairNodes' order. F: the traction on the slave.
template <int dim, int nfn, class T, class Out>
void SetPairForces(const double *Ns, const T *N, double w, const T *F, bool wantK, Out &out)
{
  for (int a = 0; a < nfn; ++a)
    for (int d = 0; d < dim; ++d) {
      const T fs = -(Ns[a] * w) * F[d];
      const T fm = (N[a] * w) * F[d];
      out.f(dim * a + d) = fs.value();
      out.f(dim * nfn + dim * a + d) = fm.value();
      if (wantK) {
        out.K.row(dim * a + d) = fs.derivatives().transpose();
        out.K.row(dim * nfn + dim * a + d) = fm.derivatives().transpose();
      }
    }
}

}  // namespace compax
