# Rail sampling : orientation modes, channels and timing, sampling contracts.
find_package(Threads REQUIRED)
pathrail_add_test(test_rails test_rail_orientation.cpp test_rail_channels.cpp test_rail_contracts.cpp
                  test_rail_profile_timing.cpp test_rail_follow_timing.cpp
                  test_rail_markers.cpp
                  LIBS Threads::Threads)
