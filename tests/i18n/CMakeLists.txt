# The translations are complete and in step with the sources.
ascent_add_test(tst_translations tst_translations.cpp LIBS Qt6::Core)
target_compile_definitions(tst_translations PRIVATE ASCENT_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
  ASCENT_LUPDATE_PROJECT="${CMAKE_BINARY_DIR}/.lupdate/ascent_ui_project.json")
