#include "meshing/GmshSession.hh"

#include <gmsh.h>

namespace compax {

namespace {

std::mutex &gmshMutex() {
  static std::mutex m;
  return m;
}

// Guarded by gmshMutex().
bool gmshInitialised = false;

}  // namespace

GmshSession::GmshSession(const std::string &modelName) : lock_(gmshMutex()) {
  if (!gmshInitialised) {
    // No config files: a user's gmshrc must not change our meshes.
    gmsh::initialize(0, nullptr, false);
    gmshInitialised = true;
  }
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 1);
  gmsh::option::setNumber("General.AbortOnError", 3);  // errors become exceptions
  // One thread everywhere: the multithreaded meshers are not reproducible.
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads1D", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads3D", 1);
  gmsh::option::setNumber("Mesh.RandomSeed", 1);
  gmsh::option::setNumber("Mesh.RandomFactor", 1e-9);
  gmsh::option::setNumber("Mesh.RecombineAll", 0);
  // The background field alone decides the size.
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFactor", 1);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
  gmsh::option::setNumber("Mesh.MeshSizeMax", 1e22);
  // P2 nodes of curved edges on the geometry, and no high-order untangling that could
  // move other nodes.
  gmsh::option::setNumber("Mesh.ElementOrder", 1);
  gmsh::option::setNumber("Mesh.SecondOrderLinear", 0);
  gmsh::option::setNumber("Mesh.HighOrderOptimize", 0);
  gmsh::model::add(modelName);
  modelAdded_ = true;
}

GmshSession::~GmshSession() {
  if (!modelAdded_) return;
  try {
    gmsh::model::remove();
  } catch (...) {
    // Nothing useful to do: the next session adds a fresh model anyway.
  }
}

}  // namespace compax
