# ascent-bench: the performance figures of docs/performance.md, one line each. Not a test: run it on purpose
# (scripts/benchmark runs it beside the export comparison).
add_executable(ascent-bench ascent_bench.cpp)
target_link_libraries(ascent-bench PRIVATE ascent_widgets)
target_compile_definitions(ascent-bench PRIVATE ASCENT_EXECUTABLE="$<TARGET_FILE:ascent>"
                           ASCENT_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(ascent-bench ascent)
# A smoke run keeps it working: a few iterations, figures not judged.
add_test(NAME ascent_bench_smoke COMMAND ascent-bench --iterations 5)
set_tests_properties(ascent_bench_smoke PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
