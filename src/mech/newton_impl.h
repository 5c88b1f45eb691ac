/* newton_impl.h — private layout of the equilibrium driver (lasr_newton, mech.h), shared by
 * its static path (newton.c: Newton / modified Newton / BFGS) and its pseudo-dynamic path
 * (pseudo_dynamic.c: dynamic relaxation in a pseudo-time).  Both evaluate the residual
 * through lasr_newton_evaluate and factorize through lasr_newton_factorize. */
#ifndef LASR_NEWTON_IMPL_H
#define LASR_NEWTON_IMPL_H

#include "lasr/mech.h"

struct lasr_newton {
    const lasr_mech *me;
    const lasr_mesh *m;
    lasr_facet_law law;
    lasr_newton_opts o;
    int64_t ndof, nf;
    lasr_linsolve *ls;
    lasr_csc K;
    double *eps[3], *sig[3];
    double *tangent;           /* [9 nf], when the law's tangent is ever factorized */
    double *hist_old, *hist_new; /* n_hist > 0 only */
    double *eps_V;             /* [nf] tet volumetric strain of each facet's tet (n_hist > 0 only) */
    double *fint, *R, *dq;
    double *q0, *R0;           /* line search: start point and its residual */
    double *S, *Y, *rho;       /* BFGS pairs: S[i] = s_i Δq_i, Y[i] = R_before − R_after, rho = 1/S·Y */
    int n_pairs, head;         /* pairs stored; index of the oldest */
    double *alpha_ls;          /* [bfgs_memory] two-loop coefficients */
    int analyzed, factor_valid;
    int prev_iters;            /* iterations of the previous call (refactor_every rule) */
    double visc_c;             /* viscosity c = η/Δt, 0 = off */
    double *visc_ref;          /* [6 nf] mechanical strains (ε_N − ε⁰_N, ε_M, ε_L) of the reference,
                                  then 3 nf of scratch for the viscous stresses */
    double visc_force;         /* ‖viscous force‖ on the free DOFs after the last converged call */
    const lasr_bc *bc_seen;
    int64_t bc_version;
    lasr_newton_stats st;
    /* Pseudo-dynamic path (pseudo_dynamic.c), allocated only when it is chosen. */
    double *hist_from;         /* [n_hist nf] history the next evaluation starts from (path mode) */
    double *mass;              /* [ndof] lumped fictitious masses (dynamic_relaxation) */
    int mass_valid;            /* masses / the kept factorization of K0 belong to the current bc */
    double *vel, *mom;         /* [ndof] velocity v (displacement per pseudo step) and momentum P v */
    double *vel_c, *mom_c;     /* [ndof] their committed values (warm start of the next call) */
    double *eps0_c;            /* [nf] eigenstrain of the committed state (start of the ramp) */
    double *eps0_k;            /* [nf] the ramped eigenstrain of the current pseudo step */
    double *qfix;              /* [ndof] start values of the prescribed DOFs (their ramp) */
    double *Rprev;             /* [ndof] residual of the previous pseudo step */
    double lam, lam_c;         /* Rayleigh-quotient estimate of the slowest mode (λ of P⁻¹K), committed */
    double lam_call;           /* the estimate of the last call: geometric mean of its positive quotients */
    double ke_ratio;           /* kinetic / strain energy of the last converged call */
};

/* Strains, tractions (and the tangent if asked), f_int and the free residual R at q from
 * the committed history hist_from (NULL = the committed history hist_old); the trial
 * history goes to hist_new.  *rnorm = ‖R‖ (free DOFs), *reac_norm = ‖f_int‖ at the fixed
 * DOFs, *facet_norm = ‖A σ‖ over the facets. */
int lasr_newton_evaluate(lasr_ctx *ctx, lasr_newton *nt, const lasr_bc *bc, const double *q,
                         const double *eps0_N, const double *hist_from, int want_tangent,
                         double *rnorm, double *reac_norm, double *facet_norm);
/* Assemble K (the law's tangent, or with use_tangent = 0 the elastic stiffness, plus the
 * springs of bc) into nt->K and apply the Dirichlet rows and columns of bc. */
void lasr_newton_assemble(lasr_newton *nt, const lasr_bc *bc, int use_tangent);
/* lasr_newton_assemble, then analyze (once) and factorize. */
int lasr_newton_factorize(lasr_ctx *ctx, lasr_newton *nt, const lasr_bc *bc, int use_tangent);
/* Σ a·b over the free DOFs of bc. */
double lasr_newton_dot_free(const lasr_bc *bc, int64_t n, const double *a, const double *b);
/* The pseudo-dynamic equilibrium (pseudo_dynamic.c), called by lasr_newton_solve when
 * opts.equilibrium is not LASR_EQ_STATIC; same contract. */
int lasr_newton_relax(lasr_ctx *ctx, lasr_newton *nt, const lasr_bc *bc, const double *eps0_N, double *q,
                      lasr_newton_outcome *outcome);
/* Allocate the pseudo-dynamic state (zero velocity, zero committed eigenstrain). */
int lasr_newton_relax_alloc(lasr_newton *nt);
void lasr_newton_relax_free(lasr_newton *nt);
/* Accept the last pseudo-dynamic solution: velocity, momentum, eigenstrain and estimate. */
void lasr_newton_relax_commit(lasr_newton *nt);

#endif
