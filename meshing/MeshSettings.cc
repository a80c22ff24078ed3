#include "meshing/MeshSettings.hh"

#include <algorithm>
#include <cmath>
#include <cstdio>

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
  PetscCall(OptionsInt(PetscOptionsObject, "-order", "Element order: 1 (linear) or 2 (quadratic)", nullptr, ord,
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
  PetscCall(PetscOptionsReal("-max_cells",
                             "Largest number of cells the particles' meshes may have, estimated before meshing "
                             "(a guard against sizes that would exhaust the memory)",
                             nullptr, max_cells, &max_cells, nullptr));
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
  PetscCheck(pole_radius == 0.0 || dim == 3, comm, PETSC_ERR_USER_INPUT,
             "-mesh_pole_radius bounds the refined poles of spheres: it needs -dimension 3");
  PetscCheck(h_pole == 0.0 || (h_pole > 0.0 && h_pole <= h_surface), comm, PETSC_ERR_USER_INPUT,
             "-mesh_h_pole = %s must be positive and at most -mesh_h_surface = %s", FormatReal(h_pole).c_str(),
             FormatReal(h_surface).c_str());
  PetscCheck(h_pole == 0.0 || (pole_radius > 0.0 && 2.0 * pole_radius <= rmin), comm, PETSC_ERR_USER_INPUT,
             "-mesh_pole_radius = %s must be positive and at most half the smallest radius (%s) with -mesh_h_pole",
             FormatReal(pole_radius).c_str(), FormatReal(0.5 * rmin).c_str());
  PetscCall(CheckNonNegative(comm, "-mesh_grading_distance", grading_distance, " (0: R/2)"));
  PetscCall(CheckPositive(comm, "-mesh_max_cells", max_cells));
  PetscFunctionReturn(0);
}

double MeshSettings::estimateCells(int dim, const std::vector<double> &radii) const
{
  // The poles of -mesh_h_pole are small patches: the surface at h_surface dominates.
  const double hs = h_surface, hi = h_interior;
  double cells = 0.0;
  for (double R : radii) {
    const double g = std::min(grading_distance > 0.0 ? grading_distance : 0.5 * R, R);
    if (dim == 2) cells += 2.3 * (M_PI * R * R / (hi * hi) + 2 * M_PI * R * g / (hs * hi));
    else cells += 6.0 * (4.0 / 3.0 * M_PI * R * R * R / (hi * hi * hi) + 4 * M_PI * R * R * g * (hi + hs) / (2 * hs * hs * hi * hi));
  }
  return cells;
}

PetscErrorCode MeshSettings::checkCells(MPI_Comm comm, int dim, const std::vector<double> &radii) const
{
  PetscFunctionBeginUser;
  const double n = estimateCells(dim, radii);
  char estimate[32];
  std::snprintf(estimate, sizeof(estimate), "%.2g", n);
  PetscCheck(n <= max_cells, comm, PETSC_ERR_USER_INPUT,
             "-mesh_h_surface %s and -mesh_h_interior %s would make about %s cells (%d particles), more than "
             "-mesh_max_cells %s: use larger sizes, or raise -mesh_max_cells if the memory allows",
             FormatReal(h_surface).c_str(), FormatReal(h_interior).c_str(), estimate, (int)radii.size(),
             FormatReal(max_cells).c_str());
  PetscFunctionReturn(0);
}

}  // namespace compax
