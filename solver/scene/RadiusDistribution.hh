// The size distribution of a random bed (-particles_radius_distribution): the radii are drawn from
// a uniform, normal or lognormal distribution truncated to [min, max], or from the values of a file
// (an empirical distribution, for instance a measured particle-size list), each with equal weight.
//
// - uniform: on [min, max];
// - normal: mean and standard deviation of the untruncated radius;
// - lognormal: mean m and standard deviation s of the untruncated radius (not of its logarithm, as a
//   particle-size analysis reports them): ln r is normal with σ² = ln(1 + s²/m²), μ = ln m − σ²/2;
// - file: one radius per line (blank lines and lines starting with '#' skipped).
//
// Truncation is by rejection, so the draws follow the truncated distribution exactly; cdf() is that
// truncated distribution (the Kolmogorov–Smirnov test compares draws with it).
#pragma once

#include <petscsys.h>

#include <string>
#include <vector>

#include "utils/SplitMix64.hh"

namespace compax {

class RadiusDistribution {
 public:
  enum class Kind { Uniform, Normal, Lognormal, File };

  // Reads -particles_radius_distribution and its parameters, and checks them.
  PetscErrorCode setFromOptions(MPI_Comm comm);
  // The same, from values (tests; file: the values instead of a file's).
  PetscErrorCode set(MPI_Comm comm, Kind kind, double mean, double stddev, double rmin, double rmax,
                     const std::vector<double> &values = {});

  double sample(SplitMix64 &rng) const;
  double cdf(double r) const;  // of the truncated distribution
  double smallest() const { return min_; }
  double largest() const { return max_; }
  Kind kind() const { return kind_; }

 private:
  double untruncatedCdf(double r) const;
  double standardNormal(SplitMix64 &rng) const;

  Kind kind_ = Kind::Uniform;
  double mean_ = 0.0, std_ = 0.0, min_ = 0.0, max_ = 0.0;
  double mu_ = 0.0, sigma_ = 0.0;  // of ln r (lognormal)
  std::vector<double> values_;     // file: sorted
};

}  // namespace compax
