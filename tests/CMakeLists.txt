find_package(doctest CONFIG REQUIRED)
include(doctest)

# Generators, random paths, point sets, the quadrature oracle and the frame hash, shared with bench/.
add_subdirectory(fixtures)

# Shared main and doctest helpers (CHECK_VEC3_NEAR, assert guard, the fixtures under pathrail_test::)
# for every suite.
add_library(pathrail_test_support STATIC support/test_main.cpp support/test_helpers.cpp)
target_include_directories(pathrail_test_support PUBLIC support)
target_link_libraries(pathrail_test_support PUBLIC pathrail_fixtures pathrail::runtime pathrail::tools doctest::doctest)
pathrail_set_warnings(pathrail_test_support)

# pathrail_add_test(NAME sources... [LIBS libs...]): one doctest executable per area, every case its
# own ctest test, run from the tests/ folder so data paths are stable.
function(pathrail_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE pathrail_test_support ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE PATHRAIL_TEST_DATA="${CMAKE_CURRENT_FUNCTION_LIST_DIR}/data"
                                             PATHRAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  pathrail_set_warnings(${name})
  doctest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
endfunction()

# One executable per source area (runtime/src/{core,path,rail,motion}, tools/): test_core,
# test_path, test_rail, test_motion, test_tools.
add_subdirectory(core)
add_subdirectory(path)
add_subdirectory(rail)
add_subdirectory(motion)
add_subdirectory(tools)
add_subdirectory(editing)
if(TARGET pathrail_json AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/json/CMakeLists.txt)
  add_subdirectory(json)
endif()
if(TARGET pathrail)
  add_subdirectory(cli)
endif()
add_subdirectory(package)
add_subdirectory(hardening)
if(TARGET pathrail_gltf)
  add_subdirectory(gltf)
endif()
# Replay of the fuzz targets' regression inputs and seed corpora (tests/regress).
add_subdirectory(regress)
# The include directions of docs/architecture.md.
add_subdirectory(architecture)
