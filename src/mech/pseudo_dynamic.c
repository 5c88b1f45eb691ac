/* pseudo_dynamic.c — equilibrium by dynamic relaxation in a pseudo-time τ (mech.h,
 * lasr_equilibrium_kind; issue 14), the path of the equilibrium driver for heavy cracking.
 *
 * The static problem R(q) = f_ext − f_int(q) = 0 is reached as the rest state of the damped
 * pseudo-dynamics P q̈ + C q̇ = R(q), integrated with unit pseudo-step by central
 * differences with the heavy-ball form of the damping (Polyak 1964; dynamic relaxation:
 * Underwood 1983, in Computational Methods for Transient Analysis, ch. 5):
 *   P v_{k+1} = β_k P v_k + R(q_k),   q_{k+1} = q_k + v_{k+1}
 * (v the displacement per pseudo step, m = P v its momentum, kept as a vector so that the
 * kinetic energy ½ v·m costs no product).  One facet-law batch per step, no line search, no
 * refactorization; the matrix P is fixed for the mesh and its supports:
 *   DYNAMIC_RELAXATION    P = diag(Σ_j |K0_ij|) (lumped, Gershgorin: every eigenvalue of
 *                         P⁻¹K0 lies in (0, 1], so the unit step is stable), no solve;
 *   STIFFNESS_RELAXATION  P = K0, the elastic stiffness with the supports' springs, one
 *                         solve with its kept factorization per step: P⁻¹K0 = I, so all
 *                         elastic modes share one pseudo-frequency and only softened
 *                         facets make slower modes.
 * For a mode λ of P⁻¹K_t the recursion is e_{k+1} = (1 + β − λ) e_k − β e_{k−1}; β =
 * (1 − √λ_min)² damps the slowest mode critically and every faster one at least as fast
 * (|z| = √β for λ ∈ [λ_min, 1]).  λ_min is estimated by the Rayleigh quotient of the last
 * move at constant load, λ̂ = v·(R_{k−1} − R_k)/(v·P v) (adaptive damping); a softening
 * move (λ̂ ≤ 0) gets the lightest damping, LAM_FLOOR.  The estimate of a converged call
 * is kept for the next one.
 * Load ramp: the increment of the eigenstrains (ε⁰ from the committed one to eps0_N) and
 * of the prescribed DOFs (from their values in q on entry to those of bc) follows
 * s(x) = (1 − cos πx)/2 over n_ramp = ⌈dyn_ramp_periods · 2π/√(α λ̂)⌉ pseudo steps (the
 * period of the slowest mode), so that the response is quasi-static within each step.
 * With P = K0 the free DOFs follow the ramp by the elastic predictor as well: q += Δs K0⁻¹ r_0,
 * r_0 the unbalanced force of the whole increment on the elastic facets (one solve per
 * call), which is the exact response of every elastic mode (a uniform eigenstrain is
 * carried by it without a transient); the dynamics supply what the cracking adds.
 * History (dyn_path): 1, the facet law steps along the pseudo-time path (each evaluation
 * starts from the previous one's trial state: a transient overshoot cracks as it would in
 * a real dynamic test, and softening or snap-through is crossed by the inertia, not by a
 * static iteration); 0, every evaluation starts from the committed history (the static
 * incremental problem, solved by the pseudo-dynamics instead of Newton).
 * Converged at a state q_k when, after the ramp, ‖R(q_k)‖ ≤ tol and β‖m_k‖ ≤ tol (no motion
 * carried on either: an undamped swing passes R = 0 at full speed), tol = max(dyn_rtol · ref,
 * atol), ref = max(‖f_ext‖, ‖reactions‖, ‖A σ‖_facets), the force scale of the static path.
 * A state that is static but still moving (along a mode nothing resists, or through the
 * equilibrium of an oscillation) has its momentum zeroed (kinetic damping) and is accepted
 * if it is still static one step later from rest.
 * The accepted state is the evaluated q_k; its static residual ‖R‖/ref and its kinetic
 * to strain energy ratio ½ v·Pv / ½ Σ A ℓ σ·(ε − ε⁰) are reported (lasr_newton_stats).
 * The facet law is rate independent: τ enters nothing but the inertia.
 * A stop request (SIGINT/SIGTERM, interrupt.h) ends a call within 64 pseudo steps with
 * LASR_INTERRUPTED and no message: the caller names the time.
 */
#include "newton_impl.h"

#include "lasr/interrupt.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Lightest damping: β ≤ (1 − √LAM_FLOOR)², for a softening move or an estimate below it. */
#define LAM_FLOOR 1e-6
/* Upper bound assumed for the spectrum of P⁻¹K_t: 1 for K0 itself (Gershgorin bounds the
 * lumped one by 1 as well), with room for laws stiffer than E0 (a densified E_d > E0). */
#define LAM_MAX 1.5

int lasr_newton_relax_alloc(lasr_newton *nt)
{
    const size_t nd = (size_t)nt->ndof, nf = (size_t)nt->nf;
    nt->vel = calloc(nd, sizeof(double));
    nt->mom = calloc(nd, sizeof(double));
    nt->vel_c = calloc(nd, sizeof(double));
    nt->mom_c = calloc(nd, sizeof(double));
    nt->qfix = calloc(nd, sizeof(double));
    nt->Rprev = calloc(nd, sizeof(double));
    nt->eps0_c = calloc(nf + 1, sizeof(double));
    nt->eps0_k = calloc(nf + 1, sizeof(double));
    int bad = !nt->vel || !nt->mom || !nt->vel_c || !nt->mom_c || !nt->qfix || !nt->Rprev || !nt->eps0_c ||
              !nt->eps0_k;
    if (nt->o.equilibrium == LASR_EQ_DYNAMIC_RELAXATION)
        bad |= !(nt->mass = calloc(nd, sizeof(double)));
    if (nt->hist_old && nt->o.dyn_path)
        bad |= !(nt->hist_from = malloc((size_t)nt->law.ops->n_hist * nf * sizeof(double)));
    nt->lam = nt->lam_c = nt->lam_call = 1.0;
    return bad ? -1 : 0;
}

void lasr_newton_relax_free(lasr_newton *nt)
{
    free(nt->vel);
    free(nt->mom);
    free(nt->vel_c);
    free(nt->mom_c);
    free(nt->qfix);
    free(nt->Rprev);
    free(nt->eps0_c);
    free(nt->eps0_k);
    free(nt->mass);
    free(nt->hist_from);
}

void lasr_newton_relax_commit(lasr_newton *nt)
{
    const size_t nd = (size_t)nt->ndof;
    memcpy(nt->vel_c, nt->vel, nd * sizeof(double));
    memcpy(nt->mom_c, nt->mom, nd * sizeof(double));
    memcpy(nt->eps0_c, nt->eps0_k, (size_t)nt->nf * sizeof(double));
    nt->lam_c = nt->lam_call;
}

/* Lumped masses: the absolute row sums of K0 over the free DOFs (K is symmetric, so the
 * column sums of the stored CSC), plus the springs; 1 at fixed DOFs (never used). */
static void lumped_masses(lasr_newton *nt, const lasr_bc *bc)
{
    lasr_newton_assemble(nt, bc, 0);
    const lasr_csc *K = &nt->K;
    for (int64_t c = 0; c < nt->ndof; c++) {
        double s = 0;
        if (!lasr_bc_is_fixed(bc, c))
            for (int64_t p = K->colptr[c]; p < K->colptr[c + 1]; p++)
                if (!lasr_bc_is_fixed(bc, K->rowind[p]))
                    s += fabs(K->val[p]);
        nt->mass[c] = s > 0 ? s : 1.0;
    }
}

static double ramp(double x) { return x >= 1.0 ? 1.0 : 0.5 * (1.0 - cos(M_PI * x)); }

/* Heavy-ball step α and momentum β for the spectrum [λ, LAM_MAX] of P⁻¹K (Polyak's
 * optimum: both ends critically damped, every mode between decays by √β per step). */
static void heavy_ball(double lam, double *alpha, double *beta)
{
    if (!(lam > LAM_FLOOR))
        lam = LAM_FLOOR;
    if (lam > LAM_MAX)
        lam = LAM_MAX;
    const double a = sqrt(lam), b = sqrt(LAM_MAX);
    *alpha = 4.0 / ((a + b) * (a + b));
    *beta = ((b - a) / (b + a)) * ((b - a) / (b + a));
}

/* ½ Σ A ℓ σ·(ε − ε⁰) of the last evaluation. */
static double strain_energy(const lasr_newton *nt, const double *eps0)
{
    const lasr_mesh *m = nt->m;
    double e = 0;
    for (int64_t f = 0; f < nt->nf; f++)
        e += m->facet_area[f] * m->facet_length[f] *
             (nt->sig[0][f] * (nt->eps[0][f] - eps0[f]) + nt->sig[1][f] * nt->eps[1][f] +
              nt->sig[2][f] * nt->eps[2][f]);
    return 0.5 * e;
}

/* Elastic predictor of the call's increment (STIFFNESS_RELAXATION): dq = K0⁻¹ r on the free
 * DOFs, r = −f_int of the elastic facet stresses D0 (B δ − Δε⁰), δ the increment of the
 * prescribed DOFs (zero elsewhere), Δε⁰ that of the eigenstrains: the exact response of
 * the elastic modes, which the ramp then applies along with the load (nt->dq, nt->eps and
 * nt->sig serve as scratch; they are rewritten by the next evaluation). */
static int elastic_predictor(lasr_ctx *ctx, lasr_newton *nt, const lasr_bc *bc, const double *eps0_N, double *pred)
{
    const int64_t nd = nt->ndof, nf = nt->nf;
    for (int64_t d = 0; d < nd; d++)
        nt->dq[d] = lasr_bc_is_fixed(bc, d) ? lasr_bc_value(bc, d) - nt->qfix[d] : 0.0;
    lasr_mech_strains(nt->me, nt->dq, nt->eps[0], nt->eps[1], nt->eps[2]);
    double EN, ET;
    nt->law.ops->elastic_moduli(nt->law.params, &EN, &ET);
    for (int64_t f = 0; f < nf; f++) {
        const double de0 = (eps0_N ? eps0_N[f] : 0.0) - nt->eps0_c[f];
        nt->sig[0][f] = EN * (nt->eps[0][f] - de0);
        nt->sig[1][f] = ET * nt->eps[1][f];
        nt->sig[2][f] = ET * nt->eps[2][f];
    }
    lasr_mech_internal_force(nt->me, nt->sig[0], nt->sig[1], nt->sig[2], nt->dq);
    for (int64_t d = 0; d < nd; d++)
        nt->dq[d] = lasr_bc_is_fixed(bc, d) ? 0.0 : -nt->dq[d];
    double t0 = lasr_wtime();
    int st = lasr_linsolve_solve(ctx, nt->ls, nt->dq, pred);
    nt->st.t_solve += lasr_wtime() - t0;
    if (st)
        return st < 0 ? st : lasr_error(ctx, LASR_ERR_NUMERIC, "pseudo-dynamics: linear solve failed");
    nt->st.solves++;
    return LASR_OK;
}

int lasr_newton_relax(lasr_ctx *ctx, lasr_newton *nt, const lasr_bc *bc, const double *eps0_N, double *q,
                      lasr_newton_outcome *outcome)
{
    const lasr_newton_opts *o = &nt->o;
    const int64_t nd = nt->ndof, nf = nt->nf;
    const int lumped = o->equilibrium == LASR_EQ_DYNAMIC_RELAXATION;
    int st;
    if (!nt->mass_valid) {
        if (lumped)
            lumped_masses(nt, bc);
        else if ((st = lasr_newton_factorize(ctx, nt, bc, 0)))
            return st;
        nt->mass_valid = 1;
    }
    double fext = 0;
    const double *fe = lasr_bc_force(bc);
    for (int64_t d = 0; d < nd; d++) {
        nt->qfix[d] = q[d];
        if (!lasr_bc_is_fixed(bc, d))
            fext += fe[d] * fe[d];
    }
    fext = sqrt(fext);
    memcpy(nt->vel, nt->vel_c, (size_t)nd * sizeof(double));
    memcpy(nt->mom, nt->mom_c, (size_t)nd * sizeof(double));
    nt->lam = nt->lam_c;
    double a0, b0;
    heavy_ball(nt->lam, &a0, &b0);
    const double period = 2.0 * M_PI / sqrt(a0 * fmax(fmin(nt->lam, LAM_MAX), LAM_FLOOR));
    double nr = ceil(o->dyn_ramp_periods * period);
    const int n_ramp = nr < 1 ? 1 : nr > 0.5 * o->dyn_max_steps ? (int)(0.5 * o->dyn_max_steps) : (int)nr;
    const int path = nt->hist_from != NULL;
    double *pred = lumped ? NULL : nt->q0; /* q0: the line search's, free on this path */
    if (pred && (st = elastic_predictor(ctx, nt, bc, eps0_N, pred)))
        return st;
    double s_prev = 0.0;
    double r = 0, reac = 0, ffac = 0, ref = 0, log_lam = 0;
    int k, conv = 0, n_lam = 0, from_rest = 0;
    for (k = 0; k < o->dyn_max_steps; k++) {
        /* a stop request is honoured within an equilibrium: one can take minutes */
        if (k % 64 == 63 && lasr_interrupt_requested()) {
            st = LASR_INTERRUPTED;
            break;
        }
        const double s = ramp((k + 1.0) / n_ramp);
        for (int64_t f = 0; f < nf; f++)
            nt->eps0_k[f] = (1.0 - s) * nt->eps0_c[f] + s * (eps0_N ? eps0_N[f] : 0.0);
        for (int64_t d = 0; d < nd; d++)
            if (lasr_bc_is_fixed(bc, d))
                q[d] = (1.0 - s) * nt->qfix[d] + s * lasr_bc_value(bc, d);
            else if (pred)
                q[d] += (s - s_prev) * pred[d];
        s_prev = s;
        if (path && k > 0) { /* the last trial state is where this step starts */
            double *t = nt->hist_from;
            nt->hist_from = nt->hist_new;
            nt->hist_new = t;
        }
        st = lasr_newton_evaluate(ctx, nt, bc, q, nt->eps0_k, path && k > 0 ? nt->hist_from : NULL, 0, &r, &reac,
                                  &ffac);
        if (st)
            break;
        ref = fmax(fmax(ffac, fext), reac);
        const int full = k + 1 >= n_ramp;
        if (k >= n_ramp) { /* both residuals at the full load: the move's Rayleigh quotient */
            double vm = 0, vdr = 0;
            for (int64_t d = 0; d < nd; d++)
                if (!lasr_bc_is_fixed(bc, d)) {
                    vm += nt->vel[d] * nt->mom[d];
                    vdr += nt->vel[d] * (nt->Rprev[d] - nt->R[d]);
                }
            if (vm > 0)
                nt->lam = vdr / vm;
            if (nt->lam > 0) {
                log_lam += log(nt->lam);
                n_lam++;
            }
        }
        double alpha, beta;
        heavy_ball(nt->lam, &alpha, &beta);
        double m2 = 0;
        for (int64_t d = 0; d < nd; d++)
            if (!lasr_bc_is_fixed(bc, d))
                m2 += nt->mom[d] * nt->mom[d];
        const double tol = fmax(o->dyn_rtol * ref, o->atol); /* atol: a stress-free state has no scale */
        int reset = 0;
        if (full && r <= tol) {
            /* at rest: no momentum to carry, or only the impulse of the last (static) residual */
            if (from_rest || beta * sqrt(m2) <= tol) {
                conv = 1;
                break;
            }
            /* Static already, but still moving: along a mode that nothing resists (a sliding
             * crack) or through the equilibrium of an oscillation at full speed.  Kinetic
             * damping: stop the motion here and go on from rest. */
            memset(nt->mom, 0, (size_t)nd * sizeof(double));
            reset = 1;
        }
        from_rest = reset;
        for (int64_t d = 0; d < nd; d++)
            nt->mom[d] = lasr_bc_is_fixed(bc, d) ? 0.0 : beta * nt->mom[d] + alpha * nt->R[d];
        if (lumped) {
            for (int64_t d = 0; d < nd; d++)
                nt->vel[d] = nt->mom[d] / nt->mass[d];
        } else {
            double t0 = lasr_wtime();
            st = lasr_linsolve_solve(ctx, nt->ls, nt->mom, nt->vel);
            nt->st.t_solve += lasr_wtime() - t0;
            if (st) {
                st = st < 0 ? st : lasr_error(ctx, LASR_ERR_NUMERIC, "pseudo-dynamics: linear solve failed");
                break;
            }
            nt->st.solves++;
        }
        memcpy(nt->Rprev, nt->R, (size_t)nd * sizeof(double));
        for (int64_t d = 0; d < nd; d++)
            if (!lasr_bc_is_fixed(bc, d))
                q[d] += nt->vel[d];
    }
    const int steps = k < o->dyn_max_steps ? k + 1 : k;
    lasr_log(ctx, LASR_LOG_DEBUG, "pseudo-dynamics: %d steps (ramp %d), slowest mode %.3g -> %.3g, residual %.3g of %.3g N, %s",
             steps, n_ramp, nt->lam_c, nt->lam, r, ref, conv ? "converged" : "not converged");
    nt->st.iterations += steps;
    nt->st.last_iterations = steps;
    nt->st.last_residual = r;
    nt->st.last_reference = ref;
    if (st)
        return st;
    nt->lam_call = n_lam > 0 ? exp(log_lam / n_lam) : nt->lam_c;
    *outcome = conv ? LASR_NEWTON_CONVERGED : LASR_NEWTON_NOT_CONVERGED;
    if (conv) {
        double ke = 0;
        for (int64_t d = 0; d < nd; d++)
            if (!lasr_bc_is_fixed(bc, d))
                ke += nt->vel[d] * nt->mom[d];
        ke *= 0.5;
        const double se = strain_energy(nt, nt->eps0_k);
        nt->ke_ratio = se > 0 ? ke / se : 0.0;
        nt->st.max_residual = fmax(nt->st.max_residual, r);
        nt->st.last_ke_ratio = nt->ke_ratio;
        nt->st.max_ke_ratio = fmax(nt->st.max_ke_ratio, nt->ke_ratio);
        nt->st.last_static_ratio = ref > 0 ? r / ref : 0.0;
        nt->st.max_static_ratio = fmax(nt->st.max_static_ratio, nt->st.last_static_ratio);
    }
    return LASR_OK;
}

const double *lasr_newton_velocity(const lasr_newton *nt) { return nt->vel_c; }
const double *lasr_newton_momentum(const lasr_newton *nt) { return nt->mom_c; }
double lasr_newton_slowest_mode(const lasr_newton *nt) { return nt->vel_c ? nt->lam_c : 0.0; }

void lasr_newton_set_dynamic_state(lasr_newton *nt, const double *vel, const double *mom, double lam)
{
    if (!nt->vel_c)
        return;
    const size_t nb = (size_t)nt->ndof * sizeof(double);
    if (vel)
        memcpy(nt->vel_c, vel, nb);
    else
        memset(nt->vel_c, 0, nb);
    if (mom)
        memcpy(nt->mom_c, mom, nb);
    else
        memset(nt->mom_c, 0, nb);
    nt->lam_c = lam > 0 ? lam : 1.0;
}

void lasr_newton_set_committed_eigenstrain(lasr_newton *nt, const double *eps0)
{
    if (!nt->eps0_c)
        return;
    const size_t nb = (size_t)nt->nf * sizeof(double);
    if (eps0)
        memcpy(nt->eps0_c, eps0, nb);
    else
        memset(nt->eps0_c, 0, nb);
}
