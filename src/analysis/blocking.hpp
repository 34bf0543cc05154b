// src/analysis/blocking.hpp: the mean of a correlated time series and its statistical
// error by block averaging (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461, 1989).
#pragma once
#include <span>
#include <vector>

namespace gd {

struct MeanError {
  double mean = 0;
  double error = 0;        // standard error of the mean
  bool converged = false;  // the blocked error reached a plateau
  int level = 0;           // blocking level used (blocks of 2^level samples)
  std::vector<double> level_errors;  // the error estimate at each level, for inspection
};

// The series is halved repeatedly by averaging neighbouring pairs; at each level the
// naive error sqrt(var / (n - 1)) is computed while at least 16 blocks remain. The error
// is taken at the first level from which the next two estimates rise by less than the
// level's own uncertainty err / sqrt(2 (n - 1)) (a plateau: blocks longer than the
// correlation time). Without a plateau the largest estimate is returned, unconverged.
MeanError block_average(std::span<const double> x);

}  // namespace gd
