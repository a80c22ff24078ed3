// Boundary faces of all particles, with their reference-configuration quadrature data: what the
// contact component needs of the discretization.
#pragma once

#include <vector>

namespace compax {

struct SurfaceMesh {
  int nfn = 2;                    // nodes per face (2D: 2 or 3 [v0 v1 n01]; 3D: 3 or 6 [v0 v1 v2 n01 n12 n20])
  int nqp = 0;                    // Gauss points per face
  std::vector<int> faceNodes;     // face-major, nfn per face, oriented with the body on the left
  std::vector<int> faceParticle;  // particle of each face
  std::vector<double> N;          // nqp x nfn shape values at the Gauss points (same for every face)
  std::vector<double> dN;         // nqp x nfn (x 2 in 3D) parameter derivatives of the shape values
  std::vector<double> dS;         // faces x nqp: weight times reference length (area) element
  std::vector<double> h;          // reference size of each face (for penetration ratios)
  // Neighbours along the boundary loop: facePrev[f] ends at f's first node, faceNext[f] starts at
  // its second (-1 at an open end). They carry the smoothed master normals of the contact.
  std::vector<int> facePrev, faceNext;
  // 2D, symmetry planes (solver/scene/SymmetryPlanes.hh): per face and end (2f: its first node,
  // 2f + 1: its second) the axis of the plane that open end lies on, -1 if none (empty: none at
  // all). There the face's neighbour is its own mirror image (x_axis -> 2 mirrorOffset[axis] −
  // x_axis), so its smoothed normal is the full model's.
  std::vector<signed char> mirrorEnd;
  double mirrorOffset[3] = {0.0, 0.0, 0.0};
  int mirrorAxis(int f, int end) const { return mirrorEnd.empty() ? -1 : mirrorEnd[2 * (size_t)f + end]; }

  // Brittle particles (solver/fracture/CohesiveZone.hh) also list both sides of every interior edge as
  // faces, inactive until the link between them has failed and opened: contact sees a face only
  // when active (empty: all faces active, no brittle particles).
  std::vector<char> active;
  // Per node: the same key for the copies of one vertex of a split (brittle) particle mesh, so
  // faces meeting at a copied vertex count as neighbours (empty: each node is its own key).
  std::vector<int> nodeKey;
  // Per face: the fragment it bounds (solver/fracture/CohesiveZone.cc, renewed whenever a link fails; empty:
  // each particle is one body). Pieces of one broken particle meet as separate bodies.
  std::vector<int> faceBody;

  int numFaces() const { return static_cast<int>(faceParticle.size()); }
  bool isActive(int f) const { return active.empty() || active[f]; }
  int key(int node) const { return nodeKey.empty() ? node : nodeKey[node]; }
  int body(int f) const { return faceBody.empty() ? faceParticle[f] : faceBody[f]; }
};

}  // namespace compax
