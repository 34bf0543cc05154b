find_package(GTest REQUIRED)
include(GoogleTest)

set(GRANUDRAG_TEST_SOURCES
  test_cell_list.cpp test_neighbor_list.cpp test_forces.cpp test_collisions.cpp
  test_conservation.cpp test_determinism.cpp test_packing.cpp test_config.cpp
  test_restart.cpp test_lammps_data.cpp test_run_file.cpp test_analysis.cpp
  test_statistics.cpp test_spectrum.cpp test_segments.cpp test_xdmf.cpp
  test_drag_table.cpp test_drag_fit.cpp)
foreach(src IN LISTS GRANUDRAG_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE granudrag_config granudrag_analysis GTest::gtest_main granudrag_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

add_test(NAME cli.bad_configs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_configs.sh $<TARGET_FILE:granudrag>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_configs)
add_test(NAME cli.bad_files
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_files.sh $<TARGET_FILE:granudrag>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/small_run.toml)
add_test(NAME cli.disk_full
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_disk_full.sh $<TARGET_FILE:granudrag>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/small_run.toml)
set_tests_properties(cli.disk_full PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli.kill_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_kill_resume.sh $<TARGET_FILE:granudrag>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/small_run.toml)
add_test(NAME cli.drag_table
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_drag_table.sh $<TARGET_FILE:granudrag>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/small_run.toml)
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
# The sweep workflow end to end at scale=small (runs/Snakefile; skipped without snakemake).
add_test(NAME workflow.small
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/workflow_small.sh $<TARGET_FILE:granudrag> ${PROJECT_SOURCE_DIR})
set_tests_properties(workflow.small PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
