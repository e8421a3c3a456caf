# Determinism and degenerate geometry : golden hashes per path kind and orientation mode,
# thread counts, flush-to-zero, degenerate inputs, precision at large coordinates.
find_package(Threads REQUIRED)
pathrail_add_test(test_hardening hardening_fixture.cpp test_golden.cpp test_threads.cpp test_flush_to_zero.cpp test_degenerate.cpp
                  test_large_coordinates.cpp test_sampling_api.cpp test_budgets.cpp test_overflow.cpp
                  LIBS Threads::Threads)
