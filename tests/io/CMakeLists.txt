# test_io reads rebay's VTU and PVD files back with VTK's own reader and XML parser.
target_link_libraries(${target} PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOXMLParser)
