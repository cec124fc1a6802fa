# The translations are complete and in step with the sources.
ascent_add_test(tst_translations tst_translations.cpp LIBS Qt6::Core)
# lupdate reads the same project description as CMake's update_translations; the test turns the .cmake form
# that configure writes into the .json lupdate takes, in a temporary folder, as the update target does.
target_compile_definitions(tst_translations PRIVATE ASCENT_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
  ASCENT_CMAKE="${CMAKE_COMMAND}"
  ASCENT_LUPDATE_PROJECT_CMAKE="${CMAKE_BINARY_DIR}/.lupdate/ascent_document_project.cmake"
  ASCENT_LUPDATE_PROJECT_SCRIPT="${_Qt6_LINGUIST_TOOLS_DIR}/GenerateLUpdateProject.cmake")
