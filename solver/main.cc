// compax: deformable discrete-element simulation of powder compaction. main only parses, builds
// and runs; everything else is in the library.
#include <petscsys.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "solver/CommandLine.hh"
#include "solver/Simulation.hh"
#include "utils/StopSignals.hh"

static const char help[] =
  "compax: particles as deformable finite-element bodies, compacted by rigid punches.\n"
  "Usage: compax -options_file_yaml scene.yaml [-option value ...]\n";

int main(int argc, char **argv)
{
  std::string msg, scene = "compax";
  if (!compax::PrevalidateArgs(argc, argv, msg)) {
    std::fprintf(stderr, "compax: error: %s\n", msg.c_str());
    return 1;
  }
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "-options_file_yaml") == 0) {
      scene = argv[i + 1];
      scene = scene.substr(scene.find_last_of('/') + 1);
      scene = scene.substr(0, scene.rfind(".yaml"));
    }
  if (PetscInitialize(&argc, &argv, nullptr, help)) return 1;
  PetscErrorCode ierr = compax::PushCompaxErrorHandler();
  if (!ierr) ierr = compax::RunSimulation(PETSC_COMM_WORLD, scene);
  PetscFinalize();
  if (ierr) return 1;
  // Interrupted (and everything written): the exit status a shell gives a process the signal
  // killed, so batch systems and scripts see the interruption.
  return compax::StopSignal() ? 128 + compax::StopSignal() : 0;
}
