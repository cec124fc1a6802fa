# Shared by check_install.cmake and check_deb.cmake (run with cmake -P).

# VERSION, APPSTREAM_ID and ICON_SIZES, as cmake/Install.cmake configured them.
include("${BUILD_DIR}/ascent-install-facts.cmake")

# Fails unless the program found at configure time is there; names the Debian package to install.
function(ascent_require_tool path package)
  if(NOT path OR NOT EXISTS "${path}")
    message(FATAL_ERROR "a validator is missing: install the Debian package ${package} "
                        "(scripts/common.sh lists it) and configure again")
  endif()
endfunction()

# ascent_run(<what> OUTPUT <var> COMMAND <command...>): runs the command, fails with its output unless it
# exits 0, and gives stdout and stderr together in <var>.
function(ascent_run what)
  cmake_parse_arguments(arg "" "OUTPUT;ERROR" "COMMAND" ${ARGN})
  execute_process(COMMAND ${arg_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(JOIN " " shown ${arg_COMMAND})
    message(FATAL_ERROR "${what}: exit status ${rc}\n  ${shown}\n${out}${err}")
  endif()
  if(arg_OUTPUT)
    set(${arg_OUTPUT} "${out}" PARENT_SCOPE)
  endif()
  if(arg_ERROR)
    set(${arg_ERROR} "${err}" PARENT_SCOPE)
  endif()
endfunction()

function(ascent_expect_file path)
  if(NOT EXISTS "${path}" OR IS_DIRECTORY "${path}")
    message(FATAL_ERROR "not installed: ${path}")
  endif()
endfunction()

# The width and height in a PNG's IHDR chunk.
function(ascent_png_size path out_width out_height)
  file(READ "${path}" signature LIMIT 8 HEX)
  if(NOT signature STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "${path}: not a PNG file")
  endif()
  file(READ "${path}" width LIMIT 4 OFFSET 16 HEX)
  file(READ "${path}" height LIMIT 4 OFFSET 20 HEX)
  math(EXPR width "0x${width}")
  math(EXPR height "0x${height}")
  set(${out_width} ${width} PARENT_SCOPE)
  set(${out_height} ${height} PARENT_SCOPE)
endfunction()

# Runs the installed program on its own examples and on every scenario file given; each must give a JSON
# report with the ideal velocity in it.
function(ascent_check_program program)
  ascent_run("${program} --version" OUTPUT version COMMAND "${program}" --version)
  if(NOT version STREQUAL "ascent ${VERSION}\n")
    message(FATAL_ERROR "${program} --version says '${version}', not 'ascent ${VERSION}'")
  endif()
  ascent_run("${program} --example 4.1 --report json" OUTPUT report
             COMMAND "${program}" --example 4.1 --report json)
  string(JSON velocity ERROR_VARIABLE json_error GET "${report}" ideal_velocity)
  if(json_error)
    message(FATAL_ERROR "--example 4.1 --report json: not a report with ideal_velocity (${json_error})")
  endif()
  # A headless export draws offscreen and writes a PNG of the size asked for.
  set(charts "${WORK_DIR}/charts")
  file(REMOVE_RECURSE "${charts}")
  ascent_run("${program} --export-charts"
             COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen
                     "${program}" --example 4.1 --export-charts "${charts}" --charts mass-budget)
  ascent_png_size("${charts}/mass-budget.png" width height)
  foreach(scenario IN LISTS ARGN)
    ascent_run("${program} --scenario ${scenario} --report json" OUTPUT report
               COMMAND "${program}" --scenario "${scenario}" --report json)
    string(JSON velocity ERROR_VARIABLE json_error GET "${report}" ideal_velocity)
    if(json_error)
      message(FATAL_ERROR "${scenario}: the report has no ideal_velocity (${json_error})")
    endif()
  endforeach()
endfunction()

# The Python module installed under `root` (the prefix's folder): `import ascent` from there solves
# Example 4.1. Nothing to check where the build has no module (no pybind11).
function(ascent_check_python_module root)
  if(NOT PYTHON_MODULE)
    return()
  endif()
  ascent_expect_file("${root}/${PYTHON_DIR}/ascent/__init__.py")
  file(GLOB native "${root}/${PYTHON_DIR}/ascent/_ascent*.so")
  if(NOT native)
    message(FATAL_ERROR "the Python module's native part is not installed in ${root}/${PYTHON_DIR}/ascent")
  endif()
  # Lines, not ';', between the statements: CMake would split the argument there.
  ascent_run("import ascent" OUTPUT velocity
             COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=${root}/${PYTHON_DIR}" "${PYTHON}" -c
                     "import ascent\nprint(round(ascent.solve(ascent.example('4.1'))['burnout_velocity'], 3))")
  if(NOT velocity STREQUAL "1052.035\n")
    message(FATAL_ERROR "the installed Python module gives V_f = '${velocity}' for Example 4.1, not 1052.035")
  endif()
endfunction()
