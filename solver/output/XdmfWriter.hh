// XDMF3 + HDF5 time series in the layout meshio's TimeSeriesReader reads (ParaView opens it too).
//
// fields.xdmf holds one Uniform grid "mesh" (reference geometry and topology) and a Temporal
// collection with one grid per step. Each step grid xi:includes the mesh topology, carries its own
// deformed Geometry (ParaView shows the deformed mesh; meshio skips it), a Time and Attributes.
// Data are written through the HDF5 C API.
//
// Readable at every moment, even after a kill -9: no file is ever written under its final name.
// Each step's data go to their own file, fields.d/step_<k>.h5, written as step_<k>.h5.tmp, closed
// and renamed; fields.h5 is a small index of HDF5 external links to those files, and it and
// fields.xdmf are rewritten (temporary + rename) after every step. An HDF5 file that is being
// appended to is not consistent between flushes (its metadata cache evicts blocks at any time), so
// flushing one growing file could not promise this; renames are atomic. The index costs one link
// per written step per step (the field output is bounded to about 100 frames by default).
//
// fields.h5 layout (what readers see; external links are followed transparently by h5py, meshio
// and ParaView): /mesh/geometry (nodes x gdim), /mesh/topology (cells x nodesPerCell, int64),
// /steps/<k>/geometry (deformed, nodes x gdim), /steps/<k>/point/<name>, /steps/<k>/cell/<name>.
// /mesh links to the root of fields.d/mesh.h5, /steps/<k> to the root of fields.d/step_<k>.h5.
// Fields are float64 (integer-valued ones such as particle ids too); scalars are 1-D, others
// (n x ncomp), except 2-component vectors, stored with a zero third component because ParaView
// only warps by 3-component vectors. The writer is serial: call it on one rank with gathered data.
#pragma once

#include <petscsys.h>

#include <cstdint>
#include <string>
#include <vector>

namespace compax {

struct OutputField {
  std::string name;
  int ncomp = 1;             // 1 scalar, gdim vector, 3x3 tensor as 9
  std::vector<double> data;  // ncomp per node (point field) or per cell (cell field)
};

class XdmfWriter {
 public:
  XdmfWriter() = default;
  ~XdmfWriter();
  XdmfWriter(const XdmfWriter &) = delete;
  XdmfWriter &operator=(const XdmfWriter &) = delete;

  // dir: output directory (exists). gdim: 2 or 3. X: reference coordinates, gdim per node.
  // topology: XDMF TopologyType ("Triangle", "Triangle_6", "Tetrahedron", "Tetrahedron_10");
  // conn: nodesPerCell per cell, 0-based, in XDMF/VTK node order. fields.xdmf and fields.h5 left
  // in dir by an earlier run, and its fields.d/, are removed, so the new XDMF never points at the
  // old data.
  PetscErrorCode open(const std::string &dir, int gdim, const std::vector<double> &X,
                      const std::string &topology, int nodesPerCell,
                      const std::vector<std::int64_t> &conn);
  // Continues the series of an earlier run in dir at its first numSteps frames (a restart: xml is
  // what steps() returned then); frames it wrote after them are removed. Same arguments as open.
  PetscErrorCode resume(const std::string &dir, int gdim, const std::vector<double> &X, const std::string &topology,
                        int nodesPerCell, const std::vector<std::int64_t> &conn, int numSteps,
                        const std::string &xml);
  int numSteps() const { return numSteps_; }
  const std::string &steps() const { return xml_; }  // the step grids written (for a checkpoint)
  // Append one step. x: deformed coordinates (gdim per node). The index fields.h5 and the XDMF file
  // are rewritten and renamed after every step, so they always describe the data written so far.
  PetscErrorCode writeStep(double time, const std::vector<double> &x,
                           const std::vector<OutputField> &pointFields,
                           const std::vector<OutputField> &cellFields);
  // Ends the series (with no step written, writes the index and an XDMF file of the mesh alone).
  // Safe to call twice.
  PetscErrorCode close();

 private:
  std::string dir_;
  std::string xml_;  // accumulated step grids
  bool open_ = false;
  int gdim_ = 2, nodesPerCell_ = 3, numSteps_ = 0;
  std::int64_t numNodes_ = 0, numCells_ = 0;
  std::string topology_;
  std::string meshXml_;  // the Uniform grid "mesh"

  std::string path(const std::string &name, bool tmp) const;
  PetscErrorCode openSeries(const std::string &dir, int gdim, const std::vector<double> &X,
                            const std::string &topology, int nodesPerCell, const std::vector<std::int64_t> &conn,
                            int keep);
  // close() without PETSc error handling, so the destructor can use it; "" or what went wrong.
  std::string finish();
  // Rewrites the index fields.h5 (via fields.h5.tmp) with links to the mesh and the steps written
  // so far; "" or the error.
  std::string writeIndex() const;
  // Rewrites fields.xdmf (via fields.xdmf.tmp) from the steps written so far; "" or the error.
  std::string writeXdmf() const;
};

}  // namespace compax
