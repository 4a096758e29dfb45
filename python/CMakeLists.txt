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
# exactly one copy in the process. It is the static kanegen_runtime (CLI, tests; position-independent
# for this) linked whole, and the module holds the very objects of the bundled models the CLI links:
# nothing is compiled twice.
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

# Whole archive: every object, referenced by the module or not, since build()'s model libraries may
# call any of them. The archive's usage requirements are repeated PUBLIC here instead of linking it
# PUBLIC, which would link the archive into the module as well: a second registry.
add_library(kanegen_pyruntime SHARED shared_runtime.cpp)
set_target_properties(kanegen_pyruntime PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/kanegen)
target_link_libraries(kanegen_pyruntime PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,kanegen_runtime>")
target_include_directories(kanegen_pyruntime PUBLIC ${PROJECT_SOURCE_DIR}/runtime/include)
target_include_directories(kanegen_pyruntime SYSTEM PUBLIC ${Boost_INCLUDE_DIRS})
target_compile_definitions(kanegen_pyruntime PUBLIC KANEGEN_VERSION="${PROJECT_VERSION}")
target_link_libraries(kanegen_pyruntime
  PUBLIC Eigen3::Eigen SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
  PRIVATE kanegen_warnings)

# The bundled models' generated code (runtime/CMakeLists.txt's kanegen_models, the CLI's objects), in
# the module so that engine="generated" finds them as the CLI does. Their registry.cpp registers them
# in the one GeneratedRegistry, which lives in libkanegen_pyruntime.so (GeneratedRegistry::instance()
# is defined out of line there). The objects, not the target: its link to the static runtime would
# come with it.
pybind11_add_module(_kanegen MODULE kanegen_module.cpp $<TARGET_OBJECTS:kanegen_models>)
add_dependencies(_kanegen kanegen_models)
target_include_directories(_kanegen PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(_kanegen PRIVATE kanegen_pyruntime kanegen_warnings)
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
