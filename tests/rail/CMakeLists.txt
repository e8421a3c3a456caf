# rail: orientation modes, channels and timing (profile and follow timings too), sampling contracts
# (no allocation, 8 threads bit for bit, golden hashes) and batch sampling, markers and the markers
# crossed between frames, rails sharing one baked path and frame table, key anchors (knot, ratio), cubic-c1 rotation keys (C1 in distance). The thread test runs under ThreadSanitizer (make test-tsan).
find_package(Threads REQUIRED)
pathrail_add_test(test_rail test_rail_orientation.cpp test_rail_channels.cpp test_rail_contracts.cpp
                  test_rail_profile_timing.cpp test_rail_follow_timing.cpp test_rail_markers.cpp
                  test_markers_crossed.cpp test_rail_frames_shared.cpp test_rail_sharing.cpp
                  test_rail_key_anchors.cpp test_rail_rotation_c1.cpp
                  LIBS Threads::Threads)
# The cubic-c1 rotation test's rail-file cases, where the JSON importer is built.
if(TARGET pathrail_json)
  target_link_libraries(test_rail PRIVATE pathrail::json)
  target_compile_definitions(test_rail PRIVATE PATHRAIL_TEST_HAS_JSON=1)
endif()
