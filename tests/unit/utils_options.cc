// The array-option helpers (utils/Options.hh): read under an explicit prefix with PETSc's public
// API, marked used, refused when not finite, and listed by -help once per option in PETSc's
// "<current : default>" form.
#include <cstdarg>
#include <cstdio>
#include <string>
#include <vector>

#include "PetscTestMain.hh"
#include "utils/Options.hh"

using namespace compax;
using namespace compax::test;

namespace {

// Collects what -help prints while alive, instead of printing it.
class HelpCapture {
 public:
  HelpCapture() : saved_(PetscHelpPrintf)
  {
    text_().clear();
    PetscHelpPrintf = &HelpCapture::print;
  }
  ~HelpCapture() { PetscHelpPrintf = saved_; }
  HelpCapture(const HelpCapture &) = delete;
  HelpCapture &operator=(const HelpCapture &) = delete;
  const std::string &text() const { return text_(); }

 private:
  static std::string &text_()
  {
    static std::string t;
    return t;
  }
  static PetscErrorCode print(MPI_Comm, const char *format, ...)
  {
    char buf[1024];
    va_list ap;
    va_start(ap, format);
    std::vsnprintf(buf, sizeof(buf), format, ap);
    va_end(ap);
    text_() += buf;
    return 0;
  }
  PetscErrorCode (*saved_)(MPI_Comm, const char[], ...);
};

// Requirement: a real array is read under the given prefix, replaces the default, and counts as
// used (the unknown-option check does not report it).
TEST(OptionsRealArray, ReadsUnderPrefixAndMarksUsed)
{
  ScopedOptions options("-pre_values 1,2.5,-3");
  std::vector<double> v = {7.0};
  PetscBool set = PETSC_FALSE;
  ASSERT_EQ(OptionsRealArray(PETSC_COMM_SELF, "pre_", "-values", "text", nullptr, v, &set), 0);
  EXPECT_TRUE(set);
  EXPECT_EQ(v, std::vector<double>({1.0, 2.5, -3.0}));
  PetscInt unused = -1;
  ASSERT_EQ(PetscOptionsAllUsed(nullptr, &unused), 0);
  EXPECT_EQ(unused, 0);
}

// Requirement: an array that is not set keeps its default and reports so.
TEST(OptionsRealArray, UnsetKeepsDefault)
{
  ScopedOptions options("-other_values 1");
  std::vector<double> v = {0.0, 1.0};
  PetscBool set = PETSC_TRUE;
  ASSERT_EQ(OptionsRealArray(PETSC_COMM_SELF, "pre_", "-values", "text", nullptr, v, &set), 0);
  EXPECT_FALSE(set);
  EXPECT_EQ(v, std::vector<double>({0.0, 1.0}));
}

// Requirement: a number that is not finite is refused naming the option, its value and the item.
TEST(OptionsRealArray, NonFiniteIsRefused)
{
  ScopedOptions options("-pre_values 1,inf");
  std::vector<double> v;
  PetscErrorCapture capture;
  EXPECT_NE(OptionsRealArray(PETSC_COMM_SELF, "pre_", "-values", "text", nullptr, v, nullptr), 0);
  EXPECT_EQ(capture.message(), "-pre_values = 1,inf: value 2 is not a finite number");
}

// Requirement: a list of names is read under the given prefix (none for a null prefix).
TEST(OptionsStringList, ReadsNames)
{
  ScopedOptions options("-pre_names top,bottom -names a");
  std::vector<std::string> v, w;
  PetscBool set = PETSC_FALSE;
  ASSERT_EQ(OptionsStringList(PETSC_COMM_SELF, "pre_", "-names", "text", nullptr, v, &set), 0);
  EXPECT_TRUE(set);
  EXPECT_EQ(v, std::vector<std::string>({"top", "bottom"}));
  ASSERT_EQ(OptionsStringList(PETSC_COMM_SELF, nullptr, "-names", "text", nullptr, w, nullptr), 0);
  EXPECT_EQ(w, std::vector<std::string>({"a"}));
}

// Requirement: with -help, each array option is listed once, however often it is read, as
// "-<prefix><name> <current : default>: text (man)", "none" standing for an empty list.
TEST(OptionsHelp, ListedOnceWithCurrentAndDefault)
{
  ScopedOptions options("-help -helped_values 1,2");
  HelpCapture help;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<double> v = {0.0, 1.0};
    std::vector<std::string> names;
    ASSERT_EQ(OptionsRealArray(PETSC_COMM_SELF, "helped_", "-values", "Some values", "man", v, nullptr), 0);
    ASSERT_EQ(OptionsStringList(PETSC_COMM_SELF, "helped_", "-names", "Some names", nullptr, names, nullptr), 0);
  }
  EXPECT_EQ(help.text(), "  -helped_values <1,2 : 0,1>: Some values (man)\n"
                         "  -helped_names <none : none>: Some names (None)\n");
}

// Requirement: without -help nothing is listed.
TEST(OptionsHelp, SilentWithoutHelp)
{
  ScopedOptions options("-quiet_values 1");
  HelpCapture help;
  std::vector<double> v;
  ASSERT_EQ(OptionsRealArray(PETSC_COMM_SELF, "quiet_", "-values", "Some values", nullptr, v, nullptr), 0);
  EXPECT_EQ(help.text(), "");
}

}  // namespace
