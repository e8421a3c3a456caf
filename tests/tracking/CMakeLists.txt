# Rail tracking : nearest point, PathTracker, markers crossed between frames.
pathrail_add_test(test_tracking test_nearest_point.cpp test_tracker.cpp test_markers.cpp test_speed_profile.cpp
                  test_speed_profile_scurve.cpp test_speed_profile_curvature.cpp
                  test_auto_dolly.cpp)
