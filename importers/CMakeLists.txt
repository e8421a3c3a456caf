find_package(nlohmann_json CONFIG REQUIRED)

add_library(pathrail_json
  src/json_read.cpp
  src/json_write.cpp
  src/atomic_file.cpp
)
add_library(pathrail::json ALIAS pathrail_json)
set_target_properties(pathrail_json PROPERTIES EXPORT_NAME json)
target_compile_features(pathrail_json PUBLIC cxx_std_17)
target_include_directories(pathrail_json PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pathrail_json PUBLIC pathrail::runtime PRIVATE nlohmann_json::nlohmann_json)
pathrail_set_warnings(pathrail_json)
pathrail_set_determinism(pathrail_json)

# glTF 2.0 animation import/export (pathrail::gltf), on Debian's shared tinygltf 2.7.0: never define
# TINYGLTF_IMPLEMENTATION here.
find_package(TinyGLTF CONFIG)
if(TinyGLTF_FOUND)
  add_library(pathrail_gltf
    src/gltf_load.cpp
    src/gltf_sample.cpp
    src/gltf_rail.cpp
    src/gltf_export.cpp
  )
  add_library(pathrail::gltf ALIAS pathrail_gltf)
  set_target_properties(pathrail_gltf PROPERTIES EXPORT_NAME gltf)
  target_compile_features(pathrail_gltf PUBLIC cxx_std_17)
  target_include_directories(pathrail_gltf PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(pathrail_gltf PUBLIC pathrail::json pathrail::runtime
                                      PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
  pathrail_set_warnings(pathrail_gltf)
  pathrail_set_determinism(pathrail_gltf)
endif()
