// Broad phase of the contact search: a uniform grid over axis-aligned boxes (one per boundary
// face), stored as compressed rows (cell -> faces). Building and querying cost O(number of boxes)
// for boxes of similar size, which is what particle surfaces are.
#pragma once

#include <vector>

namespace compax {

template <int dim>
class BroadPhase {
 public:
  // lo/hi: dim values per box. The cell size is the mean box extent, so a box overlaps few cells.
  void build(const std::vector<double> &lo, const std::vector<double> &hi);
  // Indices of the boxes overlapping [qlo, qhi] (each once, ascending).
  void query(const double *qlo, const double *qhi, std::vector<int> &out) const;
  int size() const { return static_cast<int>(lo_.size()) / dim; }

 private:
  bool overlaps(int b, const double *qlo, const double *qhi) const;
  int cellIndex(const int *c) const;
  void cellRange(const double *lo, const double *hi, int *c0, int *c1) const;

  std::vector<double> lo_, hi_;
  double origin_[dim] = {}, cell_ = 1.0;
  int n_[dim] = {};
  std::vector<int> start_, items_;
  mutable std::vector<int> stamp_;
  mutable int epoch_ = 0;
};

}  // namespace compax
