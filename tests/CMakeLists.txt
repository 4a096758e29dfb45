# Catch2 2.x tests: one executable, every test case registered with ctest. Test files are
# tests/test_*.cpp; data for them is under tests/data/.
find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB KANEGEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(kanegen_tests main.cpp ${KANEGEN_TEST_SOURCES})
target_link_libraries(kanegen_tests PRIVATE kanegen_runtime kanegen_models Catch2::Catch2 kanegen_warnings yaml-cpp)
target_compile_definitions(kanegen_tests PRIVATE
  KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KANEGEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  KANEGEN_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/output"
  KANEGEN_CLI="$<TARGET_FILE:kanegen>")
add_dependencies(kanegen_tests kanegen)
# Generated code compiled into the tests, and the generator's own tests (generator/generated.cmake).
include(${PROJECT_SOURCE_DIR}/generator/generated.cmake)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)
# Tests tagged [slow] (whole scenes) get the ctest label "slow": the sanitizer run leaves them out.
catch_discover_tests(kanegen_tests TEST_SPEC "~[slow]" TEST_PREFIX "unit:" PROPERTIES TIMEOUT 600)
catch_discover_tests(kanegen_tests TEST_SPEC "[slow]" TEST_PREFIX "slow:" PROPERTIES TIMEOUT 900 LABELS slow)

# Command-line tests (exit status, messages, no partial output) live in tests/cli/.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
# libFuzzer target for the model loader (clang only; run for a bounded time by the test command).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
