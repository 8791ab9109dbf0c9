# The installed CMake package, so that users build plug-ins outside the source tree:
#
#   cmake --install build --prefix /opt/rebay --component rebay_dev
#   # in the plug-in's CMakeLists.txt:
#   find_package(rebay REQUIRED)             # with -DCMAKE_PREFIX_PATH=/opt/rebay
#   add_library(my_plugin MODULE my_plugin.cpp)
#   target_link_libraries(my_plugin PRIVATE rebay::plugin_api)
#
# Installs (component rebay_dev): the framework's headers under include/rebay/ (keeping their
# folders, so "size/size_field.hpp" resolves), rebay/plugin_api.hpp, librebay_framework.a, and
# lib/cmake/rebay/ with the exported targets rebay::framework and rebay::plugin_api.
# A plug-in links the framework statically (it is built position-independent), so it carries its own
# copy of the few out-of-line functions it calls (ParamTable's readers, for example).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# rebay::plugin_api: what a plug-in links. The one public header lives in adaptors/plugin/include.
add_library(rebay_plugin_api INTERFACE)
target_include_directories(rebay_plugin_api INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/adaptors/plugin/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rebay_plugin_api INTERFACE rebay_framework)
set_target_properties(rebay_plugin_api PROPERTIES EXPORT_NAME plugin_api)
set_target_properties(rebay_framework PROPERTIES EXPORT_NAME framework)

install(TARGETS rebay_framework rebay_plugin_api rebay_warnings EXPORT rebayTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT rebay_dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/framework/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rebay COMPONENT rebay_dev
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_SOURCE_DIR}/adaptors/plugin/include/rebay/plugin_api.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rebay COMPONENT rebay_dev)
install(EXPORT rebayTargets NAMESPACE rebay:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rebay
        COMPONENT rebay_dev)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/rebayConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/rebayConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rebay)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rebayConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rebayConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rebayConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rebay COMPONENT rebay_dev)
