#include "solver/Options.hh"

#include <yaml.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace compax {

namespace {

// Parse a YAML file completely with libyaml: PETSc's own reader aborts inside PetscInitialize with a
// long traceback, so malformed scenes are caught here first with the line and the reason.
bool CheckYAMLFile(const std::string &file, std::string &msg)
{
  FILE *fp = std::fopen(file.c_str(), "rb");
  if (!fp) {
    msg = "scene file '" + file + "': " + std::strerror(errno);
    return false;
  }
  yaml_parser_t parser;
  yaml_parser_initialize(&parser);
  yaml_parser_set_input_file(&parser, fp);
  bool ok = true, done = false, seenRoot = false;
  while (ok && !done) {
    yaml_event_t ev;
    if (!yaml_parser_parse(&parser, &ev)) {
      std::ostringstream s;
      s << "scene file '" << file << "': malformed YAML at line " << parser.problem_mark.line + 1
        << ", column " << parser.problem_mark.column + 1 << ": "
        << (parser.problem ? parser.problem : "parse error");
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
        s << "scene file '" << file << "': line " << ev.start_mark.line + 1
          << ": the top level must be a mapping of option names to values";
        msg = s.str();
        ok = false;
      }
    }
    done = ev.type == YAML_STREAM_END_EVENT;
    yaml_event_delete(&ev);
  }
  yaml_parser_delete(&parser);
  std::fclose(fp);
  return ok;
}

PetscErrorCode CompaxErrorHandler(MPI_Comm comm, int line, const char *fun, const char *file,
                                  PetscErrorCode n, PetscErrorType p, const char *mess, void *ctx)
{
  if (p == PETSC_ERROR_INITIAL) {
    std::string m = mess ? mess : "";
    for (char &c : m)
      if (c == '\n') c = ' ';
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
  static const char *prefixes[] = {"log", "info", "malloc", "debugger", "viewer_", "saws",
                                   "petsc_", "mpiuni", "options_"};
  for (const char *p : prefixes)
    if (StartsWith(o, p)) return true;
  // PETSc solver-object options read only when the object views itself or factors.
  static const char *objects[] = {"snes_", "ksp_", "pc_", "ts_", "dm_", "vec_", "mat_", "sub_",
                                  "is_", "sf_", "petscpartitioner_", "snes_linesearch_"};
  for (const char *p : objects) {
    if (!StartsWith(o, p)) continue;
    if (o.find("view") != std::string::npos || o.find("converged_reason") != std::string::npos)
      return true;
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

bool PrevalidateArgs(int argc, char **argv, std::string &msg)
{
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "-options_file_yaml") != 0) continue;
    if (i + 1 >= argc) {
      msg = "-options_file_yaml needs a file name";
      return false;
    }
    if (!CheckYAMLFile(argv[i + 1], msg)) return false;
  }
  return true;
}

PetscErrorCode PushCompaxErrorHandler()
{
  PetscBool trace = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetBool(nullptr, nullptr, "-compax_traceback", &trace, nullptr));
  if (!trace) PetscCall(PetscPushErrorHandler(CompaxErrorHandler, nullptr));
  PetscFunctionReturn(0);
}

PetscErrorCode InsertDefaultsFromYAML(MPI_Comm comm, const std::string &file)
{
  PetscOptions defaults;
  char *all = nullptr;
  PetscFunctionBeginUser;
  {
    std::ifstream probe(file);
    PetscCheck(probe.good(), comm, PETSC_ERR_FILE_OPEN, "materials file '%s': cannot be read",
               file.c_str());
  }
  std::string msg;
  PetscCheck(CheckYAMLFile(file, msg), comm, PETSC_ERR_FILE_UNEXPECTED, "%s", msg.c_str());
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
    if (!has) PetscCall(PetscOptionsSetValue(nullptr, k.c_str(), v.empty() ? nullptr : v.c_str()));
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
  std::string bad;
  for (PetscInt i = 0; i < n && bad.empty(); ++i) {
    std::string o = names[i];
    bool ours = false;
    // -mat_<material>_... of a defined material was queried in full: leftovers are misspelt.
    for (const auto &m : materialNames)
      if (StartsWith(o, ("mat_" + m + "_").c_str())) ours = true;
    if (ours || !IsLatePetscOption(o)) bad = o;
  }
  PetscCall(PetscOptionsLeftRestore(nullptr, &n, &names, &values));
  PetscCheck(bad.empty(), comm, PETSC_ERR_USER_INPUT,
             "unknown option -%s (no compax or PETSc component uses it; see -help)", bad.c_str());
  PetscFunctionReturn(0);
}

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

PetscErrorCode OptionsRealArray(PetscOptionItems *PetscOptionsObject, const char *opt,
                                const char *text, const char *man, std::vector<double> &v,
                                PetscBool *set)
{
  std::vector<PetscReal> buf(4096);
  PetscInt n = static_cast<PetscInt>(buf.size());
  PetscBool flg = PETSC_FALSE;
  PetscFunctionBeginUser;
  for (size_t i = 0; i < v.size() && i < buf.size(); ++i) buf[i] = v[i];
  PetscCall(PetscOptionsRealArray_Private(PetscOptionsObject, opt, text, man, buf.data(), &n, &flg));
  if (flg) v.assign(buf.begin(), buf.begin() + n);
  if (set) *set = flg;
  PetscFunctionReturn(0);
}

PetscErrorCode OptionsStringList(PetscOptionItems *PetscOptionsObject, const char *opt,
                                 const char *text, const char *man, std::vector<std::string> &v,
                                 PetscBool *set)
{
  std::vector<char *> buf(4096, nullptr);
  PetscInt n = static_cast<PetscInt>(buf.size());
  PetscBool flg = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsStringArray_Private(PetscOptionsObject, opt, text, man, buf.data(), &n, &flg));
  if (flg) {
    v.clear();
    for (PetscInt i = 0; i < n; ++i) {
      if (buf[i] && buf[i][0]) v.emplace_back(buf[i]);
      PetscCall(PetscFree(buf[i]));
    }
  }
  if (set) *set = flg;
  PetscFunctionReturn(0);
}

std::string Join(const std::vector<std::string> &v, const char *sep)
{
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

std::string FormatReals(const std::vector<double> &v)
{
  std::ostringstream s;
  for (size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << v[i];
  return s.str();
}

}  // namespace compax
