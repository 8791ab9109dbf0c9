# The bad-input catalogue (docs/errors.md): a shared library without the plug-in entry point.
add_library(rebay_errors_no_entry SHARED ${CMAKE_CURRENT_LIST_DIR}/no_entry_plugin/no_entry.cpp)
add_dependencies(${target} rebay_errors_no_entry)
target_compile_definitions(${target} PRIVATE REBAY_NO_ENTRY_LIBRARY="$<TARGET_FILE:rebay_errors_no_entry>")
