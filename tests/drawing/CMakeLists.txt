# Drawing and modeling: forward differencing, adaptive flattening, subdivision curves, SVG pictures,
# and the flatten / subdivide / convert --to svg verbs.
set(_drawing_sources test_forward_difference.cpp test_flatten.cpp test_subdivision.cpp test_svg.cpp xml_check.cpp)
set(_drawing_cli OFF)
if(TARGET pathrail AND TARGET pathrail_json)
  set(_drawing_cli ON)
  list(APPEND _drawing_sources test_drawing_cli.cpp ../cli/cli_runner.cpp)
endif()
pathrail_add_test(test_drawing ${_drawing_sources})
target_include_directories(test_drawing PRIVATE ../cli)
if(_drawing_cli)
  target_link_libraries(test_drawing PRIVATE pathrail::json)
  target_compile_definitions(test_drawing PRIVATE PATHRAIL_CLI="$<TARGET_FILE:pathrail>"
                                                  PATHRAIL_SAMPLES_DATA="${PROJECT_SOURCE_DIR}/samples/data"
                                                  PATHRAIL_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output")
  add_dependencies(test_drawing pathrail)
endif()
