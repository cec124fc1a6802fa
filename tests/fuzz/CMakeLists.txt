# The fuzz path replayed on every kept finding (always), and the libFuzzer targets (clang, ASCENT_FUZZ=ON):
#   fuzz_scenario      a scenario file's bytes through reading, solving, the reports and writing back
#   fuzz_command_line  a command line (one argument a line) through the parser, --size and the rest
# With ASCENT_FUZZ the libraries under test are built with coverage instrumentation too (see the top-level
# CMakeLists.txt), so that libFuzzer sees the code it drives, not only the target's own file.
ascent_add_test(tst_fuzz_regressions tst_fuzz_regressions.cpp LIBS ascent_document)
if(ASCENT_FUZZ)
  add_executable(fuzz_scenario fuzz_scenario.cpp)
  target_link_libraries(fuzz_scenario PRIVATE ascent_document)
  add_executable(fuzz_command_line fuzz_command_line.cpp ${PROJECT_SOURCE_DIR}/app/command_line.cpp)
  target_link_libraries(fuzz_command_line PRIVATE ascent_charts)
  foreach(target IN ITEMS fuzz_scenario fuzz_command_line)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
