# The SPH-FE exchange: panel map, CPS algorithm, load formulations, interface energies.
add_library(fsi_coupling STATIC parameters.cc panel_map.cc coupler.cc coupler_checkpoint.cc
                                instability_monitor.cc
                                cps_scheme.cc)
target_include_directories(fsi_coupling PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(fsi_coupling fsi_structure fsi_fluid)
deal_ii_setup_target(fsi_coupling)
fsi_set_warnings(fsi_coupling)
