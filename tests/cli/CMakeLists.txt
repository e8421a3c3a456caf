# nlohmann-json (header-only) lets the tracking tests parse the CLI's JSON output independently.
find_package(nlohmann_json CONFIG REQUIRED)
pathrail_add_test(test_cli test_cli.cpp test_cli_tracking.cpp test_cli_catalogue.cpp test_cli_follow.cpp cli_runner.cpp
                  LIBS pathrail::json nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE PATHRAIL_CLI="$<TARGET_FILE:pathrail>"
                                            PATHRAIL_SAMPLES_DATA="${PROJECT_SOURCE_DIR}/samples/data"
                                            PATHRAIL_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output")
add_dependencies(test_cli pathrail)
