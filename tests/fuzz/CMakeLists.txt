# libFuzzer targets (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DPATHRAIL_BUILD_FUZZ=ON.
# `make fuzz-smoke` builds them in build-fuzz and runs each for a short, fixed budget.
add_executable(fuzz_rail_json fuzz_rail_json.cpp)
target_link_libraries(fuzz_rail_json PRIVATE pathrail::json)
target_compile_options(fuzz_rail_json PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_rail_json PRIVATE -fsanitize=fuzzer)
