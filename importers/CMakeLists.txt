# The importers (docs/importers.md):
#   include/pathrail/   public headers, installed as they are: json.hpp, gltf.hpp, import.hpp
#   common/             pathrail::import, what the importers share: the file reader with its size
#                       limit and the atomic writer (common/src/posix_file.cpp, the only source
#                       that calls the operating system), the SAX limit pre-pass, ImportReport;
#                       common/include holds the importers' internal headers (never installed)
#   json/src/           pathrail::json, the rail-file reader and writer
#   gltf/src/           pathrail::gltf, glTF 2.0 import and export
find_package(nlohmann_json CONFIG REQUIRED)

set(_importers_public_include
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set(_importers_internal_include ${CMAKE_CURRENT_SOURCE_DIR}/common/include)

# pathrail::import: static, linked PUBLIC by pathrail::json and pathrail::gltf (their headers
# include pathrail/import.hpp). Position-independent so it also links into shared importers.
add_library(pathrail_import STATIC
  common/src/posix_file.cpp
  common/src/read_file_text.cpp
  common/src/sax_prepass.cpp
  common/src/import_report.cpp
)
add_library(pathrail::import ALIAS pathrail_import)
set_target_properties(pathrail_import PROPERTIES EXPORT_NAME import POSITION_INDEPENDENT_CODE ON)
target_compile_features(pathrail_import PUBLIC cxx_std_17)
target_include_directories(pathrail_import PUBLIC ${_importers_public_include}
                                           PRIVATE ${_importers_internal_include})
target_link_libraries(pathrail_import PUBLIC pathrail::runtime PRIVATE nlohmann_json::nlohmann_json)
pathrail_set_warnings(pathrail_import)
pathrail_set_determinism(pathrail_import)

add_library(pathrail_json
  json/src/json_values.cpp
  json/src/json_read_path.cpp
  json/src/json_read_rail.cpp
  json/src/json_read_file.cpp
  json/src/json_write.cpp
)
add_library(pathrail::json ALIAS pathrail_json)
set_target_properties(pathrail_json PROPERTIES EXPORT_NAME json)
target_compile_features(pathrail_json PUBLIC cxx_std_17)
target_include_directories(pathrail_json PUBLIC ${_importers_public_include}
                                         PRIVATE ${_importers_internal_include})
target_link_libraries(pathrail_json PUBLIC pathrail::import pathrail::runtime PRIVATE nlohmann_json::nlohmann_json)
pathrail_set_warnings(pathrail_json)
pathrail_set_determinism(pathrail_json)

# glTF 2.0 animation import/export (pathrail::gltf), on Debian's shared tinygltf 2.7.0: never define
# TINYGLTF_IMPLEMENTATION here.
find_package(TinyGLTF CONFIG)
if(TinyGLTF_FOUND)
  add_library(pathrail_gltf
    gltf/src/gltf_load.cpp
    gltf/src/gltf_sandbox.cpp
    gltf/src/gltf_prepass.cpp
    gltf/src/gltf_validate.cpp
    gltf/src/gltf_glb.cpp
    gltf/src/gltf_accessors.cpp
    gltf/src/gltf_convert_nodes.cpp
    gltf/src/gltf_convert_animations.cpp
    gltf/src/gltf_frame.cpp
    gltf/src/gltf_sample.cpp
    gltf/src/gltf_player.cpp
    gltf/src/gltf_rail.cpp
    gltf/src/gltf_export.cpp
  )
  add_library(pathrail::gltf ALIAS pathrail_gltf)
  set_target_properties(pathrail_gltf PROPERTIES EXPORT_NAME gltf)
  target_compile_features(pathrail_gltf PUBLIC cxx_std_17)
  target_include_directories(pathrail_gltf PUBLIC ${_importers_public_include}
                                           PRIVATE ${_importers_internal_include})
  target_link_libraries(pathrail_gltf PUBLIC pathrail::import pathrail::runtime
                                      PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
  pathrail_set_warnings(pathrail_gltf)
  pathrail_set_determinism(pathrail_gltf)
endif()
