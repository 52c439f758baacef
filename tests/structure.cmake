# Structure, driver and input tests (need deal.II).
file(GLOB structure_unit_sources ${CMAKE_CURRENT_SOURCE_DIR}/unit/structure/test_*.cc)
if(structure_unit_sources)
  add_executable(test_structure ${structure_unit_sources})
  target_link_libraries(test_structure fsi_structure GTest::gtest_main)
  deal_ii_setup_target(test_structure)
  gtest_discover_tests(test_structure TEST_PREFIX "unit.structure." DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "unit;structure")
endif()
