#include "solver/output/Recorder.hh"

#include <utility>

#include <petsctime.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "solver/output/AtomicFileWriter.hh"
#include "solver/output/CheckpointWriter.hh"
#include "solver/output/PackingWriter.hh"
#include "utils/StopSignals.hh"

namespace compax {

namespace {
double VonMises(const double *s)
{
  const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
  return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}
std::string Num(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}
// "newton  4" in implicit stages, "explicit E_kin 1.2e-05" in explicit ones.
std::string StageText(const SolverStats &st)
{
  char b[64];
  if (st.stage == Stage::Explicit) std::snprintf(b, sizeof(b), "explicit E_kin %.3g", st.kineticEnergy);
  else if (st.stage == Stage::Dynamic)
    std::snprintf(b, sizeof(b), "dynamic newton %2d E_kin %.3g", st.lastNewtonIts, st.kineticEnergy);
  else std::snprintf(b, sizeof(b), "newton %2d", st.lastNewtonIts);
  return b;
}

}  // namespace

template <int dim>
PetscErrorCode Recorder<dim>::setup(const Scene &scene, const OutputSettings &output, bool hasDie, double tEnd,
                                    const Model<dim> *model)
{
  PetscFunctionBeginUser;
  scene_ = &scene;
  model_ = model;
  output_ = output;
  tEnd_ = tEnd;
  dir_ = output.dir;
  PetscCall(MakeDirectories(dir_));
  // A restart continues the directory's run (load), a new run clears it.
  if (!output.restart) PetscCall(RemoveEarlierRun(dir_));
  PetscCall(WritePacking(dir_, scene));
  columns_ = {"step", "time", "newton_its"};
  // Per body: displacement and force components, and the contact width (2D, per unit thickness)
  // or area (3D).
  const char *xyz[] = {"x", "y", "z"};
  for (const auto &b : model->bodies()) {
    for (int d = 0; d < dim; ++d) columns_.push_back(b.name() + "_u" + xyz[d]);
    for (int d = 0; d < dim; ++d) columns_.push_back(b.name() + "_f" + xyz[d]);
    columns_.push_back(b.name() + (dim == 2 ? "_contact_width" : "_contact_area"));
  }
  columns_.push_back("max_penetration_ratio");
  for (const char *s : {"load_dt", "linear_its", "wall_time", "E_strain", "E_contact", "W_ext",
                        "D_plastic", "yielded_points", "E_kin", "D_contact", "D_damping", "energy_error",
                        "force_imbalance", "quasi_static", "kinetic_ratio"})
    columns_.push_back(s);
  for (int d = 0; d < dim; ++d) columns_.push_back(std::string("momentum_") + xyz[d]);
  columns_.push_back("stage");
  if (output.particle_forces)
    for (const auto &b : model->bodies())
      for (int k = 0; k < model->contact().numParticles(); ++k) {
        const std::string pre = b.name() + "_p" + std::to_string(k);
        for (int d = 0; d < dim; ++d) columns_.push_back(pre + "_f" + xyz[d]);
        columns_.push_back(pre + (dim == 2 ? "_contact_width" : "_contact_area"));
      }
  for (const auto &b : model->bodies()) {
    columns_.push_back(b.name() + "_penetration");
    columns_.push_back(b.name() + "_peak_pressure");
  }
  // Particle-particle contact, where particles can meet.
  hasParticleContact_ = model->particleContact().active();
  // In contact with other particles: a length in 2D, an area in 3D (ParticleContact::contactWidth).
  if (hasParticleContact_) columns_.push_back(dim == 2 ? "particle_contact_width" : "particle_contact_area");
  // Brittle particles: energy dissipated by fracture, pieces of brittle particles, broken particles.
  hasFracture_ = model->fracture().active();
  if (hasFracture_)
    for (const char *c : {"D_fracture", "n_fragments", "n_broken_particles", "failed_links"}) columns_.push_back(c);
  hasDie_ = hasDie;
  if (hasDie_)
    for (const std::string &c : DieMeasures<dim>::columns()) columns_.push_back(c);
  csv_.clear();
  for (size_t i = 0; i < columns_.size(); ++i) csv_ += (i ? "," : "") + columns_[i];
  csv_ += "\n";
  frames_ = FieldFrames(output.fields_every, output.fields_frames, tEnd);
  PetscCall(PetscTime(&start_));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Recorder<dim>::record(const SolverStats &st, const typename StateMeasures<dim>::Values &v, bool last)
{
  PetscLogDouble t0, t1;
  PetscFunctionBeginUser;
  PetscCall(PetscTime(&t0));
  const Model<dim> &m = *model_;
  Vec U = m.committed();
  const double t = m.committedTime();
  std::vector<double> x;
  PetscCall(m.currentCoordinates(U, x));
  std::vector<double> width, nodal(m.disc().numNodes(), 0.0), peak, particleWidth;
  m.contact().widths(x.data(), t, width, output_.particle_forces ? &particleWidth : nullptr);
  m.contact().nodalPressure(x.data(), t, nodal, &peak);
  const auto &cr = m.contactResult();
  int yielded = 0;
  for (unsigned char y : m.cells().points().yielded) yielded += y;
  std::vector<std::string> row = {std::to_string(st.steps), Num(t), std::to_string(st.lastNewtonIts)};
  // A reduced model reports the full one (SymmetryImage.hh; the identity without planes).
  const SymmetryImage<dim> &im = m.image();
  for (size_t b = 0; b < m.bodies().size(); ++b) {
    const auto u = m.bodies()[b].displacement(t);
    const auto f = im.bodyForce(b, m.bodyForce()[b]);
    for (int d = 0; d < dim; ++d) row.push_back(Num(u(d)));
    for (int d = 0; d < dim; ++d) row.push_back(Num(f(d)));
    row.push_back(Num(im.bodyMeasure(b, width[b])));
  }
  row.push_back(Num(m.maxPenetrationRatio()));
  row.push_back(Num(st.lastDt));
  row.push_back(std::to_string(st.lastLinearIts));
  row.push_back(Num(t0 - start_));
  for (double e : {m.energy().strainEnergy(), m.energy().contactEnergy(), m.energy().externalWork(),
                   m.plasticDissipation()})
    row.push_back(Num(im.extensive(e)));
  row.push_back(std::to_string(im.copies() * yielded));
  for (double e : {v.energy.kinetic, v.energy.contactDissipation, v.energy.damping}) row.push_back(Num(im.extensive(e)));
  row.push_back(Num(v.energy.error));
  row.push_back(Num(v.forceImbalance));
  row.push_back(v.quasiStatic ? "1" : "0");
  row.push_back(Num(v.kineticRatio));
  rows_++;
  quasiStaticRows_ += v.quasiStatic;
  typename SymmetryImage<dim>::Vec momentum = SymmetryImage<dim>::Vec::Zero();
  for (int d = 0; d < dim && st.stage == Stage::Explicit; ++d) momentum(d) = st.momentum[d];
  momentum = im.momentum(momentum);
  for (int d = 0; d < dim; ++d) row.push_back(Num(momentum(d)));
  row.push_back(StageName(st.stage));  // the one text column
  for (size_t i = 0; i < particleWidth.size(); ++i) {
    for (int d = 0; d < dim; ++d) row.push_back(Num(m.particleForce()[i](d)));
    row.push_back(Num(particleWidth[i]));
  }
  for (size_t b = 0; b < m.bodies().size(); ++b) {
    row.push_back(Num(cr.bodyPenetration[b]));
    row.push_back(Num(peak[b]));
  }
  if (hasParticleContact_)
    row.push_back(Num(im.extensive(m.particleContact().contactWidth(x.data()))));
  // No plane cuts a brittle particle (ModelBuilder::Symmetry): each piece has its copies.
  if (hasFracture_) {
    row.push_back(Num(im.extensive(m.fractureDissipation())));
    row.push_back(std::to_string(im.copies() * m.fracture().numFragments()));
    row.push_back(std::to_string(im.copies() * m.fracture().brokenParticles()));
    row.push_back(std::to_string(im.copies() * m.fracture().numFailed()));
  }
  if (hasDie_) {
    const auto &d = v.die;
    for (double x : {d.relativeDensity, d.sigma[0], d.sigma[1], d.sigma[2], d.p, d.q, d.qPaper}) row.push_back(Num(x));
    lastDensity_ = d.relativeDensity;
  }
  for (size_t i = 0; i < row.size(); ++i) csv_ += (i ? "," : "") + row[i];
  csv_ += "\n";
  // The whole file is rewritten (temporary + rename: a crash never leaves a torn file), so writing
  // it at every row costs the square of the row count: 7.7k rows of an explicit run wrote 15 GB.
  // It is written at most once a second of wall time, at the last step and at the end (finish), so
  // a crash loses at most that second of rows and never what was written.
  historyPending_ = true;
  if (last || t0 - lastHistoryWrite_ >= 1.0) PetscCall(flushHistory(t0));

  fieldsWrittenLast_ = frames_.due(t, last);
  if (fieldsWrittenLast_) PetscCall(writeFields(U));
  PetscCall(PetscTime(&t1));
  outputTime_ += t1 - t0;
  const double frac = t / tEnd_, elapsed = t1 - start_;
  if (rows_ == 1) firstDensity_ = lastDensity_;
  const ProgressState progress{elapsed, t1 - output_.startTime, frac, firstDensity_, lastDensity_,
                               st.steps - st.explicitSteps};
  const Eta eta = EstimateEta(progress, output_.limits);
  char density[48] = "";
  if (hasDie_) std::snprintf(density, sizeof(density), "  density %.4f", lastDensity_);
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "step %4d  t %.5g (%5.1f%%)  dt %.3g  %s  elapsed %.1fs  ETA %.1fs (%s)%s\n",
                        st.steps, t, 100.0 * frac, st.lastDt, StageText(st).c_str(), elapsed, eta.seconds,
                        eta.rule.c_str(), density));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Recorder<dim>::flushHistory(double now)
{
  PetscFunctionBeginUser;
  if (!historyPending_) PetscFunctionReturn(0);
  PetscCall(WriteFileAtomically(dir_ + "/history.csv", csv_));
  historyPending_ = false;
  lastHistoryWrite_ = now;
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Recorder<dim>::openFields(int keepFrames, const std::string &frames)
{
  const Discretization<dim> &d = model_->disc();
  const int nc = d.numCells(), nen = d.nodesPerCell();
  PetscFunctionBeginUser;
  std::vector<std::int64_t> conn(d.cellNodes().begin(), d.cellNodes().end());
  // XDMF (and VTK, meshio) order a 10-node tetrahedron's last two edge nodes (1,3), (2,3); gmsh
  // and compax order them (2,3), (1,3).
  if (dim == 3 && nen == 10)
    for (int c = 0; c < nc; ++c) std::swap(conn[(size_t)c * 10 + 8], conn[(size_t)c * 10 + 9]);
  if (keepFrames < 0) PetscCall(xdmf_.open(dir_, dim, d.X(), d.xdmfTopology(), nen, conn));
  else PetscCall(xdmf_.resume(dir_, dim, d.X(), d.xdmfTopology(), nen, conn, keepFrames, frames));
  fieldsOpen_ = true;
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Recorder<dim>::checkpoint(StateArchive &a)
{
  PetscFunctionBeginUser;
  a.put("run.options_hash", output_.optionsHash);
  a.put("recorder.csv", csv_);
  a.put("recorder.ints", std::vector<int>{rows_, quasiStaticRows_, fieldsOpen_, fieldsWrittenLast_,
                                          fieldsOpen_ ? xdmf_.numSteps() : 0});
  a.put("recorder.densities", std::vector<double>{firstDensity_, lastDensity_});
  a.put("recorder.frames", frames_);
  a.put("recorder.xdmf", fieldsOpen_ ? xdmf_.steps() : std::string());
  PetscCall(WriteArchive(a, dir_ + "/checkpoint.h5"));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Recorder<dim>::load(const StateArchive &a)
{
  std::vector<int> ints;
  std::vector<double> densities;
  std::string frames;
  PetscFunctionBeginUser;
  PetscCall(a.get("recorder.csv", csv_));
  PetscCall(a.get("recorder.ints", ints, 5));
  rows_ = ints[0], quasiStaticRows_ = ints[1], fieldsWrittenLast_ = ints[3];
  PetscCall(a.get("recorder.densities", densities, 2));
  firstDensity_ = densities[0], lastDensity_ = densities[1];
  PetscCall(a.get("recorder.frames", frames_));
  PetscCall(a.get("recorder.xdmf", frames));
  if (ints[2]) PetscCall(openFields(ints[4], frames));
  // The rows after the checkpoint, which the interrupted run may have written, go.
  historyPending_ = true;
  PetscCall(flushHistory(start_));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Recorder<dim>::writeFields(Vec U)
{
  const Model<dim> &m = *model_;
  const Discretization<dim> &d = m.disc();
  const int nn = d.numNodes(), nc = d.numCells(), nqp = d.quadraturePoints(), nen = d.nodesPerCell();
  const PointStorage &ps = m.cells().points();
  PetscFunctionBeginUser;
  if (!fieldsOpen_) PetscCall(openFields(-1, ""));
  std::vector<double> x;
  PetscCall(m.currentCoordinates(U, x));
  // Cell means of the Gauss-point values, then volume-weighted nodal averages of the cell means.
  OutputField cStress{"stress_cell", 9, std::vector<double>((size_t)nc * 9, 0.0)};
  OutputField cVm{"von_mises_cell", 1, std::vector<double>(nc, 0.0)};
  OutputField cEps{"equivalent_plastic_strain_cell", 1, std::vector<double>(nc, 0.0)};
  OutputField cPart{"particle_id", 1, std::vector<double>(nc)};
  OutputField cMat{"material_id", 1, std::vector<double>(nc)};
  std::vector<double> vol(nc, 0.0);
  const double *W = d.wdetJ().data();
  static const int map9[9] = {0, 3, 5, 3, 1, 4, 5, 4, 2};
  for (int c = 0; c < nc; ++c) {
    const Material<dim> &mat = m.cells().material(c);
    const int hs = ps.histSize[c];
    for (int q = 0; q < nqp; ++q) {
      const size_t cq = (size_t)c * nqp + q;
      const double w = W[cq];
      const double *s = &ps.stress[cq * 6];
      for (int k = 0; k < 9; ++k) cStress.data[(size_t)c * 9 + k] += w * s[map9[k]];
      cVm.data[c] += w * VonMises(s);
      if (hs) cEps.data[c] += w * mat.equivalentPlasticStrain(&ps.histOld[ps.histOffset[c] + (size_t)q * hs]);
      vol[c] += w;
    }
    for (int k = 0; k < 9; ++k) cStress.data[(size_t)c * 9 + k] /= vol[c];
    cVm.data[c] /= vol[c];
    cEps.data[c] /= vol[c];
    const int p = d.cellParticle()[c];
    cPart.data[c] = p;
    cMat.data[c] = m.materialIndex(p);
  }
  OutputField nStress{"stress", 9, std::vector<double>((size_t)nn * 9, 0.0)};
  OutputField nVm{"von_mises", 1, std::vector<double>(nn, 0.0)};
  OutputField nEps{"equivalent_plastic_strain", 1, std::vector<double>(nn, 0.0)};
  std::vector<double> nw(nn, 0.0);
  for (int c = 0; c < nc; ++c)
    for (int a = 0; a < nen; ++a) {
      const int n = d.cellNodes()[(size_t)c * nen + a];
      nw[n] += vol[c];
      for (int k = 0; k < 9; ++k) nStress.data[(size_t)n * 9 + k] += vol[c] * cStress.data[(size_t)c * 9 + k];
      nVm.data[n] += vol[c] * cVm.data[c];
      nEps.data[n] += vol[c] * cEps.data[c];
    }
  for (int n = 0; n < nn; ++n) {
    for (int k = 0; k < 9; ++k) nStress.data[(size_t)n * 9 + k] /= nw[n];
    nVm.data[n] /= nw[n];
    nEps.data[n] /= nw[n];
  }
  OutputField disp{"displacement", 3, std::vector<double>((size_t)nn * 3, 0.0)};
  OutputField pres{"contact_pressure", 1, std::vector<double>(nn, 0.0)};
  for (int n = 0; n < nn; ++n) {
    for (int i = 0; i < dim; ++i) disp.data[(size_t)n * 3 + i] = x[(size_t)n * dim + i] - d.X()[(size_t)n * dim + i];
  }
  m.contact().nodalPressure(x.data(), m.committedTime(), pres.data);
  if (hasParticleContact_) m.particleContact().nodalPressure(pres.data);
  std::vector<OutputField> cells = {cPart, cMat, cVm, cStress, cEps};
  if (hasFracture_) {
    // Damage: the largest of the cell's links (0 intact, 1 failed); fragment: the connected piece.
    OutputField cDamage{"damage_cell", 1, {}}, cFrag{"fragment_id", 1, {}};
    m.fracture().cellDamage(cDamage.data);
    cFrag.data.assign(m.fracture().cellFragment().begin(), m.fracture().cellFragment().end());
    cells.push_back(cDamage);
    cells.push_back(cFrag);
  }
  PetscCall(xdmf_.writeStep(m.committedTime(), x, {disp, nVm, nStress, pres, nEps}, cells));
  PetscFunctionReturn(0);
}

template <int dim>
PetscErrorCode Recorder<dim>::finish(const SolverStats &st, Vec U,
                                     const std::map<std::string, double> &timeSplit, double wallTime)
{
  PetscLogDouble now;
  PetscFunctionBeginUser;
  PetscCall(PetscTime(&now));
  PetscCall(flushHistory(now));
  if (st.steps > 0 && !fieldsWrittenLast_) PetscCall(writeFields(U));
  if (fieldsOpen_) PetscCall(xdmf_.close());
  const Model<dim> &m = *model_;
  std::ostringstream j;
  j << "{\n  \"scene\": \"" << scene_->name << "\",\n";
  const bool interrupted = st.stop.kind == StopReason::Kind::Interrupted;
  j << "  \"status\": \""
    << (st.stop.kind == StopReason::Kind::Completed ? "completed" : interrupted ? "interrupted" : "stopped") << "\",\n";
  if (interrupted) j << "  \"signal\": \"" << SignalName(StopSignal()) << "\",\n";
  std::string reason = st.stop.str();
  for (char &c : reason)
    if (c == '"') c = '\'';
  j << "  \"stop_reason\": \"" << reason << "\",\n";
  j << "  \"options_hash\": \"" << output_.optionsHash << "\",\n";
  j << "  \"warnings\": [";
  for (size_t k = 0; k < warnings_.size(); ++k) {
    std::string w = warnings_[k];
    for (char &c : w)
      if (c == '"' || c == '\\') c = '\'';
    j << (k ? ", " : "") << "\"" << w << "\"";
  }
  j << "],\n";
  j << "  \"wall_time\": " << Num(wallTime) << ",\n";
  j << "  \"steps\": " << st.steps << ",\n  \"newton_iterations\": " << st.newtonIts << ",\n";
  j << "  \"linear_iterations\": " << st.linearIts << ",\n  \"cutbacks\": " << st.cutbacks << ",\n";
  j << "  \"dofs\": " << m.disc().numDofs() << ",\n  \"nodes\": " << m.disc().numNodes() << ",\n";
  j << "  \"cells\": " << m.disc().numCells() << ",\n  \"particles\": " << m.disc().numParticles() << ",\n";
  j << "  \"element_order\": " << m.disc().order() << ",\n";
  // Dofs, cells, fragments and the particle-wise figures are the reduced model's; history.csv's
  // columns the full model's (SymmetryImage.hh).
  j << "  \"symmetry\": {\"planes\": [";
  for (size_t p = 0; p < scene_->symmetry.planes().size(); ++p)
    j << (p ? ", " : "") << "\"" << scene_->symmetry.planes()[p].text() << "\"";
  j << "], \"copies\": " << m.image().copies() << "},\n";
  j << "  \"explicit_steps\": " << st.explicitSteps << ",\n  \"dynamic_steps\": " << st.dynamicSteps << ",\n";
  j << "  \"stage_switches\": " << st.stageSwitches << ",\n";
  j << "  \"checkpoints\": " << st.checkpoints << ",\n  \"checkpoint_time\": " << Num(st.checkpointTime) << ",\n";
  // Every change of stage by transition, so that history.csv's stage column and the log agree.
  j << "  \"stage_changes\": {";
  bool firstChange = true;
  for (int a = 0; a < kNumStages; ++a)
    for (int b = 0; b < kNumStages; ++b) {
      if (!st.stageChanges[a][b]) continue;
      j << (firstChange ? "" : ", ") << "\"" << StageName((Stage)a) << "_to_" << StageName((Stage)b)
        << "\": " << st.stageChanges[a][b];
      firstChange = false;
    }
  j << "},\n";
  j << "  \"rows\": " << rows_ << ",\n  \"quasi_static_rows\": " << quasiStaticRows_ << ",\n";
  j << "  \"max_kinetic_ratio\": " << Num(st.maxKineticRatio) << ",\n";
  j << "  \"explicit_rejections\": " << st.explicitRejections << ",\n";
  j << "  \"linear_solver_fallbacks\": " << st.linearFallbacks << ",\n";
  j << "  \"added_mass_percent\": " << Num(st.addedMassPercent) << ",\n";
  j << "  \"explicit_time\": " << Num(st.explicitTime) << ",\n";
  j << "  \"final_time\": " << Num(m.committedTime()) << ",\n";
  if (scene_->packing.random) {
    // The random bed: its seed and region, and its density from the exact particle shapes.
    const PackingInfo &pk = scene_->packing;
    j << "  \"packing\": {\"seed\": " << pk.seed << ", \"region\": [";
    for (int d = 0; d < 2 * dim; ++d) j << (d ? ", " : "") << Num(d < dim ? pk.lower[d] : pk.upper[d - dim]);
    j << "], \"region_volume\": " << Num(pk.regionVolume) << ", \"initial_density\": " << Num(pk.initialDensity)
      << ", \"top\": " << Num(pk.top) << "},\n";
  }
  if (hasFracture_) {
    // Final fragment size distribution: every piece of a brittle particle, largest first.
    std::vector<std::pair<int, double>> sizes;
    m.fracture().fragmentSizes(sizes);
    j << "  \"n_fragments\": " << m.image().copies() * m.fracture().numFragments() << ",\n";
    j << "  \"n_broken_particles\": " << m.image().copies() * m.fracture().brokenParticles() << ",\n";
    j << "  \"D_fracture\": " << Num(m.image().extensive(m.fractureDissipation())) << ",\n";
    j << "  \"fragments\": [";
    for (size_t i = 0; i < sizes.size(); ++i)
      j << (i ? ", " : "") << "{\"particle\": " << sizes[i].first << ", \"area\": " << Num(sizes[i].second) << "}";
    j << "],\n";
  }
  j << "  \"time_split\": {";
  bool first = true;
  for (const auto &[k, v] : timeSplit) {
    j << (first ? "" : ",") << "\n    \"" << k << "\": " << Num(v);
    first = false;
  }
  j << "\n  }\n}\n";
  PetscCall(WriteFileAtomically(dir_ + "/summary.json", j.str()));
  PetscFunctionReturn(0);
}

template class Recorder<2>;
template class Recorder<3>;

}  // namespace compax
