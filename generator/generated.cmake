# Generated code in the tests (included from tests/CMakeLists.txt). The bundled models come with
# kanegen_models (runtime/CMakeLists.txt); the tests' own models below are generated the same way
# (cmake/KanegenGenerate.cmake) and compiled into kanegen_tests. The committed copies under
# generated/<model>/ must equal what the generator writes: the ctest entry generator:golden checks
# it (update them with the command in generator/README.md).
set(KANEGEN_TEST_GENERATED_MODELS
    flexible_tree ${CMAKE_CURRENT_SOURCE_DIR}/data/models/generated/flexible_tree.yaml
    free_floating_tree ${CMAKE_CURRENT_SOURCE_DIR}/data/models/generated/free_floating_tree.yaml
    attachment_tree ${CMAKE_CURRENT_SOURCE_DIR}/data/models/generated/attachment_tree.yaml)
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
