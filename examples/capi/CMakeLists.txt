# The C and C++ clients of examples/capi, built against an installed tsep package:
#   cmake -S examples/capi -B build-clients -DCMAKE_PREFIX_PATH=/where/tsep/is/installed
#   cmake --build build-clients
# (the prefix may be omitted for a package installed in /usr or /usr/local).
cmake_minimum_required(VERSION 3.20)
project(tsep_clients LANGUAGES C CXX)

find_package(tsep 0.1 REQUIRED CONFIG)

add_executable(check check.c)
set_target_properties(check PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(check PRIVATE tsep::tsep)

add_executable(plan plan.cpp)
set_target_properties(plan PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_link_libraries(plan PRIVATE tsep::tsep)
