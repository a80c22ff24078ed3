// How particles are meshed (-mesh_*): element sizes, order and symmetry, which Discretization hands
// to the disc and sphere meshers (DiscMeshParams, SphereMeshParams) for every particle.
#pragma once

#include <petscsys.h>

#include <vector>

namespace compax {

struct MeshSettings {
  double h_surface = 0.0;   // mm, element size on particle surfaces
  double h_interior = 0.0;  // mm, element size inside
  double grading_distance = 0.0;
  int order = 2;
  bool symmetric = true;
  bool diagonal_symmetry = false;  // also mirror about x = y (needs symmetric; DiscMeshParams)
  // 3D: element size at the spheres' poles (0, 0, ±R) within pole_radius of them (0: none;
  // SphereMeshParams).
  double h_pole = 0.0, pole_radius = 0.0;
  // Refuse a scene whose cells are estimated above this before meshing (-mesh_max_cells).
  double max_cells = 4e6;
  // The element size where contact happens, which the halo thickness is a fraction of.
  double contactSize() const { return h_pole > 0.0 ? h_pole : h_surface; }

  // Reads and checks -mesh_*. The automatic sizes depend on the particles: h_surface R/25 and
  // h_interior R/4 of the smallest radius rmin, which also bounds -mesh_pole_radius; the poles of
  // -mesh_h_pole exist only in dimension 3.
  PetscErrorCode setFromOptions(MPI_Comm comm, int dim, double rmin);

  // The cells gmsh would make for particles of these circumscribing radii, estimated before
  // meshing: per particle c (V/h_i^d + ∫ S dx / h(x)^d over the band of depth g where the size
  // grows linearly from h_surface to h_interior), the band integral S g / (h_s h_i) in 2D and
  // S g (h_i + h_s) / (2 h_s² h_i²) in 3D; V and S the circumscribing disc's or sphere's, c the
  // cells per unit area or volume at unit size (2.3 triangles, 6 tetrahedra).
  double estimateCells(int dim, const std::vector<double> &radii) const;
  // Refuses the scene when estimateCells exceeds max_cells, before gmsh could exhaust the memory.
  PetscErrorCode checkCells(MPI_Comm comm, int dim, const std::vector<double> &radii) const;

 private:
  PetscErrorCode check(MPI_Comm comm, int dim, double rmin) const;
};

}  // namespace compax
