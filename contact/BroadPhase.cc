#include "contact/BroadPhase.hh"

#include <algorithm>
#include <cmath>

namespace compax {

template <int dim>
void BroadPhase<dim>::build(const std::vector<double> &lo, const std::vector<double> &hi)
{
  lo_ = lo;
  hi_ = hi;
  const int nb = size();
  stamp_.assign(nb, 0);
  epoch_ = 0;
  double gmin[dim], gmax[dim], mean = 0.0;
  for (int d = 0; d < dim; ++d) gmin[d] = 1e300, gmax[d] = -1e300;
  for (int b = 0; b < nb; ++b)
    for (int d = 0; d < dim; ++d) {
      gmin[d] = std::min(gmin[d], lo_[b * dim + d]);
      gmax[d] = std::max(gmax[d], hi_[b * dim + d]);
      mean += hi_[b * dim + d] - lo_[b * dim + d];
    }
  // No boxes, or coordinates that are not finite (a diverged trial state: the residual is then
  // NaN too and the solver rejects it): an empty grid, so queries find nothing and nothing
  // overflows.
  bool finite = std::isfinite(mean);
  for (int d = 0; d < dim; ++d) finite = finite && std::isfinite(gmin[d]) && std::isfinite(gmax[d]);
  if (nb == 0 || !finite) {
    start_.assign(1, 0);
    items_.clear();
    for (int d = 0; d < dim; ++d) n_[d] = 0;
    return;
  }
  mean /= nb * dim;
  double extent = 0.0;
  for (int d = 0; d < dim; ++d) extent = std::max(extent, gmax[d] - gmin[d]);
  // Mean box size, but never so small that the grid has more cells than ~8 per box.
  cell_ = std::max({mean, extent / std::pow(8.0 * nb, 1.0 / dim), 1e-300});
  long total = 1;
  for (int d = 0; d < dim; ++d) {
    origin_[d] = gmin[d];
    n_[d] = std::max(1, (int)std::ceil((gmax[d] - gmin[d]) / cell_));
    total *= n_[d];
  }
  start_.assign(total + 1, 0);
  int c0[dim], c1[dim], c[dim];
  auto forCells = [&](int b, auto &&fn) {
    cellRange(&lo_[b * dim], &hi_[b * dim], c0, c1);
    for (int d = 0; d < dim; ++d) c[d] = c0[d];
    while (true) {
      fn(cellIndex(c));
      int d = 0;
      for (; d < dim; ++d) {
        if (++c[d] <= c1[d]) break;
        c[d] = c0[d];
      }
      if (d == dim) break;
    }
  };
  for (int b = 0; b < nb; ++b) forCells(b, [&](int i) { start_[i + 1]++; });
  for (long i = 0; i < total; ++i) start_[i + 1] += start_[i];
  items_.assign(start_[total], 0);
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (int b = 0; b < nb; ++b) forCells(b, [&](int i) { items_[fill[i]++] = b; });
}

template <int dim>
int BroadPhase<dim>::cellIndex(const int *c) const
{
  int i = 0;
  for (int d = dim - 1; d >= 0; --d) i = i * n_[d] + c[d];
  return i;
}

template <int dim>
void BroadPhase<dim>::cellRange(const double *lo, const double *hi, int *c0, int *c1) const
{
  // Clamp before converting: a box reaching more than INT_MAX cells beyond the grid must not
  // overflow the int conversion (undefined; INT_MIN on x86, which clamped to cell 0).
  for (int d = 0; d < dim; ++d) {
    const double top = n_[d] - 1;
    c0[d] = (int)std::clamp(std::floor((lo[d] - origin_[d]) / cell_), 0.0, top);
    c1[d] = (int)std::clamp(std::floor((hi[d] - origin_[d]) / cell_), 0.0, top);
  }
}

template <int dim>
bool BroadPhase<dim>::overlaps(int b, const double *qlo, const double *qhi) const
{
  for (int d = 0; d < dim; ++d)
    if (hi_[b * dim + d] < qlo[d] || lo_[b * dim + d] > qhi[d]) return false;
  return true;
}

template <int dim>
void BroadPhase<dim>::query(const double *qlo, const double *qhi, std::vector<int> &out) const
{
  out.clear();
  if (size() == 0) return;
  for (int d = 0; d < dim; ++d)
    if (qhi[d] < origin_[d] || qlo[d] > origin_[d] + n_[d] * cell_) return;
  if (++epoch_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    epoch_ = 1;
  }
  int c0[dim], c1[dim], c[dim];
  cellRange(qlo, qhi, c0, c1);
  for (int d = 0; d < dim; ++d) c[d] = c0[d];
  while (true) {
    const int i = cellIndex(c);
    for (int k = start_[i]; k < start_[i + 1]; ++k) {
      const int b = items_[k];
      if (stamp_[b] != epoch_ && overlaps(b, qlo, qhi)) {
        stamp_[b] = epoch_;
        out.push_back(b);
      }
    }
    int d = 0;
    for (; d < dim; ++d) {
      if (++c[d] <= c1[d]) break;
      c[d] = c0[d];
    }
    if (d == dim) break;
  }
  std::sort(out.begin(), out.end());
}

template class BroadPhase<2>;
template class BroadPhase<3>;

}  // namespace compax
