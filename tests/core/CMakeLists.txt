# core: Transform (to_mat4, the float form, the quaternion layout).
pathrail_add_test(test_core test_transform.cpp)
