# Benchmarks (PATHRAIL_BUILD_BENCH=ON; `make bench`). Not part of `make test`.
find_package(benchmark CONFIG REQUIRED)

# Flags of the raw-evaluation kernels: AVX2 + FMA (x86-64-v3), which valgrind 3.19 can decode, unlike
# the AVX-512 that -march=native picks on this machine. Override with -DPATHRAIL_BENCH_ARCH=...
set(PATHRAIL_BENCH_ARCH "-mavx2;-mfma" CACHE STRING "Target flags of the benchmark kernels")

# The fixtures shared with the tests (tests/fixtures: splitmix64, the walk and cube point sets and
# their Catmull-Rom paths, the Gauss-Kronrod accuracy reference), added here when the tests are off.
if(NOT TARGET pathrail_fixtures)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fixtures ${PROJECT_BINARY_DIR}/tests/fixtures)
endif()

# The peers, with the library's own flags (determinism: no contraction), so library-versus-peer
# timings compare like with like; the fixtures are built the same way.
add_library(pathrail_bench_support STATIC peers.cpp)
target_link_libraries(pathrail_bench_support PUBLIC pathrail::runtime pathrail_fixtures)
pathrail_set_warnings(pathrail_bench_support)
pathrail_set_determinism(pathrail_bench_support)

# The raw-evaluation kernels, one source compiled twice: with and without FP contraction.
foreach(mode fast off)
  add_library(pathrail_bench_kernels_${mode} OBJECT kernels.cpp)
  target_link_libraries(pathrail_bench_kernels_${mode} PRIVATE pathrail::runtime)
  target_compile_definitions(pathrail_bench_kernels_${mode} PRIVATE PATHRAIL_BENCH_NS=contract_${mode})
  target_compile_options(pathrail_bench_kernels_${mode} PRIVATE -O3 ${PATHRAIL_BENCH_ARCH} -ffp-contract=${mode})
  pathrail_set_warnings(pathrail_bench_kernels_${mode})
endforeach()

add_executable(bench_pathrail bench_pathrail.cpp $<TARGET_OBJECTS:pathrail_bench_kernels_fast>
                              $<TARGET_OBJECTS:pathrail_bench_kernels_off>)
target_link_libraries(bench_pathrail PRIVATE pathrail_bench_support benchmark::benchmark)
pathrail_set_warnings(bench_pathrail)
pathrail_set_determinism(bench_pathrail)

# Many rails on one path: build cost against one path bake, bytes per rail, a 65,536-rail file.
add_executable(bench_shared_rails bench_shared_rails.cpp live_bytes.cpp)
target_link_libraries(bench_shared_rails PRIVATE pathrail_bench_support pathrail::json benchmark::benchmark)
pathrail_set_warnings(bench_shared_rails)
pathrail_set_determinism(bench_shared_rails)

# Live edits: one PathEditor edit (move, insert, remove; with an rmf rail rebuilt on the result)
# against the full rebake it replaces, on 1,000- and 10,000-point walks; bytes per segment.
add_executable(bench_edit bench_edit.cpp live_bytes.cpp)
target_link_libraries(bench_edit PRIVATE pathrail_bench_support pathrail::tools benchmark::benchmark)
pathrail_set_warnings(bench_edit)
pathrail_set_determinism(bench_edit)

# Rail sampling: every orientation mode per call, with and without velocities, float and double,
# batches, and one frame of many rails through the frame job on 1 and 2 threads.
add_executable(bench_rail_sampling bench_rail_sampling.cpp)
target_link_libraries(bench_rail_sampling PRIVATE pathrail_bench_support benchmark::benchmark)
pathrail_set_warnings(bench_rail_sampling)
pathrail_set_determinism(bench_rail_sampling)

# Callgrind: instruction counts of the sample paths. A copy of the runtime built with -O3 -mavx2
# -mfma (its sources read from the runtime target, so the list stays in sync), a plain executable
# (no Google Benchmark) that runs each kernel a fixed number of times between CALLGRIND_TOGGLE_COLLECT
# markers, and a `bench_callgrind` script that `make bench` runs like the other bench_* programs.
find_path(PATHRAIL_CALLGRIND_INCLUDE valgrind/callgrind.h)
find_program(PATHRAIL_VALGRIND valgrind)
if(PATHRAIL_CALLGRIND_INCLUDE)
  get_target_property(runtime_sources pathrail_runtime SOURCES)
  get_target_property(runtime_dir pathrail_runtime SOURCE_DIR)
  set(avx2_sources "")
  foreach(source IN LISTS runtime_sources)
    if(NOT IS_ABSOLUTE "${source}")
      set(source "${runtime_dir}/${source}")
    endif()
    list(APPEND avx2_sources "${source}")
  endforeach()
  add_library(pathrail_runtime_avx2 STATIC ${avx2_sources})
  target_include_directories(pathrail_runtime_avx2 PRIVATE ${runtime_dir}/src PUBLIC ${runtime_dir}/include)
  target_compile_features(pathrail_runtime_avx2 PUBLIC cxx_std_17)
  target_link_libraries(pathrail_runtime_avx2 PUBLIC glm::glm Threads::Threads)
  target_compile_options(pathrail_runtime_avx2 PRIVATE -O3 ${PATHRAIL_BENCH_ARCH})
  pathrail_set_determinism(pathrail_runtime_avx2)

  # The shared fixtures as objects, linked against this copy of the runtime (not pathrail::runtime).
  add_executable(pathrail_callgrind callgrind_pathrail.cpp $<TARGET_OBJECTS:pathrail_fixtures_objects>
                                    $<TARGET_OBJECTS:pathrail_bench_kernels_fast>)
  target_include_directories(pathrail_callgrind PRIVATE ${PATHRAIL_CALLGRIND_INCLUDE} ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(pathrail_callgrind PRIVATE pathrail_runtime_avx2)
  target_compile_options(pathrail_callgrind PRIVATE -O3 ${PATHRAIL_BENCH_ARCH})
  pathrail_set_warnings(pathrail_callgrind)
  pathrail_set_determinism(pathrail_callgrind)

  if(PATHRAIL_VALGRIND)
    string(REPLACE ";" " " PATHRAIL_BENCH_ARCH_TEXT "${PATHRAIL_BENCH_ARCH}")
    configure_file(bench_callgrind.sh.in ${CMAKE_CURRENT_BINARY_DIR}/bench_callgrind @ONLY
                   FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ
                                    WORLD_EXECUTE)
  endif()
endif()

# Whole-process runs against three.js (npm, under Node): a driver program and the scripts beside it.
add_subdirectory(threejs)
