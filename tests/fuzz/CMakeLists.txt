# libFuzzer targets (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DPATHRAIL_BUILD_FUZZ=ON.
# `make fuzz-smoke` builds them in build-fuzz and runs each for a short, fixed budget; `make fuzz`
# runs them longer. The same sources are compiled without libFuzzer by tests/regress (the replay of
# tests/regress/<target>/ and the seed corpora in the normal build), so they must stay plain C++17.
function(pathrail_add_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

pathrail_add_fuzz_target(fuzz_rail_json pathrail::json)
pathrail_add_fuzz_target(fuzz_builder_numerics pathrail::runtime)
pathrail_add_fuzz_target(fuzz_arc_length pathrail::runtime)
if(TARGET pathrail_gltf)
  pathrail_add_fuzz_target(fuzz_gltf_import pathrail::gltf)
  pathrail_add_fuzz_target(fuzz_export_roundtrip pathrail::gltf)
endif()
