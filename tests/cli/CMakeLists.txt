# nlohmann-json (header-only) lets the tracking tests parse the CLI's JSON output independently.
find_package(nlohmann_json CONFIG REQUIRED)
pathrail_add_test(test_cli test_cli.cpp test_cli_tracking.cpp test_cli_catalogue.cpp test_cli_follow.cpp test_cli_edit.cpp
                  test_cli_budgets.cpp test_cli_io.cpp test_cli_names.cpp cli_runner.cpp
                  LIBS pathrail::json pathrail::tools nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE PATHRAIL_CLI="$<TARGET_FILE:pathrail>"
                                            PATHRAIL_SAMPLES_DATA="${PROJECT_SOURCE_DIR}/samples/data"
                                            PATHRAIL_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output")
add_dependencies(test_cli pathrail)

# Preloaded into pathrail by test_cli_io.cpp: allocation failures and a SIGTERM in the middle of an
# -o write, on demand (fault_shim.cpp). Not instrumented: it only forwards to malloc and fsync.
if(NOT WIN32)
  add_library(pathrail_fault_shim SHARED fault_shim.cpp)
  target_compile_options(pathrail_fault_shim PRIVATE -fno-sanitize=all)
  target_link_options(pathrail_fault_shim PRIVATE -fno-sanitize=all)
  add_dependencies(test_cli pathrail_fault_shim)
  target_compile_definitions(test_cli PRIVATE PATHRAIL_FAULT_SHIM="$<TARGET_FILE:pathrail_fault_shim>")
endif()

# Every CLI output on the shipped examples (exit code, stdout, stderr, every file written) byte for
# byte against cli_outputs/expected/, recorded before the source restructuring; the cases and how to
# regenerate the expectations are in cli_outputs/cases.txt. Runs from the repository root.
if(NOT WIN32)
  add_test(NAME cli_outputs_byte_identical
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_outputs/run_cases.sh --root ${PROJECT_SOURCE_DIR}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/cli_outputs.work $<TARGET_FILE:pathrail>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_outputs_byte_identical PROPERTIES TIMEOUT 300)
endif()
