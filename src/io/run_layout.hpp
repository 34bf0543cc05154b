// src/io/run_layout.hpp: the names of the run file's growing series (run_file.hpp has the
// layout), shared by its writer and its reader. Internal to src/io.
#pragma once

namespace gd::run_layout {

inline constexpr const char* kSeries[] = {"observables/intruder/position", "observables/intruder/velocity",
                                          "observables/intruder/contact_force",
                                          "observables/intruder/contact_count"};
// The grains' centre of mass (observables.hpp), the packing's frame. Files written before
// it was recorded lack it; a resumed run then goes on without it (read_run's has_com).
inline constexpr const char* kCentreSeries[] = {"observables/grains/center_of_mass/position",
                                                "observables/grains/center_of_mass/velocity"};
inline constexpr const char* kFrames[] = {"particles/grains/position", "particles/grains/velocity",
                                          "particles/intruder/position", "particles/intruder/velocity",
                                          "contacts"};

}  // namespace gd::run_layout
