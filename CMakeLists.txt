cmake_minimum_required(VERSION 3.25)
project(Ascent VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Calculator and plotter for rocket flight dynamics")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# The desktop's name of the program: the AppStream component id, the launcher's and the icon's file names
# and the window's desktop file name. The project has no public home yet, so it is under example.org, which
# is reserved and claims nobody's domain.
set(ASCENT_APPSTREAM_ID "org.example.ascent"
    CACHE STRING "AppStream component id (reverse DNS of the project's home)")

option(ASCENT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ASCENT_FUZZ "Build the libFuzzer target (needs clang)" OFF)

if(ASCENT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
# Python: the module (python/) and the tests of the schemas, the notebook and the module (tests/python).
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets Concurrent Charts Svg Xml Test LinguistTools)
qt_standard_project_setup()

include(CTest)

# The static libraries are linked into the Python module too, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_subdirectory(model)
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(python)
# Fuzzing: the libraries the fuzz targets drive carry libFuzzer's coverage instrumentation (the targets
# themselves link the fuzzer's main, tests/fuzz).
if(ASCENT_FUZZ)
  foreach(target IN ITEMS ascent_model ascent_document ascent_charts)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# Translations: lupdate reads every source of ui/ and app/; the .qm files are embedded in ascent_document
# under :/i18n. `cmake --build build --target update_translations` refreshes the .ts files.
file(GLOB_RECURSE ascent_translatable_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.hpp
     ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/app/*.hpp)
qt_add_translations(ascent_document
  TS_FILES translations/ascent_cs.ts translations/ascent_en.ts
  SOURCES ${ascent_translatable_sources}
  # Every layer's headers, so that lupdate knows each class a message's context names.
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/ui/document/include ${PROJECT_SOURCE_DIR}/ui/charts/include
                      ${PROJECT_SOURCE_DIR}/ui/widgets/include ${PROJECT_SOURCE_DIR}/ui/charts/src
                      ${PROJECT_SOURCE_DIR}/model/include ${PROJECT_SOURCE_DIR}/app
  LUPDATE_OPTIONS -locations none -no-obsolete)

# Installation (bin, desktop integration, manual, examples, documents) and the .deb made by `cpack -G DEB`.
include(cmake/Install.cmake)
include(cmake/Package.cmake)
