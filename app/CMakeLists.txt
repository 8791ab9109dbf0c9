# build/rebay: one program, one file per subcommand.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rebay ${app_sources})
target_link_libraries(rebay PRIVATE rebay_adaptors rebay_solvers rebay_framework CLI11::CLI11 fmt::fmt
                      rebay_warnings)
set_target_properties(rebay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
