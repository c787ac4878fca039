file(GLOB TRACS_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tracs_cli ${TRACS_CLI_SOURCES})
set_target_properties(tracs_cli PROPERTIES OUTPUT_NAME tracs)
target_link_libraries(tracs_cli PRIVATE tracs::tracs tracs_bench_harness CLI11::CLI11 fmt::fmt PkgConfig::CAIRO
                      tracs_warnings)
target_compile_definitions(tracs_cli PRIVATE TRACS_PLOT_DIR="${PROJECT_SOURCE_DIR}/scripts/plots")
