# rebay_framework: the meshing core. Depends on Eigen (and GMP inside predicates.cpp only, for the
# exact evaluation at extreme exponents), nothing else.
file(GLOB_RECURSE framework_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rebay_framework STATIC ${framework_sources})
target_include_directories(rebay_framework PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:include/rebay>)
target_link_libraries(rebay_framework PUBLIC Eigen3::Eigen PRIVATE PkgConfig::GMP rebay_warnings)
