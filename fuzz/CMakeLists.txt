# libFuzzer targets (clang only). The library itself is compiled with
# -fsanitize=fuzzer-no-link,address,undefined by the `fuzz` preset.
file(GLOB TRACS_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src IN LISTS TRACS_FUZZ_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE tracs::tracs tracs_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
