#include "meshing/GmshSession.hh"

#include <gmsh.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace compax {

namespace {

// gmsh element type numbers (fixed by the MSH format).
constexpr int kGmshTriangle3 = 2;
constexpr int kGmshTriangle6 = 9;
constexpr int kGmshTetrahedron4 = 4;
constexpr int kGmshTetrahedron10 = 11;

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

bool GmshSession::extractCells(int dim, int order, int tag, double scale, RawMesh &raw,
                               std::vector<int> &tagToLocal, std::string &error) const
{
  const bool tets = dim == 3;
  raw.dim = dim;
  raw.nodesPerCell = tets ? (order == 2 ? 10 : 4) : (order == 2 ? 6 : 3);
  const int type = tets ? (order == 2 ? kGmshTetrahedron10 : kGmshTetrahedron4)
                        : (order == 2 ? kGmshTriangle6 : kGmshTriangle3);
  std::vector<std::size_t> elemTags, elemNodes;
  gmsh::model::mesh::getElementsByType(type, elemTags, elemNodes, tag);
  std::vector<std::size_t> nodeTags;
  std::vector<double> coords, params;
  gmsh::model::mesh::getNodes(nodeTags, coords, params, -1, -1, false, false);
  if (elemTags.empty() || elemNodes.size() != elemTags.size() * raw.nodesPerCell) {
    error = tets ? "gmsh produced no tetrahedra" : "gmsh produced no triangles";
    return false;
  }
  std::size_t maxTag = 0;
  for (std::size_t t : nodeTags) maxTag = std::max(maxTag, t);
  std::vector<std::size_t> tagToCoord(maxTag + 1, SIZE_MAX);
  for (std::size_t i = 0; i < nodeTags.size(); ++i) tagToCoord[nodeTags[i]] = i;
  tagToLocal.assign(maxTag + 1, -1);
  raw.cells.reserve(elemNodes.size());
  for (std::size_t t : elemNodes) {
    if (t > maxTag || tagToCoord[t] == SIZE_MAX) {
      error = tets ? "gmsh tetrahedron references an unknown node" : "gmsh triangle references an unknown node";
      return false;
    }
    if (tagToLocal[t] < 0) {
      tagToLocal[t] = raw.numNodes();
      for (int k = 0; k < dim; ++k) raw.X.push_back(scale * coords[3 * tagToCoord[t] + k]);
    }
    raw.cells.push_back(tagToLocal[t]);
  }
  return true;
}

void GmshSession::flagNodes(int dim, int tag, const std::vector<int> &tagToLocal, std::vector<char> &flags,
                            char value) const
{
  std::vector<std::size_t> tags;
  std::vector<double> coords, params;
  gmsh::model::mesh::getNodes(tags, coords, params, dim, tag, true, false);
  for (std::size_t t : tags)
    if (t < tagToLocal.size() && tagToLocal[t] >= 0) flags[tagToLocal[t]] |= value;
}

}  // namespace compax
