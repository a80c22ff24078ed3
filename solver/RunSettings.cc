#include "solver/RunSettings.hh"

namespace compax {

PetscErrorCode RunSettings::setFromOptions(MPI_Comm comm, const Scene &scene)
{
  PetscFunctionBeginUser;
  PetscCall(mesh.setFromOptions(comm, scene.dim, scene.smallestRadius()));
  std::vector<double> radii;
  for (const ParticleDesc &p : scene.particles) radii.push_back(p.radius);
  PetscCall(mesh.checkCells(comm, scene.dim, radii));
  PetscCall(contact.setFromOptions(comm, scene.materials));
  PetscCall(load.setFromOptions(comm));
  PetscCall(output.setFromOptions(comm, scene.name));
  PetscCall(die.setFromOptions(comm, scene.rigidBodies));
  PetscCall(fracture.setFromOptions(comm));
  PetscFunctionReturn(0);
}

ModelSettings RunSettings::model() const
{
  ModelSettings m;
  m.mesh = mesh;
  m.contact = contact;
  m.fracture = fracture;
  m.kinematics = load.kinematics;
  m.regularization = load.regularization;
  m.stabilization = load.stabilization;
  m.t_end = load.t_end;
  return m;
}

}  // namespace compax
