// Planes of mirror symmetry that bound a reduced model (-symmetry_planes x=0,y=0): a half,
// quarter or eighth of a symmetric scene, as CalculiX and Abaqus users build them. The model keeps
// the positive side of each plane (x >= c for x=c). A disc or sphere the plane passes through the
// centre of is meshed as its part on that side (meshing/DiscMesher.hh, SphereMesher.hh: cut);
// its nodes on the plane are held normal to it (solver/model/SymmetryTerm.hh); history.csv
// reports the full model, mirrored (solver/model/SymmetryImage.hh).
#pragma once

#include <petscsys.h>

#include <string>
#include <vector>

namespace compax {

struct ParticleDesc;

struct SymmetryPlane {
  int axis = 0;        // normal e_axis
  double offset = 0.0;  // the plane x_axis = offset
  std::string text() const;  // "x = 0.5"
};

class SymmetryPlanes {
 public:
  // Reads -symmetry_planes (at most one plane per axis; z only in 3D).
  PetscErrorCode setFromOptions(MPI_Comm comm, int dim);
  const std::vector<SymmetryPlane> &planes() const { return planes_; }
  bool empty() const { return planes_.empty(); }
  // How many mirror copies of the reduced model make the full one: 2 per plane.
  int copies() const { return 1 << planes_.size(); }
  // Sets each particle's cut mask (ParticleDesc::cut) and checks that the planes bound the model:
  // a plane passes through a disc's or sphere's centre (its centre is put exactly on it), or the
  // particle lies wholly on the plane's positive side. A cut particle must not move across the
  // plane at the start (no initial velocity along its normal).
  PetscErrorCode cutParticles(MPI_Comm comm, std::vector<ParticleDesc> &particles) const;

 private:
  std::vector<SymmetryPlane> planes_;
};

}  // namespace compax
