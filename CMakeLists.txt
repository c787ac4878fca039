cmake_minimum_required(VERSION 3.25)
project(tracs VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Traffic-aware routing and aisle coordination for warehouse robot fleets")

set(TRACS_IS_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(TRACS_BUILD_TESTS "Build the GoogleTest suite" ${TRACS_IS_TOP_LEVEL})
option(TRACS_BUILD_BENCH "Build the Google Benchmark targets" ${TRACS_IS_TOP_LEVEL})
option(TRACS_BUILD_APP "Build the tracs command-line tool" ON)
option(TRACS_WERROR "Treat warnings as errors" OFF)
option(TRACS_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(TRACS_INSTALL "Generate the install target" ${TRACS_IS_TOP_LEVEL})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Before any target: the install paths appear in the targets' INSTALL_INTERFACE.
include(GNUInstallDirs)

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)

add_library(tracs_warnings INTERFACE)
target_compile_options(tracs_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${TRACS_WERROR}>:-Werror>)

add_subdirectory(src)
if(TRACS_BUILD_APP)
  find_package(CLI11 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
  add_subdirectory(harness)
  add_subdirectory(app)
endif()
if(TRACS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TRACS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TRACS_FUZZ)
  add_subdirectory(fuzz)
endif()

if(TRACS_INSTALL)
  include(CMakePackageConfigHelpers)
  install(TARGETS tracs tracs_warnings EXPORT tracsTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/tracs DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT tracsTargets NAMESPACE tracs:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tracs)
  configure_package_config_file(cmake/tracsConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/tracsConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tracs)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tracsConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tracsConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/tracsConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tracs)
  if(TRACS_BUILD_APP)
    install(TARGETS tracs_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endif()
