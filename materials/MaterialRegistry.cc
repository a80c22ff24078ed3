#include "materials/MaterialRegistry.hh"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "materials/LinearElastic.hh"
#include "materials/Rankine.hh"
#include "materials/VonMises.hh"

namespace compax {

namespace {

enum class Bound { Positive, NonNegative, PoissonRange };

struct ParameterSpec {
  const char *key;   // option name without prefix and dash
  const char *help;  // shown by -help
  Bound bound;
};

// Union of the parameters of all models. Every entry is queried for every material (so -help shows
// all of them); each model then says which ones it uses.
constexpr ParameterSpec kParameters[] = {
    {"E", "Young's modulus (MPa) [required]", Bound::Positive},
    {"nu", "Poisson's ratio, in (-1, 0.5) [required]", Bound::PoissonRange},
    {"density", "Mass density (t/mm^3) [required]", Bound::Positive},
    {"yield_stress", "Initial yield stress sigma_y0 (MPa) [von_mises, required]", Bound::Positive},
    {"hardening_modulus",
     "Linear isotropic hardening dsigma_y/d(equivalent log plastic strain) (MPa) [von_mises, required]",
     Bound::NonNegative},
    {"tensile_strength", "Tensile strength f_t of the cohesive links (MPa) [rankine, required]", Bound::Positive},
    {"fracture_energy", "Fracture energy G_f, dissipated per unit crack area (N mm/mm^2) [rankine, required]",
     Bound::Positive},
};
constexpr int kNumParameters = sizeof(kParameters) / sizeof(kParameters[0]);

int parameterIndex(const char *key) {
  for (int i = 0; i < kNumParameters; ++i)
    if (std::strcmp(kParameters[i].key, key) == 0) return i;
  return -1;
}

struct ParameterValues {
  PetscReal value[kNumParameters] = {};
  PetscBool set[kNumParameters] = {};
  // Only called for parameters the model declares, which validation has already required.
  double operator[](const char *key) const { return value[parameterIndex(key)]; }
};

template <int dim>
struct ModelEntry {
  const char *model;
  std::vector<const char *> parameters;  // required, validated in this order
  std::unique_ptr<Material<dim>> (*create)(const std::string &name, const ParameterValues &p);
};

// The registration table. A new model adds its parameters to kParameters and a row
// here; the option parsing, -help listing and validation below need no change.
template <int dim>
const std::vector<ModelEntry<dim>> &modelTable() {
  static const std::vector<ModelEntry<dim>> table = {
      {"elastic",
       {"E", "nu", "density"},
       [](const std::string &name, const ParameterValues &p) -> std::unique_ptr<Material<dim>> {
         return std::make_unique<LinearElastic<dim>>(name, p["E"], p["nu"], p["density"]);
       }},
      {"von_mises",
       {"E", "nu", "density", "yield_stress", "hardening_modulus"},
       [](const std::string &name, const ParameterValues &p) -> std::unique_ptr<Material<dim>> {
         return std::make_unique<VonMises<dim>>(name, p["E"], p["nu"], p["density"], p["yield_stress"],
                                                p["hardening_modulus"]);
       }},
      {"rankine",
       {"E", "nu", "density", "tensile_strength", "fracture_energy"},
       [](const std::string &name, const ParameterValues &p) -> std::unique_ptr<Material<dim>> {
         return std::make_unique<Rankine<dim>>(name, p["E"], p["nu"], p["density"], p["tensile_strength"],
                                               p["fracture_energy"]);
       }},
  };
  return table;
}

std::string joinedModelNames() {
  std::string s;
  for (const auto &m : knownMaterialModels()) s += (s.empty() ? "" : ", ") + m;
  return s;
}

}  // namespace

std::vector<std::string> knownMaterialModels() {
  std::vector<std::string> names;
  for (const auto &e : modelTable<3>()) names.emplace_back(e.model);
  return names;
}

template <int dim>
PetscErrorCode CreateMaterial(MPI_Comm comm, const std::string &name, std::unique_ptr<Material<dim>> &mat) {
  PetscFunctionBeginUser;
  PetscCheck(!name.empty(), comm, PETSC_ERR_USER_INPUT, "material name must not be empty");
  const char *n = name.c_str();
  const std::string known = joinedModelNames();
  const std::string prefix = "mat_" + name + "_";
  const std::string title = "Material '" + name + "'";
  const std::string modelHelp = "Constitutive model (" + known + ")";
  char model[64] = "";
  PetscBool modelSet = PETSC_FALSE;
  ParameterValues p;

  // Validation happens after PetscOptionsEnd(): returning from inside the block would skip its
  // cleanup.
  PetscOptionsBegin(comm, prefix.c_str(), title.c_str(), "Material");
  PetscCall(PetscOptionsString("-model", modelHelp.c_str(), "CreateMaterial", "", model, sizeof(model), &modelSet));
  for (int i = 0; i < kNumParameters; ++i) {
    const std::string option = std::string("-") + kParameters[i].key;
    PetscCall(PetscOptionsReal(option.c_str(), kParameters[i].help, "CreateMaterial", p.value[i], &p.value[i], &p.set[i]));
  }
  PetscOptionsEnd();

  PetscCheck(modelSet, comm, PETSC_ERR_USER_INPUT, "material '%s': -mat_%s_model is required (known: %s)", n, n,
             known.c_str());
  const ModelEntry<dim> *entry = nullptr;
  for (const auto &e : modelTable<dim>())
    if (std::strcmp(e.model, model) == 0) entry = &e;
  PetscCheck(entry, comm, PETSC_ERR_USER_INPUT, "material '%s': unknown -mat_%s_model '%s' (known: %s)", n, n, model,
             known.c_str());

  for (const char *key : entry->parameters) {
    const int i = parameterIndex(key);
    const PetscReal v = p.value[i];
    PetscCheck(p.set[i], comm, PETSC_ERR_USER_INPUT, "material '%s': -mat_%s_%s is required", n, n, key);
    // The value is formatted here because PETSc's own %g appends a '.' to integral values ("-1.").
    char value[32];
    std::snprintf(value, sizeof(value), "%g", (double)v);
    PetscCheck(std::isfinite(v), comm, PETSC_ERR_USER_INPUT, "material '%s': -mat_%s_%s = %s must be finite", n, n, key,
               value);
    // Comparisons are written so that NaN fails them.
    switch (kParameters[i].bound) {
      case Bound::Positive:
        PetscCheck(v > 0.0, comm, PETSC_ERR_USER_INPUT, "material '%s': -mat_%s_%s = %s must be positive", n, n, key,
                   value);
        break;
      case Bound::NonNegative:
        PetscCheck(v >= 0.0, comm, PETSC_ERR_USER_INPUT, "material '%s': -mat_%s_%s = %s must be non-negative", n, n,
                   key, value);
        break;
      case Bound::PoissonRange:
        PetscCheck(v > -1.0 && v < 0.5, comm, PETSC_ERR_USER_INPUT,
                   "material '%s': -mat_%s_%s = %s must be in (-1, 0.5)", n, n, key, value);
        break;
    }
  }
  mat = entry->create(name, p);
  PetscFunctionReturn(0);
}

template PetscErrorCode CreateMaterial<2>(MPI_Comm, const std::string &, std::unique_ptr<Material<2>> &);
template PetscErrorCode CreateMaterial<3>(MPI_Comm, const std::string &, std::unique_ptr<Material<3>> &);

}  // namespace compax
