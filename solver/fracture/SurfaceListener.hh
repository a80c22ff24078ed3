// What fracture tells the owner of the surface mesh (the model), which alone changes it: crack
// faces that join the contact surfaces (or leave them again when that is not admissible), and the
// bodies contact tells apart. The cohesive zone only reads the discretization.
#pragma once

#include <vector>

namespace compax {

class SurfaceListener {
 public:
  virtual ~SurfaceListener() = default;
  virtual void setFaceActive(int face, bool on) = 0;
  // Per surface face: the body it belongs to (the pieces over the links not yet released).
  virtual void setFaceBodies(std::vector<int> body) = 0;
  // Whether the committed state stays admissible with the faces as they now are (no point past a
  // halo barrier of a face that just joined).
  virtual bool releaseAdmissible() = 0;
};

}  // namespace compax
