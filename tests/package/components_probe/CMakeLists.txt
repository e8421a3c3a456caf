# Configure-only probe of the package's components (run_components.cmake): calls
# find_package(pathrail CONFIG <PROBE_ARGS>) and, with PROBE_ARGS2, a second time, then reports
# what was found and which pathrail targets exist. Arguments are separated by ','.
cmake_minimum_required(VERSION 3.25)
# CXX, not NONE: without a language CMake knows no library architecture, and Debian keeps
# TinyGLTF's config under /usr/lib/<arch>/cmake.
project(pathrail_components_probe LANGUAGES CXX)
if(PROBE_OLD_POLICIES)
  cmake_policy(VERSION 3.1)  # a consumer with an old cmake_minimum_required (no IN_LIST)
endif()
string(REPLACE "," ";" _args "${PROBE_ARGS}")
find_package(pathrail CONFIG ${_args})
if(PROBE_ARGS2)
  string(REPLACE "," ";" _args "${PROBE_ARGS2}")
  find_package(pathrail CONFIG ${_args})
endif()
set(_report "pathrail_FOUND=${pathrail_FOUND}")
set(_targets "")
foreach(_c runtime tools import json gltf)
  string(APPEND _report " ${_c}=${pathrail_${_c}_FOUND}")
  if(TARGET pathrail::${_c})
    string(APPEND _targets " ${_c}")
  endif()
endforeach()
message(STATUS "PROBE ${_report} targets:${_targets};")
if(NOT pathrail_FOUND)
  message(STATUS "PROBE message: ${pathrail_NOT_FOUND_MESSAGE}")
endif()
