# Catch2 2.x tests: one executable, every test case registered with ctest. Test files are
# tests/test_*.cpp; data for them is under tests/data/.
find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB KANEGEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(kanegen_tests main.cpp ${KANEGEN_TEST_SOURCES})
target_link_libraries(kanegen_tests PRIVATE kanegen_runtime kanegen_models Catch2::Catch2 kanegen_warnings yaml-cpp)
# The runtime's private headers, for white-box tests of its parts (test_sundials_linear_algebra.cpp).
target_include_directories(kanegen_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
target_compile_definitions(kanegen_tests PRIVATE
  KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KANEGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  KANEGEN_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output"
  KANEGEN_CLI="$<TARGET_FILE:kanegen>"
  # models/stiff/ have generated code outside the sanitizer build only (runtime/CMakeLists.txt).
  KANEGEN_STIFF_GENERATED=$<NOT:$<BOOL:${KANEGEN_SANITIZE}>>)
add_dependencies(kanegen_tests kanegen)
# Generated code compiled into the tests, and the generator's own tests (generator/generated.cmake).
include(${PROJECT_SOURCE_DIR}/generator/generated.cmake)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)
# Tests tagged [slow] (whole scenes) get the ctest label "slow": the sanitizer run leaves them out.
catch_discover_tests(kanegen_tests TEST_SPEC "~[slow]" TEST_PREFIX "unit:" PROPERTIES TIMEOUT 600)
catch_discover_tests(kanegen_tests TEST_SPEC "[slow]" TEST_PREFIX "slow:" PROPERTIES TIMEOUT 900 LABELS slow)

# The evaluation hot path allocates nothing (counts malloc; sanitizers replace malloc, so not there).
if(NOT KANEGEN_SANITIZE)
  add_executable(kanegen_no_allocation alloc/no_allocation.cpp)
  target_link_libraries(kanegen_no_allocation PRIVATE kanegen_runtime kanegen_models kanegen_warnings)
  target_compile_definitions(kanegen_no_allocation PRIVATE KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME unit:no-allocation COMMAND kanegen_no_allocation)
endif()

# Command-line tests (exit status, messages, no partial output) live in tests/cli/.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
# libFuzzer target for the model loader (clang only; run for a bounded time by the test command).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
# The embedding example: installs this build into a prefix under the build tree, builds
# examples/embed against the installed package only, runs it and checks its output (slow: it
# compiles a project; the sanitizer run leaves it out).
add_test(NAME embed:example
         COMMAND ${CMAKE_COMMAND} -DKANEGEN_BUILD_DIR=${PROJECT_BINARY_DIR} -DKANEGEN_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/embed-example -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DGENERATOR=${CMAKE_GENERATOR} -P ${PROJECT_SOURCE_DIR}/examples/embed/run_example.cmake)
set_tests_properties(embed:example PROPERTIES LABELS slow TIMEOUT 900)

# The Python module (python/, tests/python/): pytest against the CLI of this build. Not in the
# sanitizer build (KANEGEN_BUILD_PYTHON is off there: its module cannot be loaded by an uninstrumented
# python). A run that collects no test exits 5, which ctest reports as a failure.
if(KANEGEN_PYTHON_MODULE_BUILT)
  set(_pytest ${KANEGEN_PYTHON} -m pytest -q -p no:cacheprovider --strict-markers -rs ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set(_pyenv "KANEGEN_BUILD_DIR=${PROJECT_BINARY_DIR};KANEGEN_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME python:module COMMAND ${_pytest} -m "not slow")
  set_tests_properties(python:module PROPERTIES LABELS python TIMEOUT 600 ENVIRONMENT "${_pyenv}")
  # kanegen.build() compiles a project (tens of seconds).
  add_test(NAME python:build COMMAND ${_pytest} -m slow)
  set_tests_properties(python:build PROPERTIES LABELS "python;slow" TIMEOUT 900 ENVIRONMENT "${_pyenv}")
endif()
