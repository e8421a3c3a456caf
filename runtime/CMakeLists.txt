add_library(pathrail_runtime
  src/assert.cpp
  src/status.cpp
  src/names.cpp
  src/raw_path.cpp
  src/raw_rail.cpp
  src/rail_check.cpp
  src/basis.cpp
  src/bezier.cpp
  src/path_builder.cpp
  src/baked_path.cpp
  src/continuity.cpp
  src/baked_rail.cpp
  src/rail_batch.cpp
  src/frames.cpp
  src/transform.cpp
  src/curves_1d.cpp
  src/arc_length.cpp
  src/bezier_export.cpp
  src/forward_difference.cpp
  src/flatten.cpp
  src/subdivision_curve.cpp
  src/svg.cpp
  src/detail/arc_length_quadrature.cpp
  src/batch_eval.cpp
  src/nearest_point.cpp src/markers.cpp src/speed_profile.cpp
  src/scurve_profile.cpp src/curvature_profile.cpp src/rail_profile.cpp
  src/auto_dolly.cpp
)
add_library(pathrail::runtime ALIAS pathrail_runtime)
set_target_properties(pathrail_runtime PROPERTIES EXPORT_NAME runtime OUTPUT_NAME pathrail_runtime)
target_compile_features(pathrail_runtime PUBLIC cxx_std_17)
target_include_directories(pathrail_runtime PRIVATE src)
target_include_directories(pathrail_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pathrail_runtime PUBLIC glm::glm)
pathrail_set_warnings(pathrail_runtime)
pathrail_set_determinism(pathrail_runtime)
if(PATHRAIL_NO_EXCEPTIONS)
  target_compile_options(pathrail_runtime PRIVATE -fno-exceptions -fno-rtti)
endif()
if(PATHRAIL_ENABLE_ASSERTS)
  target_compile_definitions(pathrail_runtime PUBLIC PATHRAIL_ENABLE_ASSERTS)
endif()
