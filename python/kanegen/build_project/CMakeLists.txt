# kanegen.build(): one model's generated code as a shared library that the Python module dlopen()s.
# Configured by kanegen/__init__.py (_compile) with
#   -DCMAKE_PREFIX_PATH=<the installed kanegen package> -DKANEGEN_MODEL=<model.yaml>
#   -DKANEGEN_PYRUNTIME=<the module's libkanegen_pyruntime.so>
# The code is generated and compiled by the installed package's kanegen_generate_model(), as in
# examples/embed/. The library links the module's shared runtime, not kanegen::runtime (a static,
# non-PIC library): its registry.cpp registers the model in that runtime's GeneratedRegistry when it
# is loaded, and its evaluator runs on the same runtime as the module (one copy in the process).
cmake_minimum_required(VERSION 3.25)
project(kanegen_model LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(kanegen 0.1 REQUIRED)
if(NOT EXISTS "${KANEGEN_PYRUNTIME}")
  message(FATAL_ERROR "kanegen.build: KANEGEN_PYRUNTIME '${KANEGEN_PYRUNTIME}' not found")
endif()

# The generated folder and namespace are the model's name as an identifier (as examples/embed/).
get_target_property(_export kanegen::export LOCATION)
execute_process(COMMAND ${_export} ${KANEGEN_MODEL} RESULT_VARIABLE _rc OUTPUT_VARIABLE _json ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "kanegen.build: ${KANEGEN_MODEL} is not a valid model file:\n${_err}")
endif()
string(JSON _name GET "${_json}" name)
string(REGEX REPLACE "[^A-Za-z0-9_]" "_" _ident "${_name}")
if(_ident STREQUAL "" OR _ident MATCHES "^[0-9]")
  set(_ident "m_${_ident}")
endif()

add_library(kanegen_model MODULE)
kanegen_generate_model(kanegen_model NAME ${_ident} MODEL ${KANEGEN_MODEL})
target_include_directories(kanegen_model PRIVATE $<TARGET_PROPERTY:kanegen::runtime,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(kanegen_model PRIVATE $<TARGET_PROPERTY:kanegen::runtime,INTERFACE_COMPILE_DEFINITIONS>)
target_link_libraries(kanegen_model PRIVATE Eigen3::Eigen ${KANEGEN_PYRUNTIME})
# Every symbol resolved at link time (against the shared runtime), so a mismatch fails here and not at dlopen.
target_link_options(kanegen_model PRIVATE -Wl,--no-undefined)
get_filename_component(_runtime_dir ${KANEGEN_PYRUNTIME} DIRECTORY)
set_target_properties(kanegen_model PROPERTIES PREFIX "lib" OUTPUT_NAME kanegen_model
                      BUILD_RPATH ${_runtime_dir})
