cmake_minimum_required(VERSION 3.25)
project(granudrag VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(GRANUDRAG_NATIVE "Tune for the build machine's CPU (-march=native)" ON)
option(GRANUDRAG_TESTS "Build the tests" ON)
option(GRANUDRAG_BENCH "Build the benchmarks" ON)

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# -fno-math-errno: sqrt and rint never need to set errno here; without it GCC guards every
# sqrt with a branch.
set(GRANUDRAG_COMMON_FLAGS -Wall -Wextra -Wpedantic -Wshadow -fno-math-errno)
add_library(granudrag_warnings INTERFACE)
target_compile_options(granudrag_warnings INTERFACE ${GRANUDRAG_COMMON_FLAGS})
if(GRANUDRAG_NATIVE)
  # -ffp-contract=fast (GCC's default) fuses multiply-adds: results are bitwise
  # reproducible for one binary, not between builds with different flags.
  target_compile_options(granudrag_warnings INTERFACE -march=native)
endif()

# The hot loops: no I/O, no allocation in a step.
set(GRANUDRAG_KERNEL_SOURCES
  kernels/particles.cpp kernels/cell_list.cpp kernels/neighbor_list.cpp
  kernels/forces.cpp kernels/pair_kernel.cpp kernels/step.cpp kernels/integrate.cpp kernels/state_hash.cpp
  kernels/grain_shares.cpp kernels/friction.cpp kernels/history.cpp kernels/bumpy_wall.cpp
  kernels/placement.cpp)
add_library(granudrag_kernels STATIC ${GRANUDRAG_KERNEL_SOURCES})
# The frictional contact is written so that both sides of a pair round alike (friction.hpp):
# no multiply-add may be fused behind its back.
set_source_files_properties(kernels/friction.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(granudrag_kernels PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(granudrag_kernels PUBLIC OpenMP::OpenMP_CXX PRIVATE granudrag_warnings)
if(GRANUDRAG_TESTS)
  # The same kernels as a machine without AVX builds them (one lane: lanes::Wide is double),
  # for tests/test_row_loop.cpp: every other test runs this machine's vector lanes, so the
  # one-lane build would otherwise go unbuilt.
  set(GRANUDRAG_PORTABLE_FLAGS ${GRANUDRAG_COMMON_FLAGS} -march=x86-64 -mtune=generic)
  add_library(granudrag_kernels_portable STATIC ${GRANUDRAG_KERNEL_SOURCES})
  target_compile_options(granudrag_kernels_portable PRIVATE ${GRANUDRAG_PORTABLE_FLAGS})
  target_include_directories(granudrag_kernels_portable PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(granudrag_kernels_portable PUBLIC OpenMP::OpenMP_CXX)
endif()

# The plain data the engine, the files and the analysis share, headers only:
# kernels/particles.hpp (Grains, Intruder), kernels/contact.hpp (ContactLaw),
# src/sim/restart_state.hpp. Its include folders hold engine headers too; what links
# against it alone must not call them (the analysis tests link no engine library).
add_library(granudrag_data INTERFACE)
target_include_directories(granudrag_data INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)

# The closed-form results of docs/MODEL.md (contact time, restitution, the drag models).
add_library(granudrag_models STATIC src/sim/models.cpp)
target_link_libraries(granudrag_models PUBLIC granudrag_data PRIVATE granudrag_warnings)

# Everything the time loop stands on: state, observables, initial states.
add_library(granudrag_core STATIC
  src/sim/system.cpp src/sim/observables.cpp src/sim/health.cpp src/setup/packing.cpp src/setup/fire.cpp)
target_include_directories(granudrag_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granudrag_core PUBLIC granudrag_kernels granudrag_models PRIVATE fmt::fmt granudrag_warnings)

# The run configuration: the table of keys (defaults, ranges, roles), TOML file + --set
# overrides, validated.
add_library(granudrag_config STATIC src/config/keys.cpp src/config/config.cpp)
target_include_directories(granudrag_config PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granudrag_config PUBLIC granudrag_data granudrag_models PRIVATE tomlplusplus::tomlplusplus fmt::fmt granudrag_warnings)

# Files: HDF5 layouts (packings, runs), atomic writes, provenance, LAMMPS data files.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(GRANUDRAG_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}} -fno-math-errno")
if(GRANUDRAG_NATIVE)
  string(APPEND GRANUDRAG_FLAGS " -march=native")
endif()
string(STRIP "${GRANUDRAG_FLAGS}" GRANUDRAG_FLAGS)
configure_file(src/io/build_info.hpp.in ${CMAKE_BINARY_DIR}/generated/build_info.hpp @ONLY)
# Files without the engine (HDF5 and the plain data only): the HDF5 layer, atomic writes,
# provenance, the run file's records and reader, XDMF.
add_library(granudrag_files STATIC
  src/io/h5.cpp src/io/atomic_file.cpp src/io/provenance.cpp src/io/run_file.cpp src/io/xdmf.cpp)
target_include_directories(granudrag_files PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(granudrag_files PUBLIC granudrag_data HDF5::HDF5 PRIVATE fmt::fmt granudrag_warnings)

# Files written from the engine's state: the run file's writer, packings, LAMMPS data files.
add_library(granudrag_io STATIC
  src/io/run_writer.cpp src/io/pack_file.cpp src/io/lammps_data.cpp)
target_include_directories(granudrag_io PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(granudrag_io PUBLIC granudrag_files granudrag_core PRIVATE fmt::fmt granudrag_warnings)

# The run driver: the time loop of `granudrag run` (samples, snapshots, checkpoints,
# health, the stop request) over a System and a RunWriter.
add_library(granudrag_run STATIC src/run/driver.cpp src/run/starting_packing.cpp)
target_include_directories(granudrag_run PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granudrag_run PUBLIC granudrag_io granudrag_core granudrag_config PRIVATE fmt::fmt granudrag_warnings)

# The analysis of one stored run: reads run files without the engine (links no
# granudrag_core / granudrag_kernels / granudrag_config), writes analysis files and JSON.
add_library(granudrag_analysis STATIC
  src/analysis/blocking.cpp src/analysis/steady_state.cpp src/analysis/summary.cpp
  src/analysis/displacement.cpp src/analysis/spectrum.cpp src/analysis/segments.cpp
  src/analysis/frame.cpp src/analysis/fields.cpp src/analysis/analysis_file.cpp src/analysis/structure.cpp)
target_include_directories(granudrag_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granudrag_analysis PUBLIC granudrag_files granudrag_models nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::FFTW3 OpenMP::OpenMP_CXX fmt::fmt granudrag_warnings)

# The analysis that reads the runs' stored configs: a run's settings (run_settings.hpp), the
# drag table across runs (it compares configs) and its fits (Eigen). It links
# granudrag_config, which still pulls in the engine (config.hpp includes system.hpp).
add_library(granudrag_analysis_config STATIC
  src/analysis/run_settings.cpp src/analysis/drag_table.cpp src/analysis/drag_fit.cpp)
target_link_libraries(granudrag_analysis_config PUBLIC granudrag_analysis granudrag_config
                      PRIVATE Eigen3::Eigen fmt::fmt granudrag_warnings)

add_executable(granudrag src/cli/main.cpp src/cli/progress.cpp src/cli/common.cpp
  src/cli/pack_command.cpp src/cli/run_command.cpp src/cli/analyze_command.cpp
  src/cli/packing_structure.cpp src/cli/export_lammps.cpp
  src/cli/drag_table_command.cpp src/cli/verify_command.cpp src/cli/config_command.cpp)
target_include_directories(granudrag PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granudrag PRIVATE granudrag_config granudrag_io granudrag_run granudrag_analysis_config
                      CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json granudrag_warnings)
target_compile_definitions(granudrag PRIVATE GRANUDRAG_VERSION="${PROJECT_VERSION}")

if(GRANUDRAG_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRANUDRAG_BENCH)
  add_subdirectory(bench)
endif()
