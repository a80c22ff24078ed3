// What a constitutive model tells the registry (materials/MaterialRegistry.hh) about itself: its
// name, the parameters it reads from -mat_<name>_<key>, and the factory that builds it from their
// values. Each model defines its spec next to its class (a static spec() in its own .cc), so a new
// model touches its own files, its test and one line of the registry's list, and the option
// parsing, -help listing and validation stay in one place.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "materials/Material.hh"

namespace compax {

// Admissible range of a parameter; the registry's message for a violation names it.
enum class Bound { Positive, NonNegative, PoissonRange };

struct ParameterSpec {
  const char *key;   // option name without prefix and dash
  const char *help;  // shown by -help
  Bound bound;
  // A typical admissible value. The unit tests build every registered model from these and run
  // it through states at strains of 3e-4 to 5e-4, which must stay elastic, and of 0.03 to 0.4,
  // beyond yield for a plastic model (tests/unit/materials_tangent.cc).
  double representative;
};

// The elastic constants every model declares (Material<dim> reports them for penalty scaling and
// stable time steps). One key and one help text for all models, so that -help lists each once and
// a value set for one model means the same for another; the representative values are the model's.
inline std::vector<ParameterSpec> elasticConstantSpecs(double E, double nu, double density) {
  return {{"E", "Young's modulus (MPa) [required]", Bound::Positive, E},
          {"nu", "Poisson's ratio, in (-1, 0.5) [required]", Bound::PoissonRange, nu},
          {"density", "Mass density (t/mm^3) [required]", Bound::Positive, density}};
}

// The validated values of the parameters one model declared, by key.
class ParameterValues {
 public:
  void set(const std::string &key, double value) { values_[key] = value; }
  // Asking for a key the model did not declare is a programming error: std::map::at throws.
  double operator[](const std::string &key) const { return values_.at(key); }

 private:
  std::map<std::string, double> values_;
};

template <int dim>
struct ModelSpec {
  const char *model;                      // value of -mat_<name>_model
  std::vector<ParameterSpec> parameters;  // all required, validated in this order
  std::unique_ptr<Material<dim>> (*create)(const std::string &name, const ParameterValues &p);
};

// The spec of a model whose parameters are the elastic constants alone, built as
// Model<dim>(name, E, nu, density).
template <template <int> class Model, int dim>
ModelSpec<dim> elasticModelSpec(const char *model, double E, double nu, double density) {
  return {model, elasticConstantSpecs(E, nu, density),
          [](const std::string &name, const ParameterValues &p) -> std::unique_ptr<Material<dim>> {
            return std::make_unique<Model<dim>>(name, p["E"], p["nu"], p["density"]);
          }};
}

}  // namespace compax
