# Regression replay of the libFuzzer targets in the normal (gcc or clang) build: each target's
# LLVMFuzzerTestOneInput, compiled without -fsanitize=fuzzer, linked with replay_main.cpp and run
# over every file of tests/regress/<target>/ (minimized crashes and interesting inputs) and of its
# seed corpus tests/fuzz/corpus/<target>/. A property violation aborts, which fails the test.
function(pathrail_add_fuzz_replay target corpus)
  set(exe replay_${target})
  add_executable(${exe} replay_main.cpp ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_${target}.cpp)
  target_link_libraries(${exe} PRIVATE ${ARGN})
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
  pathrail_set_warnings(${exe})
  add_test(NAME regress_${target}
           COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/${target} ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/${corpus})
endfunction()

if(TARGET pathrail_json)
  pathrail_add_fuzz_replay(rail_json rail_json pathrail::json)
endif()
pathrail_add_fuzz_replay(builder_numerics builder_numerics pathrail::runtime)
pathrail_add_fuzz_replay(arc_length arc_length pathrail::runtime)
if(TARGET pathrail_gltf)
  pathrail_add_fuzz_replay(gltf_import gltf_import pathrail::gltf)
  pathrail_add_fuzz_replay(export_roundtrip export_roundtrip pathrail::gltf)
endif()
