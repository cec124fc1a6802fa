# The fuzz path replayed on every kept finding (always), and the libFuzzer target (clang, ASCENT_FUZZ=ON).
ascent_add_test(tst_fuzz_regressions tst_fuzz_regressions.cpp LIBS ascent_document)
if(ASCENT_FUZZ)
  add_executable(fuzz_scenario fuzz_scenario.cpp)
  target_link_libraries(fuzz_scenario PRIVATE ascent_document)
  target_compile_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
endif()
