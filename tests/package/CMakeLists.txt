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

# Install this build, then build and run a consumer with find_package(pathrail CONFIG REQUIRED).
if(PATHRAIL_INSTALL)
  add_test(NAME package.find_package_consumer
           COMMAND ${CMAKE_COMMAND} -DPATHRAIL_BUILD=${PROJECT_BINARY_DIR} -DWORK=${_work}/consumer
                   -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DGENERATOR=${CMAKE_GENERATOR}
                   -DSANITIZE=${PATHRAIL_SANITIZE} -DCONFIG=$<CONFIG>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  set_tests_properties(package.find_package_consumer PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()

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
