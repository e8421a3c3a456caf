# The areas' include rules (docs/architecture.md), checked on the sources, and the checker itself
# checked on a small tree that breaks three rules.
add_test(NAME architecture.includes_point_one_way
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
add_test(NAME architecture.check_refuses_wrong_includes
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/bad_tree -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(architecture.check_refuses_wrong_includes PROPERTIES
                     PASS_REGULAR_EXPRESSION "bad_motion.hpp: includes .*bad_rail.hpp: includes .*bad_importer.cpp: includes ")
