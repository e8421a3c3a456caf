# Configures and builds the runtime alone with PATHRAIL_NO_EXCEPTIONS=ON and -Werror.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK} -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${COMPILER}
                        -DCMAKE_BUILD_TYPE=Release -DPATHRAIL_NO_EXCEPTIONS=ON -DPATHRAIL_WARNINGS_AS_ERRORS=ON
                        -DPATHRAIL_BUILD_TESTS=OFF -DPATHRAIL_BUILD_SAMPLES=OFF -DPATHRAIL_BUILD_JSON=OFF
                        -DPATHRAIL_INSTALL=OFF
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "configure failed:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "build failed:\n${out}\n${err}")
endif()
message(STATUS "runtime built with -fno-exceptions -fno-rtti using ${COMPILER}")
