# The JSON rail-file reader and writer: round trips, one test per bad input, limits, atomic writes.
pathrail_add_test(test_json test_json_roundtrip.cpp test_json_errors.cpp test_json_limits.cpp
                  test_json_files.cpp test_json_catalogue.cpp
                  test_rail_validate.cpp test_json_profile_timing.cpp test_json_follow_timing.cpp json_test_helpers.cpp LIBS pathrail::json)
