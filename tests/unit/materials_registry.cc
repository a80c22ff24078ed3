// Unit tests of the material registry: creation from -mat_<name>_* options, the exact error
// messages users see for bad input, and the -help listing.
#include "materials/MaterialRegistry.hh"

#include <cstdarg>
#include <cstdio>

#include "PetscTestMain.hh"
#include "materials/Fracturing.hh"
#include "materials/LinearElastic.hh"
#include "materials/Rankine.hh"
#include "materials/VonMises.hh"

using namespace compax;
using compax::test::PetscErrorCapture;
using compax::test::ScopedOptions;

namespace {

// Runs CreateMaterial<dim> with the given options and returns the error message ("" on success).
template <int dim>
std::string creationError(const char *options, const std::string &name, std::unique_ptr<Material<dim>> &mat) {
  ScopedOptions opts(options);
  PetscErrorCapture capture;
  const PetscErrorCode ierr = CreateMaterial<dim>(PETSC_COMM_WORLD, name, mat);
  if (ierr) {
    EXPECT_EQ(ierr, PETSC_ERR_USER_INPUT) << capture.message();
  }
  return ierr ? capture.message() : std::string();
}

std::string creationError3(const char *options, const std::string &name) {
  std::unique_ptr<Material<3>> mat;
  const std::string message = creationError<3>(options, name, mat);
  EXPECT_EQ(message.empty(), mat != nullptr);
  return message;
}

// The models registered today, in their registration order; models registered later follow them.
const std::vector<std::string> kExistingModels = {"elastic", "von_mises", "rankine"};

// The "(known: ...)" tail of the model messages: every registered model, in registration order.
std::string known() {
  std::string s;
  for (const std::string &m : knownMaterialModels()) s += (s.empty() ? "" : ", ") + m;
  return "(known: " + s + ")";
}

// Options describing material "r" of the given model with its representative parameters, leaving
// out the parameter `omit` and giving `override` the value `value` (formatted to round-trip).
template <int dim>
std::string representativeOptions(const ModelSpec<dim> &spec, const std::string &omit = "",
                                  const std::string &override = "", double value = 0.0) {
  std::string opts = std::string("-mat_r_model ") + spec.model;
  char buf[64];
  for (const ParameterSpec &s : spec.parameters) {
    if (s.key == omit) continue;
    std::snprintf(buf, sizeof(buf), " -mat_r_%s %.17g", s.key, s.key == override ? value : s.representative);
    opts += buf;
  }
  return opts;
}

const char *kVonMises =
    "-mat_x_model von_mises -mat_x_E 70000 -mat_x_nu 0.33 -mat_x_density 2.7e-9 -mat_x_yield_stress 100 "
    "-mat_x_hardening_modulus 500";

}  // namespace

// Requirement: a complete elastic description creates a LinearElastic with exactly those values,
// name and model, for dim = 2 and 3.
TEST(MaterialRegistry, CreatesElastic) {
  const char *opts = "-mat_steel_model elastic -mat_steel_E 210000 -mat_steel_nu 0.3 -mat_steel_density 7.85e-9";
  std::unique_ptr<Material<2>> m2;
  EXPECT_EQ(creationError<2>(opts, "steel", m2), "");
  ASSERT_NE(dynamic_cast<LinearElastic<2> *>(m2.get()), nullptr);
  EXPECT_EQ(m2->youngsModulus(), 210000.0);
  EXPECT_EQ(m2->poissonRatio(), 0.3);
  EXPECT_EQ(m2->density(), 7.85e-9);
  EXPECT_EQ(m2->name(), "steel");
  EXPECT_EQ(m2->model(), "elastic");
  EXPECT_EQ(m2->historySize(), 0);
  std::unique_ptr<Material<3>> m3;
  EXPECT_EQ(creationError<3>(opts, "steel", m3), "");
  ASSERT_NE(dynamic_cast<LinearElastic<3> *>(m3.get()), nullptr);
}

// Requirement: a complete rankine description creates a brittle material with those values, an
// elastic bulk (no history, the elastic stress) and its fracture parameters.
TEST(MaterialRegistry, CreatesRankine) {
  const char *opts = "-mat_b_model rankine -mat_b_E 5e5 -mat_b_nu 0.2 -mat_b_density 2e-9 "
                     "-mat_b_tensile_strength 0.2 -mat_b_fracture_energy 0.002";
  std::unique_ptr<Material<2>> m;
  EXPECT_EQ(creationError<2>(opts, "b", m), "");
  ASSERT_NE(dynamic_cast<Rankine<2> *>(m.get()), nullptr);
  EXPECT_EQ(m->model(), "rankine");
  EXPECT_EQ(m->name(), "b");
  const Fracturing *f = fracturing(*m);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->tensileStrength(), 0.2);
  EXPECT_EQ(f->fractureEnergy(), 0.002);
  EXPECT_EQ(m->historySize(), 0);
  LinearElastic<2> ref("ref", 5e5, 0.2, 2e-9);
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  H(0, 0) = 1e-3, H(0, 1) = 2e-4, H(1, 1) = -5e-4;
  PointResponse<2> a, b;
  m->evaluate(Kinematics::Finite, H, nullptr, nullptr, a, true);
  ref.evaluate(Kinematics::Finite, H, nullptr, nullptr, b, true);
  EXPECT_EQ((a.P - b.P).norm(), 0.0);
  EXPECT_EQ((a.A - b.A).norm(), 0.0);
  // Elastic materials do not fracture.
  std::unique_ptr<Material<2>> e;
  EXPECT_EQ(creationError<2>("-mat_e_model elastic -mat_e_E 1 -mat_e_nu 0.3 -mat_e_density 1", "e", e), "");
  EXPECT_EQ(fracturing(*e), nullptr);
}

// Requirement: a complete von Mises description creates a VonMises with those values.
TEST(MaterialRegistry, CreatesVonMises) {
  std::unique_ptr<Material<3>> mat;
  EXPECT_EQ(creationError<3>(kVonMises, "x", mat), "");
  const auto *vm = dynamic_cast<VonMises<3> *>(mat.get());
  ASSERT_NE(vm, nullptr);
  EXPECT_EQ(vm->initialYieldStress(), 100.0);
  EXPECT_EQ(vm->hardeningModulus(), 500.0);
  EXPECT_EQ(vm->model(), "von_mises");
  EXPECT_EQ(vm->historySize(), 8);
  std::unique_ptr<Material<2>> m2;
  EXPECT_EQ(creationError<2>(kVonMises, "x", m2), "");
  EXPECT_NE(dynamic_cast<VonMises<2> *>(m2.get()), nullptr);
}

// Requirement: hardening_modulus = 0 (perfect plasticity) is valid.
TEST(MaterialRegistry, ZeroHardeningAccepted) {
  EXPECT_EQ(creationError3("-mat_x_model von_mises -mat_x_E 1 -mat_x_nu 0 -mat_x_density 1 -mat_x_yield_stress 1 "
                           "-mat_x_hardening_modulus 0",
                           "x"),
            "");
}

// Requirement: every required parameter, density included, is reported by name when missing.
TEST(MaterialRegistry, MissingParametersAreErrors) {
  EXPECT_EQ(creationError3("-mat_soft_ductile_model von_mises -mat_soft_ductile_nu 0.3 -mat_soft_ductile_density 1 "
                           "-mat_soft_ductile_yield_stress 1 -mat_soft_ductile_hardening_modulus 1",
                           "soft_ductile"),
            "material 'soft_ductile': -mat_soft_ductile_E is required");
  EXPECT_EQ(creationError3("-mat_x_model elastic -mat_x_E 1 -mat_x_nu 0.3", "x"),
            "material 'x': -mat_x_density is required");
  EXPECT_EQ(creationError3("-mat_x_model von_mises -mat_x_E 1 -mat_x_nu 0.3 -mat_x_density 1 -mat_x_yield_stress 1", "x"),
            "material 'x': -mat_x_hardening_modulus is required");
  EXPECT_EQ(creationError3("-mat_x_E 1 -mat_x_nu 0.3 -mat_x_density 1", "x"),
            "material 'x': -mat_x_model is required " + known());
  // Options of another material do not count.
  EXPECT_EQ(creationError3("-mat_y_model elastic -mat_y_E 1 -mat_y_nu 0.3 -mat_y_density 1", "x"),
            "material 'x': -mat_x_model is required " + known());
}

// Requirement: out-of-range values are rejected with the value and the admissible range.
TEST(MaterialRegistry, OutOfRangeValuesAreErrors) {
  EXPECT_EQ(creationError3("-mat_x_model elastic -mat_x_E 1 -mat_x_nu 0.5 -mat_x_density 1", "x"),
            "material 'x': -mat_x_nu = 0.5 must be in (-1, 0.5)");
  EXPECT_EQ(creationError3("-mat_x_model elastic -mat_x_E 1 -mat_x_nu -1 -mat_x_density 1", "x"),
            "material 'x': -mat_x_nu = -1 must be in (-1, 0.5)");
  EXPECT_EQ(creationError3("-mat_x_model elastic -mat_x_E 0 -mat_x_nu 0.3 -mat_x_density 1", "x"),
            "material 'x': -mat_x_E = 0 must be positive");
  EXPECT_EQ(creationError3("-mat_x_model elastic -mat_x_E 1 -mat_x_nu 0.3 -mat_x_density -2", "x"),
            "material 'x': -mat_x_density = -2 must be positive");
  EXPECT_EQ(creationError3("-mat_x_model von_mises -mat_x_E 1 -mat_x_nu 0.3 -mat_x_density 1 -mat_x_yield_stress -1 "
                           "-mat_x_hardening_modulus 1",
                           "x"),
            "material 'x': -mat_x_yield_stress = -1 must be positive");
  EXPECT_EQ(creationError3("-mat_x_model von_mises -mat_x_E 1 -mat_x_nu 0.3 -mat_x_density 1 -mat_x_yield_stress 0 "
                           "-mat_x_hardening_modulus 1",
                           "x"),
            "material 'x': -mat_x_yield_stress = 0 must be positive");
  EXPECT_EQ(creationError3("-mat_x_model von_mises -mat_x_E 1 -mat_x_nu 0.3 -mat_x_density 1 -mat_x_yield_stress 1 "
                           "-mat_x_hardening_modulus -3",
                           "x"),
            "material 'x': -mat_x_hardening_modulus = -3 must be non-negative");
}

// Requirement: an unknown model names the known ones. A parameter of another model is accepted and
// ignored, so a model can be switched on the command line over a defaults table that sets the old
// model's parameters.
TEST(MaterialRegistry, UnknownModelAndForeignParameters) {
  EXPECT_EQ(creationError3("-mat_x_model foo -mat_x_E 1 -mat_x_nu 0.3 -mat_x_density 1", "x"),
            "material 'x': unknown -mat_x_model 'foo' " + known());
  std::unique_ptr<Material<3>> mat;
  EXPECT_EQ(creationError<3>("-mat_x_model elastic -mat_x_E 1 -mat_x_nu 0.3 -mat_x_density 1 -mat_x_yield_stress 5",
                             "x", mat),
            "");
  EXPECT_NE(dynamic_cast<LinearElastic<3> *>(mat.get()), nullptr);
  const std::vector<std::string> models = knownMaterialModels();
  ASSERT_GE(models.size(), kExistingModels.size());
  EXPECT_EQ(std::vector<std::string>(models.begin(), models.begin() + kExistingModels.size()), kExistingModels);
}

// Requirement: every registered model is created, for dim = 2 and 3, from its representative
// parameters given as options, with that name, model and those elastic constants.
template <int dim>
void checkRepresentativeCreation() {
  for (const ModelSpec<dim> &spec : registeredMaterialModels<dim>()) {
    std::unique_ptr<Material<dim>> mat;
    ASSERT_EQ(creationError<dim>(representativeOptions(spec).c_str(), "r", mat), "") << spec.model;
    ASSERT_NE(mat, nullptr) << spec.model;
    EXPECT_EQ(mat->model(), spec.model);
    EXPECT_EQ(mat->name(), "r");
    for (const ParameterSpec &s : spec.parameters) {
      const std::string key = s.key;
      if (key == "E") EXPECT_EQ(mat->youngsModulus(), s.representative) << spec.model;
      if (key == "nu") EXPECT_EQ(mat->poissonRatio(), s.representative) << spec.model;
      if (key == "density") EXPECT_EQ(mat->density(), s.representative) << spec.model;
    }
  }
}
TEST(MaterialRegistry, EveryModelFromRepresentativeParameters) {
  checkRepresentativeCreation<2>();
  checkRepresentativeCreation<3>();
}

// Requirement: for every registered model, each of its parameters is required (the message names
// the option) and a value outside its bound is refused with the bound's message.
TEST(MaterialRegistry, EveryParameterIsRequiredAndBounded) {
  for (const ModelSpec<3> &spec : registeredMaterialModels<3>())
    for (const ParameterSpec &s : spec.parameters) {
      const std::string option = std::string("-mat_r_") + s.key;
      EXPECT_EQ(creationError3(representativeOptions(spec, s.key).c_str(), "r"),
                "material 'r': " + option + " is required");
      const double bad = s.bound == Bound::PoissonRange ? 0.5 : (s.bound == Bound::Positive ? 0.0 : -1.0);
      const std::string expected = s.bound == Bound::PoissonRange ? " = 0.5 must be in (-1, 0.5)"
                                   : s.bound == Bound::Positive    ? " = 0 must be positive"
                                                                   : " = -1 must be non-negative";
      EXPECT_EQ(creationError3(representativeOptions(spec, "", s.key, bad).c_str(), "r"),
                "material 'r': " + option + expected);
    }
}

namespace {
std::string gHelp;
PetscErrorCode captureHelp(MPI_Comm, const char format[], ...) {
  char buf[4096];
  va_list args;
  va_start(args, format);
  vsnprintf(buf, sizeof(buf), format, args);
  va_end(args);
  gHelp += buf;
  return 0;
}
}  // namespace

// Requirement: -help lists every option of every model under the material's prefix, so a user can
// discover them (even those the chosen model does not use). PETSc only honours -help when it comes
// through PetscOptionsInsert (as from the command line), so the options are inserted that way.
TEST(MaterialRegistry, HelpListsAllOptions) {
  const char *argv0[] = {"materials_registry", "-help", "-mat_h_model", "elastic", "-mat_h_E", "1",
                         "-mat_h_nu", "0.2", "-mat_h_density", "1"};
  int argc = sizeof(argv0) / sizeof(argv0[0]);
  char **argv = const_cast<char **>(argv0);
  PetscOptions options;
  ASSERT_EQ(PetscOptionsCreate(&options), 0);
  ASSERT_EQ(PetscOptionsInsert(options, &argc, &argv, nullptr), 0);
  ASSERT_EQ(PetscOptionsPush(options), 0);
  auto *saved = PetscHelpPrintf;
  PetscHelpPrintf = captureHelp;
  gHelp.clear();
  std::unique_ptr<Material<3>> mat;
  EXPECT_EQ(CreateMaterial<3>(PETSC_COMM_WORLD, "h", mat), 0);
  PetscHelpPrintf = saved;
  PetscOptionsPop();
  PetscOptionsDestroy(&options);
  for (const char *opt : {"-mat_h_model", "-mat_h_E ", "-mat_h_nu", "-mat_h_density", "-mat_h_yield_stress",
                          "-mat_h_hardening_modulus", "-mat_h_tensile_strength", "-mat_h_fracture_energy"})
    EXPECT_NE(gHelp.find(opt), std::string::npos) << opt << "\n" << gHelp;
  for (const ModelSpec<3> &spec : registeredMaterialModels<3>())
    for (const ParameterSpec &s : spec.parameters) {
      const std::string opt = std::string("-mat_h_") + s.key + " ";
      EXPECT_NE(gHelp.find(opt), std::string::npos) << opt << "\n" << gHelp;
      EXPECT_NE(gHelp.find(s.help), std::string::npos) << s.help << "\n" << gHelp;
    }
}
