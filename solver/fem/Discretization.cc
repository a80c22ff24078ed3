#include "solver/fem/Discretization.hh"

#include <petsctime.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "meshing/CohesiveSplitter.hh"
#include "utils/StopSignals.hh"
#include "meshing/DiscMesher.hh"
#include "meshing/ClosedSpline.hh"
#include "meshing/ContourMesher.hh"
#include "meshing/EllipseMesher.hh"
#include "meshing/RoundedPolygonMesher.hh"
#include "meshing/SphereMesher.hh"
#include "solver/fem/ReferenceElement.hh"

namespace compax {

template <int dim>
Discretization<dim>::~Discretization()
{
  if (dm_) DMDestroy(&dm_);
}

template <int dim>
const char *Discretization<dim>::xdmfTopology() const
{
  if (dim == 2) return order_ == 1 ? "Triangle" : "Triangle_6";
  return order_ == 1 ? "Tetrahedron" : "Tetrahedron_10";
}

template <int dim>
PetscErrorCode Discretization<dim>::create(MPI_Comm comm, const Scene &scene, const MeshSettings &mesh,
                                           int faceQuadrature, const std::vector<char> &split)
{
  PetscMPIInt size;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_size(comm, &size));
  PetscCheck(size == 1, comm, PETSC_ERR_SUP, "compax runs serially for now (got %d MPI ranks)", size);
  PetscCheck(dim == 2 || std::none_of(split.begin(), split.end(), [](char s) { return s != 0; }), comm,
             PETSC_ERR_SUP, "brittle particles (cohesive splitting) are implemented in 2D only");
  order_ = mesh.order;
  numParticles_ = static_cast<int>(scene.particles.size());
  hSurface_ = mesh.h_surface;

  // Identical particles share one template mesh: the mesher caches by parameters.
  std::vector<const TemplateMesh *> meshes(numParticles_);
  PetscLogDouble t0, t1;
  PetscCall(PetscTime(&t0));
  for (int k = 0; k < numParticles_; ++k) {
    // The wall-time limit covers meshing too: one gmsh call cannot be interrupted, so it is checked
    // between particles (identical ones come from the cache at no cost).
    PetscCheck(!WallTimeLimitPassed(), comm, PETSC_ERR_USER_INPUT, "%s while meshing particle %d of %d: nothing was written",
               WallTimeLimitText().c_str(), k + 1, numParticles_);
    if (const TemplateMesh *T = scene.particles[k].mesh) {
      PetscCheck(!scene.particles[k].cut, comm, PETSC_ERR_USER_INPUT,
                 "particle %d: a symmetry plane cuts its prebuilt mesh: planes may cut meshed discs and spheres only", k);
      PetscCheck(T->dim == dim && T->order == order_ && T->numCells() > 0, comm, PETSC_ERR_USER_INPUT,
                 "particle %d: its prebuilt mesh (dim %d, order %d, %d cells) does not match the "
                 "scene (dim %d, order %d)", k, T->dim, T->order, T->numCells(), dim, order_);
      meshes[k] = T;
      continue;
    }
    // Discs in 2D, spheres in 3D, from the same mesh options.
    std::string err;
    auto common = [&](auto &p) {
      p.radius = scene.particles[k].radius;
      p.h_surface = mesh.h_surface;
      p.h_interior = mesh.h_interior;
      p.grading_distance = mesh.grading_distance;
      p.order = mesh.order;
      p.symmetric = mesh.symmetric;
      p.cut = scene.particles[k].cut;
    };
    if constexpr (dim == 2) {
      // Each shape in its reference frame: the particle's orientation turns it where it is placed.
      const ParticleDesc &pk = scene.particles[k];
      if (pk.ellipse()) {
        const double a = pk.radius;
        meshes[k] = &EllipseMesher::get(EllipseMeshParams{a, a / pk.aspect, mesh.h_surface, mesh.h_interior,
                                                          mesh.grading_distance, mesh.order, mesh.symmetric},
                                        err);
      } else if (pk.shape == ParticleShape::Polygon) {
        meshes[k] = &RoundedPolygonMesher::get(RoundedPolygonMeshParams{pk.sides, pk.radius, pk.corner, mesh.h_surface,
                                                                        mesh.h_interior, mesh.grading_distance,
                                                                        mesh.order},
                                               err);
      } else if (pk.shape == ParticleShape::Contour) {
        ContourMeshParams p{pk.contour->points(), mesh.h_surface, mesh.h_interior, mesh.grading_distance, mesh.order};
        for (auto &x : p.points) x = {pk.radius * x[0], pk.radius * x[1]};
        meshes[k] = &ContourMesher::get(p, err);
      } else {
        DiscMeshParams p;
        common(p);
        p.diagonal = mesh.diagonal_symmetry;
        meshes[k] = &DiscMesher::get(p, err);
      }
    } else {
      SphereMeshParams p;
      common(p);
      p.h_pole = mesh.h_pole;
      p.pole_radius = mesh.pole_radius;
      meshes[k] = &SphereMesher::get(p, err);
    }
    PetscCheck(meshes[k]->numCells() > 0, comm, PETSC_ERR_LIB, "meshing particle %d: %s", k,
               err.c_str());
  }
  // Brittle particles: split at every interior edge (cached per template, so identical brittle
  // particles are split once).
  std::vector<const SplitMesh *> splits(numParticles_, nullptr);
  for (int k = 0; k < numParticles_ && !split.empty(); ++k) {
    if (!split[k]) continue;
    std::string err;
    splits[k] = &CohesiveSplitter::get(*meshes[k], err);
    PetscCheck(splits[k]->mesh.numCells() > 0, comm, PETSC_ERR_LIB, "splitting the mesh of brittle particle %d: %s",
               k, err.c_str());
    meshes[k] = &splits[k]->mesh;
  }
  PetscCall(PetscTime(&t1));
  meshingTime_ = t1 - t0;
  const int ncorner = dim + 1;
  nen_ = meshes[0]->nodesPerCell;

  // Corner vertices of all particles, particle by particle, then the cell lists for DMPlex.
  std::vector<int> vOff(numParticles_ + 1, 0), cOff(numParticles_ + 1, 0);
  for (int k = 0; k < numParticles_; ++k) {
    vOff[k + 1] = vOff[k] + meshes[k]->numVertices;
    cOff[k + 1] = cOff[k] + meshes[k]->numCells();
  }
  const int nv = vOff.back(), nc = cOff.back();
  std::vector<PetscReal> vcoords(static_cast<size_t>(nv) * dim);
  std::vector<PetscInt> cells(static_cast<size_t>(nc) * ncorner);
  cellParticle_.resize(nc);
  for (int k = 0; k < numParticles_; ++k) {
    const TemplateMesh &T = *meshes[k];
    for (int v = 0; v < T.numVertices; ++v)
      scene.particles[k].place(dim, &T.X[(size_t)v * dim], &vcoords[(size_t)(vOff[k] + v) * dim]);
    for (int c = 0; c < T.numCells(); ++c) {
      cellParticle_[cOff[k] + c] = k;
      for (int a = 0; a < ncorner; ++a)
        cells[(size_t)(cOff[k] + c) * ncorner + a] = vOff[k] + T.cells[(size_t)c * T.nodesPerCell + a];
    }
  }
  PetscCall(DMPlexCreateFromCellListPetsc(comm, dim, nc, nv, ncorner, PETSC_TRUE, cells.data(), dim,
                                          vcoords.data(), &dm_));
  PetscCall(PetscObjectSetName((PetscObject)dm_, "particles"));

  PetscInt pStart, pEnd, vStart, vEnd, eStart, eEnd, fStart, fEnd;
  PetscCall(DMPlexGetChart(dm_, &pStart, &pEnd));
  PetscCall(DMPlexGetDepthStratum(dm_, 0, &vStart, &vEnd));
  PetscCall(DMPlexGetDepthStratum(dm_, 1, &eStart, &eEnd));
  PetscCall(DMPlexGetHeightStratum(dm_, 1, &fStart, &fEnd));
  PetscSection sec;
  PetscCall(PetscSectionCreate(comm, &sec));
  PetscCall(PetscSectionSetChart(sec, pStart, pEnd));
  for (PetscInt p = vStart; p < vEnd; ++p) PetscCall(PetscSectionSetDof(sec, p, dim));
  if (order_ == 2)
    for (PetscInt p = eStart; p < eEnd; ++p) PetscCall(PetscSectionSetDof(sec, p, dim));
  PetscCall(PetscSectionSetUp(sec));
  PetscCall(DMSetLocalSection(dm_, sec));
  PetscCall(PetscSectionDestroy(&sec));
  PetscCall(DMGetLocalSection(dm_, &sec));

  auto nodeOf = [&](PetscInt point, PetscInt &node) -> PetscErrorCode {
    PetscInt off;
    PetscFunctionBeginUser;
    PetscCall(PetscSectionGetOffset(sec, point, &off));
    node = off / dim;
    PetscFunctionReturn(0);
  };
  // The DMPlex edge joining two vertices: where P2 edge nodes and 2D faces live.
  auto edgeOf = [&](PetscInt va, PetscInt vb, PetscInt &edge) -> PetscErrorCode {
    const PetscInt pts[2] = {vStart + va, vStart + vb};
    PetscInt n;
    const PetscInt *join;
    PetscFunctionBeginUser;
    PetscCall(DMPlexGetJoin(dm_, 2, pts, &n, &join));
    PetscCheck(n == 1, comm, PETSC_ERR_PLIB, "vertices %d and %d share %d edges", (int)va, (int)vb, (int)n);
    edge = join[0];
    PetscCall(DMPlexRestoreJoin(dm_, 2, pts, &n, &join));
    PetscFunctionReturn(0);
  };

  // The DMPlex face of three vertices (3D): the full join, since no edge holds all three.
  auto faceOf = [&](const std::int32_t *v, int off, PetscInt &face) -> PetscErrorCode {
    const PetscInt pts[3] = {vStart + off + v[0], vStart + off + v[1], vStart + off + v[2]};
    PetscInt n;
    const PetscInt *join;
    PetscFunctionBeginUser;
    PetscCall(DMPlexGetFullJoin(dm_, 3, pts, &n, &join));
    PetscCheck(n == 1 && join[0] >= fStart && join[0] < fEnd, comm, PETSC_ERR_PLIB,
               "vertices %d %d %d share %d faces", (int)pts[0], (int)pts[1], (int)pts[2], (int)n);
    face = join[0];
    PetscCall(DMPlexRestoreJoin(dm_, 3, pts, &n, &join));
    PetscFunctionReturn(0);
  };

  PetscInt ndofs;
  PetscCall(PetscSectionGetStorageSize(sec, &ndofs));
  X_.assign(ndofs, 0.0);
  nodeParticle_.assign(ndofs / dim, -1);
  cellNodes_.resize((size_t)nc * nen_);
  // The edges of a cell in the gmsh order of its edge nodes (triangle: n01 n12 n20; tetrahedron:
  // n01 n12 n20 n03 n23 n13); a 3D face's three edges are the triangle's.
  static const int edgeCorners[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {2, 3}, {1, 3}};
  PetscCall(DMCreateLabel(dm_, "particle"));
  PetscCall(DMCreateLabel(dm_, "particle_boundary"));
  for (int k = 0; k < numParticles_; ++k) {
    const TemplateMesh &T = *meshes[k];
    for (int c = 0; c < T.numCells(); ++c) {
      const int gc = cOff[k] + c;
      const std::int32_t *tn = &T.cells[(size_t)c * nen_];
      PetscCall(DMSetLabelValue(dm_, "particle", gc, k));
      for (int a = 0; a < nen_; ++a) {
        PetscInt node = -1;
        if (a < ncorner) {
          PetscCall(nodeOf(vStart + vOff[k] + tn[a], node));
        } else {
          PetscInt e = -1;
          const int *ec = edgeCorners[a - ncorner];
          PetscCall(edgeOf(vOff[k] + tn[ec[0]], vOff[k] + tn[ec[1]], e));
          PetscCall(nodeOf(e, node));
        }
        cellNodes_[(size_t)gc * nen_ + a] = (int)node;
        nodeParticle_[node] = k;
        scene.particles[k].place(dim, &T.X[(size_t)tn[a] * dim], &X_[(size_t)node * dim]);
      }
    }
    // Boundary faces (edges in 2D, triangles in 3D), labelled by particle for the contact search:
    // corner nodes, then (P2) the edge nodes.
    for (int f = 0; f < T.numFaces(); ++f) {
      const std::int32_t *fn = &T.faces[(size_t)f * T.nodesPerFace];
      PetscInt face = -1;
      if constexpr (dim == 2) PetscCall(edgeOf(vOff[k] + fn[0], vOff[k] + fn[1], face));
      else PetscCall(faceOf(fn, vOff[k], face));
      PetscCall(DMSetLabelValue(dm_, "particle_boundary", face, k));
      for (int a = 0; a < dim; ++a) {
        PetscInt n = -1;
        PetscCall(nodeOf(vStart + vOff[k] + fn[a], n));
        surface_.faceNodes.push_back((int)n);
      }
      if (order_ == 2) {
        PetscInt nm = -1;
        if constexpr (dim == 2) {
          PetscCall(nodeOf(face, nm));
          surface_.faceNodes.push_back((int)nm);
        } else {
          for (int e = 0; e < 3; ++e) {
            PetscInt edge = -1;
            PetscCall(edgeOf(vOff[k] + fn[edgeCorners[e][0]], vOff[k] + fn[edgeCorners[e][1]], edge));
            PetscCall(nodeOf(edge, nm));
            surface_.faceNodes.push_back((int)nm);
          }
        }
      }
      surface_.faceParticle.push_back(k);
      surface_.active.push_back(1);
    }
    if (!splits[k]) continue;
    // Cohesive links and their two (inactive) faces; copies of one source vertex share a key.
    const SplitMesh &S = *splits[k];
    if (surface_.nodeKey.empty()) {
      surface_.nodeKey.resize(ndofs / dim);
      for (size_t n = 0; n < surface_.nodeKey.size(); ++n) surface_.nodeKey[n] = (int)n;
    }
    std::map<int, int> firstCopy;
    for (int c = 0; c < T.numCells(); ++c)
      for (int a = 0; a < nen_; ++a) {
        const int node = cellNodes_[(size_t)(cOff[k] + c) * nen_ + a];
        surface_.nodeKey[node] = firstCopy.emplace(S.origin[T.cells[(size_t)c * nen_ + a]], node).first->second;
      }
    for (int l = 0; l < S.numLinks(); ++l) {
      const int *L = &S.links[(size_t)l * 4];
      const int cA = cOff[k] + L[0], eA = L[1], cB = cOff[k] + L[2], eB = L[3];
      const int *nA = &cellNodes_[(size_t)cA * nen_], *nB = &cellNodes_[(size_t)cB * nen_];
      const int fa[3] = {nA[eA], nA[(eA + 1) % 3], order_ == 2 ? nA[3 + eA] : -1};
      const int fb[3] = {nB[eB], nB[(eB + 1) % 3], order_ == 2 ? nB[3 + eB] : -1};
      const int nfn = order_ == 1 ? 2 : 3;
      for (int a = 0; a < nfn; ++a) linkNodes_.push_back(fa[a]);
      // B's nodes facing A's: B runs along the edge the other way.
      linkNodes_.push_back(fb[1]);
      linkNodes_.push_back(fb[0]);
      if (nfn == 3) linkNodes_.push_back(fb[2]);
      for (const int *fn : {fa, fb}) {
        linkFaces_.push_back(surface_.numFaces());
        for (int a = 0; a < nfn; ++a) surface_.faceNodes.push_back(fn[a]);
        surface_.faceParticle.push_back(k);
        surface_.active.push_back(0);
      }
      linkCells_.push_back(cA);
      linkCells_.push_back(cB);
    }
  }
  surface_.nfn = dim == 2 ? (order_ == 1 ? 2 : 3) : (order_ == 1 ? 3 : 6);
  // No brittle particles: every face is active, and SurfaceMesh says so by an empty list.
  if (linkCells_.empty()) surface_.active.clear();
  const int fq = faceQuadrature > 0 ? faceQuadrature : order_ + 1;
  if constexpr (dim == 2) {
    buildSurfaceLoops();
    markMirrorEnds(scene);
    if (order_ == 1) computeGeometry<Triangle<3>, Line<2>>(fq);
    else computeGeometry<Triangle<6>, Line<3>>(fq);
  } else {
    // Triangle faces have no boundary loop: their neighbours are not used in 3D.
    surface_.facePrev.assign(surface_.numFaces(), -1);
    surface_.faceNext.assign(surface_.numFaces(), -1);
    if (order_ == 1) computeGeometry<Tetrahedron<4>, Triangle<3>>(fq);
    else computeGeometry<Tetrahedron<10>, Triangle<6>>(fq);
  }
  for (size_t c = 0; c < wdetJ_.size(); ++c)
    PetscCheck(wdetJ_[c] > 0.0, comm, PETSC_ERR_PLIB, "cell %d is inverted in the reference mesh",
               (int)(c / nqp_));
  PetscFunctionReturn(0);
}

template <int dim>
void Discretization<dim>::markMirrorEnds(const Scene &scene)
{
  // An open end on a symmetry plane: the face continues into its own mirror image there.
  const int nf = surface_.numFaces(), nfn = surface_.nfn;
  surface_.mirrorEnd.clear();
  for (const SymmetryPlane &p : scene.symmetry.planes()) surface_.mirrorOffset[p.axis] = p.offset;
  for (int f = 0; f < nf; ++f)
    for (int end = 0; end < 2; ++end) {
      if ((end == 0 ? surface_.facePrev[f] : surface_.faceNext[f]) >= 0) continue;
      const int node = surface_.faceNodes[(size_t)f * nfn + end], cut = scene.particles[surface_.faceParticle[f]].cut;
      for (const SymmetryPlane &p : scene.symmetry.planes()) {
        if (!(cut >> p.axis & 1) || X_[(size_t)node * dim + p.axis] != p.offset) continue;
        if (surface_.mirrorEnd.empty()) surface_.mirrorEnd.assign(2 * (size_t)nf, -1);
        surface_.mirrorEnd[2 * (size_t)f + end] = (signed char)p.axis;
      }
    }
}

template <int dim>
void Discretization<dim>::buildSurfaceLoops()
{
  // Faces are oriented with the body on the left, so a loop's next face starts where one ends
  // (at a copy of its end vertex, in a split particle). Keys are node numbers, distinct between
  // particles.
  const int nf = surface_.numFaces(), nfn = surface_.nfn;
  std::map<int, int> startsAt;
  for (int f = 0; f < nf; ++f)
    if (surface_.isActive(f)) startsAt[surface_.key(surface_.faceNodes[(size_t)f * nfn])] = f;
  surface_.facePrev.assign(nf, -1);
  surface_.faceNext.assign(nf, -1);
  for (int f = 0; f < nf; ++f) {
    if (!surface_.isActive(f)) continue;
    const auto it = startsAt.find(surface_.key(surface_.faceNodes[(size_t)f * nfn + 1]));
    if (it == startsAt.end() || it->second == f) continue;
    surface_.faceNext[f] = it->second;
    surface_.facePrev[it->second] = f;
  }
}

template <int dim>
template <class Cell, class Face>
void Discretization<dim>::computeGeometry(int faceQuadrature)
{
  constexpr int nen = Cell::nen;
  const QuadraturePoint<dim> *qp;
  nqp_ = SimplexRule<dim>(Cell::order == 1 ? 1 : 2, &qp);
  const int nc = numCells();
  gradN_.assign((size_t)nc * nqp_ * nen * dim, 0.0);
  wdetJ_.assign((size_t)nc * nqp_, 0.0);
  shapeN_.assign((size_t)nqp_ * nen, 0.0);
  double N[nen], dN[nen][dim];
  for (int q = 0; q < nqp_; ++q) {
    Cell::shape(qp[q].xi, N, dN);
    for (int a = 0; a < nen; ++a) shapeN_[q * nen + a] = N[a];
  }
  // HRZ lumping: diagonal of the consistent mass (degree-4 rule, exact for P2 products), scaled
  // per cell to the cell's volume. Positive for P2, where row sums give zero corner masses.
  const QuadraturePoint<dim> *mq;
  const int nmq = SimplexRule<dim>(4, &mq);
  nodeVolume_.assign(numNodes(), 0.0);
  using Mat = Eigen::Matrix<double, dim, dim>;
  for (int c = 0; c < nc; ++c) {
    const int *cn = &cellNodes_[(size_t)c * nen];
    auto jacobian = [&](const double *xi, double *Nq, double (*dNq)[dim], Mat &J) {
      Cell::shape(xi, Nq, dNq);
      J.setZero();
      for (int a = 0; a < nen; ++a)
        for (int i = 0; i < dim; ++i)
          for (int j = 0; j < dim; ++j) J(i, j) += X_[(size_t)cn[a] * dim + i] * dNq[a][j];
    };
    for (int q = 0; q < nqp_; ++q) {
      Mat J;
      jacobian(qp[q].xi, N, dN, J);
      const double det = J.determinant();
      const Mat Jinv = J.inverse();
      wdetJ_[(size_t)c * nqp_ + q] = qp[q].w * det;
      double *G = &gradN_[((size_t)c * nqp_ + q) * nen * dim];
      for (int a = 0; a < nen; ++a)
        for (int j = 0; j < dim; ++j) {
          double s = 0.0;
          for (int i = 0; i < dim; ++i) s += dN[a][i] * Jinv(i, j);
          G[a * dim + j] = s;
        }
    }
    double diag[nen] = {}, vol = 0.0, dsum = 0.0;
    for (int q = 0; q < nmq; ++q) {
      Mat J;
      jacobian(mq[q].xi, N, dN, J);
      const double w = mq[q].w * J.determinant();
      vol += w;
      for (int a = 0; a < nen; ++a) diag[a] += N[a] * N[a] * w;
    }
    for (int a = 0; a < nen; ++a) dsum += diag[a];
    for (int a = 0; a < nen; ++a) nodeVolume_[cn[a]] += vol * diag[a] / dsum;
  }

  if constexpr (dim == 2) lineFaceGeometry<Face>(faceQuadrature);
  else triangleFaceGeometry<Face>(faceQuadrature);
}

template <int dim>
template <class Face>
void Discretization<dim>::lineFaceGeometry(int faceQuadrature)
{
  constexpr int nfn = Face::nfn;
  const double *gx, *gw;
  surface_.nqp = GaussLegendre(faceQuadrature, &gx, &gw);
  const int nf = surface_.numFaces();
  surface_.N.assign((size_t)surface_.nqp * nfn, 0.0);
  surface_.dN.assign((size_t)surface_.nqp * nfn, 0.0);
  surface_.dS.assign((size_t)nf * surface_.nqp, 0.0);
  surface_.h.assign(nf, 0.0);
  double Nf[nfn], dNf[nfn];
  for (int q = 0; q < surface_.nqp; ++q) {
    Face::shape(gx[q], Nf, dNf);
    for (int a = 0; a < nfn; ++a) surface_.N[q * nfn + a] = Nf[a], surface_.dN[q * nfn + a] = dNf[a];
  }
  for (int f = 0; f < nf; ++f) {
    const int *fn = &surface_.faceNodes[(size_t)f * nfn];
    for (int q = 0; q < surface_.nqp; ++q) {
      Face::shape(gx[q], Nf, dNf);
      double t[dim] = {};
      for (int a = 0; a < nfn; ++a)
        for (int d = 0; d < dim; ++d) t[d] += dNf[a] * X_[(size_t)fn[a] * dim + d];
      double len = 0.0;
      for (int d = 0; d < dim; ++d) len += t[d] * t[d];
      surface_.dS[(size_t)f * surface_.nqp + q] = gw[q] * std::sqrt(len);
    }
    double h2 = 0.0;
    for (int d = 0; d < dim; ++d) {
      const double dx = X_[(size_t)fn[1] * dim + d] - X_[(size_t)fn[0] * dim + d];
      h2 += dx * dx;
    }
    surface_.h[f] = std::sqrt(h2);
  }
}

template <int dim>
template <class Face>
void Discretization<dim>::triangleFaceGeometry(int faceQuadrature)
{
  constexpr int nfn = Face::nen;  // a triangle face's nodes (Face::nfn counts its edges' nodes)
  // n Gauss points per direction on a line integrate degree 2n - 1: the triangle rule of that
  // degree does the same on a face.
  const QuadraturePoint2 *qp;
  surface_.nqp = TriangleRule(2 * faceQuadrature - 1, &qp);
  const int nf = surface_.numFaces();
  surface_.N.assign((size_t)surface_.nqp * nfn, 0.0);
  surface_.dN.assign((size_t)surface_.nqp * nfn * 2, 0.0);
  surface_.dS.assign((size_t)nf * surface_.nqp, 0.0);
  surface_.h.assign(nf, 0.0);
  double Nf[nfn], dNf[nfn][2];
  for (int q = 0; q < surface_.nqp; ++q) {
    Face::shape(qp[q].xi, Nf, dNf);
    for (int a = 0; a < nfn; ++a) {
      surface_.N[q * nfn + a] = Nf[a];
      for (int r = 0; r < 2; ++r) surface_.dN[((size_t)q * nfn + a) * 2 + r] = dNf[a][r];
    }
  }
  for (int f = 0; f < nf; ++f) {
    const int *fn = &surface_.faceNodes[(size_t)f * nfn];
    for (int q = 0; q < surface_.nqp; ++q) {
      Face::shape(qp[q].xi, Nf, dNf);
      Eigen::Vector3d t0 = Eigen::Vector3d::Zero(), t1 = Eigen::Vector3d::Zero();
      for (int a = 0; a < nfn; ++a)
        for (int d = 0; d < 3; ++d) {
          t0(d) += dNf[a][0] * X_[(size_t)fn[a] * dim + d];
          t1(d) += dNf[a][1] * X_[(size_t)fn[a] * dim + d];
        }
      surface_.dS[(size_t)f * surface_.nqp + q] = qp[q].w * t0.cross(t1).norm();
    }
    // Size of a triangle face: the mean of its three corner-to-corner edges.
    double hsum = 0.0;
    for (int e = 0; e < 3; ++e) {
      double h2 = 0.0;
      for (int d = 0; d < dim; ++d) {
        const double dx = X_[(size_t)fn[(e + 1) % 3] * dim + d] - X_[(size_t)fn[e] * dim + d];
        h2 += dx * dx;
      }
      hsum += std::sqrt(h2);
    }
    surface_.h[f] = hsum / 3.0;
  }
}

template <int dim>
PetscErrorCode Discretization<dim>::createVector(Vec *U) const
{
  PetscFunctionBeginUser;
  PetscCall(DMCreateGlobalVector(dm_, U));
  PetscCall(VecSetBlockSize(*U, dim));
  PetscCall(VecZeroEntries(*U));
  PetscFunctionReturn(0);
}

template class Discretization<2>;
template class Discretization<3>;

}  // namespace compax
