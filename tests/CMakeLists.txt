find_package(GTest REQUIRED)
include(GoogleTest)

set(GRANUDRAG_TEST_SOURCES
  test_cell_list.cpp test_neighbor_list.cpp test_forces.cpp test_collisions.cpp
  test_conservation.cpp test_determinism.cpp test_packing.cpp test_config.cpp
  test_restart.cpp)
foreach(src IN LISTS GRANUDRAG_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE granudrag_config GTest::gtest_main granudrag_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

add_test(NAME cli.bad_configs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_configs.sh $<TARGET_FILE:granudrag>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_configs)
add_test(NAME cli.config_demo COMMAND granudrag config ${PROJECT_SOURCE_DIR}/runs/demo.toml)
