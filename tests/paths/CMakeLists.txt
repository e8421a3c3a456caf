pathrail_add_test(test_paths test_kinds.cpp test_validate.cpp test_locate.cpp test_continuity.cpp
                  test_properties.cpp test_precision.cpp test_path_catalogue.cpp oracles.cpp)
