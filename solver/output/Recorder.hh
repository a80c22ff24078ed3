// Everything a run writes: one history.csv row and a progress line per accepted step, fields
// (XDMF/HDF5) every N steps and at the end, summary.json at the end (or at a stop).
#pragma once

#include <petscsys.h>

#include <map>
#include <string>
#include <vector>

#include "solver/model/DieMeasures.hh"
#include "solver/model/DieSettings.hh"
#include "solver/model/Model.hh"
#include "solver/output/OutputSettings.hh"
#include "solver/output/XdmfWriter.hh"
#include "solver/stages/QuasiStaticSolver.hh"

namespace compax {

template <int dim>
class Recorder {
 public:
  // tEnd: the end of the load (the progress line's percentage).
  PetscErrorCode setup(const Scene &scene, const OutputSettings &output, const DieSettings &die, double tEnd,
                       const Model<dim> *model);
  // After an accepted step (U: its displacement).
  PetscErrorCode step(const SolverStats &st, Vec U, bool last);
  // Summary of the run; timings in seconds.
  PetscErrorCode finish(const SolverStats &st, Vec U, const std::map<std::string, double> &timeSplit,
                        double wallTime);
  double outputTime() const { return outputTime_; }
  // Column names of history.csv in order (documented in the README).
  const std::vector<std::string> &columns() const { return columns_; }
  // Die quantities of the last recorded step; null when the scene defines no die (-die_walls).
  const typename DieMeasures<dim>::Values *die() const { return hasDie_ ? &dieValues_ : nullptr; }
  // energy_error of the last recorded step (history.csv).
  double energyError() const { return energyError_; }

 private:
  PetscErrorCode writeFields(Vec U);
  PetscErrorCode flushHistory(double now);  // writes history.csv if rows were added since

  const Scene *scene_ = nullptr;
  const Model<dim> *model_ = nullptr;
  OutputSettings output_;
  double tEnd_ = 0.0;
  std::string dir_;
  std::vector<std::string> columns_;
  std::string csv_;
  XdmfWriter xdmf_;
  DieMeasures<dim> die_;
  typename DieMeasures<dim>::Values dieValues_;
  bool hasDie_ = false;
  bool fieldsOpen_ = false, fieldsWrittenLast_ = false, hasParticleContact_ = false;
  bool hasFracture_ = false;  // brittle particles: fracture columns, fields and summary
  int stepsSinceFields_ = 0;
  double outputTime_ = 0.0, start_ = 0.0, lastHistoryWrite_ = 0.0, energyError_ = 0.0;
  bool historyPending_ = false;
};

}  // namespace compax
