// src/analysis/summary.hpp: the steady-state summary of one run: V with its error, <F_c>,
// the run's identity and speed, and the two models' drag at the measured V. This is
// what `granudrag analyze RUN.h5 --json` prints (docs/CONTRACTS.md lists its fields).
#pragma once
#include <string>

#include "sim/models.hpp"

#include "analysis/blocking.hpp"
#include "analysis/frame.hpp"
#include "io/run_file.hpp"

namespace gd {

struct RunSummary {
  RunStatus status;
  double zeta = 0, k = 0;
  long samples = 0;            // samples in the record
  long steady_from_step = 0;   // first step of the steady state
  double steady_from_time = 0;
  double steady_from_travel = 0;  // the intruder's travel relative to the grains up to then
  long steady_samples = 0;
  MeanError V, Fc;  // V in the packing's frame (frame.hpp)
  MeanError V_lab;  // the same window in the lab frame
  // The whole run from t = 0 in both frames: the displacement over the run / its duration
  // (start-up included; an intruder arrested after a start-up travel still reads V > 0).
  MeanError V_run, V_lab_run;
  std::string com_source;  // how the packing's frame was found (Frames::com_source)
  DragModels models;  // at the measured V
  bool record_ok = false;      // sample steps 0, s, 2s, ... each exactly once
};

// V is the mean of the interval velocities (x_{k+1} - x_k) / (t_{k+1} - t_k) of the
// samples after the steady state starts (MSER-5 on that series), which is the
// displacement over the window divided by its duration; its error by block averaging.
// x is the intruder's position relative to the grains' centre of mass (f.packing);
// V_lab is the same average over the same window of the lab track; V_run and V_lab_run the
// same averages over every interval of the run.
RunSummary summarize(const RunRecord& r, const Frames& f, long sample_every, double k, double zeta);
std::string to_text(const RunSummary& s);

}  // namespace gd
