pathrail_add_test(test_batch test_batch.cpp)
