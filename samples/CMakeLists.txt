# The pathrail tool reads rail files and glTF: it needs both importers (PATHRAIL_BUILD_JSON, and
# tinygltf found). Without them only the hello_rail example is built.
set(PATHRAIL_HAVE_TOOL OFF)
if(TARGET pathrail_json AND TARGET pathrail_gltf)
  set(PATHRAIL_HAVE_TOOL ON)
  add_subdirectory(pathrail)
else()
  message(STATUS "pathrail: the pathrail tool needs pathrail::json and pathrail::gltf; it is not built")
endif()

# The README's C++ example, built and run as a test.
add_executable(pathrail_hello_rail hello_rail/main.cpp)
target_link_libraries(pathrail_hello_rail PRIVATE pathrail::runtime)
pathrail_set_warnings(pathrail_hello_rail)
if(PATHRAIL_BUILD_TESTS)
  add_test(NAME sample.hello_rail COMMAND pathrail_hello_rail)
  set_tests_properties(sample.hello_rail PROPERTIES PASS_REGULAR_EXPRESSION "rail length 12\\.[0-9]+, duration 6\\.[0-9]+ s")
  if(PATHRAIL_HAVE_TOOL)
    add_test(NAME sample.demo COMMAND pathrail demo --out ${CMAKE_CURRENT_BINARY_DIR}/demo-test)
    set_tests_properties(sample.demo PROPERTIES PASS_REGULAR_EXPRESSION "camera.samples.csv")
  endif()
endif()
