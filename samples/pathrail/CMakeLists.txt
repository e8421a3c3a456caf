find_package(nlohmann_json CONFIG REQUIRED)
add_executable(pathrail
  main.cpp
  cli_common.cpp
  cli_output.cpp
  cli_signals.cpp
  cli_activity.cpp
  rail_support.cpp
  cmd_inspect.cpp
  cmd_convert.cpp
  cmd_eval.cpp
  cmd_demo.cpp
  cmd_sample.cpp
  sample_table.cpp
  output_stream.cpp
  budget_options.cpp
  cmd_compare.cpp
  cmd_flatten.cpp
  cmd_subdivide.cpp
  cmd_edit.cpp
  drawing_support.cpp
  svg_export.cpp
  cmd_gltf.cpp
  cmd_gltf_inspect.cpp
)
target_link_libraries(pathrail PRIVATE pathrail::tools pathrail::json pathrail::gltf nlohmann_json::nlohmann_json)
target_compile_definitions(pathrail PRIVATE PATHRAIL_SAMPLES_DATA="${PROJECT_SOURCE_DIR}/samples/data")
pathrail_set_warnings(pathrail)
