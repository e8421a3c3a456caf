# Packaging and configuration checks, run as ctest tests.

# Every public header compiles on its own as strict C++17.
file(GLOB_RECURSE _public_headers CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/runtime/include/pathrail/*.hpp
     ${PROJECT_SOURCE_DIR}/tools/include/pathrail/*.hpp
     ${PROJECT_SOURCE_DIR}/importers/include/pathrail/*.hpp)
set(_header_sources)
foreach(header ${_public_headers})
  file(RELATIVE_PATH _name ${PROJECT_SOURCE_DIR} ${header})
  string(REGEX REPLACE "[/.]" "_" _name "${_name}")
  set(_source ${CMAKE_CURRENT_BINARY_DIR}/header_check/${_name}.cpp)
  file(CONFIGURE OUTPUT ${_source} CONTENT "#include \"${header}\"\n#include \"${header}\"\n")
  list(APPEND _header_sources ${_source})
endforeach()
add_library(pathrail_header_check_cxx17 OBJECT ${_header_sources})
target_link_libraries(pathrail_header_check_cxx17 PRIVATE pathrail::runtime pathrail::tools doctest::doctest)
target_include_directories(pathrail_header_check_cxx17 PRIVATE ${PROJECT_SOURCE_DIR}/importers/include)
set_target_properties(pathrail_header_check_cxx17 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
pathrail_set_warnings(pathrail_header_check_cxx17)

set(_work ${CMAKE_CURRENT_BINARY_DIR}/work)

# Install this build, then build and run consumers against it: the full one (find_package without
# COMPONENTS, pathrail::json), one asking only for the runtime and one for runtime + tools, both
# with the importers' packages disabled (a machine without tinygltf and nlohmann-json); then the
# components' finding and failing, configure only (run_components.cmake).
if(PATHRAIL_INSTALL)
  set(_no_importer_packages "-DCMAKE_DISABLE_FIND_PACKAGE_TinyGLTF=ON|-DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON")
  set(_consumer_common -DPATHRAIL_BUILD=${PROJECT_BINARY_DIR} -DGENERATOR=${CMAKE_GENERATOR}
                       -DSANITIZE=${PATHRAIL_SANITIZE} -DCONFIG=$<CONFIG>)
  if(TARGET pathrail_json)
    add_test(NAME package.find_package_consumer
             COMMAND ${CMAKE_COMMAND} ${_consumer_common} -DWORK=${_work}/consumer
                     -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
    set_tests_properties(package.find_package_consumer PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
  endif()
  add_test(NAME package.runtime_only_consumer
           COMMAND ${CMAKE_COMMAND} ${_consumer_common} -DWORK=${_work}/consumer_runtime
                   -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer_runtime
                   "-DCONSUMER_ARGS=${_no_importer_packages}" -DEXECUTABLE=consumer_runtime
                   "-DEXPECT=length 7, at 5: \\(3, 2, 0\\)"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  add_test(NAME package.runtime_tools_consumer
           COMMAND ${CMAKE_COMMAND} ${_consumer_common} -DWORK=${_work}/consumer_tools
                   -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer_runtime
                   "-DCONSUMER_ARGS=${_no_importer_packages}|-DCONSUMER_WITH_TOOLS=ON" -DEXECUTABLE=consumer_runtime
                   "-DEXPECT=joins 1, knot 1: C0 G0"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  set(_have_json OFF)
  set(_have_gltf OFF)
  if(TARGET pathrail_json)
    set(_have_json ON)
  endif()
  if(TARGET pathrail_gltf)
    set(_have_gltf ON)
  endif()
  add_test(NAME package.components
           COMMAND ${CMAKE_COMMAND} ${_consumer_common} -DWORK=${_work}/components
                   -DPROBE_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/components_probe -DHAVE_JSON=${_have_json} -DHAVE_GLTF=${_have_gltf}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_components.cmake)
  set_tests_properties(package.runtime_only_consumer package.runtime_tools_consumer package.components
                       PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()

# Result<T>::value() on an error: the assert handler, then abort, whatever the build type. Built
# with PATHRAIL_ASSERT on and with it off (test_result_value.cpp sets NDEBUG itself), so one ctest
# run covers both.
foreach(_asserts on off)
  set(_name test_result_value_asserts_${_asserts})
  add_executable(${_name} test_result_value.cpp)
  target_link_libraries(${_name} PRIVATE pathrail::runtime doctest::doctest)
  if(_asserts STREQUAL "on")
    target_compile_definitions(${_name} PRIVATE PATHRAIL_TEST_ASSERTS=1)
  else()
    target_compile_definitions(${_name} PRIVATE PATHRAIL_TEST_ASSERTS=0)
  endif()
  pathrail_set_warnings(${_name})
  add_test(NAME package.result_value_asserts_${_asserts} COMMAND ${_name})
  set_tests_properties(package.result_value_asserts_${_asserts} PROPERTIES TIMEOUT 60)
endforeach()

# The runtime builds with -fno-exceptions -fno-rtti and warnings as errors (with clang when present,
# so both compilers are exercised).
find_program(PATHRAIL_CLANGXX NAMES clang++-14 clang++)
set(_noexcept_compiler ${CMAKE_CXX_COMPILER})
if(PATHRAIL_CLANGXX)
  set(_noexcept_compiler ${PATHRAIL_CLANGXX})
endif()
add_test(NAME package.runtime_no_exceptions_no_rtti
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${_work}/noexcept
                 -DGENERATOR=${CMAKE_GENERATOR} -DCOMPILER=${_noexcept_compiler}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_noexcept_build.cmake)
set_tests_properties(package.runtime_no_exceptions_no_rtti PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# Every library (runtime, tools, importers) builds with g++ at -O3 (Release) with -Werror: g++'s
# optimizer finds warnings (-Warray-bounds, -Wstringop-*) that -O0 and clang do not. About a minute
# on 2 cores.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(PATHRAIL_GXX ${CMAKE_CXX_COMPILER})
else()
  find_program(PATHRAIL_GXX NAMES g++-12 g++)
endif()
if(PATHRAIL_GXX)
  add_test(NAME package.libraries_gcc_O3_werror
           COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${_work}/gcc_O3_werror
                   -DGENERATOR=${CMAKE_GENERATOR} -DCOMPILER=${PATHRAIL_GXX} -DNO_EXCEPTIONS=OFF
                   -DJSON=${PATHRAIL_BUILD_JSON} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_noexcept_build.cmake)
  set_tests_properties(package.libraries_gcc_O3_werror PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
endif()
