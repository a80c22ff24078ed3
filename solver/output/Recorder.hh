// Everything a run writes: one history.csv row and a progress line per recorded state, fields
// (XDMF/HDF5) every N rows and at the end, summary.json at the end (or at a stop). It only writes:
// what it reports (the energy balance, the die quantities) is computed below it
// (solver/model/StateMeasures.hh) and handed to it by the stage controller.
#pragma once

#include <petscsys.h>

#include <map>
#include <string>
#include <vector>

#include "solver/model/Model.hh"
#include "solver/output/FieldFrames.hh"
#include "solver/output/OutputSettings.hh"
#include "solver/output/XdmfWriter.hh"
#include "solver/stages/StepObserver.hh"

namespace compax {

template <int dim>
class Recorder : public StepObserver<dim> {
 public:
  // hasDie: the scene has a die (-die_walls): its columns are written. tEnd: the end of the load
  // (the progress line's percentage).
  PetscErrorCode setup(const Scene &scene, const OutputSettings &output, bool hasDie, double tEnd,
                       const Model<dim> *model);
  // A recorded state: the model's committed one.
  PetscErrorCode record(const SolverStats &st, const typename StateMeasures<dim>::Values &v, bool last) override;
  // Adds the rows and frames written so far to the archive and writes it as <dir>/checkpoint.h5;
  // load: continues them (history.csv rewritten with the checkpoint's rows, later frames removed).
  PetscErrorCode checkpoint(StateArchive &a) override;
  PetscErrorCode load(const StateArchive &a) override;
  // Summary of the run; timings in seconds.
  PetscErrorCode finish(const SolverStats &st, Vec U, const std::map<std::string, double> &timeSplit,
                        double wallTime);
  double outputTime() const { return outputTime_; }
  // Warnings about the scene (ReachCheck.hh), kept in summary.json's "warnings".
  void addWarning(const std::string &w) { warnings_.push_back(w); }
  // Column names of history.csv in order (documented in the README).
  const std::vector<std::string> &columns() const { return columns_; }

 private:
  PetscErrorCode writeFields(Vec U);
  PetscErrorCode openFields(int keepFrames, const std::string &frames);  // keepFrames < 0: a new series
  PetscErrorCode flushHistory(double now);  // writes history.csv if rows were added since

  const Scene *scene_ = nullptr;
  std::vector<std::string> warnings_;
  const Model<dim> *model_ = nullptr;
  OutputSettings output_;
  double tEnd_ = 0.0;
  std::string dir_;
  std::vector<std::string> columns_;
  std::string csv_;
  XdmfWriter xdmf_;
  bool hasDie_ = false;
  bool fieldsOpen_ = false, fieldsWrittenLast_ = false, hasParticleContact_ = false;
  bool hasFracture_ = false;  // brittle particles: fracture columns, fields and summary
  FieldFrames frames_;
  double outputTime_ = 0.0, start_ = 0.0, lastHistoryWrite_ = 0.0;
  double lastDensity_ = 0.0;   // relative density of the last row (the progress line)
  double firstDensity_ = 0.0;  // and of the first
  int rows_ = 0, quasiStaticRows_ = 0;  // history rows written, and those of quasi-static states
  bool historyPending_ = false;
};

}  // namespace compax
