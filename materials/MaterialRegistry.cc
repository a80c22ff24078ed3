#include "materials/MaterialRegistry.hh"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "materials/LinearElastic.hh"
#include "materials/NeoHookean.hh"
#include "materials/Rankine.hh"
#include "materials/VonMises.hh"

namespace compax {

// The registered models, one line each. Their order is that of knownMaterialModels() and of the
// parameters in -help; a new model goes at the end so that existing listings keep their order.
template <int dim>
const std::vector<ModelSpec<dim>> &registeredMaterialModels() {
  static const std::vector<ModelSpec<dim>> models = {
      LinearElastic<dim>::spec(),
      VonMises<dim>::spec(),
      Rankine<dim>::spec(),
      NeoHookean<dim>::spec(),
  };
  return models;
}

namespace {

int parameterIndex(const std::vector<ParameterSpec> &specs, const char *key) {
  for (size_t i = 0; i < specs.size(); ++i)
    if (std::strcmp(specs[i].key, key) == 0) return (int)i;
  return -1;
}

// The parameters of all registered models, each key once, in the order of first declaration. A
// key that two models share must mean the same to both (help text and bound): -help shows it once.
template <int dim>
PetscErrorCode allParameters(MPI_Comm comm, std::vector<ParameterSpec> &all) {
  PetscFunctionBeginUser;
  all.clear();
  for (const ModelSpec<dim> &m : registeredMaterialModels<dim>())
    for (const ParameterSpec &s : m.parameters) {
      const int i = parameterIndex(all, s.key);
      if (i < 0) {
        all.push_back(s);
        continue;
      }
      PetscCheck(std::strcmp(all[i].help, s.help) == 0 && all[i].bound == s.bound, comm, PETSC_ERR_PLIB,
                 "material model '%s' declares parameter '%s' with another help text or bound than an earlier model",
                 m.model, s.key);
    }
  PetscFunctionReturn(0);
}

// Checks a value the user gave (or not) for one parameter of material n's model.
PetscErrorCode checkParameter(MPI_Comm comm, const char *n, const ParameterSpec &spec, PetscReal v, PetscBool set) {
  PetscFunctionBeginUser;
  const char *key = spec.key;
  PetscCheck(set, comm, PETSC_ERR_USER_INPUT, "material '%s': -mat_%s_%s is required", n, n, key);
  // The value is formatted here because PETSc's own %g appends a '.' to integral values ("-1.").
  char value[32];
  std::snprintf(value, sizeof(value), "%g", (double)v);
  PetscCheck(std::isfinite(v), comm, PETSC_ERR_USER_INPUT, "material '%s': -mat_%s_%s = %s must be finite", n, n, key,
             value);
  // No material parameter in N, mm, s, tonne comes near 1e30 (moduli ~1e6 MPa, densities ~1e-8
  // t/mm^3); beyond it the energies and stable steps, which square the moduli, overflow (E = 1e300
  // ran into an infinite stable-step bound instead of an error naming E).
  PetscCheck(std::fabs(v) <= 1e30, comm, PETSC_ERR_USER_INPUT,
             "material '%s': -mat_%s_%s = %s is beyond 1e30, outside any material in N, mm, s and tonne", n, n, key,
             value);
  // Comparisons are written so that NaN fails them.
  switch (spec.bound) {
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
  PetscFunctionReturn(0);
}

std::string joinedModelNames() {
  std::string s;
  for (const auto &m : knownMaterialModels()) s += (s.empty() ? "" : ", ") + m;
  return s;
}

}  // namespace

std::vector<std::string> knownMaterialModels() {
  std::vector<std::string> names;
  for (const auto &m : registeredMaterialModels<3>()) names.emplace_back(m.model);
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
  std::vector<ParameterSpec> all;
  PetscCall(allParameters<dim>(comm, all));
  std::vector<PetscReal> value(all.size(), 0.0);
  std::vector<PetscBool> set(all.size(), PETSC_FALSE);

  // Validation happens after PetscOptionsEnd(): returning from inside the block would skip its
  // cleanup.
  PetscOptionsBegin(comm, prefix.c_str(), title.c_str(), "Material");
  PetscCall(PetscOptionsString("-model", modelHelp.c_str(), "CreateMaterial", "", model, sizeof(model), &modelSet));
  for (size_t i = 0; i < all.size(); ++i) {
    const std::string option = std::string("-") + all[i].key;
    PetscCall(PetscOptionsReal(option.c_str(), all[i].help, "CreateMaterial", value[i], &value[i], &set[i]));
  }
  PetscOptionsEnd();

  PetscCheck(modelSet, comm, PETSC_ERR_USER_INPUT, "material '%s': -mat_%s_model is required (known: %s)", n, n,
             known.c_str());
  const ModelSpec<dim> *spec = nullptr;
  for (const auto &m : registeredMaterialModels<dim>())
    if (std::strcmp(m.model, model) == 0) spec = &m;
  PetscCheck(spec, comm, PETSC_ERR_USER_INPUT, "material '%s': unknown -mat_%s_model '%s' (known: %s)", n, n, model,
             known.c_str());

  ParameterValues p;
  for (const ParameterSpec &s : spec->parameters) {
    const int i = parameterIndex(all, s.key);
    PetscCall(checkParameter(comm, n, s, value[i], set[i]));
    p.set(s.key, value[i]);
  }
  mat = spec->create(name, p);
  PetscFunctionReturn(0);
}

template const std::vector<ModelSpec<2>> &registeredMaterialModels<2>();
template const std::vector<ModelSpec<3>> &registeredMaterialModels<3>();
template PetscErrorCode CreateMaterial<2>(MPI_Comm, const std::string &, std::unique_ptr<Material<2>> &);
template PetscErrorCode CreateMaterial<3>(MPI_Comm, const std::string &, std::unique_ptr<Material<3>> &);

}  // namespace compax
