# Tests are found by convention; nothing here lists them one by one.
#
#  - tests/unit/<folder>/<name>.cc: a program that links the library and
#    prints "N passed, M failed"; the folders mirror include/dualcontact/.
#    Test name: unit/<folder>/<name>.
#  - tests/cli/<name>.prm: one run of the executable, described by its header
#    (see tests/README.md): the scene (the file itself unless "# SCENE:"),
#    "# ARGS:", "# MPI:", "# EXIT:", "# EXPECT:", "# FORBID:", "# FILES:",
#    "# CHECK:" and "# NEEDS:". Test name: cli/<name>.
#  - prm/*.prm: every scene runs and converges. Test name: scene/<name>.
#  - tests/answers/<group>/<case>.json: the pinned answers of each scene and
#    of some cli cases. Test name: answer/<group>/<case>.

find_program(PYTHON3 NAMES python3 HINTS /usr/bin NO_DEFAULT_PATH)
find_program(MPIEXEC_PROGRAM NAMES mpirun mpiexec)
set(DC $<TARGET_FILE:dualcontact>)
set(CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/output)
set(MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
# The checks import the Python package (python/dualcontact) and run this build's program.
set(TEST_ENV "${MPI_ENV};PYTHONPATH=${PROJECT_SOURCE_DIR}/python;DUALCONTACT=$<TARGET_FILE:dualcontact>")

# --- Unit tests -------------------------------------------------------------
file(GLOB_RECURSE unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cc)
foreach(source ${unit_sources})
  file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  string(REGEX REPLACE "\\.cc$" "" name ${relative})
  string(REPLACE "/" "_" target test_${name})
  add_executable(${target} ${source})
  target_link_libraries(${target} dualcontact_lib)
  # For the test meshes and geometries under prm/ and tests/.
  target_compile_definitions(${target} PRIVATE DUALCONTACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  deal_ii_setup_target(${target})
  target_precompile_headers(${target} REUSE_FROM dualcontact_lib)
  add_test(NAME ${name} COMMAND ${target})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${MPI_ENV}")
endforeach()

# --- Command-line cases -------------------------------------------------------
# add_run(NAME STATUS COMMAND ...): run_cli.cmake runs it and checks the rest.
function(add_run name status)
  cmake_parse_arguments(T "" "EXPECT;FORBID" "COMMAND;FILES;CHECK" ${ARGN})
  # Lists travel to the script joined by "|": ctest does not keep ";".
  string(REPLACE ";" "|" cmd "${T_COMMAND}")
  set(args -DCOMMAND=${cmd} -DEXPECT_STATUS=${status} -DCLEAN_DIR=${CLI_OUT}/${name}
           "-DSCHEMA_CHECK=${PYTHON3}|${CMAKE_CURRENT_SOURCE_DIR}/check_summary_schema.py|--doc|${PROJECT_SOURCE_DIR}/doc/summary.md")
  foreach(key EXPECT FORBID)
    if(T_${key})
      list(APPEND args "-D${key}_REGEX=${T_${key}}")
    endif()
  endforeach()
  foreach(key FILES CHECK)
    if(T_${key})
      string(REPLACE ";" "|" joined "${T_${key}}")
      list(APPEND args "-D${key}=${joined}")
    endif()
  endforeach()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${args} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  # A check that cannot run on this machine (no tmpfs mount) says SKIPPED.
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${TEST_ENV}"
                       SKIP_REGULAR_EXPRESSION "SKIPPED:")
endfunction()

# The value of header line "# KEY: value" of a case file, or "".
function(case_header file key result)
  file(STRINGS ${file} lines REGEX "^# ${key}: ")
  set(value "")
  if(lines)
    list(GET lines 0 line)
    string(REGEX REPLACE "^# ${key}: " "" value "${line}")
  endif()
  set(${result} "${value}" PARENT_SCOPE)
endfunction()

file(GLOB case_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.prm)
foreach(file ${case_files})
  get_filename_component(case ${file} NAME_WE)
  set(out ${CLI_OUT}/cli/${case})
  foreach(key SCENE ARGS MPI EXIT EXPECT FORBID FILES CHECK NEEDS)
    case_header(${file} ${key} ${key})
  endforeach()
  if(EXIT STREQUAL "")
    message(FATAL_ERROR "${file}: no '# EXIT:' line")
  endif()
  separate_arguments(args UNIX_COMMAND "${ARGS}")
  set(command ${DC} --output ${out} ${args})
  if(SCENE STREQUAL "")
    list(APPEND command ${file})
  elseif(NOT SCENE STREQUAL "none")
    list(APPEND command ${PROJECT_SOURCE_DIR}/${SCENE})
  endif()
  if(NOT MPI STREQUAL "")
    set(command ${MPIEXEC_PROGRAM} -np ${MPI} ${command})
  endif()
  set(files "")
  separate_arguments(file_names UNIX_COMMAND "${FILES}")
  foreach(f ${file_names})
    list(APPEND files ${out}/${f})
  endforeach()
  foreach(placeholder "@PYTHON@|${PYTHON3}" "@TESTS@|${CMAKE_CURRENT_SOURCE_DIR}"
                      "@CLI_OUT@|${CLI_OUT}/cli" "@SCENE_OUT@|${CLI_OUT}/scene" "@OUT@|${out}"
                      "@DC@|${DC}" "@TOP@|${PROJECT_SOURCE_DIR}")
    string(REPLACE "|" ";" pair "${placeholder}")
    list(GET pair 0 from)
    list(GET pair 1 to)
    string(REPLACE "${from}" "${to}" CHECK "${CHECK}")
  endforeach()
  separate_arguments(check UNIX_COMMAND "${CHECK}")
  add_run(cli/${case} ${EXIT} COMMAND ${command} EXPECT "${EXPECT}" FORBID "${FORBID}"
          FILES ${files} CHECK ${check})
  set_tests_properties(cli/${case} PROPERTIES FIXTURES_SETUP ${case})
  if(NOT NEEDS STREQUAL "")
    separate_arguments(needed UNIX_COMMAND "${NEEDS}")
    set_tests_properties(cli/${case} PROPERTIES FIXTURES_REQUIRED "${needed}")
  endif()
endforeach()

# --- Every scene in prm/ runs and converges -----------------------------------
file(GLOB scene_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/prm/*.prm)
foreach(scene ${scene_files})
  get_filename_component(name ${scene} NAME_WE)
  set(out ${CLI_OUT}/scene/${name})
  add_run(scene/${name} 0 COMMAND ${DC} --output ${out} ${scene} EXPECT "converged after"
          FORBID "NOT converged" FILES ${out}/summary.json ${out}/history.csv)
  set_tests_properties(scene/${name} PROPERTIES FIXTURES_SETUP scene_${name})
endforeach()

# --- Pinned answers: tests/answers/<group>/<case>.json against the case's run --
# Every scene in prm/ is pinned (one without a reference fails), and the cli
# cases that have a reference; tests/answers.py pin (make pin-answers)
# regenerates them.
set(pinned_cases "")
foreach(scene ${scene_files})
  get_filename_component(name ${scene} NAME_WE)
  list(APPEND pinned_cases scene/${name})
endforeach()
file(GLOB pinned_cli CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/answers/cli/*.json)
foreach(file ${pinned_cli})
  get_filename_component(name ${file} NAME_WE)
  list(APPEND pinned_cases cli/${name})
endforeach()
foreach(case ${pinned_cases})
  string(REGEX REPLACE "^scene/" "scene_" fixture ${case})
  string(REGEX REPLACE "^cli/" "" fixture ${fixture})
  add_test(NAME answer/${case}
           COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/answers.py check ${case}
                   --output ${CLI_OUT}/${case})
  set_tests_properties(answer/${case} PROPERTIES FIXTURES_REQUIRED ${fixture} ENVIRONMENT "${TEST_ENV}")
endforeach()

# --- summary.json's document is the program's schema --------------------------
add_test(NAME doc/summary_schema
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_summary_schema.py
                 --doc ${PROJECT_SOURCE_DIR}/doc/summary.md --program ${DC})

# --- The reference pages are the program's own: doc/parameters.md and the
# schema block of doc/summary.md (make docs regenerates them).
add_test(NAME doc/reference_current
         COMMAND ${PYTHON3} ${PROJECT_SOURCE_DIR}/tools/make_reference_docs.py $<TARGET_FILE:dualcontact> --check)

# --- The layout's limits: no library file over 400 lines, no function over 80
add_test(NAME style/lengths COMMAND ${PYTHON3} ${PROJECT_SOURCE_DIR}/tools/function_lengths.py)

# --- The study programs and recipes in benchmarks/ -------------------------------
# The Fig. 3 breakdown checks that its own combination is dualcontact's.
add_test(NAME benchmarks/fig3_breakdown COMMAND fig3_breakdown 16)
# The accuracy-target recipe (doc/accuracy.md) on two scenes it was not tuned
# on: the elliptic stamp on the half-space, and a plane-strain FEM body under
# a paraboloid with Q1 elements (the prm's cylinder has a sphere and Q2);
# each against a reference two levels finer.
add_test(NAME benchmarks/accuracy_target_elliptic
         COMMAND ${PYTHON3} ${PROJECT_SOURCE_DIR}/benchmarks/tradeoff/accuracy_target.py
                 ${PROJECT_SOURCE_DIR}/prm/elliptic_expression.prm --target 0.001
                 --build $<TARGET_FILE_DIR:dualcontact> --verify finer)
add_test(NAME benchmarks/accuracy_target_plane_strain
         COMMAND ${PYTHON3} ${PROJECT_SOURCE_DIR}/benchmarks/tradeoff/accuracy_target.py
                 ${PROJECT_SOURCE_DIR}/prm/cylinder_plane_strain.prm --target 0.003
                 --set Stamp/Shape=paraboloid --set Stamp/Radius=2 --set Loading/Depth=0.02
                 --set "Material/Poisson ratio=0.2" --set "Body/Finite element/Degree=1"
                 --build $<TARGET_FILE_DIR:dualcontact> --verify finer)
# The effect of nu < 0.5 on Cattaneo-Mindlin (doc/friction.md): the study's
# claims on a coarse grid.
add_test(NAME benchmarks/cattaneo_poisson_check
         COMMAND ${PYTHON3} ${PROJECT_SOURCE_DIR}/benchmarks/cattaneo_poisson/run.py
                 $<TARGET_FILE_DIR:dualcontact> --cells 32 --check)
set_tests_properties(benchmarks/accuracy_target_elliptic benchmarks/accuracy_target_plane_strain
                     benchmarks/cattaneo_poisson_check PROPERTIES ENVIRONMENT "${TEST_ENV}")

# Installed as a library: the package, and a program of one's own built on it.
add_test(NAME install/depth_study
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/output/install)
set_tests_properties(install/depth_study PROPERTIES ENVIRONMENT "${MPI_ENV}")

# The Python package against this build's program (doc/python.md).
add_test(NAME python/module
         COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_python_module.py
                 ${PROJECT_SOURCE_DIR}/prm/ball_halfspace.prm ${CMAKE_CURRENT_BINARY_DIR}/output/python_module)
set_tests_properties(python/module PROPERTIES ENVIRONMENT "${TEST_ENV}")

# The longest tests first. Without a timing history (a fresh clone, as on
# CI) ctest starts tests in the order written, and the study tests above
# come last: one of minutes started last holds up the end of the run.
set_tests_properties(benchmarks/accuracy_target_plane_strain scene/rolling_block cli/tet_ranks_2
                     cli/fem_cattaneo_two_ranks cli/tet_ranks_1 scene/cattaneo_strip
                     cli/fem_ranks_2_gmsh_plate scene/tet_block benchmarks/cattaneo_poisson_check
                     cli/fuzz_scenes install/depth_study
                     PROPERTIES COST 1000)
