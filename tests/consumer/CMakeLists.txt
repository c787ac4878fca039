# A project that uses an installed TRACS the way a user would: find_package and the
# namespaced target, nothing else (the fmt-style consumer check).
cmake_minimum_required(VERSION 3.25)
project(tracs_consumer LANGUAGES CXX)
find_package(tracs 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tracs::tracs)
target_compile_features(consumer PRIVATE cxx_std_20)
