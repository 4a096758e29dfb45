# Generated code in the tests (included from tests/CMakeLists.txt). The bundled models come with
# kanegen_models (runtime/CMakeLists.txt); the tests' own models below are generated the same way
# (cmake/KanegenGenerate.cmake) and compiled into kanegen_tests. The committed copies under
# generated/<model>/ must equal what the generator writes: the ctest entry generator:golden checks
# it (update them with the command in generator/README.md).
set(KANEGEN_TEST_GENERATED_MODELS
    flexible_tree ${CMAKE_CURRENT_SOURCE_DIR}/data/models/generated/flexible_tree.yaml
    free_floating_tree ${CMAKE_CURRENT_SOURCE_DIR}/data/models/generated/free_floating_tree.yaml
    attachment_tree ${CMAKE_CURRENT_SOURCE_DIR}/data/models/generated/attachment_tree.yaml
    flexible_chain ${CMAKE_CURRENT_SOURCE_DIR}/data/models/generated/flexible_chain.yaml)
set(KANEGEN_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
set(_golden_names ${KANEGEN_BUNDLED_MODEL_NAMES})
list(LENGTH KANEGEN_TEST_GENERATED_MODELS _n)
math(EXPR _last "${_n} - 1")
foreach(_i RANGE 0 ${_last} 2)
  math(EXPR _j "${_i} + 1")
  list(GET KANEGEN_TEST_GENERATED_MODELS ${_i} _name)
  list(GET KANEGEN_TEST_GENERATED_MODELS ${_j} _file)
  kanegen_generate_model(kanegen_tests NAME ${_name} MODEL ${_file} OUTPUT_DIR ${KANEGEN_GENERATED_DIR})
  list(APPEND _golden_names ${_name})
endforeach()
# flexible_tree and free_floating_tree once more with the composite recursion's column walk as the
# runtime's loop, the form the generator takes above composite.py's WALK_UNROLL_LIMIT (which no
# test tree reaches): each the same file under another name, <model>_walk_loop, since the registry
# keys generated code by the model's content. Between them the loop walks through beams with joints
# on them, rigid parents, a branch, joints of 1, 2 and 6 speeds and a prescribed speed.
# (flexible_chain takes the loop by itself: composite.py's WALK_UNROLL_RATIO.)
set(KANEGEN_WALK_LOOP_DIR ${CMAKE_CURRENT_BINARY_DIR}/data)
foreach(_base flexible_tree free_floating_tree)
  set(_source ${CMAKE_CURRENT_SOURCE_DIR}/data/models/generated/${_base}.yaml)
  set(_name ${_base}_walk_loop)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_source})
  file(READ ${_source} _yaml)
  string(REGEX REPLACE "(^|\n)name: ${_base}\n" "\\1name: ${_name}\n" _walk_yaml "${_yaml}")
  if(_walk_yaml STREQUAL _yaml)
    message(FATAL_ERROR "generated.cmake: ${_source} has no line 'name: ${_base}'")
  endif()
  file(CONFIGURE OUTPUT ${KANEGEN_WALK_LOOP_DIR}/${_name}.yaml CONTENT "${_walk_yaml}" @ONLY)
  kanegen_generate_model(kanegen_tests NAME ${_name} MODEL ${KANEGEN_WALK_LOOP_DIR}/${_name}.yaml
                         OUTPUT_DIR ${KANEGEN_GENERATED_DIR} GENERATOR_ARGS --column-walk loop)
  list(APPEND _golden_names ${_name})
endforeach()
target_compile_definitions(kanegen_tests PRIVATE KANEGEN_WALK_LOOP_DIR="${KANEGEN_WALK_LOOP_DIR}")
set(_golden_args)
foreach(_name ${_golden_names})
  foreach(_f ${KANEGEN_GENERATED_FILES})
    list(APPEND _golden_args ${KANEGEN_GENERATED_DIR}/${_name}/${_f} ${PROJECT_SOURCE_DIR}/generated/${_name}/${_f})
  endforeach()
endforeach()

# The generator's own tests (Python unittest) and the golden comparison of the committed copies.
add_test(NAME generator:unittest
         COMMAND ${CMAKE_COMMAND} -E env KANEGEN_EXPORT=$<TARGET_FILE:kanegen-export> PYTHONHASHSEED=0
                 ${KANEGEN_PYTHON} -m unittest discover -s ${PROJECT_SOURCE_DIR}/generator/tests -t ${PROJECT_SOURCE_DIR}/generator
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/generator)
set_tests_properties(generator:unittest PROPERTIES TIMEOUT 900)
string(JOIN "|" _golden_pairs ${_golden_args})
add_test(NAME generator:golden
         COMMAND ${CMAKE_COMMAND} "-DPAIRS=${_golden_pairs}" -P ${PROJECT_SOURCE_DIR}/generator/compare_golden.cmake)
