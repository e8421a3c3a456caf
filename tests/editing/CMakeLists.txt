# Live edits (PathEditor, rebuild_path, RotationMinimizingFrames::edited): every edit against a
# full build of the edited raw path, bit for bit, on random paths of every kind under random
# sequences of edits; shared chunks; bad edits.
pathrail_add_test(test_editing test_path_editor.cpp test_edit_errors.cpp test_edit_threads.cpp LIBS pathrail::tools)
# The recorded frames of tests/data/before_edits are read through the rail file reader.
if(TARGET pathrail_json)
  target_sources(test_editing PRIVATE test_before_edits.cpp)
  target_link_libraries(test_editing PRIVATE pathrail::json)
endif()
