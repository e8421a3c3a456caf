add_executable(pathrail
  main.cpp
  cli_common.cpp
  rail_support.cpp
  cmd_inspect.cpp
  cmd_convert.cpp
  cmd_eval.cpp
  cmd_demo.cpp
)
target_link_libraries(pathrail PRIVATE pathrail::json)
target_compile_definitions(pathrail PRIVATE PATHRAIL_SAMPLES_DATA="${PROJECT_SOURCE_DIR}/samples/data")
pathrail_set_warnings(pathrail)
