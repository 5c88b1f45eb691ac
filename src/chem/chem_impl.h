/* chem_impl.h — private pieces of the chemistry integrator shared by its files: the
 * block-diagonal SUNMatrix and its exact block solver (block_matrix.c, block_solver.c) and
 * the N_Vector operations installed on the state vectors (chem_vector.c); the CVODE
 * adapter (cvode_chem.c) puts them together. */
#ifndef LASR_CHEM_IMPL_H
#define LASR_CHEM_IMPL_H

#include <stdint.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

/* Below this many entries the threaded loops run serially (a parallel region costs a few
 * microseconds). */
#define PAR_MIN 4096

/* n blocks of b × b, row-major per block, threads for the block loops (1 = serial). */
typedef struct {
    int64_t n;
    int b, threads;
    double *data; /* n b² values */
} lasr_block_mat;

#define BM(A) ((lasr_block_mat *)(A)->content)

/* A zeroed block matrix, or NULL when out of memory. */
SUNMatrix lasr_block_mat_new(SUNContext sunctx, int64_t n, int b, int threads);
/* Its n b² values (block i, row r, column c at [i b² + r b + c]). */
static inline double *lasr_block_mat_data(SUNMatrix A) { return BM(A)->data; }

/* The direct solver of a block matrix: setup inverts every block of I − γJ in place,
 * solve multiplies by the inverses.  NULL when out of memory. */
SUNLinearSolver lasr_block_solver_new(SUNContext sunctx);

/* Our vector operations on v (inherited by its clones); norm_max selects the weighted max
 * norm in place of the WRMS norm. */
void lasr_chem_vec_install(N_Vector v, int norm_max);

#endif
