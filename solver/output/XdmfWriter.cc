#include "solver/output/XdmfWriter.hh"

#include <hdf5.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <set>

namespace compax {

namespace {

namespace fs = std::filesystem;

const char *const kXdmfName = "fields.xdmf";
const char *const kH5Name = "fields.h5";
const char *const kDataDir = "fields.d";  // the data files the index fields.h5 links to

// HDF5 prints its own error stack on every failed call. Failures are reported through PETSc with
// a message naming the file instead, so the stack is silenced for the duration of our calls and
// whatever handler the rest of the program installed is put back afterwards.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5 &) = delete;
  QuietHdf5 &operator=(const QuietHdf5 &) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void *data_ = nullptr;
};

// Nodes per cell of the XDMF topologies the solver produces; 0 for anything else.
int nodesPerCellOf(const std::string &topology) {
  if (topology == "Triangle") return 3;
  if (topology == "Triangle_6") return 6;
  if (topology == "Quadrilateral") return 4;
  if (topology == "Tetrahedron") return 4;
  if (topology == "Tetrahedron_10") return 10;
  if (topology == "Hexahedron") return 8;
  return 0;
}

// Field names become HDF5 link names and XML attribute values, and meshio splits the DataItem
// text "file:path" at ':'; a conservative character set keeps all three unambiguous without
// escaping.
bool validName(const std::string &name) {
  if (name.empty()) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

// ParaView only warps by (and computes vector magnitudes of) 3-component arrays, so 2-component
// vectors are stored with a zero third component.
int storedComponents(int ncomp) { return ncomp == 2 ? 3 : ncomp; }

const char *attributeType(int ncomp) {
  switch (ncomp) {
    case 1: return "Scalar";
    case 2:
    case 3: return "Vector";
    case 6: return "Tensor6";
    case 9: return "Tensor";
    default: return "Matrix";
  }
}

// 17 significant digits make every double survive the text round trip exactly.
std::string formatDouble(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string dataItem(bool isInt, const std::string &dims, const std::string &h5path) {
  return std::string("<DataItem DataType=\"") + (isInt ? "Int" : "Float") +
         "\" Precision=\"8\" Format=\"HDF\" Dimensions=\"" + dims + "\">" + kH5Name + ":" +
         h5path + "</DataItem>";
}

const char *geometryType(int gdim) { return gdim == 2 ? "XY" : "XYZ"; }

// One contiguous dataset at an absolute path; missing parent groups are created on the way.
bool writeDataset(hid_t file, const std::string &path, bool isInt, int rank, const hsize_t *dims,
                  const void *data) {
  const hid_t space = H5Screate_simple(rank, dims, nullptr);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  bool ok = space >= 0 && lcpl >= 0 && H5Pset_create_intermediate_group(lcpl, 1) >= 0;
  hid_t dset = -1;
  if (ok) {
    dset = H5Dcreate2(file, path.c_str(), isInt ? H5T_STD_I64LE : H5T_IEEE_F64LE, space, lcpl,
                      H5P_DEFAULT, H5P_DEFAULT);
    ok = dset >= 0 && H5Dwrite(dset, isInt ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE, H5S_ALL,
                               H5S_ALL, H5P_DEFAULT, data) >= 0;
  }
  if (dset >= 0) ok = H5Dclose(dset) >= 0 && ok;
  if (lcpl >= 0) H5Pclose(lcpl);
  if (space >= 0) H5Sclose(space);
  return ok;
}

// Writes one whole HDF5 file: created as `dest`.tmp, filled, closed and renamed to `dest`, so no
// reader (and no kill) ever meets it half-written. "" or what went wrong, naming the file.
std::string writeHdf5File(const std::string &dest, const std::function<bool(hid_t)> &fill) {
  const std::string tmp = dest + ".tmp";
  QuietHdf5 quiet;
  errno = 0;
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const int createErrno = errno;  // set by the open(2) inside HDF5's default file driver
  if (file < 0)
    return "cannot create HDF5 file '" + tmp + "' (" +
           (createErrno ? std::strerror(createErrno) : "HDF5 error") + ")";
  const bool filled = fill(file);
  const bool closed = H5Fclose(file) >= 0;
  if (!filled || !closed) {
    std::remove(tmp.c_str());
    return "cannot write '" + tmp + "' (disk full?)";
  }
  if (std::rename(tmp.c_str(), dest.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    return "cannot rename '" + tmp + "' to '" + dest + "' (" + std::strerror(err) + ")";
  }
  return "";
}

std::string stepFileName(int k) { return "step_" + std::to_string(k) + ".h5"; }

}  // namespace

XdmfWriter::~XdmfWriter() {
  // A destructor cannot report errors; every step written is already readable.
  finish();
}

std::string XdmfWriter::path(const std::string &name, bool tmp) const {
  return (fs::path(dir_) / (name + (tmp ? ".tmp" : ""))).string();
}

PetscErrorCode XdmfWriter::open(const std::string &dir, int gdim, const std::vector<double> &X,
                                const std::string &topology, int nodesPerCell,
                                const std::vector<std::int64_t> &conn) {
  return openSeries(dir, gdim, X, topology, nodesPerCell, conn, -1);
}

PetscErrorCode XdmfWriter::resume(const std::string &dir, int gdim, const std::vector<double> &X,
                                  const std::string &topology, int nodesPerCell,
                                  const std::vector<std::int64_t> &conn, int numSteps, const std::string &xml) {
  PetscFunctionBeginUser;
  PetscCheck(numSteps >= 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "XdmfWriter: resume at %d frames",
             numSteps);
  PetscCall(openSeries(dir, gdim, X, topology, nodesPerCell, conn, numSteps));
  xml_ = xml;
  if (numSteps_ > 0) {
    const std::string why = writeIndex();
    PetscCheck(why.empty(), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "XdmfWriter: %s", why.c_str());
    const std::string listed = writeXdmf();
    PetscCheck(listed.empty(), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "XdmfWriter: %s", listed.c_str());
  }
  PetscFunctionReturn(0);
}

// keep < 0: a new series (an earlier run's files removed); keep >= 0: the first `keep` frames of
// the series in dir are kept and any later ones removed.
PetscErrorCode XdmfWriter::openSeries(const std::string &dir, int gdim, const std::vector<double> &X,
                                      const std::string &topology, int nodesPerCell,
                                      const std::vector<std::int64_t> &conn, int keep) {
  PetscFunctionBeginUser;
  PetscCheck(!open_, PETSC_COMM_SELF, PETSC_ERR_ORDER,
             "XdmfWriter: open() called while the series in '%s' is still open", dir_.c_str());
  PetscCheck(gdim == 2 || gdim == 3, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
             "XdmfWriter: gdim must be 2 or 3, got %d", gdim);
  const int expected = nodesPerCellOf(topology);
  PetscCheck(expected > 0, PETSC_COMM_SELF, PETSC_ERR_SUP,
             "XdmfWriter: unsupported XDMF topology '%s'", topology.c_str());
  PetscCheck(expected == nodesPerCell, PETSC_COMM_SELF, PETSC_ERR_ARG_INCOMP,
             "XdmfWriter: topology '%s' has %d nodes per cell, got %d", topology.c_str(), expected,
             nodesPerCell);
  PetscCheck(!X.empty() && X.size() % gdim == 0, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ,
             "XdmfWriter: %zu reference coordinates is not a positive multiple of gdim %d",
             X.size(), gdim);
  PetscCheck(!conn.empty() && conn.size() % nodesPerCell == 0, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ,
             "XdmfWriter: %zu connectivity entries is not a positive multiple of %d", conn.size(),
             nodesPerCell);
  const std::int64_t numNodes = static_cast<std::int64_t>(X.size() / gdim);
  for (std::int64_t n : conn)
    PetscCheck(n >= 0 && n < numNodes, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE,
               "XdmfWriter: connectivity refers to node %lld of %lld", (long long)n,
               (long long)numNodes);

  dir_ = dir;
  gdim_ = gdim;
  nodesPerCell_ = nodesPerCell;
  topology_ = topology;
  numNodes_ = numNodes;
  numCells_ = static_cast<std::int64_t>(conn.size() / nodesPerCell);
  numSteps_ = 0;
  xml_.clear();

  std::error_code ec;
  PetscCheck(fs::is_directory(dir_, ec), PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN,
             "XdmfWriter: cannot create '%s': directory '%s' does not exist",
             path(kDataDir, false).c_str(), dir_.c_str());
  const std::string data = path(kDataDir, false);
  if (keep < 0) {
    // Files of an earlier run in the same directory would pair with the new ones, so they go first.
    for (const char *name : {kXdmfName, kH5Name, kDataDir}) {
      const std::string old = path(name, false);
      fs::remove_all(old, ec);
      PetscCheck(!ec, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE,
                 "XdmfWriter: cannot remove '%s' left by an earlier run (%s)", old.c_str(),
                 ec.message().c_str());
    }
  } else {
    for (int k = 0; k < keep; ++k)
      PetscCheck(fs::is_regular_file(fs::path(data) / stepFileName(k), ec), PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN,
                 "XdmfWriter: cannot continue the series in '%s': frame '%s' is missing", dir_.c_str(),
                 (fs::path(data) / stepFileName(k)).c_str());
    // Frames written after the checkpoint, by the run that was interrupted.
    for (int k = keep; fs::exists(fs::path(data) / stepFileName(k), ec); ++k) fs::remove(fs::path(data) / stepFileName(k), ec);
    numSteps_ = keep;
  }
  fs::create_directory(data, ec);
  PetscCheck(!ec, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN,
             "XdmfWriter: cannot create directory '%s' (%s)", data.c_str(), ec.message().c_str());
  const std::string why = writeHdf5File((fs::path(data) / "mesh.h5").string(), [&](hid_t f) {
    const hsize_t xdims[2] = {(hsize_t)numNodes_, (hsize_t)gdim_};
    const hsize_t cdims[2] = {(hsize_t)numCells_, (hsize_t)nodesPerCell_};
    return writeDataset(f, "/geometry", false, 2, xdims, X.data()) &&
           writeDataset(f, "/topology", true, 2, cdims, conn.data());
  });
  if (!why.empty()) fs::remove_all(data, ec);
  PetscCheck(why.empty(), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "XdmfWriter: %s", why.c_str());
  open_ = true;

  const std::string nn = std::to_string(numNodes_), nc = std::to_string(numCells_);
  meshXml_ = "    <Grid Name=\"mesh\" GridType=\"Uniform\">\n"
             "      <Topology TopologyType=\"" + topology_ + "\" NumberOfElements=\"" + nc +
             "\" NodesPerElement=\"" + std::to_string(nodesPerCell_) + "\">\n"
             "        " + dataItem(true, nc + " " + std::to_string(nodesPerCell_), "/mesh/topology") +
             "\n      </Topology>\n"
             "      <Geometry GeometryType=\"" + geometryType(gdim_) + "\">\n"
             "        " + dataItem(false, nn + " " + std::to_string(gdim_), "/mesh/geometry") +
             "\n      </Geometry>\n"
             "    </Grid>\n";
  PetscFunctionReturn(0);
}

PetscErrorCode XdmfWriter::writeStep(double time, const std::vector<double> &x,
                                     const std::vector<OutputField> &pointFields,
                                     const std::vector<OutputField> &cellFields) {
  PetscFunctionBeginUser;
  PetscCheck(open_, PETSC_COMM_SELF, PETSC_ERR_ORDER,
             "XdmfWriter: writeStep() without a successful open() (or after close())");
  PetscCheck(x.size() == static_cast<std::size_t>(numNodes_ * gdim_), PETSC_COMM_SELF,
             PETSC_ERR_ARG_SIZ, "XdmfWriter: %zu deformed coordinates, expected %lld", x.size(),
             (long long)(numNodes_ * gdim_));
  // Everything is validated before anything is written, so a rejected step leaves no trace.
  std::set<std::string> names;
  for (int pass = 0; pass < 2; ++pass) {
    const std::int64_t count = pass == 0 ? numNodes_ : numCells_;
    for (const OutputField &f : pass == 0 ? pointFields : cellFields) {
      PetscCheck(validName(f.name), PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG,
                 "XdmfWriter: field name '%s' must be non-empty and use only [A-Za-z0-9_.-]",
                 f.name.c_str());
      PetscCheck(names.insert(f.name).second, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG,
                 "XdmfWriter: field '%s' given twice in one step", f.name.c_str());
      PetscCheck(f.ncomp >= 1 && f.data.size() == static_cast<std::size_t>(count * f.ncomp),
                 PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ,
                 "XdmfWriter: %s field '%s' has %zu values, expected %lld x %d",
                 pass == 0 ? "point" : "cell", f.name.c_str(), f.data.size(), (long long)count,
                 f.ncomp);
    }
  }

  const std::string group = "/steps/" + std::to_string(numSteps_);
  const std::string nn = std::to_string(numNodes_);
  std::string grid = "      <Grid Name=\"step_" + std::to_string(numSteps_) +
                     "\" GridType=\"Uniform\">\n"
                     "        <xi:include xpointer=\"xpointer(//Grid[@Name=&quot;mesh&quot;]/"
                     "*[self::Topology])\"/>\n"
                     "        <Geometry GeometryType=\"" + geometryType(gdim_) + "\">\n"
                     "          " + dataItem(false, nn + " " + std::to_string(gdim_), group + "/geometry") +
                     "\n        </Geometry>\n"
                     "        <Time Value=\"" + formatDouble(time) + "\"/>\n";
  std::string attributes;
  const std::string file = (fs::path(path(kDataDir, false)) / stepFileName(numSteps_)).string();
  const std::string why = writeHdf5File(file, [&](hid_t h5) {
    const hsize_t xdims[2] = {(hsize_t)numNodes_, (hsize_t)gdim_};
    if (!writeDataset(h5, "/geometry", false, 2, xdims, x.data())) return false;
    std::vector<double> padded;
    for (int pass = 0; pass < 2; ++pass) {
      const std::int64_t count = pass == 0 ? numNodes_ : numCells_;
      for (const OutputField &f : pass == 0 ? pointFields : cellFields) {
        const int nc = storedComponents(f.ncomp);
        const double *data = f.data.data();
        if (nc != f.ncomp) {
          padded.assign(static_cast<std::size_t>(count * nc), 0.0);
          for (std::int64_t i = 0; i < count; ++i)
            for (int c = 0; c < f.ncomp; ++c) padded[i * nc + c] = f.data[i * f.ncomp + c];
          data = padded.data();
        }
        const std::string sub = (pass == 0 ? "/point/" : "/cell/") + f.name;
        const hsize_t dims[2] = {(hsize_t)count, (hsize_t)nc};
        // Scalars are 1-D so readers get shape (n,), as meshio itself writes them.
        if (!writeDataset(h5, sub, false, nc == 1 ? 1 : 2, dims, data)) return false;
        const std::string dimText =
            std::to_string(count) + (nc == 1 ? "" : " " + std::to_string(nc));
        attributes += "        <Attribute Name=\"" + f.name + "\" AttributeType=\"" +
                      attributeType(f.ncomp) + "\" Center=\"" + (pass == 0 ? "Node" : "Cell") +
                      "\">\n          " + dataItem(false, dimText, group + sub) +
                      "\n        </Attribute>\n";
      }
    }
    return true;
  });
  PetscCheck(why.empty(), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "XdmfWriter: step %d: %s",
             numSteps_, why.c_str());
  grid += attributes;
  grid += "      </Grid>\n";
  ++numSteps_;
  // The index first: the XDMF file never lists a step the index cannot reach.
  std::string indexed = writeIndex();
  if (!indexed.empty()) --numSteps_;
  PetscCheck(indexed.empty(), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "XdmfWriter: %s", indexed.c_str());
  xml_ += grid;
  const std::string listed = writeXdmf();
  PetscCheck(listed.empty(), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "XdmfWriter: %s", listed.c_str());
  PetscFunctionReturn(0);
}

PetscErrorCode XdmfWriter::close() {
  PetscFunctionBeginUser;
  const std::string why = finish();
  PetscCheck(why.empty(), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "XdmfWriter: %s", why.c_str());
  PetscFunctionReturn(0);
}

std::string XdmfWriter::finish() {
  if (!open_) return "";
  open_ = false;
  // With no step written there is no index nor XDMF file yet; an empty series still shows the mesh.
  if (numSteps_ > 0) return "";
  const std::string why = writeIndex();
  return why.empty() ? writeXdmf() : why;
}

std::string XdmfWriter::writeIndex() const {
  // Link targets are relative to the index's directory (HDF5 looks next to the parent file), so a
  // run directory can be moved or copied whole.
  return writeHdf5File(path(kH5Name, false), [&](hid_t h5) {
    const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    bool ok = lcpl >= 0 && H5Pset_create_intermediate_group(lcpl, 1) >= 0;
    const std::string dir = std::string(kDataDir) + "/";
    ok = ok && H5Lcreate_external((dir + "mesh.h5").c_str(), "/", h5, "/mesh", lcpl, H5P_DEFAULT) >= 0;
    for (int k = 0; k < numSteps_ && ok; ++k)
      ok = H5Lcreate_external((dir + stepFileName(k)).c_str(), "/", h5,
                              ("/steps/" + std::to_string(k)).c_str(), lcpl, H5P_DEFAULT) >= 0;
    if (lcpl >= 0) H5Pclose(lcpl);
    return ok;
  });
}

std::string XdmfWriter::writeXdmf() const {
  const std::string text =
      "<?xml version=\"1.0\"?>\n"
      "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
      "  <Domain>\n" + meshXml_ +
      "    <Grid Name=\"steps\" GridType=\"Collection\" CollectionType=\"Temporal\">\n" + xml_ +
      "    </Grid>\n"
      "  </Domain>\n"
      "</Xdmf>\n";
  const std::string tmp = path(kXdmfName, true), dest = path(kXdmfName, false);
  std::FILE *f = std::fopen(tmp.c_str(), "w");
  if (!f) return "cannot create '" + tmp + "' (" + std::strerror(errno) + ")";
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int err = errno;
  if (std::fclose(f) != 0 || !written) {
    std::remove(tmp.c_str());
    return "cannot write '" + tmp + "' (" + std::strerror(written ? errno : err) + ")";
  }
  if (std::rename(tmp.c_str(), dest.c_str()) != 0)
    return "cannot rename '" + tmp + "' to '" + dest + "' (" + std::strerror(errno) + ")";
  return "";
}

}  // namespace compax
