# The runtime: model loading, beam finite elements and modal data, the generic Kane engine,
# integrators and outputs. One folder per layer under src/ and include/kanegen/.
file(GLOB_RECURSE KANEGEN_RUNTIME_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER KANEGEN_RUNTIME_SOURCES EXCLUDE REGEX ".*/src/cli/.*")

add_library(kanegen_runtime STATIC ${KANEGEN_RUNTIME_SOURCES})
add_library(kanegen::runtime ALIAS kanegen_runtime)
# Position-independent, so that the Python module's shared runtime is this very archive linked whole
# (python/CMakeLists.txt) instead of a second compilation of its sources. No semantic interposition:
# nothing replaces the runtime's functions at load time, so calls inside it stay direct and inlinable.
set_target_properties(kanegen_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(kanegen_runtime PRIVATE -fno-semantic-interposition)
target_include_directories(kanegen_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(kanegen_runtime
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp $<BUILD_INTERFACE:kanegen_warnings>  # warnings: this build only, not exported
  PUBLIC SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared)
target_include_directories(kanegen_runtime SYSTEM PUBLIC ${Boost_INCLUDE_DIRS})
target_compile_definitions(kanegen_runtime PUBLIC KANEGEN_VERSION="${PROJECT_VERSION}")

# kanegen-export: the model as JSON for the code generator (generator/README.md: one loader).
add_executable(kanegen-export ${PROJECT_SOURCE_DIR}/tools/export/kanegen_export.cpp)
target_link_libraries(kanegen-export PRIVATE kanegen_runtime kanegen_warnings)

# Generated code of every bundled model (models/*.yaml), generated into the build tree and linked
# (as objects, so that each registers itself) into the CLI, the tests and the benchmarks:
# `--engine generated` finds a model's code by the file's content hash.
file(GLOB KANEGEN_BUNDLED_MODELS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models/*.yaml)
# The stiff variants (models/stiff/: no scenes of their own, no golden files) as well, so that
# `kanegen study --engine generated` compares them with the bundled models (docs/numerics.md) and the
# benchmarks time them. Not in the sanitizer build, where nothing runs them.
set(_stiff_models)
if(NOT KANEGEN_SANITIZE)
  file(GLOB _stiff_models CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models/stiff/*.yaml)
endif()
set(KANEGEN_BUNDLED_MODEL_NAMES)
add_library(kanegen_models OBJECT)
# Position-independent: the Python module links these very objects (python/CMakeLists.txt).
set_target_properties(kanegen_models PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(_model ${KANEGEN_BUNDLED_MODELS} ${_stiff_models})
  get_filename_component(_name ${_model} NAME_WE)
  kanegen_generate_model(kanegen_models NAME ${_name} MODEL ${_model} OUTPUT_DIR ${CMAKE_BINARY_DIR}/generated)
  if(_model IN_LIST KANEGEN_BUNDLED_MODELS)
    list(APPEND KANEGEN_BUNDLED_MODEL_NAMES ${_name})  # the golden tests' list
  endif()
endforeach()
set(KANEGEN_BUNDLED_MODEL_NAMES ${KANEGEN_BUNDLED_MODEL_NAMES} PARENT_SCOPE)
target_link_libraries(kanegen_models PUBLIC kanegen_runtime PRIVATE kanegen_warnings)
target_include_directories(kanegen_models PUBLIC ${CMAKE_BINARY_DIR}/generated)

file(GLOB KANEGEN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(kanegen ${KANEGEN_CLI_SOURCES})
target_link_libraries(kanegen PRIVATE kanegen_runtime kanegen_models CLI11::CLI11 kanegen_warnings)
target_compile_definitions(kanegen PRIVATE
  KANEGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KANEGEN_PYTHON="${KANEGEN_PYTHON}")
