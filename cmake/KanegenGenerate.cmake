# kanegen_generate_model(<target> NAME <name> MODEL <model.yaml> [OUTPUT_DIR <dir>]
#                        [GENERATOR_ARGS <arg>...])
#
# Runs the code generator (generator/, python3 -m kanegen_gen) on a model file at build time and
# compiles the generated sources (kinematics.cpp, dynamics.cpp, dynamics_dual.cpp, registry.cpp) into <target>. The
# generated headers are found as "<name>/kinematics.hpp" (OUTPUT_DIR is on the include path).
# GENERATOR_ARGS go to `kanegen_gen generate` (for example --column-walk loop).
# The generation depends on the model file, the generator's sources, the templates and the export
# tool, so any of them changing regenerates. The registry.cpp registers the model at static
# initialisation, so <target> must link the objects directly (an executable or OBJECT library).
#
# Needs: KANEGEN_PYTHON (cmake/KanegenPython.cmake), KANEGEN_GENERATOR_DIR (the folder holding the
# kanegen_gen package), KANEGEN_TEMPLATE_DIR, and KANEGEN_EXPORT_COMMAND (kanegen-export: a target
# name or a path).
set(KANEGEN_GENERATED_FILES kinematics.hpp kinematics.cpp dynamics_impl.hpp dynamics.cpp dynamics_dual.cpp registry.cpp)

function(kanegen_generate_model target)
  cmake_parse_arguments(G "" "NAME;MODEL;OUTPUT_DIR" "GENERATOR_ARGS" ${ARGN})
  if(NOT G_NAME OR NOT G_MODEL)
    message(FATAL_ERROR "kanegen_generate_model(${target}): NAME and MODEL are required")
  endif()
  if(NOT G_OUTPUT_DIR)
    set(G_OUTPUT_DIR ${CMAKE_BINARY_DIR}/generated)
  endif()
  get_filename_component(G_MODEL ${G_MODEL} ABSOLUTE)
  file(GLOB _gen_sources CONFIGURE_DEPENDS ${KANEGEN_GENERATOR_DIR}/kanegen_gen/*.py ${KANEGEN_TEMPLATE_DIR}/*.j2)
  if(TARGET ${KANEGEN_EXPORT_COMMAND})
    set(_export $<TARGET_FILE:${KANEGEN_EXPORT_COMMAND}>)
    set(_export_dep ${KANEGEN_EXPORT_COMMAND})
  else()
    set(_export ${KANEGEN_EXPORT_COMMAND})
    set(_export_dep ${KANEGEN_EXPORT_COMMAND})
  endif()
  set(_outputs)
  foreach(_f ${KANEGEN_GENERATED_FILES})
    list(APPEND _outputs ${G_OUTPUT_DIR}/${G_NAME}/${_f})
  endforeach()
  add_custom_command(
    OUTPUT ${_outputs}
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${KANEGEN_GENERATOR_DIR} PYTHONHASHSEED=0
            KANEGEN_TEMPLATES=${KANEGEN_TEMPLATE_DIR}
            ${KANEGEN_PYTHON} -m kanegen_gen generate ${G_MODEL} --out ${G_OUTPUT_DIR}/${G_NAME}
            --export-tool ${_export} ${G_GENERATOR_ARGS}
    DEPENDS ${_export_dep} ${G_MODEL} ${_gen_sources}
    COMMENT "kanegen_gen: generating ${G_NAME}"
    VERBATIM)
  set(_dir ${G_OUTPUT_DIR}/${G_NAME})
  set(_sources ${_dir}/kinematics.cpp ${_dir}/dynamics.cpp ${_dir}/dynamics_dual.cpp ${_dir}/registry.cpp)
  target_sources(${target} PRIVATE ${_sources})
  if(KANEGEN_SANITIZE)
    # Straight-line functions of thousands of statements: optimising them with ASan's instrumentation
    # takes GCC minutes per file (attachment_tree's dynamics.cpp: 9.5 min at -O2, with or without
    # -g; 20 s at -O0). Unoptimised code is what a sanitizer checks best anyway.
    set_source_files_properties(${_sources} TARGET_DIRECTORY ${target} PROPERTIES COMPILE_OPTIONS "-O0;-g0")
    # The dual-number instantiation has one stack object per temporary (thousands); ASan's stack
    # instrumentation of them took GCC over 15 CPU minutes for attachment_tree (39 s without). Its
    # heap, bounds-of-globals and UB checks stay; the double instantiation keeps the stack checks.
    set_source_files_properties(${_dir}/dynamics_dual.cpp TARGET_DIRECTORY ${target}
                                PROPERTIES COMPILE_OPTIONS "-O0;-g0;--param=asan-stack=0")
  endif()
  target_include_directories(${target} PRIVATE ${G_OUTPUT_DIR})
endfunction()
