# Install rules and the CMake package (included at the end of the top-level CMakeLists.txt).
#
# `cmake --install BUILD --prefix P` gives P/lib/libkanegen_runtime.a and P/include/kanegen/ (the
# runtime, target kanegen::runtime), P/bin/kanegen and P/bin/kanegen-export (kanegen::export),
# the generator and its templates under P/share/kanegen/{generator/kanegen_gen,templates} (the
# generator finds its templates relative to itself in that layout), and P/lib/cmake/kanegen/: after
# find_package(kanegen), kanegen_generate_model() generates and compiles a model's code with the
# installed generator (examples/embed/ is such a project).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(KANEGEN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/kanegen)
set(KANEGEN_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/kanegen)
set(KANEGEN_INSTALL_GENERATORDIR ${KANEGEN_INSTALL_DATADIR}/generator)
set(KANEGEN_INSTALL_TEMPLATEDIR ${KANEGEN_INSTALL_DATADIR}/templates)

# `kanegen generate` finds the installed generator relative to its own executable.
file(RELATIVE_PATH _kanegen_data_from_bin /${CMAKE_INSTALL_BINDIR} /${KANEGEN_INSTALL_DATADIR})
target_compile_definitions(kanegen PRIVATE KANEGEN_DATA_FROM_BIN="${_kanegen_data_from_bin}")

set_target_properties(kanegen_runtime PROPERTIES EXPORT_NAME runtime)
set_target_properties(kanegen-export PROPERTIES EXPORT_NAME export)
install(TARGETS kanegen_runtime kanegen-export EXPORT kanegenTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS kanegen RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/kanegen DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/generator/kanegen_gen DESTINATION ${KANEGEN_INSTALL_GENERATORDIR}
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/templates/ DESTINATION ${KANEGEN_INSTALL_TEMPLATEDIR}
        FILES_MATCHING PATTERN "*.j2")

install(EXPORT kanegenTargets NAMESPACE kanegen:: DESTINATION ${KANEGEN_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/kanegenConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/kanegenConfig.cmake
                              INSTALL_DESTINATION ${KANEGEN_INSTALL_CMAKEDIR}
                              PATH_VARS KANEGEN_INSTALL_GENERATORDIR KANEGEN_INSTALL_TEMPLATEDIR)
# 0.x: a minor version may change the generated code's interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/kanegenConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/kanegenConfig.cmake ${PROJECT_BINARY_DIR}/kanegenConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/KanegenGenerate.cmake
        DESTINATION ${KANEGEN_INSTALL_CMAKEDIR})
