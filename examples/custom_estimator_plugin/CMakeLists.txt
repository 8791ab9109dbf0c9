# An example size-field plug-in, built outside rebay's source tree against its installed package:
#
#   cmake --install <rebay build> --prefix <prefix> --component rebay_dev
#   cmake -S examples/custom_estimator_plugin -B build-plugin -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-plugin          # -> build-plugin/libcustom_estimator.so
#
# and in a case.toml:
#   [size]
#   type = "plugin"
#   file = "libcustom_estimator.so"
#   provider = "ring_refinement"
#   params = { centre = [0.0, 0.0], radius = 0.5, width = 0.1, h_near = 0.01, h_far = 0.1 }
cmake_minimum_required(VERSION 3.25)
project(custom_estimator_plugin LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(rebay 0.1 REQUIRED)

add_library(custom_estimator MODULE custom_estimator.cpp)
target_link_libraries(custom_estimator PRIVATE rebay::plugin_api)
# Only the entry point needs to be visible; REBAY_PLUGIN marks it so.
set_target_properties(custom_estimator PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                  VISIBILITY_INLINES_HIDDEN ON)
