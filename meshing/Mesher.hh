// What the particle meshers share: the validation entry point, the gmsh error handling and the
// process-wide cache of template meshes. A concrete mesher derives from Mesher<itself, its
// parameters> and supplies only its geometry, as private static members (Mesher is their friend):
//   kName                         the prefix of its messages ("disc mesh")
//   invalid(p)                    why p is refused, without the prefix (empty: p is valid)
//   key(p)                        p as a cache key (a default resolved, an unused value dropped)
//   meshWithGmsh(p, raw, error)   the raw mesh, in a GmshSession (gmsh errors are exceptions)
//   assemble(raw, p, out, error)  the TemplateMesh from it (mirroring, numbering, boundary faces)
// None of the entry points throws or calls PETSc, and all are thread-safe (GmshSession's lock).
#pragma once

#include <exception>
#include <map>
#include <mutex>
#include <string>
#include <utility>

#include "meshing/RawMesh.hh"
#include "meshing/TemplateMesh.hh"

namespace compax {

template <class Shape, class Params>
class Mesher {
 public:
  // Empty string if p is valid, else a message saying which parameter is wrong.
  static std::string validate(const Params &p)
  {
    const std::string why = Shape::invalid(p);
    return why.empty() ? why : prefixed(why);
  }

  // Meshes p into out. Returns false with a message in error on failure (out is then left empty).
  static bool build(const Params &p, TemplateMesh &out, std::string &error)
  {
    out = TemplateMesh();
    error = validate(p);
    if (!error.empty()) return false;
    RawMesh raw;
    if (!generate(p, raw, error)) return false;
    if (!Shape::assemble(std::move(raw), p, out, error)) {
      error = prefixed(error);
      out = TemplateMesh();
      return false;
    }
    return true;
  }

  // Cached build: each distinct key is meshed once per process; the reference stays valid for
  // the process lifetime (std::map never moves its elements). On failure returns an empty mesh
  // (numCells() == 0) and sets error.
  static const TemplateMesh &get(const Params &p, std::string &error)
  {
    using Key = decltype(Shape::key(p));
    static std::mutex cacheMutex;
    static std::map<Key, TemplateMesh> cache;
    static const TemplateMesh empty;
    error = validate(p);
    if (!error.empty()) return empty;
    std::lock_guard<std::mutex> lock(cacheMutex);
    const Key key = Shape::key(p);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    TemplateMesh mesh;
    if (!build(p, mesh, error)) return empty;
    return cache.emplace(key, std::move(mesh)).first->second;
  }
  // Same, for callers that have validated p and only need the mesh.
  static const TemplateMesh &get(const Params &p)
  {
    std::string ignored;
    return get(p, ignored);
  }

 private:
  static std::string prefixed(const std::string &message) { return std::string(Shape::kName) + ": " + message; }

  // gmsh reports errors by throwing (GmshSession.hh): each becomes one message line.
  static bool generate(const Params &p, RawMesh &raw, std::string &error)
  {
    try {
      if (Shape::meshWithGmsh(p, raw, error)) return true;
      error = prefixed(error);
    } catch (const std::exception &e) {
      error = prefixed(std::string("gmsh failed: ") + e.what());
    } catch (const std::string &e) {
      error = prefixed("gmsh failed: " + e);
    } catch (...) {
      error = prefixed("gmsh failed with an unknown exception");
    }
    return false;
  }
};

}  // namespace compax
