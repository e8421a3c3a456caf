# pathrail::tools: authoring and analysis on top of the runtime (continuity, basis conversion,
# flattening, forward differencing, subdivision curves, SVG pictures, doctest checks for engines'
# own tests). An engine that links only pathrail::runtime gets none of it.
add_library(pathrail_tools
  src/basis.cpp
  src/continuity.cpp
  src/flatten.cpp
  src/forward_difference.cpp
  src/path_editor.cpp
  src/subdivision_curve.cpp
  src/svg.cpp
  src/svg_canvas.cpp
  src/svg_layers.cpp
  src/svg_scene.cpp
)
add_library(pathrail::tools ALIAS pathrail_tools)
set_target_properties(pathrail_tools PROPERTIES EXPORT_NAME tools OUTPUT_NAME pathrail_tools)
target_compile_features(pathrail_tools PUBLIC cxx_std_17)
# The runtime's private small-math header (runtime/src/detail) is shared, not installed.
target_include_directories(pathrail_tools PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
target_include_directories(pathrail_tools PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pathrail_tools PUBLIC pathrail::runtime)
pathrail_set_warnings(pathrail_tools)
pathrail_set_determinism(pathrail_tools)
if(PATHRAIL_NO_EXCEPTIONS)
  target_compile_options(pathrail_tools PRIVATE -fno-exceptions -fno-rtti)
endif()
