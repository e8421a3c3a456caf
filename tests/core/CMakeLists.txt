# core: Transform (to_mat4, the float form, the quaternion layout), printable text in messages.
pathrail_add_test(test_core test_transform.cpp test_printable.cpp)
