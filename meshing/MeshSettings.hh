// How particles are meshed (-mesh_*): element sizes, order and symmetry, which Discretization hands
// to the disc and sphere meshers (DiscMeshParams, SphereMeshParams) for every particle.
#pragma once

#include <petscsys.h>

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
  // The element size where contact happens, which the halo thickness is a fraction of.
  double contactSize() const { return h_pole > 0.0 ? h_pole : h_surface; }

  // Reads and checks -mesh_*. The automatic sizes depend on the particles: h_surface R/25 and
  // h_interior R/4 of the smallest radius rmin, which also bounds -mesh_pole_radius; the poles of
  // -mesh_h_pole exist only in dimension 3.
  PetscErrorCode setFromOptions(MPI_Comm comm, int dim, double rmin);

 private:
  PetscErrorCode check(MPI_Comm comm, int dim, double rmin) const;
};

}  // namespace compax
