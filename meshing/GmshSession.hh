// Scoped, exclusive use of the gmsh library by the particle meshers.
#pragma once

#include <mutex>
#include <string>

namespace compax {

// gmsh is one global state per process. A GmshSession holds a process-wide lock for its
// lifetime, initialises gmsh on first use (never finalised: finalize/initialize cycles
// are slow, and nothing else should be disturbed), sets the options every mesher needs
// for silent, single-threaded, reproducible meshing, and adds a fresh model that it
// removes again on destruction. Options are reset by every session, so nothing done by
// an earlier mesh can influence a later one.
//
// gmsh reports errors by throwing (std::string in gmsh 4.8, General.AbortOnError = 3):
// construct sessions inside the caller's try block. The lock is released on all paths.
class GmshSession {
 public:
  explicit GmshSession(const std::string &modelName);
  ~GmshSession();
  GmshSession(const GmshSession &) = delete;
  GmshSession &operator=(const GmshSession &) = delete;

 private:
  std::unique_lock<std::mutex> lock_;
  bool modelAdded_ = false;
};

}  // namespace compax
