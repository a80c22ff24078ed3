// Where and how often a run writes its results (-output_*; Recorder).
#pragma once

#include <petscsys.h>

#include <string>

#include "solver/output/ProgressEta.hh"

namespace compax {

struct OutputSettings {
  std::string dir;
  // Field frames: every fields_every recorded steps (history rows) when given (> 0), else at most
  // fields_frames evenly spaced in load time (FieldFrames.hh); and always the last.
  int fields_every = 0;
  int fields_frames = 100;
  bool particle_forces = false;  // history.csv: each rigid body's force and contact area per particle
  std::string optionsHash;       // EffectiveOptionsHash at the start, for summary.json
  ProgressLimits limits;         // the stop rules, for the progress line's ETA (set by the program)
  double startTime = 0.0;        // PetscTime at start-up (the wall-time limit's clock)
  bool restart = false;          // -restart: the directory holds the run being continued

  // Reads and checks -output_*; the directory defaults to out/<sceneName>.
  PetscErrorCode setFromOptions(MPI_Comm comm, const std::string &sceneName);
};

}  // namespace compax
