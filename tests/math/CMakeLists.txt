pathrail_add_test(test_math test_basis.cpp test_bezier.cpp)
