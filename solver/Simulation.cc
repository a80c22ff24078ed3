#include "solver/Simulation.hh"

#include <petsctime.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "contact/RigidBody.hh"
#include "solver/CommandLine.hh"
#include "solver/ReachCheck.hh"
#include "solver/RunSettings.hh"
#include "solver/model/DieMeasures.hh"
#include "solver/model/Model.hh"
#include "solver/stages/StageController.hh"
#include "solver/output/Recorder.hh"
#include "solver/scene/Scene.hh"
#include "utils/Format.hh"
#include "utils/Options.hh"
#include "solver/output/CheckpointWriter.hh"
#include "utils/StopSignals.hh"

namespace compax {

namespace {

// Before meshing, on the exact circles: a particle that starts deeper in a rigid body than the halo
// (the contact law's barrier), or behind its face, is a placement error; name the particle and the
// body. (Model::setup checks the meshed surface again, at every node.)
template <int dim>
PetscErrorCode CheckInitialPlacement(MPI_Comm comm, const Scene &scene, const RunSettings &settings)
{
  PetscFunctionBeginUser;
  const double halo = settings.contact.halo * settings.mesh.contactSize();
  for (const std::string &name : scene.rigidBodies) {
    RigidBody<dim> body;
    PetscCall(body.setFromOptions(comm, name));
    std::vector<double> n(body.normal().data(), body.normal().data() + dim);
    for (size_t i = 0; i < scene.particles.size(); ++i) {
      const ParticleDesc &p = scene.particles[i];
      typename RigidBody<dim>::Vec c;
      for (int d = 0; d < dim; ++d) c(d) = p.center[d];
      const std::string centre =
        FormatReals(std::vector<double>(p.center.begin(), p.center.begin() + dim));
      double g;
      // Only particles whose centre faces the body and that reach the plane of its face: how far
      // the particle reaches towards the body, along -n (not +n: a contour is not symmetric).
      const double towards[3] = {-n[0], -n[1], dim == 3 ? -n[2] : 0.0};
      const double reach = p.reach(towards);
      if (!body.gap(c, 0.0, g) || std::abs(g) > reach) continue;
      PetscCheck(g >= 0.0, comm, PETSC_ERR_USER_INPUT,
                 "particle %d (centre %s) is behind rigid body '%s': -rigid_%s_normal %s must point "
                 "from the face towards the particles",
                 (int)i, centre.c_str(), name.c_str(), name.c_str(), FormatReals(n).c_str());
      PetscCheck(reach - g <= halo, comm, PETSC_ERR_USER_INPUT,
                 "particle %d (centre %s, radius %s) starts %s mm inside rigid body '%s', more than the "
                 "halo thickness %s mm (-contact_halo x -mesh_h_surface): move the body or the particle",
                 (int)i, centre.c_str(), FormatReals({p.radius}).c_str(),
                 FormatReals({reach - g}).c_str(), name.c_str(), FormatReals({halo}).c_str());
    }
  }
  PetscFunctionReturn(0);
}

// Per-dof initial velocity from each particle's -particles_velocity (explicit stages start there).
template <int dim>
PetscErrorCode InitialVelocity(const Model<dim> &model, const Scene &scene, Vec &V)
{
  PetscScalar *v;
  PetscFunctionBeginUser;
  PetscCall(model.createVector(&V));
  PetscCall(VecGetArray(V, &v));
  const std::vector<int> &np = model.disc().nodeParticle();
  for (size_t n = 0; n < np.size(); ++n)
    for (int i = 0; i < dim; ++i) v[n * dim + i] = scene.particles[np[n]].velocity[i];
  PetscCall(VecRestoreArray(V, &v));
  PetscFunctionReturn(0);
}

// Before meshing: the die walls must bound a finite region (DieSettings has checked the names).
template <int dim>
PetscErrorCode CheckDie(MPI_Comm comm, const Scene &scene, const DieSettings &dieSettings)
{
  PetscFunctionBeginUser;
  if (dieSettings.walls.empty()) PetscFunctionReturn(0);
  std::vector<RigidBody<dim>> bodies(scene.rigidBodies.size());
  for (size_t b = 0; b < bodies.size(); ++b) PetscCall(bodies[b].setFromOptions(comm, scene.rigidBodies[b]));
  DieMeasures<dim> die;
  PetscCall(die.setup(comm, dieSettings.walls, bodies, 0.0));
  // The relative density is the particles' volume over the die's: a particle outside it would
  // count without being compacted (and could meet -stop_relative_density on its own).
  for (size_t i = 0; i < scene.particles.size(); ++i)
    for (const auto &b : bodies) {
      if (std::find(dieSettings.walls.begin(), dieSettings.walls.end(), b.name()) == dieSettings.walls.end()) continue;
      typename RigidBody<dim>::Vec c;
      for (int d = 0; d < dim; ++d) c(d) = scene.particles[i].center[d];
      const double side = (c - b.origin(0.0)).dot(b.normal());
      PetscCheck(side > 0.0, comm, PETSC_ERR_USER_INPUT,
                 "particle %d (centre %s) is outside the die: behind die wall '%s' (-die_walls counts the "
                 "particles inside the walls)",
                 (int)i, FormatReals(std::vector<double>(c.data(), c.data() + dim)).c_str(), b.name().c_str());
    }
  PetscFunctionReturn(0);
}

// The load times left automatic (0) from the rigid-body histories.
template <int dim>
PetscErrorCode CompleteLoad(MPI_Comm comm, const Model<dim> &model, LoadSettings &ld)
{
  double tEnd = 0.0;
  PetscFunctionBeginUser;
  for (const auto &b : model.bodies()) tEnd = std::max(tEnd, b.endTime());
  if (ld.t_end <= 0.0) ld.t_end = tEnd;
  PetscCheck(ld.t_end > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-load_t_end must be positive (rigid-body histories end at t = 0)");
  // A small first step: contact starts at a point and its active set must grow, which Newton
  // handles in few iterations only when the first increment is small.
  if (ld.dt <= 0.0) ld.dt = ld.t_end / 1000;
  if (ld.dt_max <= 0.0) ld.dt_max = ld.t_end / 10;
  if (ld.dt_min <= 0.0) ld.dt_min = 1e-6 * ld.t_end;
  ld.dt = std::min(ld.dt, ld.dt_max);
  PetscFunctionReturn(0);
}

// -restart DIR: the checkpoint of the run in DIR, which must have been written with the same
// options (options_hash); the run continues in DIR.
PetscErrorCode ReadRestart(MPI_Comm comm, const std::string &hash, OutputSettings &output, StateArchive &a)
{
  char dir[PETSC_MAX_PATH_LEN] = "";
  PetscBool set = PETSC_FALSE, outputSet = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "", "Restart", "compax");
  PetscCall(PetscOptionsString("-restart",
                               "Continue the run in output directory DIR from its checkpoint.h5 (-checkpoint_every), "
                               "with the same options; its output goes on in DIR",
                               nullptr, dir, dir, sizeof(dir), &set));
  PetscOptionsEnd();
  if (!set || !dir[0]) PetscFunctionReturn(0);
  PetscCall(PetscOptionsHasName(nullptr, nullptr, "-output_dir", &outputSet));
  PetscCheck(!outputSet || output.dir == dir, comm, PETSC_ERR_USER_INPUT,
             "-restart %s continues the run in that directory: -output_dir %s names another", dir, output.dir.c_str());
  output.dir = dir;
  output.restart = true;
  const std::string path = output.dir + "/checkpoint.h5";
  PetscCall(ReadArchive(path, a));
  std::string written;
  PetscCall(a.get("run.options_hash", written));
  PetscCheck(written == hash, comm, PETSC_ERR_USER_INPUT,
             "-restart %s: its checkpoint was written with other options (options_hash %s, these %s): restart with "
             "the options of that run", dir, written.c_str(), hash.c_str());
  PetscFunctionReturn(0);
}

// The time split of summary.json (seconds).
template <int dim>
std::map<std::string, double> TimeSplit(const Model<dim> &model, const SolverStats &st, const Recorder<dim> &rec,
                                        double wall)
{
  std::map<std::string, double> split = {{"meshing", model.disc().meshingTime()},
                                         {"assembly", model.timings().assembly},
                                         {"contact", model.timings().contact - model.timings().contactSearch},
                                         {"contact_search", model.timings().contactSearch},
                                         {"linear_solve", st.solveTime},
                                         {"output", rec.outputTime()}};
  double other = wall;
  for (const auto &kv : split) other -= kv.second;
  split["other"] = other;
  return split;
}

template <int dim>
PetscErrorCode Run(MPI_Comm comm, const Scene &scene, RunSettings &settings, PetscLogDouble start,
                   const StateArchive *restart)
{
  Model<dim> model;
  StageController<dim> solver;
  Recorder<dim> recorder;
  PetscBool help = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscCall(CheckInitialPlacement<dim>(comm, scene, settings));
  PetscCall(CheckDie<dim>(comm, scene, settings.die));
  // The wall-time limit counts from start-up and covers meshing and set-up (utils/StopSignals.hh).
  SetWallTimeLimit(start, settings.load.max_wall_time);
  PetscCall(model.setup(comm, scene, settings.model()));
  PetscCheck(!WallTimeLimitPassed(), comm, PETSC_ERR_USER_INPUT, "%s during set-up: nothing was written",
             WallTimeLimitText().c_str());
  LoadSettings &ld = settings.load;
  PetscCall(CompleteLoad(comm, model, ld));
  double E = 0.0, L = 0.0;
  for (int c = 0; c < model.disc().numCells(); ++c) E = std::max(E, model.cells().material(c).youngsModulus());
  for (const auto &p : scene.particles) L = std::max(L, 2 * p.radius);
  PetscCall(solver.setFromOptions(comm));
  Vec V0;
  PetscCall(InitialVelocity(model, scene, V0));
  PetscCheck(settings.fracture.stop_fragments == 0 || model.fracture().active(), comm, PETSC_ERR_USER_INPUT,
             "-stop_fragments needs brittle particles (a material with model rankine)");
  const StopSettings stop{settings.die.stop_relative_density, settings.fracture.stop_fragments, settings.die.walls, start};
  PetscErrorCode verr = solver.setup(&model, ld, stop, E * L, V0);
  PetscCall(VecDestroy(&V0));
  PetscCall(verr);
  // Everything has now read its options: whatever is left is misspelt or unknown.
  PetscCall(CheckUnknownOptions(comm, scene.materials));
  PetscCall(PetscOptionsHasName(nullptr, nullptr, "-help", &help));
  if (help) PetscFunctionReturn(0);

  settings.output.limits = {settings.die.stop_relative_density, ld.max_steps, ld.max_wall_time};
  settings.output.startTime = start;
  PetscCall(recorder.setup(scene, settings.output, solver.measures().hasDie(), ld.t_end, &model));
  std::vector<std::string> warnings;
  PetscCall(UnreachableParticles<dim>(comm, scene, warnings));
  for (const std::string &w : warnings) {
    PetscCall(PetscPrintf(comm, "compax: warning: %s\n", w.c_str()));
    recorder.addWarning(w);
  }
  PetscCall(PetscPrintf(comm, "compax: scene %s: %d particles, %d cells, %d dofs (P%d), output %s\n",
                        scene.name.c_str(), model.disc().numParticles(), model.disc().numCells(),
                        model.disc().numDofs(), model.disc().order(), settings.output.dir.c_str()));
  if (scene.packing.random)
    PetscCall(PetscPrintf(comm, "compax: random bed (seed %llu): initial density %.6g of the region, top of the bed at %s = %.6g\n",
                          (unsigned long long)scene.packing.seed, scene.packing.initialDensity,
                          scene.dim == 2 ? "y" : "z", scene.packing.top));
  if (restart) {
    PetscCall(solver.restore(*restart));
    PetscCall(recorder.load(*restart));
    PetscCall(PetscPrintf(comm, "compax: restarting from %s/checkpoint.h5 at step %d, t = %s\n",
                          settings.output.dir.c_str(), solver.stats().steps,
                          FormatReals({model.committedTime()}).c_str()));
  }
  // From here on a stop signal ends the run cleanly after its step (utils/StopSignals.hh).
  InstallStopSignals();
  // A failed run still writes its summary and the fields of its last accepted step.
  PetscErrorCode ierr = solver.run(recorder);
  PetscLogDouble end;
  PetscCall(PetscTime(&end));
  SolverStats st = solver.stats();
  if (ierr && !st.stop.set()) st.stop = {StopReason::Kind::Error, ""};
  const double wall = end - start;
  PetscCall(recorder.finish(st, model.committed(), TimeSplit(model, st, recorder, wall), wall));
  PetscCall(ierr);
  // A guard's stop: everything is written, and the run fails with the guard's diagnosis.
  PetscCheck(st.stop.kind != StopReason::Kind::Failed, comm, PETSC_ERR_NOT_CONVERGED, "%s", st.stop.text.c_str());
  PetscCall(PetscPrintf(comm, "compax: done in %.2f s: %d steps (%d explicit, %d stage switches), %d Newton iterations\n",
                        wall, st.steps, st.explicitSteps, st.stageSwitches, st.newtonIts));
  if (st.stop.kind == StopReason::Kind::Stopped || st.stop.kind == StopReason::Kind::Interrupted)
    PetscCall(PetscPrintf(comm, "compax: %s%s\n", st.stop.str().c_str(),
                          st.stop.kind == StopReason::Kind::Interrupted ? ", every output written" : ""));
  PetscCall(ReportUnusedOptions(comm));
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode RunSimulation(MPI_Comm comm, const std::string &sceneName)
{
  PetscLogDouble start;
  const char *defaultFile = COMPAX_SOURCE_DIR "/inputs/materials.yaml";
  char file[PETSC_MAX_PATH_LEN];
  PetscFunctionBeginUser;
  PetscCall(PetscTime(&start));
  PetscCall(PetscStrncpy(file, defaultFile, sizeof(file)));
  PetscOptionsBegin(comm, "", "compax materials table", "compax");
  PetscCall(PetscOptionsString("-materials_file",
                               "YAML file of named materials (lowest precedence: scenes and the command "
                               "line override it)",
                               nullptr, defaultFile, file, sizeof(file), nullptr));
  PetscOptionsEnd();
  PetscCall(InsertDefaultsFromYAML(comm, file));
  // The problem as given, before anything reads it: -options_hash prints it and stops (study
  // scripts compare it with a finished run's summary.json before skipping that run).
  std::string hash;
  PetscBool printHash = PETSC_FALSE;
  PetscCall(EffectiveOptionsHash(hash));
  PetscOptionsBegin(comm, "", "compax options hash", "compax");
  PetscCall(PetscOptionsBool("-options_hash",
                             "Print the hash of the effective options (summary.json's options_hash) and exit",
                             nullptr, printHash, &printHash, nullptr));
  PetscOptionsEnd();
  if (printHash) {
    PetscCall(PetscPrintf(comm, "%s\n", hash.c_str()));
    PetscFunctionReturn(0);
  }
  Scene scene;
  scene.name = sceneName;
  PetscCall(scene.setFromOptions(comm));
  if (scene.dim == 2) PetscCall(CheckMaterialParameters<2>(comm, scene.materials));
  else PetscCall(CheckMaterialParameters<3>(comm, scene.materials));
  PetscCall(CheckUnusedMaterialParameters(comm, scene));
  RunSettings settings;
  PetscCall(settings.setFromOptions(comm, scene));
  settings.output.optionsHash = hash;
  StateArchive restart;
  PetscCall(ReadRestart(comm, hash, settings.output, restart));
  const StateArchive *from = settings.output.restart ? &restart : nullptr;
  if (scene.dim == 2) PetscCall(Run<2>(comm, scene, settings, start, from));
  else PetscCall(Run<3>(comm, scene, settings, start, from));
  PetscFunctionReturn(0);
}

}  // namespace compax
