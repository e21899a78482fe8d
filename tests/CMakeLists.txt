# Test programs: each links the library and prints "N passed, M failed".
set(DUALCONTACT_UNIT_TESTS
  closed_forms
  halfspace_kernels
  influence_operator
  hertz_convergence
  contact_iteration
  fem_operators
  elasticity_convergence
)
foreach(_test ${DUALCONTACT_UNIT_TESTS})
  add_executable(test_${_test} ${_test}.cc)
  target_link_libraries(test_${_test} dualcontact_lib)
  deal_ii_setup_target(test_${_test})
  add_test(NAME ${_test} COMMAND test_${_test})
endforeach()

# ---------------------------------------------------------------------------
# Command-line tests: the executable on scenes, good and bad.
find_program(PYTHON3 NAMES python3 HINTS /usr/bin NO_DEFAULT_PATH)
find_program(MPIEXEC_PROGRAM NAMES mpirun mpiexec)
set(DC $<TARGET_FILE:dualcontact>)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/output)

# add_cli_test(NAME STATUS REGEX COMMAND ... [FILES ...] [CHECK ...])
function(add_cli_test name status regex)
  cmake_parse_arguments(T "" "" "COMMAND;FILES;CHECK;FORBID" ${ARGN})
  # Lists travel to the script joined by "|": ctest does not keep ";".
  string(REPLACE ";" "|" cmd "${T_COMMAND}")
  string(REPLACE ";" "|" files "${T_FILES}")
  string(REPLACE ";" "|" check "${T_CHECK}")
  set(args -DCOMMAND=${cmd} -DEXPECT_STATUS=${status} -DEXPECT_REGEX=${regex}
           -DCLEAN_DIR=${OUT}/${name})
  if(T_FILES)
    list(APPEND args -DEXPECT_FILES=${files})
  endif()
  if(T_CHECK)
    list(APPEND args -DCHECK_SCRIPT=${check})
  endif()
  if(T_FORBID)
    list(APPEND args -DFORBID_REGEX=${T_FORBID})
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${args} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT
    "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endfunction()

set(SCENES ${PROJECT_SOURCE_DIR}/prm)
set(DEFAULT_SCENE ${SCENES}/ball_halfspace.prm)

# Every scene in prm/ runs and converges.
file(GLOB scene_files ${SCENES}/*.prm)
foreach(scene ${scene_files})
  get_filename_component(scene_name ${scene} NAME_WE)
  add_cli_test(scene_${scene_name} 0 "converged after"
    COMMAND ${DC} --output ${OUT}/scene_${scene_name} ${scene}
    FILES ${OUT}/scene_${scene_name}/summary.json ${OUT}/scene_${scene_name}/history.csv)
endforeach()

# The paper's example 1: what it writes is complete and consistent.
add_cli_test(paper_example_outputs 0 "Hertz"
  COMMAND ${DC} --output ${OUT}/paper_example_outputs ${DEFAULT_SCENE}
  FORBID "warning"
  FILES ${OUT}/paper_example_outputs/parameters.prm
        ${OUT}/paper_example_outputs/profile_iteration_0005.csv
        ${OUT}/paper_example_outputs/surface.vtu
  CHECK ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py ${OUT}/paper_example_outputs)

# Results do not depend on the number of ranks.
foreach(algorithm primal dual)
  add_cli_test(ranks_1_${algorithm} 0 "converged after"
    COMMAND ${MPIEXEC_PROGRAM} -np 1 ${DC} --set Contact/Algorithm=${algorithm}
            --output ${OUT}/ranks_1_${algorithm} ${DEFAULT_SCENE})
  add_cli_test(ranks_2_${algorithm} 0 "converged after"
    COMMAND ${MPIEXEC_PROGRAM} -np 2 ${DC} --set Contact/Algorithm=${algorithm}
            --output ${OUT}/ranks_2_${algorithm} ${DEFAULT_SCENE}
    CHECK ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_summaries.py
          ${OUT}/ranks_1_${algorithm}/summary.json ${OUT}/ranks_2_${algorithm}/summary.json)
  set_tests_properties(ranks_1_${algorithm} PROPERTIES FIXTURES_SETUP ranks_${algorithm})
  set_tests_properties(ranks_2_${algorithm} PROPERTIES FIXTURES_REQUIRED ranks_${algorithm})
endforeach()

# Command line.
add_cli_test(help 0 "Usage: dualcontact" COMMAND ${DC} --help)
add_cli_test(print_parameters_prm 0 "Poisson ratio nu of the body[^\n]*\n *set Poisson ratio *= 0.3"
  COMMAND ${DC} --print-parameters prm)
add_cli_test(print_parameters_json 0 "\"Shear modulus\": {"
  COMMAND ${DC} --print-parameters json)
add_cli_test(check_scene 0 "the scene is valid" COMMAND ${DC} --check ${DEFAULT_SCENE})
add_cli_test(set_override 0 "128 x 128 cells"
  COMMAND ${DC} --set "Body/Half-space/Grid cells per side=128" --output ${OUT}/set_override ${DEFAULT_SCENE})

# Stopping rules, both conditions, force loading, through the executable.
foreach(rule "global change" "global norm change")
  string(REPLACE " " "_" rule_name "${rule}")
  add_cli_test(stopping_${rule_name} 0 "converged after [0-9]+ iterations \\(${rule}\\)"
    COMMAND ${DC} --set "Solver/Stopping rule=${rule}" --output ${OUT}/stopping_${rule_name} ${DEFAULT_SCENE})
endforeach()
add_cli_test(prescribed_force 0 "total force +0\\.(2|19999[0-9]*|20000[0-9]*) "
  COMMAND ${DC} --set Loading/Mode=force --set Loading/Force=0.2
          --set "Loading/Force tolerance=1e-6" --output ${OUT}/prescribed_force ${DEFAULT_SCENE})
add_cli_test(no_contact 0 "does not touch the surface: no contact, zero force"
  COMMAND ${DC} --set Loading/Depth=-0.01 --output ${OUT}/no_contact ${DEFAULT_SCENE})
add_cli_test(no_contact_relative_tolerance 0 "does not touch the surface: no contact, zero force"
  COMMAND ${DC} --set Loading/Depth=-0.01 --set "Solver/Tolerance meaning=relative"
          --output ${OUT}/no_contact_relative_tolerance ${DEFAULT_SCENE})

# The paper's absolute eps in a scene whose pressures are 1e-9: the run
# stops at once, and says the tolerance was too coarse; a relative eps runs
# the iteration as in the paper's units, and does not warn.
add_cli_test(tolerance_coarse_warning 0 "warning: Solver/Tolerance = 1e-06 is [0-9.]+ times the pressure's own scale"
  COMMAND ${DC} --set "Material/Shear modulus=1e-9" --set "Output/Write VTU=false"
          --output ${OUT}/tolerance_coarse_warning ${DEFAULT_SCENE})
add_cli_test(tolerance_relative 0 "converged after"
  COMMAND ${DC} --set "Material/Shear modulus=1e-9" --set "Solver/Tolerance meaning=relative"
          --set "Output/Write VTU=false" --output ${OUT}/tolerance_relative ${DEFAULT_SCENE}
  FORBID "warning")

# Failures of the iteration: their own exit status, the history kept.
add_cli_test(diverging_step 4 "diverged.*history so far is in"
  COMMAND ${DC} --set "Solver/Step size=2" --output ${OUT}/diverging_step ${DEFAULT_SCENE}
  FILES ${OUT}/diverging_step/history.csv ${OUT}/diverging_step/summary.json)
add_cli_test(diverging_absolute_step 4 "diverged"
  COMMAND ${DC} --set "Solver/Step size meaning=absolute" --set "Solver/Step size=1e4"
          --output ${OUT}/diverging_absolute_step ${DEFAULT_SCENE})
add_cli_test(iteration_cap 3 "not converged \\(iteration cap\\)"
  COMMAND ${DC} --set "Solver/Maximum iterations=5" --output ${OUT}/iteration_cap ${DEFAULT_SCENE}
  FILES ${OUT}/iteration_cap/history.csv)

# Bad input: a clear message with file, line and entry, exit status 2.
set(IN ${CMAKE_CURRENT_SOURCE_DIR}/input)
add_cli_test(bad_unknown_entry 2 "unknown_entry.prm:3: entry 'Material/Poison ratio' is unknown"
  COMMAND ${DC} ${IN}/unknown_entry.prm)
add_cli_test(bad_malformed_value 2 "malformed_value.prm:2: entry 'Material/Poisson ratio': value 'zero point three' is not allowed"
  COMMAND ${DC} ${IN}/malformed_value.prm)
add_cli_test(bad_poisson_too_large 2 "poisson_too_large.prm:2: entry 'Material/Poisson ratio': value '0.7' is not allowed"
  COMMAND ${DC} ${IN}/poisson_too_large.prm)
add_cli_test(bad_poisson_minus_one 2 "poisson_minus_one.prm:4: entry 'Material/Poisson ratio': must be in \\(-1, 0.5."
  COMMAND ${DC} ${IN}/poisson_minus_one.prm)
add_cli_test(bad_zero_shear_modulus 2 "zero_shear_modulus.prm:2: entry 'Material/Shear modulus': must be > 0"
  COMMAND ${DC} ${IN}/zero_shear_modulus.prm)
add_cli_test(bad_one_cell 2 "one_cell.prm:3: entry 'Body/Half-space/Grid cells per side': value '1' is not allowed"
  COMMAND ${DC} ${IN}/one_cell.prm)
add_cli_test(bad_zero_tolerance 2 "zero_tolerance.prm:2: entry 'Solver/Tolerance': must be > 0"
  COMMAND ${DC} ${IN}/zero_tolerance.prm)
add_cli_test(bad_negative_step 2 "negative_step.prm:2: entry 'Solver/Step size': value '-0.5' is not allowed"
  COMMAND ${DC} ${IN}/negative_step.prm)
add_cli_test(bad_unknown_subsection 2 "unknown_subsection.prm:1: subsection 'Materials' is unknown"
  COMMAND ${DC} ${IN}/unknown_subsection.prm)
add_cli_test(bad_unbalanced 2 "unbalanced.prm: There are unequal numbers of 'subsection' and 'end'"
  COMMAND ${DC} ${IN}/unbalanced.prm)
add_cli_test(bad_expression 2 "bad_expression.prm:3: entry 'Stamp/Profile': cannot parse"
  COMMAND ${DC} ${IN}/bad_expression.prm)
add_cli_test(bad_missing_file 2 "no_such_scene.prm: cannot open the scene file"
  COMMAND ${DC} ${IN}/no_such_scene.prm)
add_cli_test(bad_set_unknown 2 "--set 'Solver/Stepsize=1': entry 'Solver/Stepsize' is unknown"
  COMMAND ${DC} --set Solver/Stepsize=1 ${DEFAULT_SCENE})
add_cli_test(bad_set_zero_step 2 "--set: entry 'Solver/Step size': must be > 0"
  COMMAND ${DC} --set "Solver/Step size=0" ${DEFAULT_SCENE})
add_cli_test(bad_unwritable_output 2 "--output: output directory '/proc/dualcontact' cannot be created or written"
  COMMAND ${DC} --output /proc/dualcontact ${DEFAULT_SCENE})
add_cli_test(bad_option 2 "unknown option '--bogus'" COMMAND ${DC} --bogus ${DEFAULT_SCENE})
# On two ranks: every rank stops with the same status, the message once.
add_cli_test(bad_input_two_ranks 2 "unknown_entry.prm:3: entry 'Material/Poison ratio' is unknown"
  COMMAND ${MPIEXEC_PROGRAM} -np 2 ${DC} ${IN}/unknown_entry.prm
  FORBID "is unknown[^\n]*\n[^\n]*is unknown")

# ---------------------------------------------------------------------------
# Finite-element bodies.
set(BALL_BLOCK ${SCENES}/ball_block.prm)
add_cli_test(fem_outputs 0 "block \\(3d\\), Q1"
  COMMAND ${DC} --output ${OUT}/fem_outputs ${BALL_BLOCK}
  FILES ${OUT}/fem_outputs/volume_00.pvtu ${OUT}/fem_outputs/summary.json
        ${OUT}/fem_outputs/profile_final.csv)
# Primal and dual FEM iterations solve the same discrete problem.
foreach(algorithm primal dual)
  add_cli_test(fem_${algorithm} 0 "converged after"
    COMMAND ${DC} --set Contact/Algorithm=${algorithm} --set Solver/Tolerance=1e-10
            --set "Output/Write VTU=false" --output ${OUT}/fem_${algorithm} ${BALL_BLOCK})
endforeach()
add_test(NAME fem_primal_equals_dual COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_summaries.py
  --physics-only --tolerance 1e-6 ${OUT}/fem_primal/summary.json ${OUT}/fem_dual/summary.json)
set_tests_properties(fem_primal fem_dual PROPERTIES FIXTURES_SETUP fem_primal_dual)
set_tests_properties(fem_primal_equals_dual PROPERTIES FIXTURES_REQUIRED fem_primal_dual)
# 1 against 2 ranks: p4est for the block, METIS for the imported mesh.
foreach(scene ball_block gmsh_plate)
  add_cli_test(fem_ranks_1_${scene} 0 "converged after"
    COMMAND ${MPIEXEC_PROGRAM} -np 1 ${DC} --set Solver/Tolerance=1e-9 --set "Output/Write VTU=false"
            --output ${OUT}/fem_ranks_1_${scene} ${SCENES}/${scene}.prm)
  add_cli_test(fem_ranks_2_${scene} 0 "converged after"
    COMMAND ${MPIEXEC_PROGRAM} -np 2 ${DC} --set Solver/Tolerance=1e-9
            --output ${OUT}/fem_ranks_2_${scene} ${SCENES}/${scene}.prm
    FILES ${OUT}/fem_ranks_2_${scene}/volume_00.1.vtu
    CHECK ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_summaries.py --physics-only --tolerance 1e-6
          ${OUT}/fem_ranks_1_${scene}/summary.json ${OUT}/fem_ranks_2_${scene}/summary.json)
  set_tests_properties(fem_ranks_1_${scene} PROPERTIES FIXTURES_SETUP fem_ranks_${scene})
  set_tests_properties(fem_ranks_2_${scene} PROPERTIES FIXTURES_REQUIRED fem_ranks_${scene})
endforeach()

# Bad input for finite bodies.
add_cli_test(bad_missing_mesh 2 "gmsh_missing_mesh.prm:5: entry 'Body/Finite element/Gmsh/Mesh file': cannot open the mesh file"
  COMMAND ${DC} ${IN}/gmsh_missing_mesh.prm)
add_cli_test(bad_malformed_mesh 2 "gmsh_malformed_mesh.prm:5: entry 'Body/Finite element/Gmsh/Mesh file': '[^']*malformed.msh' is not a readable 3d gmsh mesh"
  COMMAND ${DC} ${IN}/gmsh_malformed_mesh.prm)
add_cli_test(bad_boundary_id 2 "gmsh_wrong_boundary_id.prm:8: entry 'Body/Finite element/Gmsh/Contact boundary id': the mesh '[^']*' has no boundary with id 7"
  COMMAND ${DC} ${IN}/gmsh_wrong_boundary_id.prm)
add_cli_test(bad_stamp_cannot_touch 2 "the stamp cannot touch the contact surface"
  COMMAND ${DC} --set Loading/Depth=-1 ${BALL_BLOCK})
add_cli_test(bad_fem_incompressible 2 "fem_incompressible.prm:5: entry 'Material/Poisson ratio': must be < 0.5 for a finite-element body"
  COMMAND ${DC} ${IN}/fem_incompressible.prm)
add_cli_test(linear_solver_fails 5 "linear solver failed: the elastic solve \\(CG with AMG\\) did not converge"
  COMMAND ${DC} --set "Body/Finite element/Maximum linear iterations=1" --output ${OUT}/linear_solver_fails ${BALL_BLOCK}
  FILES ${OUT}/linear_solver_fails/history.csv)
add_cli_test(linear_solver_fails_two_ranks 5 "linear solver failed"
  COMMAND ${MPIEXEC_PROGRAM} -np 2 ${DC} --set "Body/Finite element/Maximum linear iterations=1"
          --output ${OUT}/linear_solver_fails_two_ranks ${BALL_BLOCK})
# Trilinos's own failure (AztecOO cannot reach a tolerance below double
# precision) stops the run the same way, on every rank.
add_cli_test(linear_solver_precision_two_ranks 5 "failed in Trilinos: AztecOO[^\n]*loss of precision"
  COMMAND ${MPIEXEC_PROGRAM} -np 2 ${DC} --set "Body/Finite element/Linear solver tolerance=1e-18"
          --output ${OUT}/linear_solver_precision_two_ranks ${BALL_BLOCK}
  FILES ${OUT}/linear_solver_precision_two_ranks/history.csv)
# A load many orders below the step estimate's: the warm start must not ask
# CG for more digits than double precision holds.
add_cli_test(fem_tiny_load 0 "converged after"
  COMMAND ${DC} --set Loading/Depth=1e-7 --set "Solver/Tolerance meaning=relative"
          --set "Output/Write VTU=false" --output ${OUT}/fem_tiny_load ${BALL_BLOCK}
  FORBID "warning")
add_cli_test(bad_mesh_two_ranks 2 "cannot open the mesh file"
  COMMAND ${MPIEXEC_PROGRAM} -np 2 ${DC} ${IN}/gmsh_missing_mesh.prm)
# The linearized condition on a curved S_c (the hemisphere on a flat).
add_cli_test(fem_linearized_hemisphere 0 "linearized condition.*\n.*converged after"
  COMMAND ${DC} --set "Contact/Non-penetration condition=linearized" --set "Output/Write VTU=false"
          --output ${OUT}/fem_linearized_hemisphere ${SCENES}/hemisphere_on_flat.prm)

# FEM against the half-space engine, same ball and depth. The band is the
# block-size effect measured in doc/benchmark_fem.md: a 4 x 4 x 2 block fixed
# at its base is stiffer than the half-space by +10.5 % (+5.2 % at width 8,
# +23 % at width 2), while this scene's mesh is within 0.2 % of the finest
# run; +-3.5 % covers the mesh, the iteration tolerance and the half-space
# engine's own grid error (< 0.1 % at M = 64).
add_cli_test(halfspace_for_ball_block 0 "converged after"
  COMMAND ${DC} --set "Body/Half-space/Grid cells per side=64" --set Loading/Depth=0.05
          --set Solver/Tolerance=1e-8 --output ${OUT}/halfspace_for_ball_block ${DEFAULT_SCENE})
add_test(NAME fem_ball_block_vs_halfspace COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_force_ratio.py
  ${OUT}/fem_outputs/summary.json ${OUT}/halfspace_for_ball_block/summary.json 0.07 0.14)
set_tests_properties(fem_outputs halfspace_for_ball_block PROPERTIES FIXTURES_SETUP ball_block_runs)
set_tests_properties(fem_ball_block_vs_halfspace PROPERTIES FIXTURES_REQUIRED ball_block_runs)

# The direct solver gives the answer of CG with AMG.
add_cli_test(fem_direct_solver 0 "converged after"
  COMMAND ${DC} --set "Body/Finite element/Linear solver=direct" --set Solver/Tolerance=1e-10
          --set "Output/Write VTU=false" --output ${OUT}/fem_direct_solver ${BALL_BLOCK})
set_tests_properties(fem_direct_solver PROPERTIES FIXTURES_SETUP fem_direct)
add_test(NAME fem_direct_equals_amg COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_summaries.py
  --physics-only --tolerance 1e-6 ${OUT}/fem_dual/summary.json ${OUT}/fem_direct_solver/summary.json)
set_tests_properties(fem_direct_equals_amg PROPERTIES FIXTURES_REQUIRED "fem_direct;fem_primal_dual")

# Curved S_c against Hertz with the body's radius: doc/verification.md finds
# the hemisphere fixed on its flat face +7 % (2 local levels) and +8 % (3)
# stiffer than Hertz's half-space; the band allows +-4 %.
add_cli_test(fem_hemisphere_hertz 0 "converged after"
  COMMAND ${DC} --set "Output/Write VTU=false" --output ${OUT}/fem_hemisphere_hertz ${SCENES}/hemisphere_on_flat.prm
  CHECK ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_force_ratio.py ${OUT}/fem_hemisphere_hertz/summary.json hertz 0.03 0.11)

add_cli_test(bad_same_boundary_ids 2 "gmsh_same_ids.prm:7: entry 'Body/Finite element/Gmsh/Fixed boundary id': must differ from the contact boundary id"
  COMMAND ${DC} ${IN}/gmsh_same_ids.prm)

# The accelerated scheme (Section 3) solves the same FEM problem.
add_cli_test(fem_dual_accelerated 0 "converged after"
  COMMAND ${DC} --set "Solver/Scheme=accelerated" --set Solver/Tolerance=1e-10
          --set "Output/Write VTU=false" --output ${OUT}/fem_dual_accelerated ${BALL_BLOCK})
set_tests_properties(fem_dual_accelerated PROPERTIES FIXTURES_SETUP fem_accelerated)
add_test(NAME fem_accelerated_equals_first_order COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/compare_summaries.py
  --physics-only --tolerance 1e-6 ${OUT}/fem_dual/summary.json ${OUT}/fem_dual_accelerated/summary.json)
set_tests_properties(fem_accelerated_equals_first_order PROPERTIES FIXTURES_REQUIRED "fem_accelerated;fem_primal_dual")
