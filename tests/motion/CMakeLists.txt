# motion: nearest point and the tracker, auto-dolly and follow tracks, speed profiles (trapezoid,
# S-curve, curvature-limited).
pathrail_add_test(test_motion test_nearest_point.cpp test_tracker.cpp test_auto_dolly.cpp test_speed_profile.cpp
                  test_speed_profile_scurve.cpp test_speed_profile_curvature.cpp)
