#include "analysis/frame.hpp"

#include <fmt/core.h>

namespace gd {

Frames intruder_frames(const RunRecord& r, bool counterforce) {
  Frames f;
  f.lab = {r.x, r.vx};
  const std::size_t n = r.x.size();
  f.packing.x.resize(n);
  f.packing.vx.resize(n);
  if (r.has_com) {
    f.com_source = "recorded";
    for (std::size_t i = 0; i < n; ++i) {
      f.packing.x[i] = r.x[i] - r.com_x[i];
      f.packing.vx[i] = r.vx[i] - r.com_vx[i];
    }
    return f;
  }
  if (n == 0) return f;
  if (counterforce)
    throw FrameError("the run file does not record the grains' centre of mass, and with "
                     "drive.counterforce it cannot be reconstructed");
  if (r.step[0] != 0 || r.vx[0] != 0.0)
    throw FrameError(fmt::format(
        "the run file does not record the grains' centre of mass, and its first sample (step {}, "
        "v_x {}) is not a start from rest, from which it could be reconstructed (P_x = F_ex t)",
        r.step[0], r.vx[0]));
  f.com_source = "reconstructed from P_x = F_ex t";
  const double F = r.status.force, N = double(r.status.n), m0 = r.intruder_mass;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = r.time[i] - r.time[0];
    const double com_x = (0.5 * F * t * t - m0 * (r.x[i] - r.x[0])) / N;
    const double com_vx = (F * t - m0 * r.vx[i]) / N;
    f.packing.x[i] = r.x[i] - com_x;
    f.packing.vx[i] = r.vx[i] - com_vx;
  }
  return f;
}

}  // namespace gd
