find_package(nlohmann_json CONFIG REQUIRED)
set(_gltf_sources test_gltf_import.cpp test_gltf_bad.cpp test_gltf_export.cpp test_gltf_axes.cpp
                  test_gltf_catalogue.cpp test_import_convention.cpp test_gltf_sparse.cpp
                  test_gltf_player.cpp test_gltf_rail_channels.cpp test_gltf_export_accuracy.cpp
                  test_gltf_validation.cpp test_gltf_dcc_safe.cpp)
if(TARGET pathrail)
  list(APPEND _gltf_sources test_gltf_cli.cpp ../cli/cli_runner.cpp)
endif()
pathrail_add_test(test_gltf ${_gltf_sources} LIBS pathrail::gltf pathrail::json nlohmann_json::nlohmann_json)
target_compile_definitions(test_gltf PRIVATE PATHRAIL_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output"
                                             PATHRAIL_NODE_MODULES="${PROJECT_SOURCE_DIR}/build/node/node_modules")
if(TARGET pathrail)
  target_compile_definitions(test_gltf PRIVATE PATHRAIL_CLI="$<TARGET_FILE:pathrail>")
  add_dependencies(test_gltf pathrail)
endif()

# The player per frame: no allocation (a global operator new counter, hence its own executable)
# and its cost against the node count and against the implementation before it.
pathrail_add_test(test_gltf_player_frame test_gltf_player_frame.cpp LIBS pathrail::gltf nlohmann_json::nlohmann_json)
