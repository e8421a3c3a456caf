include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PATHRAIL_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/pathrail")
set(_pathrail_targets pathrail_runtime pathrail_tools)
set(PATHRAIL_HAS_JSON FALSE)
set(PATHRAIL_HAS_GLTF FALSE)
if(TARGET pathrail_json)
  list(APPEND _pathrail_targets pathrail_json)
  set(PATHRAIL_HAS_JSON TRUE)
endif()
if(TARGET pathrail_gltf)
  list(APPEND _pathrail_targets pathrail_gltf)
  set(PATHRAIL_HAS_GLTF TRUE)
endif()

install(TARGETS ${_pathrail_targets} EXPORT pathrailTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY runtime/include/pathrail tools/include/pathrail DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET pathrail_json OR TARGET pathrail_gltf)
  install(DIRECTORY importers/include/pathrail DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
if(TARGET pathrail)
  install(TARGETS pathrail RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(EXPORT pathrailTargets NAMESPACE pathrail:: DESTINATION ${PATHRAIL_CMAKE_DIR})

configure_package_config_file(cmake/pathrailConfig.cmake.in
  "${PROJECT_BINARY_DIR}/pathrailConfig.cmake" INSTALL_DESTINATION ${PATHRAIL_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/pathrailConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/pathrailConfig.cmake"
              "${PROJECT_BINARY_DIR}/pathrailConfigVersion.cmake"
        DESTINATION ${PATHRAIL_CMAKE_DIR})
