# test_adapt: the shipped-case tests read the PVD with VTK's XML parser (independent of rebay's writer);
# a plug-in estimator for the `estimator = "plugin"` path of rebay run.
target_link_libraries(${target} PRIVATE VTK::CommonCore VTK::IOXML VTK::IOXMLParser)
add_library(test_plugin_solution_estimator MODULE ${CMAKE_CURRENT_LIST_DIR}/test_plugins/solution_estimator.cpp)
target_link_libraries(test_plugin_solution_estimator PRIVATE rebay_plugin_api)
add_dependencies(${target} test_plugin_solution_estimator)
target_compile_definitions(${target} PRIVATE
  REBAY_TEST_ESTIMATOR_PLUGIN="$<TARGET_FILE:test_plugin_solution_estimator>")
