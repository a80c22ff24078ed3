// The program's side of the options database: the command line and scene files checked before
// PETSc reads them, the materials table as lowest-precedence defaults, one-line error messages, and
// the options nobody read.
#pragma once

#include <petscsys.h>

#include <string>
#include <vector>

namespace compax {

struct Scene;

// Before PetscInitialize: every -options_file_yaml file on the command line must exist and be a
// YAML mapping PETSc can read. On failure returns false with a one-line reason in msg.
bool PrevalidateArgs(int argc, char **argv, std::string &msg);

// Replace PETSc's multi-line traceback with one line "compax: error: <message>" (the full trace is
// still available with -compax_traceback).
PetscErrorCode PushCompaxErrorHandler();

// Lowest-precedence defaults: insert every option of a YAML file that is not already set (used for
// inputs/materials.yaml, so scenes and the command line override the shipped material table).
PetscErrorCode InsertDefaultsFromYAML(MPI_Comm comm, const std::string &file);

// After the run is fully set up: an option nobody asked for is a typo or a wrong name, so it is an
// error. Options PETSc only reads later (viewers, factorization packages) are deferred to
// ReportUnusedOptions at the end of the run.
PetscErrorCode CheckUnknownOptions(MPI_Comm comm, const std::vector<std::string> &materialNames);
// A parameter given to a material whose model has no such parameter (-mat_steel_yield_stress on
// an elastic steel) would be read and ignored: refused, with the model's parameters. Values the
// materials table supplied are exempt: a scene may give a table material another model.
template <int dim>
PetscErrorCode CheckMaterialParameters(MPI_Comm comm, const std::vector<std::string> &materialNames);
// A parameter the scene or command line sets on a materials-table material that no particle is
// made of (-mat_glass_fracture_energy where the brittle particles are 'brazilian_brittle') would
// be read and ignored: refused. A material the scene defines itself (its model given) may stay
// unused, as a palette the command line picks from.
PetscErrorCode CheckUnusedMaterialParameters(MPI_Comm comm, const Scene &scene);
PetscErrorCode ReportUnusedOptions(MPI_Comm comm);

}  // namespace compax
