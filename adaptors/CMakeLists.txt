# rebay_adaptors: everything that touches a third-party library other than Eigen
# (VTK, OpenVDB, toml++, muParser, cairo, dlopen).
file(GLOB_RECURSE adaptor_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rebay_adaptors STATIC ${adaptor_sources})
target_include_directories(rebay_adaptors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rebay_adaptors
  PUBLIC rebay_framework
  PRIVATE rebay_warnings VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOCore
          OpenVDB::openvdb tomlplusplus::tomlplusplus muparser::muparser PkgConfig::CAIRO
          fmt::fmt ${CMAKE_DL_LIBS})
