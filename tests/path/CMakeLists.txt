# path: Bézier segments, every path kind against independent oracles, validation, locating
# parameters and times, precision, properties of random paths, the bad-input catalogue, arc length
# (against the fixtures' Gauss-Kronrod oracle) and batch evaluation.
pathrail_add_test(test_path test_bezier.cpp test_kinds.cpp test_validate.cpp test_locate.cpp test_properties.cpp
                  test_precision.cpp test_path_catalogue.cpp oracles.cpp test_arclength.cpp
                  test_arclength_properties.cpp test_batch.cpp)
