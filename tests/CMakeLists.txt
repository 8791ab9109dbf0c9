# One GoogleTest executable per subfolder of tests/ (tests/<folder>/*.cpp -> test_<folder>),
# each test discovered by CTest. Tests run from the build directory; REBAY_SOURCE_DIR and
# REBAY_BINARY are compiled in so tests can find shipped cases and the rebay program.
include(GoogleTest)
file(GLOB test_folders LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder ${test_folders})
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
    continue()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  set(target test_${folder})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE rebay_adaptors rebay_solvers rebay_framework
                        GTest::gtest GTest::gtest_main rebay_warnings)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # test_scratch.hpp
  target_compile_definitions(${target} PRIVATE
    REBAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    REBAY_BINARY="$<TARGET_FILE:rebay>")
  add_dependencies(${target} rebay)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    # A folder may add libraries or definitions its tests need (for example a reference library).
    include(${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
  endif()
  gtest_discover_tests(${target} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
endforeach()
