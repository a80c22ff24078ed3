#include "meshing/MeshSettings.hh"

#include <algorithm>
#include <cmath>

#include "utils/Format.hh"
#include "utils/Options.hh"

namespace compax {

PetscErrorCode MeshSettings::setFromOptions(MPI_Comm comm, int dim, double rmin)
{
  PetscInt ord = order;
  PetscBool sym = symmetric ? PETSC_TRUE : PETSC_FALSE;
  PetscBool diag = diagonal_symmetry ? PETSC_TRUE : PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "mesh_", "Particle meshes", "meshing");
  PetscCall(PetscOptionsReal("-h_surface", "Element size on particle surfaces (mm; 0: R/25)", nullptr,
                             h_surface, &h_surface, nullptr));
  PetscCall(PetscOptionsReal("-h_interior", "Element size inside particles (mm; 0: R/4)", nullptr,
                             h_interior, &h_interior, nullptr));
  PetscCall(PetscOptionsReal("-grading_distance",
                             "Depth over which the size grows from surface to interior (mm; 0: R/2)",
                             nullptr, grading_distance, &grading_distance, nullptr));
  PetscCall(PetscOptionsInt("-order", "Element order: 1 (linear) or 2 (quadratic)", nullptr, ord,
                            &ord, nullptr));
  PetscCall(PetscOptionsBool("-symmetric", "Mirror-symmetric particle meshes (quarter mirrored)",
                             nullptr, sym, &sym, nullptr));
  PetscCall(PetscOptionsBool("-diagonal_symmetry",
                             "Also mirror each disc mesh about the diagonal x = y (8-fold symmetric "
                             "meshes, for square packings under equal x and y loading)",
                             nullptr, diag, &diag, nullptr));
  PetscCall(PetscOptionsReal("-h_pole",
                             "3D: element size at the spheres' poles (0,0,+-R), where contacts along z "
                             "form (mm; 0: h_surface); the halo is a fraction of it",
                             nullptr, h_pole, &h_pole, nullptr));
  PetscCall(PetscOptionsReal("-pole_radius",
                             "3D: distance from a pole within which -mesh_h_pole holds; the size grows "
                             "to h_surface over as much again (mm)",
                             nullptr, pole_radius, &pole_radius, nullptr));
  PetscOptionsEnd();
  order = (int)ord;
  symmetric = sym;
  diagonal_symmetry = diag;
  if (h_surface == 0.0) h_surface = rmin / 25;
  if (h_interior == 0.0) h_interior = std::max(rmin / 4, h_surface);
  PetscCall(check(comm, dim, rmin));
  PetscFunctionReturn(0);
}

PetscErrorCode MeshSettings::check(MPI_Comm comm, int dim, double rmin) const
{
  PetscFunctionBeginUser;
  PetscCheck(order == 1 || order == 2, comm, PETSC_ERR_USER_INPUT, "-mesh_order = %d must be 1 or 2", order);
  // The diagonal mirror acts on the quarter mesh that -mesh_symmetric builds.
  PetscCheck(symmetric || !diagonal_symmetry, comm, PETSC_ERR_USER_INPUT,
             "-mesh_diagonal_symmetry needs -mesh_symmetric true");
  PetscCheck(h_surface > 0.0 && h_interior >= h_surface && std::isfinite(h_interior), comm, PETSC_ERR_USER_INPUT,
             "-mesh_h_surface = %s and -mesh_h_interior = %s: need 0 < h_surface <= h_interior, finite",
             FormatReal(h_surface).c_str(), FormatReal(h_interior).c_str());
  PetscCheck(h_pole == 0.0 || dim == 3, comm, PETSC_ERR_USER_INPUT,
             "-mesh_h_pole refines the poles of spheres: it needs -dimension 3");
  PetscCheck(h_pole == 0.0 || (h_pole > 0.0 && h_pole <= h_surface), comm, PETSC_ERR_USER_INPUT,
             "-mesh_h_pole = %s must be positive and at most -mesh_h_surface = %s", FormatReal(h_pole).c_str(),
             FormatReal(h_surface).c_str());
  PetscCheck(h_pole == 0.0 || (pole_radius > 0.0 && 2.0 * pole_radius <= rmin), comm, PETSC_ERR_USER_INPUT,
             "-mesh_pole_radius = %s must be positive and at most half the smallest radius (%s) with -mesh_h_pole",
             FormatReal(pole_radius).c_str(), FormatReal(0.5 * rmin).c_str());
  PetscCall(CheckNonNegative(comm, "-mesh_grading_distance", grading_distance, " (0: R/2)"));
  PetscFunctionReturn(0);
}

}  // namespace compax
