// The part every particle mesher shares (meshing/Mesher.hh): validation, the gmsh error handling
// and the template cache, on a stand-in mesher whose "gmsh" step fails on request.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <tuple>

#include "meshing/Mesher.hh"

using namespace compax;

namespace {

enum class Failure { None, GmshString, GmshException, GmshUnknown, GmshMessage, Assembly };

struct StandInParams {
  double size = 1.0;
  Failure failure = Failure::None;
};

class StandInMesher : public Mesher<StandInMesher, StandInParams> {
 public:
  static inline int gmshRuns = 0;  // calls of the "gmsh" step

 private:
  friend class Mesher<StandInMesher, StandInParams>;
  static constexpr const char *kName = "stand-in mesh";
  static std::string invalid(const StandInParams &p) { return p.size > 0 ? "" : "size must be positive"; }
  static std::tuple<double, int> key(const StandInParams &p) { return {p.size, static_cast<int>(p.failure)}; }
  static bool meshWithGmsh(const StandInParams &p, RawMesh &raw, std::string &error)
  {
    ++gmshRuns;
    switch (p.failure) {
      case Failure::GmshString: throw std::string("Unknown model");  // what gmsh 4.8 throws
      case Failure::GmshException: throw std::runtime_error("out of memory");
      case Failure::GmshUnknown: throw 42;
      case Failure::GmshMessage: error = "gmsh produced no triangles"; return false;
      default: break;
    }
    raw.X = {0.0, 0.0, p.size, 0.0, 0.0, p.size};
    raw.cells = {0, 1, 2};
    return true;
  }
  static bool assemble(RawMesh raw, const StandInParams &p, TemplateMesh &out, std::string &error)
  {
    out.X = raw.X;
    out.cells = raw.cells;
    if (p.failure != Failure::Assembly) return true;
    error = "the mesh has no boundary";
    return false;
  }
};

}  // namespace

// Requirement: invalid parameters are refused by validate, build and get alike, with the mesher's
// prefix, before gmsh runs.
TEST(Mesher, InvalidParametersAreRefusedBeforeMeshing)
{
  const int runs = StandInMesher::gmshRuns;
  const StandInParams p{-1.0};
  const std::string expected = "stand-in mesh: size must be positive";
  EXPECT_EQ(StandInMesher::validate(p), expected);
  TemplateMesh m;
  std::string error;
  EXPECT_FALSE(StandInMesher::build(p, m, error));
  EXPECT_EQ(error, expected);
  EXPECT_EQ(StandInMesher::get(p, error).numCells(), 0);
  EXPECT_EQ(error, expected);
  EXPECT_EQ(StandInMesher::gmshRuns, runs);
  EXPECT_EQ(StandInMesher::validate(StandInParams{}), "");
}

// Requirement: whatever the gmsh step throws or reports becomes one prefixed message, and a failed
// build leaves the mesh empty.
TEST(Mesher, FailuresBecomeOneMessage)
{
  const struct {
    Failure failure;
    const char *message;
  } cases[] = {
      {Failure::GmshString, "stand-in mesh: gmsh failed: Unknown model"},
      {Failure::GmshException, "stand-in mesh: gmsh failed: out of memory"},
      {Failure::GmshUnknown, "stand-in mesh: gmsh failed with an unknown exception"},
      {Failure::GmshMessage, "stand-in mesh: gmsh produced no triangles"},
      {Failure::Assembly, "stand-in mesh: the mesh has no boundary"},
  };
  for (const auto &c : cases) {
    TemplateMesh m;
    m.cells = {0, 1, 2};  // a previous mesh: build must clear it
    std::string error;
    EXPECT_FALSE(StandInMesher::build({1.0, c.failure}, m, error));
    EXPECT_EQ(error, c.message);
    EXPECT_EQ(m.numCells(), 0);
    EXPECT_TRUE(m.X.empty());
  }
}

// Requirement: get meshes each parameter set once and returns the same mesh for it afterwards; a
// failed build is not cached.
TEST(Mesher, CacheMeshesEachKeyOnce)
{
  static double size = 1.0;  // a size not meshed before in this process (tests may repeat)
  size += 1.0;
  const int runs = StandInMesher::gmshRuns;
  std::string error;
  const TemplateMesh &a = StandInMesher::get({size}, error);
  EXPECT_EQ(error, "");
  EXPECT_EQ(a.numCells(), 1);
  EXPECT_EQ(a.X[2], size);
  EXPECT_EQ(&StandInMesher::get({size}, error), &a);
  EXPECT_EQ(StandInMesher::gmshRuns, runs + 1);
  const TemplateMesh &b = StandInMesher::get({size + 0.5});
  EXPECT_NE(&b, &a);
  EXPECT_EQ(b.X[2], size + 0.5);
  EXPECT_EQ(StandInMesher::gmshRuns, runs + 2);
  const int failedRuns = StandInMesher::gmshRuns;
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(StandInMesher::get({size, Failure::GmshString}, error).numCells(), 0);
    EXPECT_EQ(error, "stand-in mesh: gmsh failed: Unknown model");
  }
  EXPECT_EQ(StandInMesher::gmshRuns, failedRuns + 2);
}

int main(int argc, char **argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
