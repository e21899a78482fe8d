cmake_minimum_required(VERSION 3.13)

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

project(dualcontact VERSION 0.5.0 LANGUAGES CXX)

# The solver relies on these deal.II features; fail at configure time, not at
# link time or, worse, at run time.
foreach(_feature MPI TRILINOS METIS P4EST MUPARSER)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR "deal.II was configured without ${_feature}; dualcontact needs it.")
  endif()
endforeach()

find_path(FFTW3_INCLUDE_DIR fftw3.h)
find_library(FFTW3_LIBRARY fftw3)
find_library(FFTW3_THREADS_LIBRARY fftw3_threads)
if(NOT FFTW3_INCLUDE_DIR OR NOT FFTW3_LIBRARY OR NOT FFTW3_THREADS_LIBRARY)
  message(FATAL_ERROR "FFTW3 (with its threads library) not found (Debian package libfftw3-dev).")
endif()

# The library: every source under source/, one folder per concept
# (doc/architecture.md). A new plugin is a new file here and one line in
# its folder's register list.
file(GLOB_RECURSE DUALCONTACT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/source/*.cc)

# The version and the git revision at configure time, for --version and
# summary.json ("unknown" outside a git checkout).
set(DUALCONTACT_GIT_REVISION "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE _revision OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _git_status ERROR_QUIET)
  if(_git_status EQUAL 0)
    set(DUALCONTACT_GIT_REVISION "${_revision}")
  endif()
endif()
# A generated header read by source/base/version.cc and the launcher alone,
# so a new revision recompiles those two files.
configure_file(${PROJECT_SOURCE_DIR}/source/base/version_config.h.in
               ${CMAKE_BINARY_DIR}/generated/version_config.h @ONLY)

include(GNUInstallDirs)
add_library(dualcontact_lib ${DUALCONTACT_SOURCES})
target_include_directories(dualcontact_lib
                           PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> ${FFTW3_INCLUDE_DIR}
                           PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(dualcontact_lib ${FFTW3_THREADS_LIBRARY} ${FFTW3_LIBRARY})
deal_ii_setup_target(dualcontact_lib)
# Parsing deal.II's headers is most of each file's compile time: parse the
# ones most files include once (the unit tests reuse them too).
target_precompile_headers(dualcontact_lib PRIVATE
  <deal.II/base/parameter_handler.h> <deal.II/base/mpi.h> <deal.II/base/point.h>
  <deal.II/base/quadrature_lib.h> <deal.II/lac/vector.h> <deal.II/lac/full_matrix.h>
  <deal.II/lac/trilinos_vector.h> <deal.II/lac/affine_constraints.h>
  <deal.II/grid/tria.h> <deal.II/dofs/dof_handler.h> <deal.II/fe/fe_values.h>
  <map> <memory> <string> <vector>)

# The solver, and the command users run: a launcher that sets the C
# library's huge-page tunable and becomes the solver (app/launcher.cc).
add_executable(dualcontact_solver app/main.cc)
set_target_properties(dualcontact_solver PROPERTIES OUTPUT_NAME dualcontact-solver)
target_link_libraries(dualcontact_solver dualcontact_lib)
deal_ii_setup_target(dualcontact_solver)
add_executable(dualcontact app/launcher.cc)
target_include_directories(dualcontact PRIVATE include ${CMAKE_BINARY_DIR}/generated)
add_dependencies(dualcontact dualcontact_solver)

# A study program on the library (benchmarks/fig3_breakdown/README.md), built and tested
# with the rest so it cannot rot.
add_executable(fig3_breakdown benchmarks/fig3_breakdown/fig3_breakdown.cc)
target_link_libraries(fig3_breakdown dualcontact_lib)
deal_ii_setup_target(fig3_breakdown)

# Installation (cmake --install build --prefix DIR): the executables, the
# library with its headers, and a CMake package, so that a deal.II program
# of one's own links the engines: find_package(dualcontact), target
# dualcontact::dualcontact (doc/examples/depth_study).
include(CMakePackageConfigHelpers)
set_target_properties(dualcontact_lib PROPERTIES OUTPUT_NAME dualcontact EXPORT_NAME dualcontact)
install(TARGETS dualcontact dualcontact_solver RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS dualcontact_lib EXPORT dualcontactTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/dualcontact DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/dualcontact)
install(EXPORT dualcontactTargets NAMESPACE dualcontact:: DESTINATION ${_package_dir})
configure_package_config_file(source/dualcontactConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/dualcontactConfig.cmake INSTALL_DESTINATION ${_package_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/dualcontactConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/dualcontactConfig.cmake ${CMAKE_BINARY_DIR}/dualcontactConfigVersion.cmake
        DESTINATION ${_package_dir})
# The manual page, from the program's own --help and --print-parameters.
find_program(PYTHON3_FOR_MAN NAMES python3 HINTS /usr/bin NO_DEFAULT_PATH)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/dualcontact.1
                   COMMAND ${PYTHON3_FOR_MAN} ${PROJECT_SOURCE_DIR}/tools/make_manpage.py $<TARGET_FILE:dualcontact>
                           > ${CMAKE_BINARY_DIR}/dualcontact.1
                   DEPENDS dualcontact dualcontact_solver ${PROJECT_SOURCE_DIR}/tools/make_manpage.py
                   COMMENT "The manual page dualcontact.1")
add_custom_target(manual_page ALL DEPENDS ${CMAKE_BINARY_DIR}/dualcontact.1)
install(FILES ${CMAKE_BINARY_DIR}/dualcontact.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# The Python package (doc/python.md), where Debian's Python looks under a
# prefix, and the path of the program installed with it, for it to run.
install(DIRECTORY python/dualcontact DESTINATION lib/python3/dist-packages
        PATTERN __pycache__ EXCLUDE)
install(CODE "file(WRITE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/lib/python3/dist-packages/dualcontact/_installed_program\"
                \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/dualcontact\\n\")")

enable_testing()
add_subdirectory(tests)
