# test_size: OpenVDB to write grids in the tests; in-tree plug-ins for the loader's error cases;
# what the out-of-tree plug-in test needs to install the package and build the example.
target_link_libraries(${target} PRIVATE OpenVDB::openvdb ${CMAKE_DL_LIBS})
foreach(plugin no_entry wrong_abi throws)
  add_library(test_plugin_${plugin} MODULE ${CMAKE_CURRENT_LIST_DIR}/test_plugins/${plugin}.cpp)
  target_link_libraries(test_plugin_${plugin} PRIVATE rebay_plugin_api)
  add_dependencies(${target} test_plugin_${plugin})
endforeach()
target_compile_definitions(${target} PRIVATE
  REBAY_TEST_PLUGIN_NO_ENTRY="$<TARGET_FILE:test_plugin_no_entry>"
  REBAY_TEST_PLUGIN_WRONG_ABI="$<TARGET_FILE:test_plugin_wrong_abi>"
  REBAY_TEST_PLUGIN_THROWS="$<TARGET_FILE:test_plugin_throws>"
  REBAY_CMAKE_COMMAND="${CMAKE_COMMAND}"
  REBAY_BUILD_DIR="${CMAKE_BINARY_DIR}")
