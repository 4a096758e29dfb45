# ctest embed:example (tests/CMakeLists.txt): installs the kanegen build KANEGEN_BUILD_DIR into a
# fresh prefix under WORK_DIR, configures and builds examples/embed against that installed package
# only, runs the example and checks what it prints.
#
#   cmake -DKANEGEN_BUILD_DIR=... -DKANEGEN_SOURCE_DIR=... -DWORK_DIR=... [-DCXX_COMPILER=...]
#         [-DGENERATOR=Ninja] -P run_example.cmake
foreach(_v KANEGEN_BUILD_DIR KANEGEN_SOURCE_DIR WORK_DIR)
  if(NOT ${_v})
    message(FATAL_ERROR "run_example.cmake: -D${_v}=... is required")
  endif()
endforeach()
if(NOT GENERATOR)
  set(GENERATOR Ninja)
endif()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _out)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "embed:example: ${what} failed (${_rc}):\n${_out}")
  endif()
  set(step_output "${_out}" PARENT_SCOPE)
endfunction()

set(_prefix ${WORK_DIR}/prefix)
set(_build ${WORK_DIR}/build)
set(_run ${WORK_DIR}/run)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${_run})

run_step("cmake --install" ${CMAKE_COMMAND} --install ${KANEGEN_BUILD_DIR} --prefix ${_prefix})
set(_configure ${CMAKE_COMMAND} -S ${KANEGEN_SOURCE_DIR}/examples/embed -B ${_build} -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${_prefix}
    # Only the prefix just installed may provide kanegen (not a package registry or another install).
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
if(CXX_COMPILER)
  list(APPEND _configure -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
run_step("configuring examples/embed" ${_configure})
file(STRINGS ${_build}/CMakeCache.txt _kanegen_dir REGEX "^kanegen_DIR:")
if(NOT _kanegen_dir MATCHES "=${_prefix}/")
  message(FATAL_ERROR "embed:example: kanegen found outside the test prefix ${_prefix}: ${_kanegen_dir}")
endif()
run_step("building examples/embed" ${CMAKE_COMMAND} --build ${_build} -j 2)
run_step("running kanegen_embed" ${_build}/kanegen_embed --out-dir ${_run})
message("${step_output}")
set(_out "${step_output}")

# b and f from the generated class and from the generic engine: the same equations evaluated by
# two codes, so they differ by rounding only; 1e-12 relative (scaled by the norm) is the bound the
# generated code is held to (issue 4), ~1000 times the rounding of these sums.
if(NOT _out MATCHES "generated vs generic: relative difference of b ([0-9.e+-]+), of f ([0-9.e+-]+)")
  message(FATAL_ERROR "embed:example: no generated-vs-generic evaluation line")
endif()
foreach(_d ${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
  if(NOT _d LESS 1e-12)
    message(FATAL_ERROR "embed:example: generated and generic b, f differ by ${_d} (relative) > 1e-12")
  endif()
endforeach()
foreach(_engine generated generic)
  if(NOT _out MATCHES "${_engine} engine: completed at t = ")
    message(FATAL_ERROR "embed:example: the run with the ${_engine} engine did not complete")
  endif()
  if(NOT EXISTS ${_run}/kane_beam.${_engine}.csv)
    message(FATAL_ERROR "embed:example: ${_run}/kane_beam.${_engine}.csv not written")
  endif()
endforeach()
if(NOT _out MATCHES "sensors, generated engine, at t = [0-9.e+-]+ s: tip.u1 = [0-9.e+-]+ tip.u2 = ([0-9.e+-]+)")
  message(FATAL_ERROR "embed:example: no final tip deflection printed")
endif()
# The spin-up bends the beam in its plane of rotation: a run that left it straight did nothing.
if(CMAKE_MATCH_1 EQUAL 0)
  message(FATAL_ERROR "embed:example: the tip did not deflect in the plane of rotation (u2 = ${CMAKE_MATCH_1})")
endif()
# Both runs use dopri5 at rtol 1e-8, atol 1e-10 on right-hand sides that agree to rounding; if
# a step decision flips they still differ by no more than their global errors, a few hundred times
# rtol at most over this scenario's steps: 1e-6 relative.
if(NOT _out MATCHES "generated vs generic run: final sensors differ by [0-9.e+-]+ \\(relative ([0-9.e+-]+)\\)")
  message(FATAL_ERROR "embed:example: no generated-vs-generic run comparison")
endif()
if(NOT CMAKE_MATCH_1 LESS 1e-6)
  message(FATAL_ERROR "embed:example: generated and generic runs end ${CMAKE_MATCH_1} apart (relative) > 1e-6")
endif()
message("embed:example: passed")
