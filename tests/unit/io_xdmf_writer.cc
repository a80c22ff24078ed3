// XdmfWriter round trip: files written here are read back by meshio (tests/unit/io_xdmf_dump.py
// prints what it gets as exact text) and compared bit for bit.
#include "solver/output/XdmfWriter.hh"

#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

namespace compax {
namespace {

namespace fs = std::filesystem;

// The first message of the last PETSc error, captured instead of printed.
std::string lastError;
PetscErrorCode recordError(MPI_Comm, int, const char *, const char *, PetscErrorCode n,
                           PetscErrorType p, const char *mess, void *) {
  if (p == PETSC_ERROR_INITIAL) lastError = mess ? mess : "";
  return n;
}

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "compax_io_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) std::abort();
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  // Names in the directory (or in its subdirectory `sub`), sorted.
  std::vector<std::string> files(const std::string &sub = "") const {
    std::vector<std::string> names;
    for (const auto &e : fs::directory_iterator(path / sub)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path path;
};

// What meshio (and h5py for the step geometry) read back, parsed from io_xdmf_dump.py's output.
struct Array {
  std::vector<std::size_t> shape;
  std::vector<double> v;
};
struct Step {
  double time = 0;
  std::string include;
  Array geometry;
  std::map<std::string, Array> point, cell;
};
struct Series {
  Array points;
  std::string cellType;
  std::vector<std::size_t> cellShape;
  std::vector<std::int64_t> cells;
  int numSteps = -1;
  std::vector<Step> steps;
};

Array readArray(std::istringstream &in, int ndim) {
  Array a;
  std::size_t n = 1;
  for (int d = 0; d < ndim; ++d) {
    std::size_t s;
    in >> s;
    a.shape.push_back(s);
    n *= s;
  }
  std::string tok;
  for (std::size_t i = 0; i < n && in >> tok; ++i) a.v.push_back(std::strtod(tok.c_str(), nullptr));
  return a;
}

Series readBack(const fs::path &xdmf) {
  const char *env = std::getenv("COMPAX_SOURCE_DIR");
  const std::string script =
      std::string(env ? env : COMPAX_SOURCE_DIR) + "/tests/unit/io_xdmf_dump.py";
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + xdmf.string() + "' 2>&1";
  Series s;
  FILE *p = popen(cmd.c_str(), "r");
  if (!p) return s;
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  EXPECT_EQ(status, 0) << out;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream in(line);
    std::string tag, name;
    in >> tag;
    if (tag == "points") {
      s.points = readArray(in, 2);
    } else if (tag == "cells") {
      std::size_t r, c;
      in >> s.cellType >> r >> c;
      s.cellShape = {r, c};
      for (std::int64_t i; in >> i;) s.cells.push_back(i);
    } else if (tag == "steps") {
      in >> s.numSteps;
    } else if (tag == "time") {
      std::string t;
      in >> t;
      s.steps.emplace_back();
      s.steps.back().time = std::strtod(t.c_str(), nullptr);
    } else if (tag == "include") {
      std::getline(in >> std::ws, s.steps.back().include);
    } else if (tag == "geometry") {
      s.steps.back().geometry = readArray(in, 2);
    } else if (tag == "point" || tag == "cell") {
      int ndim;
      in >> name >> ndim;
      (tag == "point" ? s.steps.back().point : s.steps.back().cell)[name] = readArray(in, ndim);
    }
  }
  return s;
}

// Values that need all 17 digits, so any loss of precision on the way shows up.
std::vector<double> values(std::size_t n, double seed) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = std::sin(seed + 0.7 * i) * 1e3 / 3.0;
  return v;
}

void expectArray(const Array &got, const std::vector<std::size_t> &shape,
                 const std::vector<double> &want, const std::string &what) {
  EXPECT_EQ(got.shape, shape) << what;
  ASSERT_EQ(got.v.size(), want.size()) << what;
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(got.v[i], want[i]) << what << " [" << i << "]";
}

// Writes `steps` steps of point and cell fields on the given mesh and checks that meshio returns
// every point, cell, time and field value exactly, plus the deformed geometry of each step.
void roundTrip(int gdim, const std::vector<double> &X, const std::string &topology,
               const std::string &meshioType, int npc, const std::vector<std::int64_t> &conn,
               int steps) {
  TempDir tmp;
  const std::size_t nn = X.size() / gdim, nc = conn.size() / npc;
  std::vector<double> times;
  std::vector<std::vector<double>> xs;
  std::vector<std::vector<OutputField>> pfs, cfs;
  {
    XdmfWriter w;
    ASSERT_EQ(w.open(tmp.path.string(), gdim, X, topology, npc, conn), 0) << lastError;
    for (int k = 0; k < steps; ++k) {
      times.push_back(0.1 * (k + 1) / 3.0);
      std::vector<double> u = values(nn * gdim, k), x = X;
      for (std::size_t i = 0; i < x.size(); ++i) x[i] += 1e-3 * u[i];
      xs.push_back(x);
      pfs.push_back({{"displacement", gdim, u},
                     {"von_mises", 1, values(nn, 10 + k)},
                     {"stress", 9, values(nn * 9, 20 + k)}});
      std::vector<double> ids(nc);
      for (std::size_t c = 0; c < nc; ++c) ids[c] = double(c % 2);
      cfs.push_back({{"particle_id", 1, ids},
                     {"material_id", 1, std::vector<double>(nc, 1.0)},
                     {"plastic_strain", 1, values(nc, 30 + k)}});
      ASSERT_EQ(w.writeStep(times.back(), x, pfs.back(), cfs.back()), 0) << lastError;
    }
    ASSERT_EQ(w.close(), 0) << lastError;
  }
  const Series s = readBack(tmp.path / "fields.xdmf");
  expectArray(s.points, {nn, std::size_t(gdim)}, X, "points");
  EXPECT_EQ(s.cellType, meshioType);
  EXPECT_EQ(s.cellShape, (std::vector<std::size_t>{nc, std::size_t(npc)}));
  EXPECT_EQ(s.cells, conn);
  EXPECT_EQ(s.numSteps, steps);
  ASSERT_EQ(s.steps.size(), std::size_t(steps));
  for (int k = 0; k < steps; ++k) {
    const Step &st = s.steps[k];
    const std::string at = " step " + std::to_string(k);
    EXPECT_EQ(st.time, times[k]) << at;
    EXPECT_EQ(st.include, "xpointer(//Grid[@Name=\"mesh\"]/*[self::Topology])") << at;
    expectArray(st.geometry, {nn, std::size_t(gdim)}, xs[k], "geometry" + at);
    EXPECT_EQ(st.point.size(), pfs[k].size()) << at;
    EXPECT_EQ(st.cell.size(), cfs[k].size()) << at;
    for (const OutputField &f : pfs[k]) {
      ASSERT_TRUE(st.point.count(f.name)) << f.name << at;
      std::vector<double> want = f.data;
      int nc3 = f.ncomp;
      if (f.ncomp == 2) {  // 2D vectors come back with a zero z component
        nc3 = 3;
        want.clear();
        for (std::size_t i = 0; i < nn; ++i) want.insert(want.end(), {f.data[2 * i], f.data[2 * i + 1], 0.0});
      }
      const std::vector<std::size_t> shape =
          nc3 == 1 ? std::vector<std::size_t>{nn} : std::vector<std::size_t>{nn, std::size_t(nc3)};
      expectArray(st.point.at(f.name), shape, want, f.name + at);
    }
    for (const OutputField &f : cfs[k]) {
      ASSERT_TRUE(st.cell.count(f.name)) << f.name << at;
      expectArray(st.cell.at(f.name), {nc}, f.data, f.name + at);
    }
  }
  // Requirement: a completed run leaves exactly the final files (the XDMF file, the index and one
  // data file per step besides the mesh's), no temporaries.
  EXPECT_EQ(tmp.files(), (std::vector<std::string>{"fields.d", "fields.h5", "fields.xdmf"}));
  std::vector<std::string> data = {"mesh.h5"};
  for (int k = 0; k < steps; ++k) data.push_back("step_" + std::to_string(k) + ".h5");
  std::sort(data.begin(), data.end());
  EXPECT_EQ(tmp.files("fields.d"), data);
}

// Requirement: a two-cell quadratic triangle mesh round-trips exactly through meshio.
TEST(XdmfWriter, Triangle6RoundTrip) {
  // Two Triangle_6 cells sharing the edge 1-2; nodes 0-3 are corners, 4-8 edge midpoints.
  const std::vector<double> X = {0, 0, 1, 0, 0, 1, 1, 1, 0.5, 0, 0.5, 0.5, 0, 0.5, 1, 0.5, 0.5, 1};
  const std::vector<std::int64_t> conn = {0, 1, 2, 4, 5, 6, 1, 3, 2, 7, 8, 5};
  roundTrip(2, X, "Triangle_6", "triangle6", 6, conn, 2);
}

// Requirement: a linear triangle mesh with three steps of point and cell fields round-trips exactly.
TEST(XdmfWriter, TriangleThreeStepsRoundTrip) {
  const std::vector<double> X = {0, 0, 2.5, 0, 0, 1.0 / 3.0, 2.5, 1.0 / 3.0};
  roundTrip(2, X, "Triangle", "triangle", 3, {0, 1, 2, 1, 3, 2}, 3);
}

// Requirement: 3D meshes use XYZ geometry and keep 3-component vectors as they are.
TEST(XdmfWriter, TetrahedronRoundTrip) {
  const std::vector<double> X = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
  roundTrip(3, X, "Tetrahedron", "tetra", 4, {0, 1, 2, 3, 1, 2, 3, 4}, 2);
}

const std::vector<double> kX = {0, 0, 1, 0, 0, 1};
const std::vector<std::int64_t> kConn = {0, 1, 2};

// Requirement: open() removes an earlier run's files; while a run is in progress the files under
// their final names are complete and read through meshio with every step written so far (what a
// kill -9 would leave); close() is safe to call twice.
TEST(XdmfWriter, FilesDuringAndAfterRun) {
  TempDir tmp;
  std::ofstream(tmp.path / "fields.h5") << "old run";
  std::ofstream(tmp.path / "fields.xdmf") << "old run";
  fs::create_directory(tmp.path / "fields.d");
  std::ofstream(tmp.path / "fields.d" / "step_7.h5") << "old run";
  XdmfWriter w;
  ASSERT_EQ(w.open(tmp.path.string(), 2, kX, "Triangle", 3, kConn), 0) << lastError;
  EXPECT_EQ(tmp.files(), std::vector<std::string>{"fields.d"});
  EXPECT_EQ(tmp.files("fields.d"), std::vector<std::string>{"mesh.h5"});
  for (int k = 1; k <= 2; ++k) {
    ASSERT_EQ(w.writeStep(k, kX, {{"von_mises", 1, {1.0 * k, 2, 3}}}, {}), 0) << lastError;
    EXPECT_EQ(tmp.files(), (std::vector<std::string>{"fields.d", "fields.h5", "fields.xdmf"}));
    EXPECT_EQ(tmp.files("fields.d").size(), std::size_t(k + 1));
    const Series s = readBack(tmp.path / "fields.xdmf");
    ASSERT_EQ(s.steps.size(), std::size_t(k));
    for (int j = 0; j < k; ++j) {
      EXPECT_EQ(s.steps[j].time, j + 1.0);
      EXPECT_EQ(s.steps[j].point.at("von_mises").v, (std::vector<double>{j + 1.0, 2, 3}));
    }
  }
  EXPECT_EQ(w.close(), 0);
  EXPECT_EQ(w.close(), 0);
  EXPECT_EQ(tmp.files(), (std::vector<std::string>{"fields.d", "fields.h5", "fields.xdmf"}));
  EXPECT_EQ(tmp.files("fields.d"), (std::vector<std::string>{"mesh.h5", "step_0.h5", "step_1.h5"}));
}

// Requirement: a writer destroyed without close() still leaves the final, readable files.
TEST(XdmfWriter, DestructorCloses) {
  TempDir tmp;
  {
    XdmfWriter w;
    ASSERT_EQ(w.open(tmp.path.string(), 2, kX, "Triangle", 3, kConn), 0) << lastError;
    ASSERT_EQ(w.writeStep(0.5, kX, {}, {{"particle_id", 1, {7}}}), 0) << lastError;
  }
  EXPECT_EQ(tmp.files(), (std::vector<std::string>{"fields.d", "fields.h5", "fields.xdmf"}));
  const Series s = readBack(tmp.path / "fields.xdmf");
  ASSERT_EQ(s.steps.size(), 1u);
  EXPECT_EQ(s.steps[0].cell.at("particle_id").v, std::vector<double>{7});
}

// Requirement: opening in a non-existent directory fails with a message naming the directory.
TEST(XdmfWriter, MissingDirectoryIsAnError) {
  TempDir tmp;
  const std::string missing = (tmp.path / "no_such_dir").string();
  XdmfWriter w;
  lastError.clear();
  EXPECT_NE(w.open(missing, 2, kX, "Triangle", 3, kConn), 0);
  EXPECT_NE(lastError.find("'" + missing + "' does not exist"), std::string::npos) << lastError;
  EXPECT_NE(w.writeStep(0, kX, {}, {}), 0);
  EXPECT_EQ(w.close(), 0);
  EXPECT_TRUE(tmp.files().empty());
}

// Requirement: a file that cannot be created is reported with its name and the system's reason
// (a directory squatting on the temporary name stands in for an unwritable directory, since the
// tests may run as root).
TEST(XdmfWriter, UncreatableFilesAreErrors) {
  TempDir tmp;
  XdmfWriter w;
  ASSERT_EQ(w.open(tmp.path.string(), 2, kX, "Triangle", 3, kConn), 0) << lastError;
  const auto expectRefused = [&](const fs::path &squatted, const std::string &what) {
    fs::create_directory(squatted);
    lastError.clear();
    EXPECT_NE(w.writeStep(0, kX, {}, {}), 0);
    EXPECT_NE(lastError.find(what + squatted.string() + "'"), std::string::npos) << lastError;
    EXPECT_NE(lastError.find("Is a directory"), std::string::npos) << lastError;
    fs::remove(squatted);
  };
  expectRefused(tmp.path / "fields.d" / "step_0.h5.tmp", "cannot create HDF5 file '");
  expectRefused(tmp.path / "fields.h5.tmp", "cannot create HDF5 file '");
  expectRefused(tmp.path / "fields.xdmf.tmp", "cannot create '");
  // A step refused before its index was rewritten leaves no trace; one whose XDMF rewrite failed is
  // indexed and listed by the next rewrite.
  ASSERT_EQ(w.writeStep(0.5, kX, {}, {}), 0) << lastError;
  ASSERT_EQ(w.close(), 0);
  const Series s = readBack(tmp.path / "fields.xdmf");
  ASSERT_EQ(s.steps.size(), 2u);
  EXPECT_EQ(s.steps[1].time, 0.5);
}

// Requirement: inconsistent input is rejected before anything is written, leaving the series intact.
TEST(XdmfWriter, BadInputIsRejected) {
  TempDir tmp;
  XdmfWriter w;
  EXPECT_NE(w.writeStep(0, kX, {}, {}), 0);  // before open
  EXPECT_NE(w.open(tmp.path.string(), 2, kX, "Triangle_6", 3, kConn), 0);
  EXPECT_NE(w.open(tmp.path.string(), 2, kX, "Triangle", 3, {0, 1, 3}), 0);
  ASSERT_EQ(w.open(tmp.path.string(), 2, kX, "Triangle", 3, kConn), 0) << lastError;
  EXPECT_NE(w.open(tmp.path.string(), 2, kX, "Triangle", 3, kConn), 0);  // twice
  lastError.clear();
  EXPECT_NE(w.writeStep(0, kX, {{"von_mises", 1, {1, 2}}}, {}), 0);
  EXPECT_NE(lastError.find("von_mises"), std::string::npos) << lastError;
  EXPECT_NE(w.writeStep(0, kX, {{"a/b", 1, {1, 2, 3}}}, {}), 0);
  EXPECT_NE(w.writeStep(0, kX, {{"s", 1, {1, 2, 3}}}, {{"s", 1, {1}}}), 0);
  EXPECT_NE(w.writeStep(0, {0, 0}, {}, {}), 0);
  ASSERT_EQ(w.writeStep(0.25, kX, {{"von_mises", 1, {1, 2, 3}}}, {}), 0) << lastError;
  ASSERT_EQ(w.close(), 0);
  const Series s = readBack(tmp.path / "fields.xdmf");
  ASSERT_EQ(s.steps.size(), 1u);
  EXPECT_EQ(s.steps[0].time, 0.25);
}

}  // namespace
}  // namespace compax

int main(int argc, char **argv) {
  ::testing::InitGoogleTest(&argc, argv);
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  PetscCall(PetscPushErrorHandler(compax::recordError, nullptr));
  const int result = RUN_ALL_TESTS();
  PetscCall(PetscPopErrorHandler());
  PetscCall(PetscFinalize());
  return result;
}
