#include "utils/Options.hh"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "utils/Format.hh"

namespace compax {

namespace {

// More items than any compax array holds (a load history, the centres of a packing).
constexpr PetscInt kMaxItems = 4096;

// PETSc's own -help line for an array shows only its first value and no default. This prints the
// "<current : default>" form PETSc uses for scalars. PETSc lists a block only the first time it
// runs (the rigid bodies' blocks run several times); the same holds here per option.
PetscErrorCode PrintHelpOnce(MPI_Comm comm, const std::string &name, const char *text, const char *man,
                             const std::string &current, const std::string &def)
{
  static std::set<std::string> listed;
  PetscBool help = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsHasHelp(nullptr, &help));
  if (!help || !listed.insert(name).second) PetscFunctionReturn(0);
  PetscCall((*PetscHelpPrintf)(comm, "  -%s <%s : %s>: %s (%s)\n", name.c_str(),
                               current.empty() ? "none" : current.c_str(), def.empty() ? "none" : def.c_str(),
                               text, man ? man : "None"));
  PetscFunctionReturn(0);
}

std::string FullName(const char *prefix, const char *opt) { return std::string(prefix ? prefix : "") + (opt + 1); }

}  // namespace

PetscErrorCode OptionsInt(PetscOptionItems *PetscOptionsObject, const char *opt, const char *text, const char *man,
                          PetscInt current, PetscInt *value, PetscBool *set)
{
  char buf[256];
  PetscBool given = PETSC_FALSE;
  PetscFunctionBeginUser;
  const char *prefix = PetscOptionsObject->prefix;
  PetscCall(PetscOptionsGetString(nullptr, prefix, opt, buf, sizeof(buf), &given));
  if (given) {
    // Only a plain decimal integer is range-checked here; anything else is PETSc's to refuse.
    char *end = nullptr;
    errno = 0;
    const long long v = std::strtoll(buf, &end, 10);
    const bool integer = end != buf && *end == '\0';
    PetscCheck(!integer || (errno != ERANGE && v >= PETSC_MIN_INT && v <= PETSC_MAX_INT), PetscOptionsObject->comm,
               PETSC_ERR_USER_INPUT, "-%s = %s is out of range: an integer from %d to %d", FullName(prefix, opt).c_str(),
               buf, (int)PETSC_MIN_INT, (int)PETSC_MAX_INT);
  }
  PetscCall(PetscOptionsInt(opt, text, man, current, value, set));
  PetscFunctionReturn(0);
}

PetscErrorCode OptionsRealArray(MPI_Comm comm, const char *prefix, const char *opt, const char *text,
                                const char *man, std::vector<double> &v, PetscBool *set)
{
  std::vector<PetscReal> buf(kMaxItems);
  PetscInt n = kMaxItems;
  PetscBool flg = PETSC_FALSE;
  const std::string name = FullName(prefix, opt), def = FormatReals(v);
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetRealArray(nullptr, prefix, opt, buf.data(), &n, &flg));
  if (flg) v.assign(buf.begin(), buf.begin() + n);
  PetscCall(PrintHelpOnce(comm, name, text, man, FormatReals(v), def));
  // Every array compax reads is geometry, a load history or a list of sizes: nan or inf is a typo.
  for (PetscInt i = 0; flg && i < n; ++i)
    PetscCheck(std::isfinite(v[i]), comm, PETSC_ERR_USER_INPUT, "-%s = %s: value %d is not a finite number",
               name.c_str(), FormatReals(v).c_str(), (int)i + 1);
  if (set) *set = flg;
  PetscFunctionReturn(0);
}

PetscErrorCode OptionsStringList(MPI_Comm comm, const char *prefix, const char *opt, const char *text,
                                 const char *man, std::vector<std::string> &v, PetscBool *set)
{
  std::vector<char *> buf(kMaxItems, nullptr);
  PetscInt n = kMaxItems;
  PetscBool flg = PETSC_FALSE;
  const std::string name = FullName(prefix, opt), def = Join(v);
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetStringArray(nullptr, prefix, opt, buf.data(), &n, &flg));
  if (flg) {
    v.clear();
    for (PetscInt i = 0; i < n; ++i) {
      if (buf[i] && buf[i][0]) v.emplace_back(buf[i]);
      PetscCall(PetscFree(buf[i]));
    }
  }
  PetscCall(PrintHelpOnce(comm, name, text, man, Join(v), def));
  if (set) *set = flg;
  PetscFunctionReturn(0);
}

PetscErrorCode CheckPositive(MPI_Comm comm, const char *opt, double v, const char *note)
{
  PetscFunctionBeginUser;
  PetscCheck(v > 0.0 && std::isfinite(v), comm, PETSC_ERR_USER_INPUT, "%s = %s must be positive and finite%s", opt,
             FormatReal(v).c_str(), note);
  PetscFunctionReturn(0);
}

PetscErrorCode CheckNonNegative(MPI_Comm comm, const char *opt, double v, const char *note)
{
  PetscFunctionBeginUser;
  PetscCheck(v >= 0.0 && std::isfinite(v), comm, PETSC_ERR_USER_INPUT, "%s = %s must be non-negative and finite%s",
             opt, FormatReal(v).c_str(), note);
  PetscFunctionReturn(0);
}

PetscErrorCode EffectiveOptionsHash(std::string &hash)
{
  static const char *ignored[] = {"output_dir", "options_file_yaml", "options_file", "log_view", "help",
                                  "options_hash", "options_left", "restart"};
  char *all = nullptr;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetAll(nullptr, &all));
  // "-name value -name2 -name3 value3 ...": a token starting with '-' and a letter is a name.
  std::vector<std::pair<std::string, std::string>> pairs;
  std::istringstream in(all);
  std::string token;
  while (in >> token) {
    if (token.size() > 1 && token[0] == '-' && std::isalpha((unsigned char)token[1])) pairs.push_back({token.substr(1), ""});
    else if (!pairs.empty()) pairs.back().second += (pairs.back().second.empty() ? "" : " ") + token;
  }
  PetscCall(PetscFree(all));
  std::sort(pairs.begin(), pairs.end());
  std::uint64_t h = 1469598103934665603ull;
  for (const auto &[name, value] : pairs) {
    if (std::find(std::begin(ignored), std::end(ignored), name) != std::end(ignored)) continue;
    for (char c : name + "=" + value + "\n") h = (h ^ (unsigned char)c) * 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", (unsigned long long)h);
  hash = buf;
  PetscFunctionReturn(0);
}

}  // namespace compax
