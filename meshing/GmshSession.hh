// Scoped, exclusive use of the gmsh library by the particle meshers, and the reading of what they
// meshed.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "meshing/RawMesh.hh"

namespace compax {

// gmsh is one global state per process. A GmshSession holds a process-wide lock for its
// lifetime, initialises gmsh on first use (never finalised: finalize/initialize cycles
// are slow, and nothing else should be disturbed), sets the options every mesher needs
// for silent, single-threaded, reproducible meshing, and adds a fresh model that it
// removes again on destruction. Options are reset by every session, so nothing done by
// an earlier mesh can influence a later one.
//
// gmsh reports errors by throwing (std::string in gmsh 4.8, General.AbortOnError = 3):
// construct sessions inside the caller's try block (Mesher.hh). The lock is released on all paths.
class GmshSession {
 public:
  explicit GmshSession(const std::string &modelName);
  ~GmshSession();
  GmshSession(const GmshSession &) = delete;
  GmshSession &operator=(const GmshSession &) = delete;

  // The cells of the model's mesh on entity (dim, tag): triangles (dim 2) or tetrahedra (dim 3)
  // of the given order, into an empty raw with only the nodes they use (not, e.g., the centre of
  // an arc), in order of first use, coordinates multiplied by scale (meshers mesh unit shapes:
  // gmsh's tolerances are absolute). tagToLocal: raw node of each gmsh node tag (-1: unused).
  // false: error says why.
  bool extractCells(int dim, int order, int tag, double scale, RawMesh &raw, std::vector<int> &tagToLocal,
                    std::string &error) const;
  // flags[node] |= value for the raw nodes classified on entity (dim, tag) or on its boundary.
  void flagNodes(int dim, int tag, const std::vector<int> &tagToLocal, std::vector<char> &flags, char value) const;

 private:
  std::unique_lock<std::mutex> lock_;
  bool modelAdded_ = false;
};

}  // namespace compax
