# Configures and builds the libraries alone in Release with -Werror (PATHRAIL_WARNINGS_AS_ERRORS=ON)
# using COMPILER: by default the runtime with PATHRAIL_NO_EXCEPTIONS=ON (-fno-exceptions -fno-rtti);
# with -DNO_EXCEPTIONS=OFF -DJSON=ON every library (runtime, tools and the importers) as they ship.
if(NOT DEFINED NO_EXCEPTIONS)
  set(NO_EXCEPTIONS ON)
endif()
if(NOT DEFINED JSON)
  set(JSON OFF)
endif()
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK} -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${COMPILER}
                        -DCMAKE_BUILD_TYPE=Release -DPATHRAIL_NO_EXCEPTIONS=${NO_EXCEPTIONS} -DPATHRAIL_WARNINGS_AS_ERRORS=ON
                        -DPATHRAIL_BUILD_TESTS=OFF -DPATHRAIL_BUILD_SAMPLES=OFF -DPATHRAIL_BUILD_JSON=${JSON}
                        -DPATHRAIL_INSTALL=OFF
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "configure failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "build failed:\n${out}\n${err}")
endif()
if(NO_EXCEPTIONS)
  message(STATUS "runtime built with -fno-exceptions -fno-rtti and -Werror using ${COMPILER}")
else()
  message(STATUS "libraries built in Release with -Werror using ${COMPILER}")
endif()
