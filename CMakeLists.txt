cmake_minimum_required(VERSION 3.25)
project(pathrail VERSION 0.1.0 LANGUAGES CXX)

# Options default on only when pathrail is the top-level project (as fmt does), so an engine that
# adds us with add_subdirectory() gets the library alone.
option(PATHRAIL_BUILD_TESTS "Build the doctest suites" ${PROJECT_IS_TOP_LEVEL})
option(PATHRAIL_BUILD_SAMPLES "Build the pathrail command-line tool and demos" ${PROJECT_IS_TOP_LEVEL})
option(PATHRAIL_INSTALL "Generate the install target and package config" ${PROJECT_IS_TOP_LEVEL})
option(PATHRAIL_BUILD_BENCH "Build the Google Benchmark programs" OFF)
option(PATHRAIL_BUILD_JSON "Build the JSON rail-file importer (pathrail::json)" ON)
option(PATHRAIL_BUILD_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
option(PATHRAIL_NO_EXCEPTIONS "Build the runtime with -fno-exceptions -fno-rtti" OFF)
option(PATHRAIL_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(PATHRAIL_ENABLE_ASSERTS "Keep PATHRAIL_ASSERT on in release builds" OFF)
set(PATHRAIL_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(PathrailWarnings)

find_package(glm CONFIG REQUIRED)

if(PATHRAIL_SANITIZE)
  add_compile_options(-fsanitize=${PATHRAIL_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${PATHRAIL_SANITIZE})
endif()

add_subdirectory(runtime)
add_subdirectory(tools)
if(PATHRAIL_BUILD_JSON)
  add_subdirectory(importers)
endif()
if(PATHRAIL_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(PATHRAIL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PATHRAIL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PATHRAIL_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(PATHRAIL_INSTALL)
  include(PathrailInstall)
endif()

message(STATUS "pathrail ${PROJECT_VERSION}: tests=${PATHRAIL_BUILD_TESTS} samples=${PATHRAIL_BUILD_SAMPLES} "
               "install=${PATHRAIL_INSTALL} bench=${PATHRAIL_BUILD_BENCH} json=${PATHRAIL_BUILD_JSON} "
               "no_exceptions=${PATHRAIL_NO_EXCEPTIONS} sanitize='${PATHRAIL_SANITIZE}'")
