# The Python module `kanegen` (python/README section in the top-level README).
#
# Layout of the installed package (scripts/install-python):
#   kanegen/__init__.py              the Python API (thin: every number comes from the C++ below)
#   kanegen/_kanegen*.so             pybind11 bindings + the bundled models' generated code
#   kanegen/libkanegen_pyruntime.so  the runtime as a shared library
#   kanegen/prefix/                  the installed CMake package (cmake --install), used by build()
#
# Why a shared runtime: kanegen.build() compiles a model's generated code into a shared library
# that is dlopen'ed later. Its Evaluator derives from the runtime's classes and registers itself in
# GeneratedRegistry, so it must use the very runtime the module uses (one registry, one set of
# vtables). Both the module and the model libraries link libkanegen_pyruntime.so (SONAME
# libkanegen_pyruntime.so): the dynamic loader finds it already loaded by its SONAME, so there is
# exactly one copy in the process. The static kanegen_runtime (CLI, tests) is not PIC and stays as it is.
# The module is for the interpreter the project uses everywhere (cmake/KanegenPython.cmake: Debian's).
set(Python3_EXECUTABLE ${KANEGEN_PYTHON})
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(STATUS "kanegen: pybind11 or Python development files not found: no Python module "
                 "(apt-get install pybind11-dev python3-dev)")
  set(KANEGEN_PYTHON_MODULE_BUILT OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "kanegen: Python module for ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

# The runtime's sources, compiled once more as position-independent code.
get_target_property(_runtime_sources kanegen_runtime SOURCES)
add_library(kanegen_pyruntime SHARED ${_runtime_sources})
set_target_properties(kanegen_pyruntime PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/kanegen)
target_include_directories(kanegen_pyruntime PUBLIC ${PROJECT_SOURCE_DIR}/runtime/include)
target_include_directories(kanegen_pyruntime SYSTEM PUBLIC ${Boost_INCLUDE_DIRS})
target_compile_definitions(kanegen_pyruntime PUBLIC KANEGEN_VERSION="${PROJECT_VERSION}")
target_link_libraries(kanegen_pyruntime
  PUBLIC Eigen3::Eigen SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
         SUNDIALS::sunlinsoldense_shared
  PRIVATE yaml-cpp kanegen_warnings)

# The bundled models' generated code (generated once, by runtime/CMakeLists.txt's kanegen_models),
# compiled into the module so that engine="generated" finds them as the CLI does.
# Their registry.cpp registers them in the one GeneratedRegistry, which lives in
# libkanegen_pyruntime.so (GeneratedRegistry::instance() is defined out of line there).
get_target_property(_model_sources kanegen_models SOURCES)
add_library(kanegen_pymodels OBJECT ${_model_sources})
add_dependencies(kanegen_pymodels kanegen_models)
set_target_properties(kanegen_pymodels PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(kanegen_pymodels PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(kanegen_pymodels PUBLIC kanegen_pyruntime PRIVATE kanegen_warnings)
pybind11_add_module(_kanegen MODULE kanegen_module.cpp)
target_link_libraries(_kanegen PRIVATE kanegen_pymodels kanegen_pyruntime kanegen_warnings)
set_target_properties(_kanegen PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/kanegen
  BUILD_RPATH "$ORIGIN" INSTALL_RPATH "$ORIGIN")
if(CMAKE_DL_LIBS)
  target_link_libraries(_kanegen PRIVATE ${CMAKE_DL_LIBS})
endif()

# The package in the build tree: build/<flavour>/python/kanegen/ (tests put build/<flavour>/python first on sys.path).
add_custom_command(TARGET _kanegen POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/kanegen/__init__.py
          ${CMAKE_CURRENT_BINARY_DIR}/kanegen/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/kanegen/build_project/CMakeLists.txt
          ${CMAKE_CURRENT_BINARY_DIR}/kanegen/build_project/CMakeLists.txt
  VERBATIM)
set(KANEGEN_PYTHON_MODULE_BUILT ON PARENT_SCOPE)
set(KANEGEN_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)

# The package's install (component "python", not part of a plain `cmake --install`):
#   cmake --install BUILD --component python --prefix <site-packages>   -> <site-packages>/kanegen/
# scripts/install-python runs it for Debian's python3 and installs the CMake package build() uses
# into <site-packages>/kanegen/prefix/.
install(TARGETS _kanegen kanegen_pyruntime LIBRARY DESTINATION kanegen COMPONENT python EXCLUDE_FROM_ALL)
install(FILES kanegen/__init__.py DESTINATION kanegen COMPONENT python EXCLUDE_FROM_ALL)
install(FILES kanegen/build_project/CMakeLists.txt DESTINATION kanegen/build_project COMPONENT python EXCLUDE_FROM_ALL)
