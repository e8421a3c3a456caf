# The package's components, configure only (components_probe/): installs the build at
# PATHRAIL_BUILD into WORK/prefix (everything) and WORK/prefix-runtime (only the runtime install
# component, as a split package would), then checks what find_package(pathrail ...) finds, which
# targets it defines and how it fails, with the importers' packages present or disabled.
file(REMOVE_RECURSE ${WORK})
set(_config ${CONFIG})
if(NOT _config)
  set(_config RelWithDebInfo)
endif()
foreach(_install "prefix" "prefix-runtime,--component,runtime")
  string(REPLACE "," ";" _install "${_install}")
  list(POP_FRONT _install _dir)
  execute_process(COMMAND ${CMAKE_COMMAND} --install ${PATHRAIL_BUILD} --prefix ${WORK}/${_dir} --config ${_config} ${_install}
                  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "install into ${_dir} failed:\n${out}\n${err}")
  endif()
endforeach()

set(_no_importer_packages -DCMAKE_DISABLE_FIND_PACKAGE_TinyGLTF=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON)
set(_failures "")
set(_count 0)
# probe(name prefix "find_package args" expected-result regex [configure args...])
function(probe name prefix args expect regex)
  set(dir ${WORK}/probe-${name})
  set(problem "")
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${PROBE_SOURCE} -B ${dir} -G ${GENERATOR}
                          -DCMAKE_PREFIX_PATH=${WORK}/${prefix} "-DPROBE_ARGS=${args}" ${ARGN}
                  RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(all "${out}\n${err}")
  # CMake wraps a package's message by the line's length, which depends on the install path:
  # match against the output with every run of white space made one space.
  string(REGEX REPLACE "[ \t\r\n]+" " " flat "${all}")
  if(expect STREQUAL "ok" AND NOT result EQUAL 0)
    set(problem "configure failed")
  elseif(expect STREQUAL "fail" AND result EQUAL 0)
    set(problem "configure succeeded, expected a failure")
  elseif(NOT flat MATCHES "${regex}")
    set(problem "output does not match '${regex}'")
  endif()
  math(EXPR n "${_count} + 1")
  set(_count ${n} PARENT_SCOPE)
  if(problem)
    set(_failures "${_failures}\n--- ${name} (${args}): ${problem}\n${all}" PARENT_SCOPE)
  else()
    message(STATUS "ok: ${name}")
  endif()
  file(REMOVE_RECURSE ${dir})
endfunction()

# Without COMPONENTS: every installed component, as before the package had components.
if(HAVE_JSON)
  probe(default prefix "REQUIRED" ok "PROBE pathrail_FOUND=1 runtime=TRUE tools=TRUE import=TRUE json=TRUE.* targets: runtime tools import json")
else()
  probe(default prefix "REQUIRED" ok "PROBE pathrail_FOUND=1 runtime=TRUE tools=TRUE import= json= gltf= targets: runtime tools;")
endif()
# The runtime alone, without the importers' packages; the tools too.
probe(runtime prefix "REQUIRED,COMPONENTS,runtime" ok "PROBE pathrail_FOUND=1 runtime=TRUE tools= import= json= gltf= targets: runtime;"
      ${_no_importer_packages})
probe(tools prefix "REQUIRED,COMPONENTS,tools" ok "PROBE pathrail_FOUND=1 runtime= tools=TRUE import= json= gltf= targets: runtime tools;"
      ${_no_importer_packages})
probe(old_policies prefix "REQUIRED,COMPONENTS,tools" ok "PROBE pathrail_FOUND=1 runtime= tools=TRUE import= json= gltf= targets: runtime tools;"
      ${_no_importer_packages} -DPROBE_OLD_POLICIES=ON)
# Unknown and not-installed components: not found, with a message; REQUIRED stops the configure.
probe(unknown prefix "COMPONENTS,runtime,nope" ok "PROBE pathrail_FOUND=0.*Unknown component 'nope'")
probe(unknown_required prefix "REQUIRED,COMPONENTS,nope" fail "Unknown component 'nope'")
probe(split_default prefix-runtime "REQUIRED" ok "PROBE pathrail_FOUND=1 runtime=TRUE tools= import= json= gltf= targets: runtime;"
      ${_no_importer_packages})
probe(split_optional prefix-runtime "REQUIRED,COMPONENTS,runtime,OPTIONAL_COMPONENTS,tools" ok
      "PROBE pathrail_FOUND=1 runtime=TRUE tools=FALSE .*targets: runtime;")
if(HAVE_JSON)
  # An importer brings pathrail::import and the runtime.
  probe(json prefix "REQUIRED,COMPONENTS,json" ok "json=TRUE.* targets: runtime import json;")
  # Asked twice, first the runtime, then more: each targets file is included once.
  probe(twice prefix "REQUIRED,COMPONENTS,runtime" ok "targets: runtime tools import json;"
        "-DPROBE_ARGS2=REQUIRED,COMPONENTS,json,tools")
  # A required importer whose package is missing fails; an optional one is just not found.
  probe(json_without_nlohmann prefix "REQUIRED,COMPONENTS,json" fail "nlohmann_json" ${_no_importer_packages})
  probe(optional_importers prefix "REQUIRED,COMPONENTS,runtime,OPTIONAL_COMPONENTS,json,gltf" ok
        "PROBE pathrail_FOUND=1 runtime=TRUE tools= import= json=FALSE gltf=FALSE targets: runtime;" ${_no_importer_packages})
  probe(split_json prefix-runtime "COMPONENTS,json" ok "PROBE pathrail_FOUND=0.*'json' was built but is not installed")
else()
  probe(json_not_built prefix "COMPONENTS,json" ok "PROBE pathrail_FOUND=0.*'json' is not in this installation")
endif()
if(HAVE_GLTF)
  probe(gltf prefix "REQUIRED,COMPONENTS,gltf" ok "gltf=TRUE.* targets: runtime import.* gltf;")
  probe(gltf_without_tinygltf prefix "REQUIRED,COMPONENTS,gltf" fail "TinyGLTF" -DCMAKE_DISABLE_FIND_PACKAGE_TinyGLTF=ON)
else()
  probe(gltf_not_built prefix "COMPONENTS,gltf" ok "PROBE pathrail_FOUND=0.*'gltf' is not in this installation")
endif()

if(_failures)
  message(FATAL_ERROR "package component checks failed:${_failures}")
endif()
message(STATUS "${_count} package component checks passed")
