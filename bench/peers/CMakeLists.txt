# Rigid serial chains of 3, 7 and 15 revolute links (30 and 60 on request) and a binary tree of 31:
# our generated code and the generic engine against the peers Debian packages (MuJoCo, DART, Simbody). Each peer is optional: when its
# package is absent it is skipped with a message and the rest still builds.
#
# kanegen_bench_peers   the benchmarks (checks every peer against ours before timing anything)
# kanegen_peers_check   the same check alone (ctest bench:peers-check)

# 30 and 60 links only on request (bench/report asks): their generated code is minutes of compile
# that CI's build does not need.
option(KANEGEN_BENCH_LARGE_CHAINS "bench/peers: also the chains of 30 and 60 links" OFF)
set(KANEGEN_PEER_CHAINS 3 7 15)
if(KANEGEN_BENCH_LARGE_CHAINS)
  list(APPEND KANEGEN_PEER_CHAINS 30 60)
endif()

# The chain model files, made at configure time by the chain tool (tools/chain/make_chain.py);
# re-run when the tool changes.
set(_make_chain ${PROJECT_SOURCE_DIR}/tools/chain/make_chain.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_make_chain})
add_library(kanegen_chain_models OBJECT)
set(_trees)
foreach(_n ${KANEGEN_PEER_CHAINS})
  list(APPEND _trees "chain${_n}:${_n}:")
endforeach()
list(APPEND _trees "tree31:31:--tree")  # a binary tree of 31 links
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/models)
foreach(_tree ${_trees})
  string(REPLACE ":" ";" _fields "${_tree}")
  list(GET _fields 0 _name)
  list(GET _fields 1 _n)
  list(LENGTH _fields _nf)
  set(_flag)
  if(_nf GREATER 2)
    list(GET _fields 2 _flag)
  endif()
  set(_yaml ${CMAKE_CURRENT_BINARY_DIR}/models/${_name}.yaml)
  execute_process(COMMAND ${KANEGEN_PYTHON} ${_make_chain} --links ${_n} ${_flag} --out ${_yaml}
                  RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "bench/peers: ${_make_chain} --links ${_n} ${_flag} failed (status ${_rc})")
  endif()
  kanegen_generate_model(kanegen_chain_models NAME ${_name} MODEL ${_yaml}
                         OUTPUT_DIR ${CMAKE_BINARY_DIR}/generated)
endforeach()
target_link_libraries(kanegen_chain_models PUBLIC kanegen_runtime PRIVATE kanegen_warnings)
target_include_directories(kanegen_chain_models PUBLIC ${CMAKE_BINARY_DIR}/generated)

# The peers: one source each, compiled only when the package is found.
set(_peer_sources)
set(_peer_libs)
set(_peer_defs)
# MuJoCo: the header and the library directly. Debian's mujocoConfig.cmake names
# /usr/include/libqhull_r/ (libqhull-dev, not needed for the API used here), which stops the
# generate step when that package is absent.
find_path(KANEGEN_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(KANEGEN_MUJOCO_LIBRARY mujoco)
if(EXISTS "${KANEGEN_MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h" AND EXISTS "${KANEGEN_MUJOCO_LIBRARY}")
  message(STATUS "bench/peers: MuJoCo ${KANEGEN_MUJOCO_LIBRARY}")
  add_library(kanegen_peer_mujoco INTERFACE)
  target_include_directories(kanegen_peer_mujoco SYSTEM INTERFACE ${KANEGEN_MUJOCO_INCLUDE_DIR})
  target_link_libraries(kanegen_peer_mujoco INTERFACE ${KANEGEN_MUJOCO_LIBRARY})
  list(APPEND _peer_sources mujoco_chain.cpp)
  list(APPEND _peer_libs kanegen_peer_mujoco)
  list(APPEND _peer_defs KANEGEN_HAVE_MUJOCO)
else()
  message(STATUS "bench/peers: MuJoCo not found (libmujoco-dev): skipped")
endif()
find_package(DART CONFIG QUIET COMPONENTS dart)
if(DART_FOUND)
  message(STATUS "bench/peers: DART ${DART_VERSION}")
  list(APPEND _peer_sources dart_chain.cpp)
  list(APPEND _peer_libs ${DART_LIBRARIES})
  list(APPEND _peer_defs KANEGEN_HAVE_DART)
else()
  message(STATUS "bench/peers: DART not found (libdart-dev): skipped")
endif()
find_package(Simbody CONFIG QUIET)
if(Simbody_FOUND)
  message(STATUS "bench/peers: Simbody ${Simbody_VERSION}")
  list(APPEND _peer_sources simbody_chain.cpp)
  list(APPEND _peer_libs ${Simbody_LIBRARIES})
  list(APPEND _peer_defs KANEGEN_HAVE_SIMBODY)
  # Debian's Simbody headers change class layouts under NDEBUG (the library was not built with
  # it), which crashes at run time: this one source is compiled without NDEBUG.
  set_source_files_properties(simbody_chain.cpp PROPERTIES COMPILE_OPTIONS "-UNDEBUG")
else()
  message(STATUS "bench/peers: Simbody not found (libsimbody-dev): skipped")
endif()

# Ours, the peers and the agreement check, shared by the benchmark and the check executable
# (objects, like the chains).
add_library(kanegen_peers OBJECT ours_chain.cpp peer_check.cpp ${_peer_sources})
target_include_directories(kanegen_peers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kanegen_peers PUBLIC kanegen_runtime ${_peer_libs} PRIVATE kanegen_warnings)
if(KANEGEN_BENCH_LARGE_CHAINS)
  list(APPEND _peer_defs KANEGEN_PEER_LARGE_CHAINS)
endif()
target_compile_definitions(kanegen_peers PUBLIC ${_peer_defs}
  KANEGEN_CHAIN_MODEL_DIR="${CMAKE_CURRENT_BINARY_DIR}/models")
if(Simbody_FOUND)
  target_include_directories(kanegen_peers SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
endif()
if(DART_FOUND)
  target_include_directories(kanegen_peers SYSTEM PRIVATE ${DART_INCLUDE_DIRS})
endif()
# Usage requirements (generated headers) only: an object library's objects do not propagate, so
# each executable names kanegen_chain_models itself (the chains register at static initialisation).
target_link_libraries(kanegen_peers PUBLIC kanegen_chain_models)

add_executable(kanegen_bench_peers bench_peers.cpp)
target_link_libraries(kanegen_bench_peers PRIVATE kanegen_peers kanegen_chain_models benchmark::benchmark kanegen_warnings)

add_executable(kanegen_peers_check peers_check_main.cpp)
target_link_libraries(kanegen_peers_check PRIVATE kanegen_peers kanegen_chain_models kanegen_warnings)

# Release builds only (see bench/CMakeLists.txt: the peers' libraries are not instrumented).
if(KANEGEN_BUILD_TESTS AND NOT KANEGEN_SANITIZE)
  add_test(NAME bench:peers-check COMMAND kanegen_peers_check)
  set_tests_properties(bench:peers-check PROPERTIES TIMEOUT 60)
endif()
