# Benchmarks: executables, not tests (they are not registered with ctest).
# Each area adds its own target below; run them by hand (see BENCHMARKS.md).

# Linear solvers (issue 3): KLU vs CHOLMOD on LDPM-like matrices.
add_executable(bench_linsolve bench_linsolve.c)
target_link_libraries(bench_linsolve PRIVATE lasr_lib)
target_include_directories(bench_linsolve PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(bench_linsolve PRIVATE ${LASR_WARNINGS})
set_target_properties(bench_linsolve PROPERTIES LINKER_LANGUAGE CXX
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
