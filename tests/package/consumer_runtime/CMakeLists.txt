# A consumer that asks only for the runtime (and, with CONSUMER_WITH_TOOLS, the tools): it must
# configure, build and run on a machine without tinygltf and nlohmann-json (run_consumer.cmake
# passes -DCMAKE_DISABLE_FIND_PACKAGE_TinyGLTF=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON)
# against a package built with every importer.
cmake_minimum_required(VERSION 3.25)
project(pathrail_runtime_consumer LANGUAGES CXX)
option(CONSUMER_WITH_TOOLS "Also ask for and link pathrail::tools" OFF)

if(CONSUMER_WITH_TOOLS)
  find_package(pathrail CONFIG REQUIRED COMPONENTS runtime tools)
else()
  find_package(pathrail CONFIG REQUIRED COMPONENTS runtime)
endif()

# Only the requested components' targets exist, and no importer package was looked for.
if(NOT pathrail_runtime_FOUND OR NOT TARGET pathrail::runtime)
  message(FATAL_ERROR "pathrail::runtime missing (pathrail_runtime_FOUND=${pathrail_runtime_FOUND})")
endif()
if(CONSUMER_WITH_TOOLS AND (NOT pathrail_tools_FOUND OR NOT TARGET pathrail::tools))
  message(FATAL_ERROR "pathrail::tools missing (pathrail_tools_FOUND=${pathrail_tools_FOUND})")
endif()
if(NOT CONSUMER_WITH_TOOLS AND TARGET pathrail::tools)
  message(FATAL_ERROR "pathrail::tools defined although only the runtime was asked for")
endif()
foreach(_unwanted pathrail::import pathrail::json pathrail::gltf nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
  if(TARGET ${_unwanted})
    message(FATAL_ERROR "${_unwanted} defined although only runtime/tools were asked for")
  endif()
endforeach()

add_executable(consumer_runtime main.cpp)
target_link_libraries(consumer_runtime PRIVATE pathrail::runtime)
if(CONSUMER_WITH_TOOLS)
  target_link_libraries(consumer_runtime PRIVATE pathrail::tools)
  target_compile_definitions(consumer_runtime PRIVATE CONSUMER_WITH_TOOLS)
endif()
