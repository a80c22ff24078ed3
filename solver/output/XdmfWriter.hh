// XDMF3 + HDF5 time series in the layout meshio's TimeSeriesReader reads (ParaView opens it too).
//
// fields.xdmf holds one Uniform grid "mesh" (reference geometry and topology) and a Temporal
// collection with one grid per step. Each step grid xi:includes the mesh topology, carries its own
// deformed Geometry (ParaView shows the deformed mesh; meshio skips it), a Time and Attributes.
// Data go to fields.h5 through the HDF5 C API. Both files are written under temporary names and
// renamed into place, so an interrupted run never leaves a half-written file under the final name.
//
// fields.h5 layout: /mesh/geometry (nodes x gdim), /mesh/topology (cells x nodesPerCell, int64),
// /steps/<k>/geometry (deformed, nodes x gdim), /steps/<k>/point/<name>, /steps/<k>/cell/<name>.
// Fields are float64 (integer-valued ones such as particle ids too); scalars are 1-D, others
// (n x ncomp), except 2-component vectors, stored with a zero third component because ParaView
// only warps by 3-component vectors. The writer is serial: call it on one rank with gathered data.
// Until close() the data live in fields.h5.tmp; after a crash renaming it to fields.h5 recovers
// every step the XDMF file lists (each step is flushed).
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
  // in dir by an earlier run are removed, so the new XDMF never points at the old data.
  PetscErrorCode open(const std::string &dir, int gdim, const std::vector<double> &X,
                      const std::string &topology, int nodesPerCell,
                      const std::vector<std::int64_t> &conn);
  // Append one step. x: deformed coordinates (gdim per node). The XDMF file is rewritten and
  // renamed after every step, so it always describes the data written so far.
  PetscErrorCode writeStep(double time, const std::vector<double> &x,
                           const std::vector<OutputField> &pointFields,
                           const std::vector<OutputField> &cellFields);
  // Close the HDF5 file and rename it to fields.h5. Safe to call twice.
  PetscErrorCode close();

 private:
  std::string dir_;
  std::string xml_;  // accumulated step grids
  long long h5_ = -1;   // hid_t
  int gdim_ = 2, nodesPerCell_ = 3, numSteps_ = 0;
  std::int64_t numNodes_ = 0, numCells_ = 0;
  std::string topology_;
  std::string meshXml_;  // the Uniform grid "mesh"

  std::string path(const char *name, bool tmp) const;
  // close() without PETSc error handling, so the destructor can use it; "" or what went wrong.
  std::string finish();
  // Rewrites fields.xdmf (via fields.xdmf.tmp) from the steps written so far; "" or the error.
  std::string writeXdmf() const;
};

}  // namespace compax
