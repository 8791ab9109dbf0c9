cmake_minimum_required(VERSION 3.25)
project(rebay VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(REBAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(REBAY_BUILD_TESTS "Build the GoogleTest suite" ON)
option(REBAY_BUILD_BENCH "Build the benchmarks (need CGAL)" ON)
option(REBAY_FUZZ "Build the libFuzzer targets of fuzz/ (clang; with ASan and UBSan)" OFF)

# Warnings on, for our code only (third-party targets are imported as SYSTEM).
add_library(rebay_warnings INTERFACE)
target_compile_options(rebay_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(REBAY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(REBAY_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies (Debian 12 packages; scripts/install-deps.sh installs them) ----
# Order matters: TBB's own CMake config must define the TBB targets before VTK asks for them, and
# OpenVDB's Find modules (Debian puts them in cmake/OpenVDB) come last so their FindTBB.cmake does
# not shadow TBB's config.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)
find_package(TBB CONFIG REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOCore)
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(muparser REQUIRED)
find_package(fmt REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_subdirectory(framework)
add_subdirectory(adaptors)
add_subdirectory(solvers)
add_subdirectory(app)
include(cmake/rebay_package.cmake)  # install + export: find_package(rebay) for plug-ins

# The example plug-in (examples/custom_estimator_plugin, also built out of tree in a test) built
# in-tree into build/plugins, where the `plugin` size field looks for bare library names, so
# cases/custom_estimator runs after the normal build.
add_library(custom_estimator MODULE examples/custom_estimator_plugin/custom_estimator.cpp)
target_link_libraries(custom_estimator PRIVATE rebay_plugin_api)
set_target_properties(custom_estimator PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
add_dependencies(rebay custom_estimator)

if(REBAY_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(REBAY_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(REBAY_BUILD_TESTS OR REBAY_FUZZ)
  add_subdirectory(fuzz)  # libFuzzer targets, or their corpus replays as tests
endif()
