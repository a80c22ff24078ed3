// Small text outputs (history.csv, summary.json) are rewritten whole under a temporary name and
// renamed into place: a reader never sees a half-written file, and a failing run never destroys
// what an earlier step or run wrote.
#pragma once

#include <petscsys.h>

#include <string>

namespace compax {

PetscErrorCode WriteFileAtomically(const std::string &path, const std::string &content);
// mkdir -p
PetscErrorCode MakeDirectories(const std::string &dir);
// Removes what an earlier run wrote in dir (history.csv, summary.json, packing.csv, fields.xdmf,
// fields.h5, checkpoint.h5, their temporaries, the data directory fields.d, and the plots of python/plot_history.py and plot_fields.py's
// default), so that nothing stale sits beside the new run's files: a study script that finds
// summary.json knows it is this run's. Called after every input is checked, before the first step.
PetscErrorCode RemoveEarlierRun(const std::string &dir);

}  // namespace compax
