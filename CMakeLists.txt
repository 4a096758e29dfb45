cmake_minimum_required(VERSION 3.25)
project(kanegen VERSION 0.1.0 LANGUAGES CXX)

# kanegen: model files -> Timoshenko beam modal data -> Kane's equations b y' = f,
# evaluated by a generic tree engine (runtime/) or by generated, unrolled code (generated/).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KANEGEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KANEGEN_BUILD_TESTS "Build the Catch2 tests" ON)
option(KANEGEN_WERROR "Treat warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(KanegenPython)
# The generator, run at build time on every bundled model (runtime/CMakeLists.txt) and the tests' models.
set(KANEGEN_GENERATOR_DIR ${CMAKE_CURRENT_SOURCE_DIR}/generator)
set(KANEGEN_TEMPLATE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/templates)
set(KANEGEN_EXPORT_COMMAND kanegen-export)
include(KanegenGenerate)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
# arkode: the ESDIRK methods (runtime/src/integrate/arkode_method.cpp)
find_package(SUNDIALS REQUIRED COMPONENTS cvode arkode nvecserial sunmatrixdense)

add_library(kanegen_warnings INTERFACE)
target_compile_options(kanegen_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(KANEGEN_WERROR)
  target_compile_options(kanegen_warnings INTERFACE -Werror)
endif()
if(KANEGEN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 reports false -Wmaybe-uninitialized in libstdc++'s <functional>/<regex> under ASan;
  # the release build keeps that warning on.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(kanegen_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()

add_subdirectory(runtime)

# The Python module (python/): on when pybind11 is found; the sanitizer build's module could not be
# loaded by an uninstrumented python, so it is off there.
if(KANEGEN_SANITIZE)
  set(_kanegen_unless_sanitized OFF)
else()
  set(_kanegen_unless_sanitized ON)
endif()
option(KANEGEN_BUILD_PYTHON "Build the Python module (pybind11) when pybind11 is found" ${_kanegen_unless_sanitized})
set(KANEGEN_PYTHON_MODULE_BUILT OFF)
if(KANEGEN_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The benchmarks: off in the sanitizer build, where no test runs them (bench/CMakeLists.txt) and their
# timings mean nothing; building them there (the stiff models' generated code included) only costs CI time.
option(KANEGEN_BUILD_BENCH "Build the benchmarks (Google Benchmark)" ${_kanegen_unless_sanitized})
if(KANEGEN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(KANEGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Install rules and the package find_package(kanegen) reads (examples/embed/ uses it).
include(KanegenInstall)
