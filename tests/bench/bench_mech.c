/* bench_mech.c — mechanics benchmark (BENCHMARKS.md "Mechanics assembly and one elastic
 * equilibrium (issue 3)"): generates a cube or prism, builds the stiffness pattern, assembles,
 * and solves one elastic uniaxial-compression equilibrium (sliding platens), then re-solves
 * a second load level with the kept factorization (modified Newton).  Prints the stage
 * times, the macroscopic E/E0 and ν, and the peak RSS.
 *
 *   bench_mech X Y Z D_MIN D_MAX SEED klu|cholmod|auto [sliding|fixed]
 */
#include "facet_elastic.h"
#include "lasr/geom.h"
#include "lasr/mech.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

int main(int argc, char **argv)
{
    if (argc < 8) {
        fprintf(stderr, "usage: %s X Y Z D_MIN D_MAX SEED klu|cholmod|auto [sliding|fixed]\n", argv[0]);
        return 2;
    }
    lasr_ctx *ctx = NULL;
    lasr_ctx_create(&ctx);
    lasr_geom_config cfg = {
        .specimen = {.shape = LASR_SHAPE_PRISM, .size = {atof(argv[1]), atof(argv[2]), atof(argv[3])}},
        .mix = {.cement_kg_m3 = 300, .water_cement = 0.5, .air_fraction = 0.03, .rho_cement = 3150,
                .rho_water = 1000, .d_min = atof(argv[4]), .d_max = atof(argv[5]), .fuller_n = 0.5},
        .seed = (uint64_t)atoll(argv[6]), .gap_kappa = 0.2, .surface_clearance = 0.5,
        .boundary_spacing = 1.5, .max_attempts_per_particle = 100000};
    int kind = lasr_linsolve_kind_parse(argv[7]);
    lasr_platen_kind pk = (argc > 8 && strcmp(argv[8], "fixed") == 0) ? LASR_PLATEN_FIXED : LASR_PLATEN_SLIDING;
    if (kind < 0) {
        fprintf(stderr, "unknown solver %s\n", argv[7]);
        return 2;
    }
    lasr_mesh *m = NULL;
    lasr_mech *me = NULL;
    lasr_newton *nt = NULL;
    lasr_bc *bc = NULL;
    double *q = NULL;
    int st;
    double t0 = lasr_wtime();
    if ((st = lasr_mesh_generate(ctx, &cfg, NULL, &m)))
        goto done;
    double t_mesh = lasr_wtime() - t0;
    t0 = lasr_wtime();
    if ((st = lasr_mech_create(ctx, m, &me)))
        goto done;
    double t_pattern = lasr_wtime() - t0;
    const double E0 = 43748;
    lasr_facet_elastic_params P = {E0, 0.25};
    lasr_facet_law law = {&lasr_facet_law_elastic, &P};
    lasr_newton_opts o;
    lasr_newton_opts_default(&o);
    const int64_t nd = lasr_mech_ndof(me);
    const double H = m->specimen.size[2], strain = -1e-4;
    if ((st = lasr_newton_create(ctx, me, &law, (lasr_linsolve_kind)kind, &o, &nt)) ||
        (st = lasr_bc_create(ctx, nd, &bc)) ||
        (st = lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMIN, pk, 0.0)) ||
        (st = lasr_bc_platen(ctx, bc, m, LASR_SURF_ZMAX, pk, strain * H)) ||
        (st = lasr_bc_remove_rigid_modes(ctx, bc, m, NULL)))
        goto done;
    q = calloc((size_t)nd, sizeof *q);
    lasr_newton_outcome out;
    t0 = lasr_wtime();
    if ((st = lasr_newton_solve(ctx, nt, bc, NULL, q, &out)))
        goto done;
    double t_eq = lasr_wtime() - t0;
    const lasr_newton_stats *s = lasr_newton_get_stats(nt);
    const lasr_linsolve_stats *ls = lasr_newton_linsolve_stats(nt);
    double t_asm = s->t_assembly, t_an = ls->t_analyze, t_fac = ls->t_factor, t_sol = s->t_solve;
    double eps[3];
    lasr_mech_specimen_strain(ctx, m, q, eps);
    double E = lasr_mech_face_sum(m, lasr_newton_internal_force(nt), LASR_SURF_ZMAX, 2) /
               (m->specimen.size[0] * m->specimen.size[1]) / eps[0];
    /* re-solve: a second load level with the kept factorization */
    for (int64_t p = 0; p < m->n_particles; p++)
        if (m->surface[p] & LASR_SURF_ZMAX)
            lasr_bc_fix(ctx, bc, 6 * p + 2, 2 * strain * H);
    t0 = lasr_wtime();
    if ((st = lasr_newton_solve(ctx, nt, bc, NULL, q, &out)))
        goto done;
    double t_re = lasr_wtime() - t0;
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    printf("particles %lld  facets %lld  dof %lld  nnz %lld  solver %s\n", (long long)m->n_particles,
           (long long)m->n_facets, (long long)nd, (long long)lasr_mech_nnz(me), lasr_newton_linear_solver(nt));
    printf("mesh %.3f s  pattern %.3f s  assembly %.3f s  analyze %.3f s  factor %.3f s  solve %.3f s\n",
           t_mesh, t_pattern, t_asm, t_an, t_fac, t_sol);
    printf("equilibrium (assembly+analyze+factor+solve+residuals) %.3f s  re-solve kept factor %.3f s "
           "(factorizations %lld, iterations %lld)\n",
           t_eq, t_re, (long long)s->factorizations, (long long)s->iterations);
    printf("E/E0 %.4f  nu %.4f  factor nnz %.3g  peak RSS %.0f MB  process CPU %.2f s user + %.2f s sys\n",
           E / E0, -eps[1] / eps[0], ls->factor_nnz, ru.ru_maxrss / 1024.0,
           ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec, ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec);
done:
    if (st)
        fprintf(stderr, "error: %s\n", ctx->message);
    free(q);
    lasr_bc_destroy(&bc);
    lasr_newton_destroy(&nt);
    lasr_mech_destroy(&me);
    lasr_mesh_destroy(&m);
    lasr_ctx_destroy(&ctx);
    return st ? 1 : 0;
}
