// All particles in one PETSc DMPlex: topology, labels, the displacement section, and the
// per-cell tables the custom element loops use (node lists and reference-configuration shape
// gradients at the quadrature points, computed once: the formulation is total Lagrangian).
#pragma once

#include <petscdmplex.h>

#include <string>
#include <vector>

#include "contact/SurfaceMesh.hh"
#include "meshing/MeshSettings.hh"
#include "solver/scene/Scene.hh"

namespace compax {

template <int dim>
class Discretization {
 public:
  Discretization() = default;
  ~Discretization();
  Discretization(const Discretization &) = delete;
  Discretization &operator=(const Discretization &) = delete;

  // Meshes each distinct particle once (gmsh: discs in 2D, spheres in 3D), replicates, and builds
  // the DMPlex (triangles or tetrahedra, P1 or isoparametric P2). A particle with
  // a prebuilt mesh (ParticleDesc::mesh, e.g. an AnnulusMesher ring) uses it instead of a disc.
  // Particles with split[k] set (brittle ones) are split at every interior edge
  // (meshing/CohesiveSplitter.hh): their triangles get private nodes, their interior edges become
  // cohesive links (below) and both sides of each link are listed as inactive surface faces.
  // faceQuadrature: Gauss points per surface face (-contact_quadrature; 0: order + 1).
  PetscErrorCode create(MPI_Comm comm, const Scene &scene, const MeshSettings &mesh, int faceQuadrature,
                        const std::vector<char> &split = {});

  DM dm() const { return dm_; }
  // A zeroed displacement vector (dim dofs per node, block size dim).
  PetscErrorCode createVector(Vec *U) const;
  int order() const { return order_; }
  int nodesPerCell() const { return nen_; }
  int quadraturePoints() const { return nqp_; }
  int numNodes() const { return static_cast<int>(X_.size()) / dim; }
  int numCells() const { return static_cast<int>(cellParticle_.size()); }
  int numParticles() const { return numParticles_; }
  int numDofs() const { return numNodes() * dim; }

  const std::vector<double> &X() const { return X_; }                 // node reference coordinates
  const std::vector<int> &cellNodes() const { return cellNodes_; }    // nen per cell (gmsh order)
  const std::vector<int> &cellParticle() const { return cellParticle_; }
  const std::vector<int> &nodeParticle() const { return nodeParticle_; }
  // Reference shape gradients: cells x nqp x nen x dim; weights: cells x nqp (w·det J).
  const std::vector<double> &gradN() const { return gradN_; }
  const std::vector<double> &wdetJ() const { return wdetJ_; }
  const std::vector<double> &shapeN() const { return shapeN_; }       // nqp x nen
  // Positive (HRZ) lumping of the volume onto nodes: the weights of nodal masses and springs.
  const std::vector<double> &nodeVolume() const { return nodeVolume_; }
  const SurfaceMesh &surface() const { return surface_; }
  // Face activity changes when cohesive links fail (solver/fracture/CohesiveZone.hh).
  void setFaceActive(int f, bool on) { surface_.active[f] = on; }
  void setFaceBodies(std::vector<int> body) { surface_.faceBody = std::move(body); }
  // Cohesive links: per link nfn nodes of side A then the nfn facing nodes of side B in A's order;
  // the surface faces of the two sides (A oriented with A on its left, B with B on its left); the
  // two cells.
  int numLinks() const { return static_cast<int>(linkCells_.size()) / 2; }
  const std::vector<int> &linkNodes() const { return linkNodes_; }
  const std::vector<int> &linkFaces() const { return linkFaces_; }
  const std::vector<int> &linkCells() const { return linkCells_; }
  double hSurface() const { return hSurface_; }
  double meshingTime() const { return meshingTime_; }  // seconds spent in gmsh
  // XDMF topology name of the cells ("Triangle", "Triangle_6", "Tetrahedron", "Tetrahedron_10").
  const char *xdmfTopology() const;

 private:
  template <class Cell, class Face>
  void computeGeometry(int faceQuadrature);
  // Face quadrature data: Gauss-Legendre on the line faces of 2D cells (faceQuadrature points),
  // the triangle rule of degree 2 faceQuadrature - 1 on the triangle faces of 3D cells.
  template <class Face>
  void lineFaceGeometry(int faceQuadrature);
  template <class Face>
  void triangleFaceGeometry(int faceQuadrature);
  // The surface loops (SurfaceMesh::facePrev/faceNext) of the active faces: a face's next is the
  // active face starting at (a copy of) its end vertex.
  void buildSurfaceLoops();
  // The open ends of the surface loops on a symmetry plane that cuts their particle
  // (SurfaceMesh::mirrorEnd).
  void markMirrorEnds(const Scene &scene);

  DM dm_ = nullptr;
  int order_ = 1, nen_ = 3, nqp_ = 1, numParticles_ = 0;
  double hSurface_ = 0.0, meshingTime_ = 0.0;
  std::vector<double> X_, gradN_, wdetJ_, shapeN_, nodeVolume_;
  std::vector<int> cellNodes_, cellParticle_, nodeParticle_;
  std::vector<int> linkNodes_, linkFaces_, linkCells_;
  SurfaceMesh surface_;
};

}  // namespace compax
