# Benchmarks: executables, not tests (they are not registered with ctest).
# Each area adds its own target below; run them by hand (see BENCHMARKS.md).

# Linear solvers (issue 3): KLU vs CHOLMOD on LDPM-like matrices.
add_executable(bench_linsolve bench_linsolve.c)
target_link_libraries(bench_linsolve PRIVATE lasr_lib)
target_include_directories(bench_linsolve PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(bench_linsolve PRIVATE ${LASR_WARNINGS})
set_target_properties(bench_linsolve PROPERTIES LINKER_LANGUAGE CXX
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

# Mechanics (issue 3): assembly and one elastic equilibrium of a generated specimen.
add_executable(bench_mech bench_mech.c)
target_link_libraries(bench_mech PRIVATE lasr_lib)
target_include_directories(bench_mech PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/models)
target_compile_options(bench_mech PRIVATE ${LASR_WARNINGS})
set_target_properties(bench_mech PROPERTIES LINKER_LANGUAGE CXX
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

# Mesh generation (issue 2): wall time per stage and peak RSS of lasr_mesh_generate.
add_executable(bench_mesh bench_mesh.c)
target_link_libraries(bench_mesh PRIVATE lasr_lib)
target_compile_options(bench_mesh PRIVATE ${LASR_WARNINGS})
set_target_properties(bench_mesh PROPERTIES LINKER_LANGUAGE CXX
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

# Chemistry (issue 4): CVODE over N aggregates, block vs KLU, cost per RHS evaluation.
add_executable(bench_chem bench_chem.c)
target_link_libraries(bench_chem PRIVATE lasr_lib)
target_include_directories(bench_chem PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/models)
target_compile_options(bench_chem PRIVATE ${LASR_WARNINGS})
set_target_properties(bench_chem PROPERTIES LINKER_LANGUAGE CXX
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

# Facet law (issue 6): CPU time per facet of the Cusatis 2011 kernel.
add_executable(bench_law bench_law.c)
target_link_libraries(bench_law PRIVATE lasr_lib)
target_include_directories(bench_law PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/models)
target_compile_options(bench_law PRIVATE ${LASR_WARNINGS})
set_target_properties(bench_law PROPERTIES LINKER_LANGUAGE CXX
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

# Mesh output (issue 15): lasr_h5_write_mesh under each filter and chunk setting.
add_executable(bench_h5_mesh bench_h5_mesh.c)
target_link_libraries(bench_h5_mesh PRIVATE lasr_lib)
target_compile_options(bench_h5_mesh PRIVATE ${LASR_WARNINGS})
set_target_properties(bench_h5_mesh PROPERTIES LINKER_LANGUAGE CXX
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
