# The JSON rail-file reader and writer: round trips, one test per bad input, limits, atomic writes;
# and the plumbing the importers share (pathrail::import, with its internal headers).
pathrail_add_test(test_json test_json_roundtrip.cpp test_json_errors.cpp test_json_limits.cpp
                  test_json_files.cpp test_json_catalogue.cpp
                  test_rail_validate.cpp test_json_profile_timing.cpp test_json_follow_timing.cpp
                  test_import_plumbing.cpp test_json_channels.cpp json_test_helpers.cpp LIBS pathrail::json pathrail::import)
target_include_directories(test_json PRIVATE ${PROJECT_SOURCE_DIR}/importers/common/include)
