#include "solver/CommandLine.hh"

#include <sys/stat.h>
#include <yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "materials/MaterialRegistry.hh"
#include "solver/scene/Scene.hh"
#include "utils/Format.hh"

namespace compax {

namespace {

// Parse YAML completely with libyaml: PETSc's own reader aborts inside PetscInitialize with a long
// traceback, so malformed scenes are caught here first with the line and the reason. `what` names
// the input in messages ("scene file 'x.yaml'").
bool CheckYAML(yaml_parser_t &parser, const std::string &what, std::string &msg)
{
  bool ok = true, done = false, seenRoot = false;
  // The root mapping's keys, with their lines: a repeated key would silently replace the first
  // (measured: a repeated particles_radii ran to a force of 0).
  int depth = 0;
  bool expectKey = true;
  std::map<std::string, int> keyLine;
  while (ok && !done) {
    yaml_event_t ev;
    if (!yaml_parser_parse(&parser, &ev)) {
      std::ostringstream s;
      s << what << ": malformed YAML at line " << parser.problem_mark.line + 1 << ", column "
        << parser.problem_mark.column + 1 << ": " << (parser.problem ? parser.problem : "parse error");
      // Where the unfinished construct began (an unclosed '[' is only noticed at the end).
      if (parser.context)
        s << " (" << parser.context << " at line " << parser.context_mark.line + 1 << ", column "
          << parser.context_mark.column + 1 << ")";
      msg = s.str();
      ok = false;
      break;
    }
    // The first node of the document must be a mapping of option names to values.
    if (!seenRoot && (ev.type == YAML_MAPPING_START_EVENT || ev.type == YAML_SEQUENCE_START_EVENT ||
                      ev.type == YAML_SCALAR_EVENT)) {
      seenRoot = true;
      if (ev.type != YAML_MAPPING_START_EVENT) {
        std::ostringstream s;
        s << what << ": line " << ev.start_mark.line + 1
          << ": the top level must be a mapping of option names to values";
        msg = s.str();
        ok = false;
      }
    }
    if (ok && ev.type == YAML_SCALAR_EVENT && depth == 1) {
      if (expectKey) {
        const std::string key((const char *)ev.data.scalar.value, ev.data.scalar.length);
        const int line = (int)ev.start_mark.line + 1;
        const auto [it, fresh] = keyLine.emplace(key, line);
        if (!fresh) {
          std::ostringstream s;
          s << what << ": line " << line << ": '" << key << "' is given again (first at line " << it->second
            << "); give each option once";
          msg = s.str();
          ok = false;
        }
      }
      expectKey = !expectKey;
    } else if (ev.type == YAML_MAPPING_START_EVENT || ev.type == YAML_SEQUENCE_START_EVENT) {
      ++depth;
    } else if (ev.type == YAML_MAPPING_END_EVENT || ev.type == YAML_SEQUENCE_END_EVENT) {
      if (--depth == 1) expectKey = true;  // a nested value ended: a key comes next
    }
    done = ev.type == YAML_STREAM_END_EVENT;
    yaml_event_delete(&ev);
  }
  return ok;
}

// A regular file that can be read: otherwise msg is "<kind> '<file>': <reason>".
bool CheckReadableFile(const std::string &file, const char *kind, std::string &msg)
{
  struct stat st;
  const std::string what = std::string(kind) + " '" + file + "'";
  if (stat(file.c_str(), &st) != 0) {
    msg = what + ": " + std::strerror(errno);
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    msg = what + ": is a directory, not a file";
    return false;
  }
  std::ifstream probe(file);
  if (!probe.good()) {
    msg = what + ": cannot be read: " + std::strerror(errno);
    return false;
  }
  return true;
}

bool CheckYAMLFile(const std::string &file, const char *kind, std::string &msg)
{
  if (!CheckReadableFile(file, kind, msg)) return false;
  FILE *fp = std::fopen(file.c_str(), "rb");
  if (!fp) {
    msg = std::string(kind) + " '" + file + "': " + std::strerror(errno);
    return false;
  }
  // libyaml reads UTF-16 (by its byte-order mark) but PETSc's loader does not, and failed with a
  // 17-line traceback: a byte-order mark of UTF-16 or a NUL byte in the first block says so first.
  unsigned char head[4096];
  const size_t n = std::fread(head, 1, sizeof(head), fp);
  const bool utf16 = n >= 2 && ((head[0] == 0xFF && head[1] == 0xFE) || (head[0] == 0xFE && head[1] == 0xFF));
  if (utf16 || std::memchr(head, 0, n)) {
    msg = std::string(kind) + " '" + file + "' is not UTF-8 text (" + (utf16 ? "it is UTF-16" : "it holds NUL bytes") +
          "): save it as UTF-8";
    std::fclose(fp);
    return false;
  }
  std::rewind(fp);
  yaml_parser_t parser;
  yaml_parser_initialize(&parser);
  yaml_parser_set_input_file(&parser, fp);
  const bool ok = CheckYAML(parser, std::string(kind) + " '" + file + "'", msg);
  yaml_parser_delete(&parser);
  std::fclose(fp);
  return ok;
}

// The option of the database whose value (or one comma-separated item of it) is `value`; "" if
// none. Values never contain blanks in compax input, so the " -key value ..." dump splits cleanly.
std::string OptionHolding(const std::string &value)
{
  char *all = nullptr;
  if (PetscOptionsGetAll(nullptr, &all) || !all) return "";
  std::istringstream in(all);
  std::string tok, key, found;
  while (found.empty() && in >> tok) {
    if (tok.size() > 1 && tok[0] == '-' && std::isalpha((unsigned char)tok[1])) {
      key = tok;
      continue;
    }
    std::istringstream items(tok);
    if (tok == value && !key.empty()) found = key;
    for (std::string item; std::getline(items, item, ',');)
      if (item == value && !key.empty()) found = key;
  }
  PetscFree(all);
  return found;
}

// PETSc reports a value that does not parse by the value alone ("Input string abc has no numeric
// value"): name the option that holds it.
std::string NameUnparsableValue(const std::string &m)
{
  static const struct {
    const char *head, *tail, *what;
  } forms[] = {{"Input string ", " has no numeric value", "a number"},
               {"Input string ", " has no integer value", "an integer"},
               {"Unknown logical value: ", "", "a boolean (true/false, yes/no, 1/0)"}};
  for (const auto &f : forms) {
    const size_t h = std::strlen(f.head);
    if (m.compare(0, h, f.head) != 0) continue;
    const size_t end = *f.tail ? m.find(f.tail, h) : m.size();
    if (end == std::string::npos) continue;
    const std::string value = m.substr(h, end - h), option = OptionHolding(value);
    // A YAML list (or a comma list) where one number is expected arrives as "a,b".
    const char *list = value.find(',') != std::string::npos ? " (a list where one value is expected)" : "";
    if (!option.empty()) return "option " + option + ": '" + value + "' is not " + f.what + list;
  }
  return m;
}

PetscErrorCode CompaxErrorHandler(MPI_Comm comm, int line, const char *fun, const char *file,
                                  PetscErrorCode n, PetscErrorType p, const char *mess, void *ctx)
{
  if (p == PETSC_ERROR_INITIAL) {
    // One line: PETSc's messages may hold newlines, tabs and trailing blanks.
    std::string m;
    for (const char *c = mess ? mess : ""; *c; ++c) {
      const bool blank = std::isspace((unsigned char)*c);
      if (!(blank && (m.empty() || m.back() == ' '))) m += blank ? ' ' : *c;
    }
    while (!m.empty() && m.back() == ' ') m.pop_back();
    m = NameUnparsableValue(m);
    if (m.empty()) {
      const char *text = nullptr;
      PetscErrorMessage(n, &text, nullptr);
      m = text ? text : "unknown error";
      m += " (in " + std::string(fun) + ")";
    }
    std::fprintf(stderr, "compax: error: %s\n", m.c_str());
    std::fflush(stderr);
  }
  return n;
}

bool StartsWith(const std::string &s, const char *prefix)
{
  return s.compare(0, std::strlen(prefix), prefix) == 0;
}

// Options that PETSc itself reads at initialisation or finalisation, or only when the event they
// concern happens (viewers, factorization packages): never "unknown" at set-up time.
bool IsLatePetscOption(const std::string &o)
{
  static const char *exact[] = {"help", "version", "options_left", "options_view", "options_monitor",
                                "options_monitor_cancel", "history", "no_signal_handler", "fp_trap",
                                "memory_view", "objects_dump", "skip_petscrc", "checkstack",
                                "compax_traceback", "start_in_debugger", "stop_for_debugger",
                                "on_error_abort", "on_error_attach_debugger", "check_pointer_intensity",
                                "options_file", "options_file_yaml", "options_string_yaml",
                                "use_gpu_aware_mpi"};
  for (const char *e : exact)
    if (o == e) return true;
  // PETSc 3.18's -log_* options, by name: a misspelt one (-log_view_) is left unread.
  static const char *logs[] = {"log_view", "log_view_memory", "log_view_gpu_time", "log_all", "log_trace",
                               "log_summary", "log_sync", "log_threshold", "log_exclude", "log_exclude_actions",
                               "log_exclude_objects", "log_mpe", "log_perfstubs"};
  for (const char *l : logs)
    if (o == l) return true;
  static const char *prefixes[] = {"info", "malloc", "debugger", "viewer_", "saws", "petsc_", "mpiuni", "options_"};
  for (const char *p : prefixes)
    if (StartsWith(o, p)) return true;
  // Options of sub-solvers that PCSetUp creates at the first linear solve (block Jacobi/ASM blocks,
  // multigrid levels, field splits): read then, if at all.
  static const char *subSolvers[] = {"sub_", "mg_levels_", "mg_coarse_", "mg_fine_", "fieldsplit_",
                                     "redundant_", "telescope_"};
  for (const char *p : subSolvers)
    if (StartsWith(o, p)) return true;
  // PETSc solver-object options read only when the object views itself or reports (viewers,
  // -ksp_converged_rate, -ksp_compute_eigenvalues), at the first Jacobian (-snes_test_jacobian) or
  // when it factors (-mat_mumps_icntl_14). Any other option with an object prefix is read by
  // SNESSetFromOptions if it applies, so a leftover one is a typo (-snes_rtl) or has no effect in
  // this configuration (-ksp_rtol with the default direct solver).
  static const char *objects[] = {"snes_", "ksp_", "pc_", "ts_", "dm_", "vec_", "mat_",
                                  "is_", "sf_", "petscpartitioner_"};
  static const char *reports[] = {"view", "converged_reason", "converged_rate", "eigenvalues",
                                  "singularvalues"};
  for (const char *p : objects) {
    if (!StartsWith(o, p)) continue;
    for (const char *r : reports)
      if (o.find(r) != std::string::npos) return true;
    if (StartsWith(o, "snes_test_")) return true;
    if (std::strcmp(p, "mat_") == 0) {
      static const char *pkgs[] = {"mat_mumps_", "mat_superlu", "mat_cholmod_", "mat_umfpack_",
                                   "mat_klu_", "mat_pastix_", "mat_strumpack_", "mat_mkl_"};
      for (const char *k : pkgs)
        if (StartsWith(o, k)) return true;
    }
  }
  return false;
}

}  // namespace

// An option name on the command line: "-" and a letter, except the values -inf and -nan.
static bool IsOptionName(const char *arg)
{
  if (arg[0] != '-' || !std::isalpha((unsigned char)arg[1])) return false;
  std::string v(arg + 1);
  for (char &c : v) c = (char)std::tolower((unsigned char)c);
  return v != "inf" && v != "infinity" && v != "nan";
}

// The same option twice on the command line: PETSc keeps the last silently, so a script that
// appends an override to a base list (or a typo in a long line) would run something else than it
// shows. Option files are additive (each inserts its own keys) and may repeat.
static bool CheckRepeatedOptions(int argc, char **argv, std::string &msg)
{
  std::map<std::string, int> seen;
  for (int i = 1; i < argc; ++i) {
    if (!IsOptionName(argv[i])) continue;
    const std::string name = argv[i];
    if (name == "-options_file" || name == "-options_file_yaml" || name == "-options_string_yaml") {
      ++i;
      continue;
    }
    const auto [it, fresh] = seen.emplace(name, i);
    if (!fresh) {
      msg = "option " + name + " is given twice on the command line (arguments " + std::to_string(it->second) +
            " and " + std::to_string(i) + "): give it once";
      return false;
    }
  }
  return true;
}

bool PrevalidateArgs(int argc, char **argv, std::string &msg)
{
  if (!CheckRepeatedOptions(argc, argv, msg)) return false;
  for (int i = 1; i < argc; ++i) {
    const bool yamlFile = std::strcmp(argv[i], "-options_file_yaml") == 0;
    const bool yamlString = std::strcmp(argv[i], "-options_string_yaml") == 0;
    const bool file = std::strcmp(argv[i], "-options_file") == 0;
    if (!yamlFile && !yamlString && !file) continue;
    if (i + 1 >= argc) {
      msg = std::string(argv[i]) + " needs " + (yamlString ? "a YAML string" : "a file name");
      return false;
    }
    if (yamlFile && !CheckYAMLFile(argv[i + 1], "scene file", msg)) return false;
    if (file && !CheckReadableFile(argv[i + 1], "options file", msg)) return false;
    if (yamlString) {
      yaml_parser_t parser;
      yaml_parser_initialize(&parser);
      const char *in = argv[i + 1];
      yaml_parser_set_input_string(&parser, (const unsigned char *)in, std::strlen(in));
      const bool ok = CheckYAML(parser, "-options_string_yaml", msg);
      yaml_parser_delete(&parser);
      if (!ok) return false;
    }
  }
  return true;
}

PetscErrorCode PushCompaxErrorHandler()
{
  PetscBool trace = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscOptionsBegin(PETSC_COMM_WORLD, "", "compax error reporting", "compax");
  PetscCall(PetscOptionsBool(
    "-compax_traceback", "Show PETSc's full error traceback instead of one line 'compax: error: ...'",
    nullptr, trace, &trace, nullptr));
  PetscOptionsEnd();
  if (!trace) PetscCall(PetscPushErrorHandler(CompaxErrorHandler, nullptr));
  PetscFunctionReturn(0);
}

// The options the materials table supplied (without '-'), not given by the scene or command line.
static std::set<std::string> &TableOptions()
{
  static std::set<std::string> names;
  return names;
}

PetscErrorCode InsertDefaultsFromYAML(MPI_Comm comm, const std::string &file)
{
  PetscOptions defaults;
  char *all = nullptr;
  PetscFunctionBeginUser;
  std::string msg;
  PetscCheck(CheckYAMLFile(file, "materials file", msg), comm, PETSC_ERR_FILE_UNEXPECTED, "%s",
             msg.c_str());
  PetscCall(PetscOptionsCreate(&defaults));
  PetscCall(PetscOptionsInsertFileYAML(comm, defaults, file.c_str(), PETSC_TRUE));
  PetscCall(PetscOptionsGetAll(defaults, &all));
  // GetAll returns " -key value -key value ...": values never contain blanks in our files.
  std::istringstream in(all ? all : "");
  std::string tok, key;
  std::vector<std::pair<std::string, std::string>> kv;
  while (in >> tok) {
    if (tok[0] == '-' && !(tok.size() > 1 && (std::isdigit((unsigned char)tok[1]) || tok[1] == '.'))) {
      if (!key.empty()) kv.emplace_back(key, "");
      key = tok;
    } else if (!key.empty()) {
      kv.emplace_back(key, tok);
      key.clear();
    }
  }
  if (!key.empty()) kv.emplace_back(key, "");
  for (auto &[k, v] : kv) {
    PetscBool has;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, k.c_str(), &has));
    if (!has) {
      PetscCall(PetscOptionsSetValue(nullptr, k.c_str(), v.empty() ? nullptr : v.c_str()));
      TableOptions().insert(k.substr(1));
    }
  }
  PetscCall(PetscFree(all));
  PetscCall(PetscOptionsDestroy(&defaults));
  PetscFunctionReturn(0);
}

PetscErrorCode CheckUnknownOptions(MPI_Comm comm, const std::vector<std::string> &materialNames)
{
  PetscInt n;
  char **names, **values;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsLeftGet(nullptr, &n, &names, &values));
  std::vector<std::string> bad;
  for (PetscInt i = 0; i < n; ++i) {
    std::string o = names[i];
    bool ours = false;
    // -mat_<material>_... of a defined material was queried in full: leftovers are misspelt.
    for (const auto &m : materialNames)
      if (StartsWith(o, ("mat_" + m + "_").c_str())) ours = true;
    if (ours || !IsLatePetscOption(o)) bad.push_back("-" + o);
  }
  PetscCall(PetscOptionsLeftRestore(nullptr, &n, &names, &values));
  // All of them at once, so a scene with several typos is fixed in one go.
  PetscCheck(bad.empty(), comm, PETSC_ERR_USER_INPUT,
             "unknown option%s %s (no compax or PETSc component uses %s; see -help)",
             bad.size() > 1 ? "s" : "", Join(bad, ", ").c_str(), bad.size() > 1 ? "them" : "it");
  PetscFunctionReturn(0);
}

// The names (without '-') of every option in the database.
static PetscErrorCode OptionNames(std::vector<std::string> &names)
{
  char *all = nullptr;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetAll(nullptr, &all));
  std::istringstream in(all ? all : "");
  names.clear();
  for (std::string tok; in >> tok;)
    if (tok.size() > 1 && tok[0] == '-' && std::isalpha((unsigned char)tok[1])) names.push_back(tok.substr(1));
  PetscCall(PetscFree(all));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode CheckMaterialParameters(MPI_Comm comm, const std::vector<std::string> &materialNames)
{
  std::vector<std::string> names;
  PetscFunctionBeginUser;
  PetscCall(OptionNames(names));
  for (const std::string &m : materialNames) {
    const std::string prefix = "mat_" + m + "_";
    char model[64] = "";
    PetscBool set = PETSC_FALSE;
    PetscCall(PetscOptionsGetString(nullptr, nullptr, ("-" + prefix + "model").c_str(), model, sizeof(model), &set));
    const ModelSpec<dim> *spec = nullptr;
    for (const auto &s : registeredMaterialModels<dim>())
      if (set && std::strcmp(s.model, model) == 0) spec = &s;
    if (!spec) continue;  // CreateMaterial reports it
    std::vector<std::string> keys, anyModel;
    for (const ParameterSpec &p : spec->parameters) keys.emplace_back(p.key);
    for (const auto &other : registeredMaterialModels<dim>())
      for (const ParameterSpec &p : other.parameters) anyModel.emplace_back(p.key);
    for (const std::string &name : names) {
      if (!StartsWith(name, prefix.c_str()) || TableOptions().count(name)) continue;
      const std::string key = name.substr(prefix.size());
      // A longer material name with this one as its prefix (mat_soft_ductile_x vs mat_soft_...).
      if (key == "model" || std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
      // A key no model has is misspelt: CheckUnknownOptions names it as unknown.
      if (std::find(anyModel.begin(), anyModel.end(), key) == anyModel.end()) continue;
      if (std::any_of(materialNames.begin(), materialNames.end(), [&](const std::string &o) {
            return o.size() > m.size() && StartsWith(name, ("mat_" + o + "_").c_str());
          }))
        continue;
      PetscCheck(false, comm, PETSC_ERR_USER_INPUT, "-%s has no effect: material '%s' is %s, whose parameters are %s",
                 name.c_str(), m.c_str(), model, Join(keys, ", ").c_str());
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode CheckUnusedMaterialParameters(MPI_Comm comm, const Scene &scene)
{
  std::vector<std::string> names;
  PetscFunctionBeginUser;
  std::set<std::string> used;
  for (const ParticleDesc &p : scene.particles) used.insert(p.material);
  PetscCall(OptionNames(names));
  for (const std::string &m : scene.materials) {
    // Used, or defined by the scene itself (its model given: a palette the command line may pick
    // from), or wholly the table's: nothing the user set is lost.
    if (used.count(m) || !TableOptions().count("mat_" + m + "_model")) continue;
    const std::string prefix = "mat_" + m + "_";
    for (const std::string &name : names) {
      if (!StartsWith(name, prefix.c_str()) || TableOptions().count(name)) continue;
      // A longer material name with this one as its prefix (mat_soft_ductile_x vs mat_soft_...).
      if (std::any_of(scene.materials.begin(), scene.materials.end(), [&](const std::string &o) {
            return o.size() > m.size() && StartsWith(name, ("mat_" + o + "_").c_str());
          }))
        continue;
      PetscCheck(false, comm, PETSC_ERR_USER_INPUT,
                 "-%s has no effect: no particle is made of material '%s' (the particles are made of %s)",
                 name.c_str(), m.c_str(), Join(std::vector<std::string>(used.begin(), used.end()), ", ").c_str());
    }
  }
  PetscFunctionReturn(0);
}

template PetscErrorCode CheckMaterialParameters<2>(MPI_Comm, const std::vector<std::string> &);
template PetscErrorCode CheckMaterialParameters<3>(MPI_Comm, const std::vector<std::string> &);

PetscErrorCode ReportUnusedOptions(MPI_Comm comm)
{
  PetscInt n;
  char **names, **values;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsLeftGet(nullptr, &n, &names, &values));
  for (PetscInt i = 0; i < n; ++i) {
    std::string o = names[i];
    if (o == "help" || o == "compax_traceback" || StartsWith(o, "options_") || StartsWith(o, "log"))
      continue;
    PetscCall(PetscPrintf(comm, "compax: warning: option -%s was never used\n", names[i]));
  }
  PetscCall(PetscOptionsLeftRestore(nullptr, &n, &names, &values));
  PetscFunctionReturn(0);
}

}  // namespace compax
