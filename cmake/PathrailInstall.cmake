# Install rules and the package config. The package has components, one exported targets file each
# (pathrail-<component>-targets.cmake):
#   runtime  pathrail::runtime                       needs glm
#   tools    pathrail::tools                         needs runtime
#   import   pathrail::import (when it is built)     shared importer plumbing, part of json and gltf
#   json     pathrail::json                          needs runtime (+ import), nlohmann_json
#   gltf     pathrail::gltf                          needs json/import/runtime as it links them, TinyGLTF
# Which components and packages each one needs is read here from the targets' link libraries (a
# static library's private dependencies too: its consumers link them), so pathrailConfig.cmake finds
# only what the requested components need: COMPONENTS runtime works without tinygltf and
# nlohmann-json on the consumer's machine.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PATHRAIL_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/pathrail")

# Every component and its targets, in dependency order (a component links only those before it).
set(_pathrail_all_components runtime tools import json gltf)
set(_pathrail_targets_runtime pathrail_runtime)
set(_pathrail_targets_tools pathrail_tools)
set(_pathrail_targets_import pathrail_import)
set(_pathrail_targets_json pathrail_json)
set(_pathrail_targets_gltf pathrail_gltf)

# The package that defines an imported target, by its namespace, and how the config finds it. A
# target linked from another namespace stops the configure here: add its package to this table.
set(_pathrail_package_glm glm)
set(_pathrail_package_nlohmann_json nlohmann_json)
set(_pathrail_package_TinyGLTF TinyGLTF)
set(_pathrail_package_Threads Threads)
set(_pathrail_find_args_glm CONFIG)
set(_pathrail_find_args_nlohmann_json CONFIG)
set(_pathrail_find_args_TinyGLTF CONFIG)
set(_pathrail_find_args_Threads "")

set(_pathrail_components)  # the components this build installs
foreach(_comp IN LISTS _pathrail_all_components)
  set(_have TRUE)
  foreach(_target IN LISTS _pathrail_targets_${_comp})
    if(NOT TARGET ${_target})
      set(_have FALSE)
    endif()
  endforeach()
  if(_have)
    list(APPEND _pathrail_components ${_comp})
    foreach(_target IN LISTS _pathrail_targets_${_comp})
      set(_pathrail_component_of_${_target} ${_comp})
    endforeach()
  endif()
endforeach()

# _pathrail_component_deps(comp): sets _pathrail_requires_<comp> (the other components it needs,
# transitively, in dependency order) and _pathrail_packages_<comp> (the packages its own targets
# link; the config finds those of every needed component).
function(_pathrail_component_deps comp)
  set(requires)
  set(packages)
  foreach(target IN LISTS _pathrail_targets_${comp})
    get_target_property(type ${target} TYPE)
    get_target_property(libs ${target} INTERFACE_LINK_LIBRARIES)
    if(NOT libs)
      set(libs)
    endif()
    if(type STREQUAL "STATIC_LIBRARY" OR type STREQUAL "OBJECT_LIBRARY")
      get_target_property(private ${target} LINK_LIBRARIES)
      if(private)
        list(APPEND libs ${private})
      endif()
    endif()
    foreach(lib IN LISTS libs)
      if(lib MATCHES "^\\$<BUILD_INTERFACE:" OR lib MATCHES "^\\$<BUILD_LOCAL_INTERFACE:")
        continue()  # not part of the installed package
      endif()
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" lib "${lib}")
      string(REGEX REPLACE "^\\$<INSTALL_INTERFACE:(.*)>$" "\\1" lib "${lib}")
      if(TARGET ${lib})
        get_target_property(aliased ${lib} ALIASED_TARGET)
        if(aliased)
          set(lib ${aliased})
        endif()
      endif()
      if(DEFINED _pathrail_component_of_${lib})
        if(NOT _pathrail_component_of_${lib} STREQUAL comp)
          list(APPEND requires ${_pathrail_component_of_${lib}} ${_pathrail_requires_${_pathrail_component_of_${lib}}})
        endif()
      elseif(lib MATCHES "^pathrail(_|::)")
        message(FATAL_ERROR "PathrailInstall: ${target} links ${lib}, which is in no package component "
                            "(cmake/PathrailInstall.cmake lists them)")
      elseif(lib MATCHES "^([A-Za-z0-9_.+-]+)::")
        set(ns ${CMAKE_MATCH_1})
        if(NOT DEFINED _pathrail_package_${ns})
          message(FATAL_ERROR "PathrailInstall: ${target} links ${lib}; add the package that defines "
                              "${ns}:: to the table in cmake/PathrailInstall.cmake so the config finds it")
        endif()
        list(APPEND packages ${_pathrail_package_${ns}})
      endif()
      # Anything else (a system library by name, a linker flag) needs nothing found.
    endforeach()
  endforeach()
  # Dependency order, without repeats.
  set(ordered)
  foreach(c IN LISTS _pathrail_components)
    if(c IN_LIST requires)
      list(APPEND ordered ${c})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES packages)
  set(_pathrail_requires_${comp} ${ordered} PARENT_SCOPE)
  set(_pathrail_packages_${comp} ${packages} PARENT_SCOPE)
endfunction()

set(PATHRAIL_CONFIG_COMPONENTS "${_pathrail_components}")
set(PATHRAIL_CONFIG_COMPONENT_TABLE "")
set(_pathrail_all_packages)
foreach(_comp IN LISTS _pathrail_components)
  _pathrail_component_deps(${_comp})
  string(APPEND PATHRAIL_CONFIG_COMPONENT_TABLE
         "set(_pathrail_requires_${_comp} \"${_pathrail_requires_${_comp}}\")\n"
         "set(_pathrail_packages_${_comp} \"${_pathrail_packages_${_comp}}\")\n")
  list(APPEND _pathrail_all_packages ${_pathrail_packages_${_comp}})
  message(VERBOSE "pathrail package component ${_comp}: needs components '${_pathrail_requires_${_comp}}', "
                  "packages '${_pathrail_packages_${_comp}}'")
endforeach()
list(REMOVE_DUPLICATES _pathrail_all_packages)
string(APPEND PATHRAIL_CONFIG_COMPONENT_TABLE "set(_pathrail_all_packages \"${_pathrail_all_packages}\")\n")
foreach(_pkg IN LISTS _pathrail_all_packages)
  string(APPEND PATHRAIL_CONFIG_COMPONENT_TABLE "set(_pathrail_find_args_${_pkg} \"${_pathrail_find_args_${_pkg}}\")\n")
endforeach()

# One export set and targets file per component; a target links the others' through pathrail::.
foreach(_comp IN LISTS _pathrail_components)
  install(TARGETS ${_pathrail_targets_${_comp}} EXPORT pathrail-${_comp}-targets COMPONENT ${_comp}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT pathrail-${_comp}-targets FILE pathrail-${_comp}-targets.cmake NAMESPACE pathrail::
          DESTINATION ${PATHRAIL_CMAKE_DIR} COMPONENT ${_comp})
endforeach()
install(DIRECTORY runtime/include/pathrail DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT runtime)
install(DIRECTORY tools/include/pathrail DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT tools)
if(TARGET pathrail_json OR TARGET pathrail_gltf)
  install(DIRECTORY importers/include/pathrail DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT json)
endif()
if(TARGET pathrail)
  install(TARGETS pathrail RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
endif()

configure_package_config_file(cmake/pathrailConfig.cmake.in
  "${PROJECT_BINARY_DIR}/pathrailConfig.cmake" INSTALL_DESTINATION ${PATHRAIL_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/pathrailConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/pathrailConfig.cmake"
              "${PROJECT_BINARY_DIR}/pathrailConfigVersion.cmake"
        DESTINATION ${PATHRAIL_CMAKE_DIR} COMPONENT runtime)

unset(_comp)
unset(_have)
unset(_target)
unset(_pkg)
