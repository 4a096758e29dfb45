# A stand-alone project that embeds one model's generated code and the kanegen runtime, from an
# installed kanegen (cmake --install): see README.md.
#
#   cmake -S examples/embed -B BUILD -DCMAKE_PREFIX_PATH=<kanegen prefix>
#         [-DKANEGEN_MODEL=my_model.yaml] [-DKANEGEN_MODEL_NAME=my_model]
#   cmake --build BUILD && BUILD/kanegen_embed
cmake_minimum_required(VERSION 3.25)
project(kanegen_embed LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # The generated code is straight-line arithmetic: unoptimised it is many times slower.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(kanegen 0.1 REQUIRED)

set(KANEGEN_MODEL ${CMAKE_CURRENT_SOURCE_DIR}/kane_beam.yaml CACHE FILEPATH "Model file whose code is generated and run")
set(KANEGEN_MODEL_NAME "" CACHE STRING "Name of the generated code's folder (default: the model's name as an identifier)")
get_filename_component(_model ${KANEGEN_MODEL} ABSOLUTE)

# The model's name, from the installed kanegen-export (the runtime's own loader, so a bad file
# stops configuration with the loader's message): the generated namespace is
# kanegen::generated::<name as an identifier> (generator/kanegen_gen/generate.py: identifier()).
get_target_property(_export kanegen::export LOCATION)
execute_process(COMMAND ${_export} ${_model} RESULT_VARIABLE _rc OUTPUT_VARIABLE _json ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "kanegen_embed: ${_model} is not a valid model file:\n${_err}")
endif()
string(JSON _name GET "${_json}" name)
string(REGEX REPLACE "[^A-Za-z0-9_]" "_" _ident "${_name}")
if(_ident STREQUAL "" OR _ident MATCHES "^[0-9]")
  set(_ident "m_${_ident}")
endif()
if(NOT KANEGEN_MODEL_NAME)
  set(KANEGEN_MODEL_NAME ${_ident})
endif()
if(NOT KANEGEN_MODEL_NAME MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
  message(FATAL_ERROR "kanegen_embed: KANEGEN_MODEL_NAME '${KANEGEN_MODEL_NAME}' is not an identifier")
endif()
message(STATUS "kanegen_embed: model ${_model} (name ${_name}), generated code in generated/${KANEGEN_MODEL_NAME}/")

add_executable(kanegen_embed main.cpp)
kanegen_generate_model(kanegen_embed NAME ${KANEGEN_MODEL_NAME} MODEL ${_model})
target_link_libraries(kanegen_embed PRIVATE kanegen::runtime)
target_compile_definitions(kanegen_embed PRIVATE
  KANEGEN_EMBED_HEADER="${KANEGEN_MODEL_NAME}/kinematics.hpp"
  KANEGEN_EMBED_NAMESPACE=${_ident}
  KANEGEN_EMBED_MODEL_FILE="${_model}")
