find_package(GTest REQUIRED)
include(GoogleTest)
# The interpreter of the Python tools and their tests: Debian's, where python3-numpy,
# python3-h5py, python3-matplotlib and python3-pytest install (another python3 first on
# PATH may lack them).
set(GRANUDRAG_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy, h5py, matplotlib, pytest")

set(GRANUDRAG_TEST_SOURCES
  test_cell_list.cpp test_neighbor_list.cpp test_forces.cpp test_collisions.cpp
  test_conservation.cpp test_determinism.cpp test_packing.cpp test_config.cpp test_config_keys.cpp
  test_restart.cpp test_lammps_data.cpp test_run_file.cpp test_xdmf.cpp
  test_drag_table.cpp test_drag_fit.cpp test_health.cpp test_grain_shares.cpp
  test_step_reference.cpp test_team.cpp test_frame.cpp test_observables.cpp test_driver.cpp
  test_friction.cpp test_walls_gravity.cpp test_row_loop.cpp)
foreach(src IN LISTS GRANUDRAG_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE granudrag_config granudrag_run granudrag_analysis_config GTest::gtest_main
                        granudrag_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# The row loop's test on the kernels built without AVX (granudrag_kernels_portable).
add_executable(test_row_loop_portable test_row_loop.cpp)
target_compile_options(test_row_loop_portable PRIVATE ${GRANUDRAG_PORTABLE_FLAGS})
target_include_directories(test_row_loop_portable PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(test_row_loop_portable PRIVATE granudrag_kernels_portable granudrag_config GTest::gtest_main)
gtest_discover_tests(test_row_loop_portable TEST_PREFIX portable. DISCOVERY_TIMEOUT 60)

# The analysis of one run without the engine: these link granudrag_analysis alone (no
# granudrag_core, granudrag_kernels or granudrag_config), so a call from it into the
# engine fails their link. (support.hpp's engine headers want OpenMP to compile, not to
# link.)
set(GRANUDRAG_ENGINE_FREE_TEST_SOURCES
  test_analysis.cpp test_statistics.cpp test_spectrum.cpp test_segments.cpp test_structure.cpp)
foreach(src IN LISTS GRANUDRAG_ENGINE_FREE_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE granudrag_analysis OpenMP::OpenMP_CXX GTest::gtest_main granudrag_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

# Command-line tests: tests/cli_NAME.sh BIN INPUT, run on the built binary.
function(granudrag_cli_test name input)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_${name}.sh $<TARGET_FILE:granudrag> ${input})
endfunction()
set(small ${CMAKE_CURRENT_SOURCE_DIR}/data/small_run.toml)
granudrag_cli_test(bad_configs ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_configs)
granudrag_cli_test(bad_files ${small})
granudrag_cli_test(disk_full ${small})
set_tests_properties(cli.disk_full PROPERTIES SKIP_RETURN_CODE 77)  # no tmpfs mount allowed
granudrag_cli_test(kill_resume ${small})
granudrag_cli_test(drag_table ${small})
granudrag_cli_test(unconverged_pack ${small})
granudrag_cli_test(verify ${small})
granudrag_cli_test(friction ${small})
granudrag_cli_test(readings ${small})
granudrag_cli_test(thread_env ${small})
granudrag_cli_test(analysis_reference ${small})
set_tests_properties(cli.analysis_reference PROPERTIES SKIP_RETURN_CODE 77)
# `granudrag config --keys --json` against the resolved demo config.
granudrag_cli_test(config_keys ${PROJECT_SOURCE_DIR}/runs/demo.toml)
# Every committed run config is valid.
file(GLOB GRANUDRAG_RUN_CONFIGS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runs/*.toml
     ${PROJECT_SOURCE_DIR}/runs/table/*.toml)
foreach(cfg IN LISTS GRANUDRAG_RUN_CONFIGS)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${cfg})
  add_test(NAME cli.config.${rel} COMMAND granudrag config ${cfg})
endforeach()
add_test(NAME lammps.same_trajectory
         COMMAND ${PROJECT_SOURCE_DIR}/bench/lammps/compare_trajectory.sh $<TARGET_FILE:granudrag>)
set_tests_properties(lammps.same_trajectory PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
add_test(NAME lammps.friction_trajectory
         COMMAND ${PROJECT_SOURCE_DIR}/bench/lammps/compare_friction.sh $<TARGET_FILE:granudrag>)
set_tests_properties(lammps.friction_trajectory PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
# The Python tools (python/granudrag_tools): their physics against this binary's, the
# report tables on a committed fixture, the sweep expansion (pytest, python/tests).
add_test(NAME python.tools
         COMMAND ${GRANUDRAG_PYTHON} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
set_tests_properties(python.tools PROPERTIES LABELS python TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;GRANUDRAG_BIN=$<TARGET_FILE:granudrag>")
# The sweep workflow end to end at scale=small (runs/Snakefile; skipped without snakemake).
add_test(NAME workflow.small
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/workflow_small.sh $<TARGET_FILE:granudrag> ${PROJECT_SOURCE_DIR})
set_tests_properties(workflow.small PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# The workflow through runs/profiles/slurm on a real single-node Slurm the test starts
# (tests/slurm_cluster.sh); skipped without slurm-wlm, munge, snakemake or root.
add_test(NAME slurm.workflow
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_workflow.sh $<TARGET_FILE:granudrag> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm.workflow PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1800 LABELS slurm)
