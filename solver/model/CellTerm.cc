#include "solver/model/CellTerm.hh"

namespace compax {

template <int dim>
void CellTerm<dim>::setup(const Discretization<dim> *disc, std::vector<const Material<dim> *> cellMaterial,
                          Kinematics kin, bool cachedPositions)
{
  disc_ = disc;
  cellMaterial_ = std::move(cellMaterial);
  kin_ = kin;
  cachedPositions_ = cachedPositions;
  const int nc = disc->numCells(), nqp = disc->quadraturePoints();
  points_.histOffset.resize(nc);
  points_.histSize.resize(nc);
  size_t off = 0;
  for (int c = 0; c < nc; ++c) {
    points_.histOffset[c] = (int)off;
    points_.histSize[c] = cellMaterial_[c]->historySize();
    off += (size_t)nqp * points_.histSize[c];
  }
  points_.histOld.assign(off, 0.0);
  for (int c = 0; c < nc; ++c)
    for (int q = 0; q < nqp && points_.histSize[c]; ++q)
      cellMaterial_[c]->initHistory(&points_.histOld[points_.histOffset[c] + (size_t)q * points_.histSize[c]]);
  points_.histNew = points_.histOld;
  points_.stress.assign((size_t)nc * nqp * 6, 0.0);
  points_.yielded.assign((size_t)nc * nqp, 0);
}

template <int dim>
PetscErrorCode CellTerm<dim>::evaluate(const TermInput &in, double *R, Mat K)
{
  PetscFunctionBeginUser;
  // Cell tangents go straight into the value array where their places are known for K's pattern.
  bool direct = false;
  PetscScalar *kv = nullptr;
  if (K && cachedPositions_) PetscCall(scatter_.valid(K, direct));
  if (direct) PetscCall(MatSeqAIJGetArray(K, &kv));
  const CellScatter *sc = direct ? &scatter_ : nullptr;
  // Linear cells (3-node triangles, 4-node tetrahedra) or quadratic ones (6 and 10 nodes).
  constexpr int nenLinear = dim + 1, nenQuadratic = (dim + 1) * (dim + 2) / 2;
  if (disc_->nodesPerCell() == nenLinear)
    PetscCall((AssembleCells<dim, nenLinear>(*disc_, cellMaterial_, kin_, in.u, points_, R, K, sc, kv, totals_)));
  else
    PetscCall((AssembleCells<dim, nenQuadratic>(*disc_, cellMaterial_, kin_, in.u, points_, R, K, sc, kv, totals_)));
  if (direct) PetscCall(MatSeqAIJRestoreArray(K, &kv));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode CellTerm<dim>::assembled(Mat K)
{
  PetscFunctionBeginUser;
  if (cachedPositions_)
    PetscCall(scatter_.update(K, disc_->cellNodes().data(), disc_->numCells(), disc_->nodesPerCell(), dim));
  PetscFunctionReturn(0);
}

template <int dim>
double CellTerm<dim>::plasticDissipation() const
{
  const int nqp = disc_->quadraturePoints();
  const double *W = disc_->wdetJ().data();
  double D = 0.0;
  for (int c = 0; c < disc_->numCells(); ++c) {
    const int hs = points_.histSize[c];
    if (!hs) continue;
    for (int q = 0; q < nqp; ++q)
      D += cellMaterial_[c]->dissipatedEnergy(&points_.histOld[points_.histOffset[c] + (size_t)q * hs]) *
           W[(size_t)c * nqp + q];
  }
  return D;
}

template class CellTerm<2>;
template class CellTerm<3>;

}  // namespace compax
