# Live edits (PathEditor, rebuild_path, RotationMinimizingFrames::edited): every edit against a
# full build of the edited raw path, bit for bit, on random paths of every kind under random
# sequences of edits; shared chunks; bad edits.
pathrail_add_test(test_editing test_path_editor.cpp test_edit_errors.cpp LIBS pathrail::tools)
