# The numeric core: C++ and Eigen only. No Qt include path reaches this target,
# so an #include of a Qt header here fails to compile (tests/model checks that).
file(GLOB ascent_model_sources CONFIGURE_DEPENDS src/*.cpp)
add_library(ascent_model STATIC ${ascent_model_sources})
target_include_directories(ascent_model PUBLIC include)
target_link_libraries(ascent_model PUBLIC Eigen3::Eigen Boost::headers)
target_compile_options(ascent_model PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(ascent_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
