# test_adapt: the shipped-case tests read the PVD with VTK's XML parser (independent of rebay's writer).
target_link_libraries(${target} PRIVATE VTK::CommonCore VTK::IOXML VTK::IOXMLParser)
