// src/analysis/steady_state.hpp: where the transient of a time series ends, by MSER-5
// (White, Simulation 69, 323, 1997): the series is cut into batches of 5 samples and
// the truncation d minimising the marginal standard error
//     MSER(d) = sum_{k > d} (b_k - mean_{k > d} b)^2 / (m - d)^2
// over the batch means b_k, d <= m / 2, is taken; the steady state starts at sample 5 d.
#pragma once
#include <cstddef>
#include <span>

namespace gd {

std::size_t steady_state_start(std::span<const double> x, std::size_t batch = 5);

}  // namespace gd
