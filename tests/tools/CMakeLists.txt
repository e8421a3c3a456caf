# tools (pathrail::tools): basis matrices and conversions, continuity classification, forward
# differencing, adaptive flattening, subdivision curves, SVG pictures, and the flatten / subdivide /
# convert --to svg verbs of the command-line tool when it is built.
set(_tools_sources test_basis.cpp test_continuity.cpp test_forward_difference.cpp test_flatten.cpp
                   test_subdivision.cpp test_svg.cpp xml_check.cpp)
set(_tools_cli OFF)
if(TARGET pathrail AND TARGET pathrail_json)
  set(_tools_cli ON)
  list(APPEND _tools_sources test_drawing_cli.cpp ../cli/cli_runner.cpp)
endif()
pathrail_add_test(test_tools ${_tools_sources})
target_include_directories(test_tools PRIVATE ../cli)
if(_tools_cli)
  target_link_libraries(test_tools PRIVATE pathrail::json)
  target_compile_definitions(test_tools PRIVATE PATHRAIL_CLI="$<TARGET_FILE:pathrail>"
                                                PATHRAIL_SAMPLES_DATA="${PROJECT_SOURCE_DIR}/samples/data"
                                                PATHRAIL_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output")
  add_dependencies(test_tools pathrail)
endif()
