find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB TRACS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tracs_tests ${TRACS_TEST_SOURCES})
target_link_libraries(tracs_tests PRIVATE tracs::tracs GTest::gtest_main fmt::fmt tracs_warnings
                      $<$<TARGET_EXISTS:tracs_bench_harness>:tracs_bench_harness>)
# A few tests reach into the library's own parts (src/), which are not installed.
target_include_directories(tracs_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(tracs_tests PRIVATE
  TRACS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  $<$<TARGET_EXISTS:tracs_cli>:TRACS_CLI="$<TARGET_FILE:tracs_cli>">)
if(TARGET tracs_cli)
  add_dependencies(tracs_tests tracs_cli)
endif()
gtest_discover_tests(tracs_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Another project consumes the installed library through find_package(tracs).
if(TRACS_INSTALL)
  add_test(NAME FindPackageConsumer
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                   -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
  set_tests_properties(FindPackageConsumer PROPERTIES TIMEOUT 300)
endif()
