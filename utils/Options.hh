// Array options, whose length is not known in advance, read with PETSc's public API and listed by
// -help as PETSc lists scalar options.
#pragma once

#include <petscsys.h>

#include <string>
#include <vector>

namespace compax {

// Reads -<prefix><opt> (opt starts with '-'; prefix may be null) into v, which holds the default
// on entry and keeps it when the option is not set. Call it inside the PetscOptionsBegin/End block
// of the same prefix, so that -help lists it in that block, as
// "-<prefix><name> <current : default>: text (man)", once however often the block runs. Every
// number must be finite.
PetscErrorCode OptionsRealArray(MPI_Comm comm, const char *prefix, const char *opt, const char *text,
                                const char *man, std::vector<double> &v, PetscBool *set);

// The same for a comma-separated list of names; empty names are dropped.
PetscErrorCode OptionsStringList(MPI_Comm comm, const char *prefix, const char *opt, const char *text,
                                 const char *man, std::vector<std::string> &v, PetscBool *set);

// PetscOptionsInt (call it as OptionsInt(PetscOptionsObject, ...) inside a PetscOptionsBegin/End
// block), after checking the option's text: PETSc 3.18 converts an integer with atoi, so a value
// beyond the int range came back wrapped ("-load_max_steps 99999999999999999999" ran as -1). The
// one error line: "-<prefix><name> = <text> is out of range: an integer from -2147483648 to
// 2147483647".
PetscErrorCode OptionsInt(PetscOptionItems *PetscOptionsObject, const char *opt, const char *text, const char *man,
                          PetscInt current, PetscInt *value, PetscBool *set);

// The one error line of a real option that must be finite and positive (CheckPositive) or not
// negative (CheckNonNegative): "<opt> = <v> must be positive and finite<note>", note a hint such as
// " (0: automatic)". opt is the option's full name ("-contact_penalty").
PetscErrorCode CheckPositive(MPI_Comm comm, const char *opt, double v, const char *note = "");
PetscErrorCode CheckNonNegative(MPI_Comm comm, const char *opt, double v, const char *note = "");

// A hash of the options database as the run starts (scene, materials table and command line,
// whatever their order): FNV-1a 64 of the name=value pairs sorted by name, without the options
// that only say where output goes or what is printed (-output_dir, -options_file_yaml whose
// contents are in the database, -log_view, -help, -options_hash), as 16 hex digits. Two runs with
// the same hash solve the same problem; summary.json records it and -options_hash prints it.
PetscErrorCode EffectiveOptionsHash(std::string &hash);

}  // namespace compax
