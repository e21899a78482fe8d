# A deal.II program of one's own on an installed dualcontact:
#   cmake -S doc/examples/depth_study -B build-example -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-example && build-example/depth_study prm/ball_halfspace.prm
cmake_minimum_required(VERSION 3.13)
find_package(dualcontact 0.5 REQUIRED)
deal_ii_initialize_cached_variables()
project(depth_study LANGUAGES CXX)
add_executable(depth_study depth_study.cc)
target_link_libraries(depth_study dualcontact::dualcontact)
deal_ii_setup_target(depth_study)
