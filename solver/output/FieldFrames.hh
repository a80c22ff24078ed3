// When a run writes a field frame (Recorder). A frame of a large model is megabytes (13 MB at 142k
// dofs) and a run can take thousands of steps, so by default the output is bounded, as Abaqus'
// "number of intervals": one frame as the load time passes each of N equal intervals of the load
// (the first recorded state at or after k t_end / N, k = 1..N), at most N whatever the step count.
// Rows at a held load (an explicit stage settling) pass no interval and write none. Given a row
// cadence instead (-output_fields_every M), every M-th recorded state. The last state always has a
// frame.
#pragma once

namespace compax {

class FieldFrames {
 public:
  FieldFrames() = default;
  // every > 0: every `every` rows; else `frames` intervals over [0, tEnd].
  FieldFrames(int every, int frames, double tEnd) : every_(every), frames_(frames), tEnd_(tEnd) {}
  // Is a frame due for the recorded state at load time t (last: the run's last state)? Counts it.
  bool due(double t, bool last);

 private:
  int every_ = 1, frames_ = 1;
  double tEnd_ = 1.0;
  int sinceFrame_ = 0;    // rows since the last frame (row cadence)
  long lastInterval_ = 0; // intervals passed at the last frame (time cadence)
};

}  // namespace compax
