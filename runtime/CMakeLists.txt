# pathrail::runtime: what an engine samples every frame. Four areas, one target; headers point one
# way (docs/architecture.md): core <- path <- motion <- rail. Authoring and analysis code is in
# pathrail::tools (tools/), never here.
add_library(pathrail_runtime
  # core: status, assert, transform, worker pool, printable text
  src/core/assert.cpp
  src/core/status.cpp
  src/core/printable.cpp
  src/core/transform.cpp
  src/core/worker_pool.cpp
  # path: kinds, raw path, builder, baked path, arc length, Bézier
  src/path/path_kind.cpp
  src/path/raw_path.cpp
  src/path/bezier.cpp
  src/path/path_builder.cpp
  src/path/baked_path.cpp
  src/path/arc_length.cpp
  src/path/bezier_export.cpp
  src/path/batch_eval.cpp
  src/detail/arc_length_quadrature.cpp
  # motion: speed profiles, nearest point and tracking, auto-dolly
  src/motion/speed_profile.cpp
  src/motion/scurve_profile.cpp
  src/motion/curvature_profile.cpp
  src/motion/rail_profile.cpp
  src/motion/nearest_point.cpp
  src/motion/auto_dolly.cpp
  # rail: raw rail, rail builder, baked rail, rail set, frames, channels, markers, key anchors, batch
  src/rail/rail_modes.cpp
  src/rail/raw_rail.cpp
  src/rail/rail_check.cpp
  src/rail/rail_builder.cpp
  src/rail/baked_rail.cpp
  src/rail/rail_set.cpp
  src/rail/frames.cpp
  src/rail/curves_1d.cpp
  src/rail/markers.cpp
  src/rail/key_anchors.cpp
  src/rail/rail_batch.cpp
  src/rail/rail_jobs.cpp
  src/rail/time_channels.cpp
)
add_library(pathrail::runtime ALIAS pathrail_runtime)
set_target_properties(pathrail_runtime PROPERTIES EXPORT_NAME runtime OUTPUT_NAME pathrail_runtime)
target_compile_features(pathrail_runtime PUBLIC cxx_std_17)
target_include_directories(pathrail_runtime PRIVATE src)
target_include_directories(pathrail_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)  # WorkerPool
target_link_libraries(pathrail_runtime PUBLIC glm::glm Threads::Threads)
pathrail_set_warnings(pathrail_runtime)
pathrail_set_determinism(pathrail_runtime)
if(PATHRAIL_NO_EXCEPTIONS)
  target_compile_options(pathrail_runtime PRIVATE -fno-exceptions -fno-rtti)
endif()
if(PATHRAIL_ENABLE_ASSERTS)
  target_compile_definitions(pathrail_runtime PUBLIC PATHRAIL_ENABLE_ASSERTS)
endif()
