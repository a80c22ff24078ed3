#include "solver/output/XdmfWriter.hh"

#include <hdf5.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

namespace compax {

namespace {

namespace fs = std::filesystem;

const char *const kXdmfName = "fields.xdmf";
const char *const kH5Name = "fields.h5";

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

}  // namespace

XdmfWriter::~XdmfWriter() {
  // A destructor cannot report errors; whatever was flushed is still renamed into place so the
  // XDMF already on disk finds its data.
  finish();
}

std::string XdmfWriter::path(const char *name, bool tmp) const {
  return (fs::path(dir_) / (std::string(name) + (tmp ? ".tmp" : ""))).string();
}

PetscErrorCode XdmfWriter::open(const std::string &dir, int gdim, const std::vector<double> &X,
                                const std::string &topology, int nodesPerCell,
                                const std::vector<std::int64_t> &conn) {
  PetscFunctionBeginUser;
  PetscCheck(h5_ < 0, PETSC_COMM_SELF, PETSC_ERR_ORDER,
             "XdmfWriter: open() called while '%s' is still open", path(kH5Name, true).c_str());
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

  const std::string tmp = path(kH5Name, true);
  std::error_code ec;
  PetscCheck(fs::is_directory(dir_, ec), PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN,
             "XdmfWriter: cannot create '%s': directory '%s' does not exist", tmp.c_str(),
             dir_.c_str());
  int createErrno;
  {
    QuietHdf5 quiet;
    errno = 0;
    h5_ = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    createErrno = errno;  // set by the open(2) inside HDF5's default file driver
  }
  PetscCheck(h5_ >= 0, PETSC_COMM_SELF, PETSC_ERR_FILE_OPEN,
             "XdmfWriter: cannot create HDF5 file '%s' in directory '%s' (%s)", tmp.c_str(),
             dir_.c_str(), createErrno ? std::strerror(createErrno) : "HDF5 error");
  // On any later failure open() leaves nothing behind and the writer closed.
  const auto abandon = [&]() {
    QuietHdf5 quiet;
    H5Fclose(h5_);
    h5_ = -1;
    std::error_code ignored;
    fs::remove(tmp, ignored);
  };

  bool ok;
  {
    QuietHdf5 quiet;
    const hsize_t xdims[2] = {(hsize_t)numNodes_, (hsize_t)gdim_};
    const hsize_t cdims[2] = {(hsize_t)numCells_, (hsize_t)nodesPerCell_};
    ok = writeDataset(h5_, "/mesh/geometry", false, 2, xdims, X.data()) &&
         writeDataset(h5_, "/mesh/topology", true, 2, cdims, conn.data()) &&
         H5Fflush(h5_, H5F_SCOPE_LOCAL) >= 0;
  }
  if (!ok) abandon();
  PetscCheck(ok, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE,
             "XdmfWriter: cannot write the mesh to '%s' (disk full?)", tmp.c_str());

  // Files of an earlier run in the same directory would pair the new XDMF with the old data until
  // close() renames the new HDF5 file into place, so they go now.
  for (const char *name : {kXdmfName, kH5Name}) {
    const std::string old = path(name, false);
    fs::remove(old, ec);
    if (ec) abandon();
    PetscCheck(!ec, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE,
               "XdmfWriter: cannot remove '%s' left by an earlier run (%s)", old.c_str(),
               ec.message().c_str());
  }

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
  PetscCheck(h5_ >= 0, PETSC_COMM_SELF, PETSC_ERR_ORDER,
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
  bool ok;
  {
    QuietHdf5 quiet;
    const hsize_t xdims[2] = {(hsize_t)numNodes_, (hsize_t)gdim_};
    ok = writeDataset(h5_, group + "/geometry", false, 2, xdims, x.data());
    std::vector<double> padded;
    for (int pass = 0; pass < 2 && ok; ++pass) {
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
        const std::string dset = group + (pass == 0 ? "/point/" : "/cell/") + f.name;
        const hsize_t dims[2] = {(hsize_t)count, (hsize_t)nc};
        // Scalars are 1-D so readers get shape (n,), as meshio itself writes them.
        ok = writeDataset(h5_, dset, false, nc == 1 ? 1 : 2, dims, data);
        if (!ok) break;
        const std::string dimText =
            std::to_string(count) + (nc == 1 ? "" : " " + std::to_string(nc));
        grid += "        <Attribute Name=\"" + f.name + "\" AttributeType=\"" +
                attributeType(f.ncomp) + "\" Center=\"" + (pass == 0 ? "Node" : "Cell") +
                "\">\n          " + dataItem(false, dimText, dset) + "\n        </Attribute>\n";
      }
    }
    ok = ok && H5Fflush(h5_, H5F_SCOPE_LOCAL) >= 0;
    // A half-written step would block the next attempt at the same group name.
    if (!ok) H5Ldelete(h5_, group.c_str(), H5P_DEFAULT);
  }
  PetscCheck(ok, PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE,
             "XdmfWriter: cannot write step %d to '%s' (disk full?)", numSteps_,
             path(kH5Name, true).c_str());
  grid += "      </Grid>\n";
  xml_ += grid;
  ++numSteps_;

  const std::string why = writeXdmf();
  PetscCheck(why.empty(), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "XdmfWriter: %s", why.c_str());
  PetscFunctionReturn(0);
}

PetscErrorCode XdmfWriter::close() {
  PetscFunctionBeginUser;
  const std::string why = finish();
  PetscCheck(why.empty(), PETSC_COMM_SELF, PETSC_ERR_FILE_WRITE, "XdmfWriter: %s", why.c_str());
  PetscFunctionReturn(0);
}

std::string XdmfWriter::finish() {
  if (h5_ < 0) return "";
  const std::string tmp = path(kH5Name, true), dest = path(kH5Name, false);
  herr_t status;
  {
    QuietHdf5 quiet;
    status = H5Fclose(h5_);
  }
  h5_ = -1;
  if (status < 0) return "cannot close HDF5 file '" + tmp + "' (disk full?)";
  if (std::rename(tmp.c_str(), dest.c_str()) != 0)
    return "cannot rename '" + tmp + "' to '" + dest + "' (" + std::strerror(errno) + ")";
  // With no step written there is no XDMF file yet; one with an empty series still shows the mesh.
  return numSteps_ == 0 ? writeXdmf() : "";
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
