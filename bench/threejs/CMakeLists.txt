# bench_threejs_driver: the C++ side of the whole-process comparison with three.js (get_point_at.mjs; README.md).
# Built like the library (its warnings and determinism flags, the build type's optimisation, no -march);
# three.js is installed by hand with npm, never at build time.
add_executable(bench_threejs_driver uniform_positions.cpp)
target_link_libraries(bench_threejs_driver PRIVATE pathrail::runtime pathrail_fixtures)
pathrail_set_warnings(bench_threejs_driver)
pathrail_set_determinism(bench_threejs_driver)
