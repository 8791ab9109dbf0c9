# test_size: OpenVDB to write grids in the tests; in-tree plug-ins for the loader's error cases.
target_link_libraries(${target} PRIVATE OpenVDB::openvdb ${CMAKE_DL_LIBS})
