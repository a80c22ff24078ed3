#include "solver/scene/RadiusDistribution.hh"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "utils/Format.hh"
#include "utils/Options.hh"

namespace compax {

namespace {

const char *kKinds[] = {"uniform", "normal", "lognormal", "file"};

// The radii of a file, one per line; the error names the file and the line.
PetscErrorCode ReadRadii(MPI_Comm comm, const std::string &file, std::vector<double> &values)
{
  PetscFunctionBeginUser;
  std::ifstream in(file);
  PetscCheck(in, comm, PETSC_ERR_FILE_OPEN, "-particles_radii_file %s: cannot be read", file.c_str());
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream s(line);
    double r = 0.0;
    std::string rest;
    const bool ok = (bool)(s >> r) && !(s >> rest);
    PetscCheck(ok && std::isfinite(r) && r > 0.0, comm, PETSC_ERR_USER_INPUT,
               "-particles_radii_file %s, line %d: '%s' is not a positive radius", file.c_str(), n,
               line.c_str());
    values.push_back(r);
  }
  PetscCheck(!values.empty(), comm, PETSC_ERR_USER_INPUT, "-particles_radii_file %s has no radii",
             file.c_str());
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode RadiusDistribution::setFromOptions(MPI_Comm comm)
{
  PetscInt kind = 0;
  PetscReal mean = 0.0, stddev = 0.0, rmin = 0.0, rmax = 0.0;
  PetscBool hasKind, hasMean, hasStd, hasMin, hasMax, hasFile;
  char file[PETSC_MAX_PATH_LEN] = "";
  std::vector<double> values;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "particles_", "Random bed: radius distribution", "scene");
  PetscCall(PetscOptionsEList("-radius_distribution", "layout random: distribution of the radii", nullptr,
                              kKinds, 4, kKinds[kind], &kind, &hasKind));
  PetscCall(PetscOptionsReal("-radius_mean", "layout random, normal/lognormal: mean radius before truncation (mm)",
                             nullptr, mean, &mean, &hasMean));
  PetscCall(PetscOptionsReal("-radius_std",
                             "layout random, normal/lognormal: standard deviation of the radius before "
                             "truncation (mm)",
                             nullptr, stddev, &stddev, &hasStd));
  PetscCall(PetscOptionsReal("-radius_min",
                             "layout random: smallest radius (mm; normal/lognormal: 3 standard deviations "
                             "below the mean by default)",
                             nullptr, rmin, &rmin, &hasMin));
  PetscCall(PetscOptionsReal("-radius_max",
                             "layout random: largest radius (mm; normal/lognormal: 3 standard deviations "
                             "above the mean by default)",
                             nullptr, rmax, &rmax, &hasMax));
  PetscCall(PetscOptionsString("-radii_file",
                               "layout random, distribution file: radii drawn with equal weight, one per line",
                               nullptr, file, file, sizeof(file), &hasFile));
  PetscOptionsEnd();
  const Kind k = (Kind)kind;
  const std::string name = std::string("-particles_radius_distribution ") + kKinds[kind];
  PetscCheck(hasKind || hasMean || hasStd || hasMin || hasMax || hasFile, comm, PETSC_ERR_USER_INPUT,
             "-particles_layout random needs its radii: -particles_radius (one size) or "
             "-particles_radius_distribution uniform, normal, lognormal or file");
  if (k == Kind::Uniform || k == Kind::File) {
    PetscCheck(!hasMean && !hasStd, comm, PETSC_ERR_USER_INPUT,
               "%s: -particles_radius_%s has no effect (it sets the normal and lognormal distributions)",
               name.c_str(), hasMean ? "mean" : "std");
  }
  if (k == Kind::Uniform)
    PetscCheck(hasMin && hasMax, comm, PETSC_ERR_USER_INPUT,
               "%s needs -particles_radius_min and -particles_radius_max", name.c_str());
  if (k == Kind::Normal || k == Kind::Lognormal)
    PetscCheck(hasMean && hasStd, comm, PETSC_ERR_USER_INPUT,
               "%s needs -particles_radius_mean and -particles_radius_std", name.c_str());
  if (k == Kind::File) {
    PetscCheck(hasFile, comm, PETSC_ERR_USER_INPUT, "%s needs -particles_radii_file", name.c_str());
    PetscCheck(!hasMin && !hasMax, comm, PETSC_ERR_USER_INPUT,
               "%s: -particles_radius_%s has no effect (the file's radii are used as they are)", name.c_str(),
               hasMin ? "min" : "max");
    PetscCall(ReadRadii(comm, file, values));
  } else {
    PetscCheck(!hasFile, comm, PETSC_ERR_USER_INPUT,
               "%s: -particles_radii_file has no effect (it needs -particles_radius_distribution file)",
               name.c_str());
  }
  // Unset bounds are ±3 standard deviations (set() chooses them): mark them with NaN.
  if (!hasMin) rmin = NAN;
  if (!hasMax) rmax = NAN;
  PetscCall(set(comm, k, mean, stddev, rmin, rmax, values));
  PetscFunctionReturn(0);
}

PetscErrorCode RadiusDistribution::set(MPI_Comm comm, Kind kind, double mean, double stddev, double rmin,
                                       double rmax, const std::vector<double> &values)
{
  PetscFunctionBeginUser;
  kind_ = kind;
  mean_ = mean;
  std_ = stddev;
  if (kind == Kind::File) {
    values_ = values;
    std::sort(values_.begin(), values_.end());
    min_ = values_.front();
    max_ = values_.back();
    PetscFunctionReturn(0);
  }
  if (kind != Kind::Uniform) {
    PetscCall(CheckPositive(comm, "-particles_radius_mean", mean));
    PetscCall(CheckNonNegative(comm, "-particles_radius_std", stddev));
  }
  if (kind == Kind::Lognormal) {
    sigma_ = std::sqrt(std::log1p(stddev * stddev / (mean * mean)));
    mu_ = std::log(mean) - 0.5 * sigma_ * sigma_;
    if (std::isnan(rmin)) rmin = std::exp(mu_ - 3 * sigma_);
    if (std::isnan(rmax)) rmax = std::exp(mu_ + 3 * sigma_);
  } else if (kind == Kind::Normal) {
    if (std::isnan(rmin)) rmin = mean - 3 * stddev;
    if (std::isnan(rmax)) rmax = mean + 3 * stddev;
    PetscCheck(rmin > 0.0, comm, PETSC_ERR_USER_INPUT,
               "-particles_radius_distribution normal: the smallest radius %s (-particles_radius_min, or "
               "mean - 3 std) must be positive",
               FormatReal(rmin).c_str());
  }
  PetscCall(CheckPositive(comm, "-particles_radius_min", rmin));
  PetscCall(CheckPositive(comm, "-particles_radius_max", rmax));
  PetscCheck(rmin <= rmax, comm, PETSC_ERR_USER_INPUT,
             "-particles_radius_min = %s is larger than -particles_radius_max = %s", FormatReal(rmin).c_str(),
             FormatReal(rmax).c_str());
  min_ = rmin;
  max_ = rmax;
  // Rejection needs a truncation window of reasonable probability (and a normal with std 0 is a
  // single size, which the window must hold).
  if (kind != Kind::Uniform) {
    const bool single = stddev == 0.0 && rmin <= mean && mean <= rmax;
    const double p = untruncatedCdf(rmax) - untruncatedCdf(rmin);
    PetscCheck(single || p > 1e-3, comm, PETSC_ERR_USER_INPUT,
               "-particles_radius_min %s and -particles_radius_max %s hold %s of the distribution (mean %s, "
               "std %s): widen them",
               FormatReal(rmin).c_str(), FormatReal(rmax).c_str(), FormatReal(p).c_str(), FormatReal(mean).c_str(),
               FormatReal(stddev).c_str());
  }
  PetscFunctionReturn(0);
}

double RadiusDistribution::standardNormal(SplitMix64 &rng) const
{
  // Box–Muller, one value per pair (the generator is cheap; a cached second value would make the
  // draws depend on the history of calls).
  const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

double RadiusDistribution::sample(SplitMix64 &rng) const
{
  switch (kind_) {
    case Kind::Uniform: return min_ + (max_ - min_) * rng.uniform();
    case Kind::File: return values_[(size_t)(rng.uniform() * (double)values_.size())];
    case Kind::Normal:
    case Kind::Lognormal:
      if (std_ == 0.0) return mean_;
      for (;;) {
        const double z = standardNormal(rng);
        const double r = kind_ == Kind::Normal ? mean_ + std_ * z : std::exp(mu_ + sigma_ * z);
        if (r >= min_ && r <= max_) return r;
      }
  }
  return 0.0;
}

double RadiusDistribution::untruncatedCdf(double r) const
{
  switch (kind_) {
    case Kind::Normal: return 0.5 * std::erfc(-(r - mean_) / (std_ * M_SQRT2));
    case Kind::Lognormal: return r <= 0.0 ? 0.0 : 0.5 * std::erfc(-(std::log(r) - mu_) / (sigma_ * M_SQRT2));
    default: return 0.0;
  }
}

double RadiusDistribution::cdf(double r) const
{
  if (r < min_) return 0.0;
  if (r >= max_) return 1.0;
  switch (kind_) {
    case Kind::Uniform: return (r - min_) / (max_ - min_);
    case Kind::File:
      return (double)(std::upper_bound(values_.begin(), values_.end(), r) - values_.begin()) / (double)values_.size();
    default: {
      const double lo = untruncatedCdf(min_), hi = untruncatedCdf(max_);
      return (untruncatedCdf(r) - lo) / (hi - lo);
    }
  }
}

}  // namespace compax
