/* test_geom_preprocessor.c — lasr's tessellation against the FreeCAD/Chrono LDPM
 * pre-processor (tests/data/ldpm-preprocessor, verification.md items 1 and 3).
 *
 * cube20: the pre-processor's own particles and tets are read with d0 = 3 mm (surface
 * nodes 3.3 mm) and tessellated by lasr; every facet is compared with the facet file
 * (V_i + V_j, projected area, centroid, n) and with the facet-vertex file (T, F, E).
 * single-tet: only facet files and a VTK of the 4 nodes exist; the nodes come from the
 * VTK, and the radii are the inputs the pre-processor must have used (see below).
 * Regular tetrahedron, unit edge, equal radii: A = 0.0294627825, V_i + V_j = 0.0098209275
 * (= V_tet/12 = 1/(72√2)) for every facet, any common radius.
 */
#include "lasr/geom.h"
#include "testlib.h"

#include <stdlib.h>
#include <string.h>

/* Numeric rows of a whitespace file, skipping // and # comments. */
static double *read_table(const char *path, int width, int64_t *n)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return NULL;
    int64_t cap = 1024;
    double *v = malloc((size_t)(cap * width) * sizeof *v);
    char line[4096];
    *n = 0;
    while (fgets(line, sizeof line, f)) {
        char *s = line;
        while (*s == ' ' || *s == '\t')
            s++;
        if (*s == '\n' || *s == '#' || *s == '\0' || (s[0] == '/' && s[1] == '/'))
            continue;
        if (*n == cap) {
            cap *= 2;
            v = realloc(v, (size_t)(cap * width) * sizeof *v);
        }
        for (int k = 0; k < width; k++)
            v[*n * width + k] = strtod(s, &s);
        (*n)++;
    }
    fclose(f);
    return v;
}

/* The 4 POINTS of a single-tet VTK file. */
static int read_vtk_points(const char *path, double x[12])
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char line[512];
    int got = -1;
    while (fgets(line, sizeof line, f))
        if (strncmp(line, "POINTS 4", 8) == 0) {
            got = 0;
            for (int k = 0; k < 12; k++)
                got += fscanf(f, "%lf", &x[k]);
            break;
        }
    fclose(f);
    return got == 12 ? 0 : -1;
}

static double maxabs3(const double *a, const double *b)
{
    double m = 0;
    for (int k = 0; k < 3; k++)
        m = fmax(m, fabs(a[k] - b[k]));
    return m;
}

/* Compare every facet of m (mesh facet order = file facet order) with the files.
 * rtol/atol: see the callers. */
static void compare_facets(const lasr_mesh *m, const char *facets, const char *verts,
                           double tol_rel, double tol_abs, double tol_pos, const char *name)
{
    int64_t nf = 0, nv = 0;
    double *F = read_table(facets, 20, &nf), *V = read_table(verts, 3, &nv);
    CHECK(F != NULL && V != NULL);
    if (!F || !V)
        return;
    CHECK(nf == m->n_facets);
    CHECK(nv == 3 * m->n_facets);
    double e_vol = 0, e_area = 0, e_c = 0, e_n = 0, e_pts = 0;
    int tet_ok = 1, vidx_ok = 1;
    for (int64_t f = 0; f < nf && f < m->n_facets; f++) {
        const double *r = F + 20 * f;
        tet_ok &= r[0] == (double)(f / 12);
        double vol = m->facet_vol[2 * f] + m->facet_vol[2 * f + 1];
        e_vol = fmax(e_vol, fabs(vol - r[4]) / (tol_abs + tol_rel * fabs(r[4])));
        e_area = fmax(e_area, fabs(m->facet_area[f] - r[5]) / (tol_abs + tol_rel * fabs(r[5])));
        e_c = fmax(e_c, maxabs3(m->facet_centroid + 3 * f, r + 6));
        e_n = fmax(e_n, maxabs3(m->facet_frame + 9 * f, r + 9));
        for (int p = 0; p < 3; p++) {
            int64_t iv = (int64_t)r[1 + p];
            vidx_ok &= iv >= 0 && iv < nv;
            if (iv >= 0 && iv < nv)
                e_pts = fmax(e_pts, maxabs3(m->facet_vertex + 9 * f + 3 * p, V + 3 * iv));
        }
    }
    printf("%s: %lld facets; max |dV|/tol %.3g, max |dA|/tol %.3g, max |dc| %.3g mm, "
           "max |dn| %.3g, max |dT,F,E| %.3g mm\n",
           name, (long long)nf, e_vol, e_area, e_c, e_n, e_pts);
    CHECK(tet_ok);
    CHECK(vidx_ok);
    CHECK(e_vol <= 1.0);
    CHECK(e_area <= 1.0);
    CHECK(e_c <= tol_pos);
    CHECK(e_n <= tol_pos);
    CHECK(e_pts <= tol_pos);
    free(F);
    free(V);
}

/* Folded facets of cube20 (item 1 with folds).  The barycentric dual (all radii 0) of the
 * same tets never folds, so the sign of its a0 against its raw ½(F−T)×(E−T) gives the
 * combinatorial orientation σ of each facet; the real facet folded iff σ·raw·n < 0.
 * Then exactly: Σ cells = Σ (V_i + V_j) = V_hull + 2 Σ_folded (V_i + V_j), and the count
 * matches m->n_folded_facets. */
static void check_folds(lasr_ctx *ctx, const lasr_mesh *m)
{
    lasr_mesh *b = NULL;
    if (lasr_mesh_alloc_particles(&b, m->n_particles))
        return;
    memcpy(b->x, m->x, (size_t)(3 * m->n_particles) * sizeof *b->x);
    b->n_tets = m->n_tets;
    b->tet = malloc((size_t)(4 * m->n_tets) * sizeof *b->tet);
    memcpy(b->tet, m->tet, (size_t)(4 * m->n_tets) * sizeof *b->tet);
    CHECK(lasr_tessellate(ctx, b) == LASR_OK);
    CHECK(b->n_folded_facets == 0);
    int64_t nfold = 0;
    double vfold = 0, vsum = 0, vhull = 0, vcells = 0;
    for (int64_t f = 0; f < m->n_facets; f++) {
        double raw[3], rawb[3];
        for (int mesh = 0; mesh < 2; mesh++) {
            const double *V = (mesh ? b : m)->facet_vertex + 9 * f;
            double u[3] = {V[3] - V[0], V[4] - V[1], V[5] - V[2]};
            double w[3] = {V[6] - V[0], V[7] - V[1], V[8] - V[2]};
            double *c = mesh ? rawb : raw;
            c[0] = 0.5 * (u[1] * w[2] - u[2] * w[1]);
            c[1] = 0.5 * (u[2] * w[0] - u[0] * w[2]);
            c[2] = 0.5 * (u[0] * w[1] - u[1] * w[0]);
        }
        const double *ab = b->facet_area_vec + 3 * f, *n = m->facet_frame + 9 * f;
        double sigma = ab[0] * rawb[0] + ab[1] * rawb[1] + ab[2] * rawb[2];
        double rn = raw[0] * n[0] + raw[1] * n[1] + raw[2] * n[2];
        double vv = m->facet_vol[2 * f] + m->facet_vol[2 * f + 1];
        vsum += vv;
        if (sigma * rn < 0) {
            nfold++;
            vfold += vv;
        }
    }
    for (int64_t t = 0; t < m->n_tets; t++) {
        const int64_t *v = m->tet + 4 * t;
        vhull += lasr_tet_volume(m->x + 3 * v[0], m->x + 3 * v[1], m->x + 3 * v[2], m->x + 3 * v[3]);
    }
    for (int64_t i = 0; i < m->n_particles; i++)
        vcells += m->cell_volume[i];
    printf("cube20: %lld folded facets, folded volume %.6g mm^3, cells %.10g, hull %.10g\n",
           (long long)nfold, vfold, vcells, vhull);
    CHECK(nfold == m->n_folded_facets);
    CHECK(nfold > 0); /* the reference mesh does have folds: the identity is not vacuous */
    /* round-off of sums over 12 000 facets of O(1) mm³: 1e-12 relative to 8000 mm³ */
    CHECK_CLOSE(vsum, vhull + 2.0 * vfold, 1e-12, 0.0);
    CHECK_CLOSE(vcells, vsum, 1e-12, 0.0);
    lasr_mesh_destroy(&b);
}

static lasr_mesh *single_tet(lasr_ctx *ctx, const double x[12], const double d[4])
{
    lasr_mesh *m = NULL;
    if (lasr_mesh_alloc_particles(&m, 4))
        return NULL;
    memcpy(m->x, x, 12 * sizeof *x);
    memcpy(m->d, d, 4 * sizeof *d);
    m->n_aggregates = 4;
    m->n_tets = 1;
    m->tet = malloc(4 * sizeof *m->tet);
    for (int a = 0; a < 4; a++)
        m->tet[a] = a;
    if (lasr_tessellate(ctx, m)) {
        fprintf(stderr, "%s\n", ctx->message);
        lasr_mesh_destroy(&m);
    }
    return m;
}

int main(void)
{
    lasr_ctx *ctx = NULL;
    lasr_ctx_create(&ctx);
    char path[4096], p2[4096];

    /* --- cube20 ------------------------------------------------------------- */
    lasr_mesh *m = NULL;
    snprintf(path, sizeof path, "%s",
             lasr_test_source_path("tests/data/ldpm-preprocessor/cube20/LDPMgeo000"));
    int st = lasr_mesh_read_preprocessor(ctx, path, 3.0, &m);
    if (st)
        fprintf(stderr, "%s\n", ctx->message);
    CHECK(st == LASR_OK);
    if (m) {
        CHECK(m->n_particles == 340);
        CHECK(m->n_aggregates == 26);
        CHECK(m->n_tets == 999);
        CHECK(m->n_facets == 11988);
        /* Aggregates first, largest first; surface nodes carry 1.1 d0 and surface bits. */
        int order_ok = 1, bnd_ok = 1;
        for (int64_t i = 1; i < m->n_aggregates; i++)
            order_ok &= m->d[i] <= m->d[i - 1] && m->surface[i] == 0;
        for (int64_t i = m->n_aggregates; i < m->n_particles; i++)
            bnd_ok &= m->d[i] == 1.1 * 3.0 && m->surface[i] != 0
                      && m->surface[i] != LASR_SURF_LATERAL;
        CHECK(order_ok);
        CHECK(bnd_ok);
        /* Volume of the 20 mm cube (hull of the surface nodes); the node coordinates are
         * single precision, so the corners sit within ~1e-6 mm of the ideal cube. */
        CHECK_CLOSE(m->volume_specimen, 8000.0, 1e-6, 0.0);
        /* The file prints 10 significant digits (rounding 5e-10 relative) of values the
         * pre-processor computed in double from the same single-precision coordinates we
         * read.  Tolerances: 1e-9 relative + 1e-10 absolute for V and A (mm³, mm²), 1e-8 mm
         * for points up to 20 mm (printed to 10 digits: rounding ≤ 5e-9) and for n. */
        snprintf(path, sizeof path, "%s",
                 lasr_test_source_path("tests/data/ldpm-preprocessor/cube20/LDPMgeo000-data-facets.dat"));
        snprintf(p2, sizeof p2, "%s",
                 lasr_test_source_path(
                     "tests/data/ldpm-preprocessor/cube20/LDPMgeo000-data-facetsVertices.dat"));
        compare_facets(m, path, p2, 1e-9, 1e-10, 1e-8, "cube20");
        check_folds(ctx, m);
    }
    lasr_mesh_destroy(&m);

    /* --- single tets ------------------------------------------------------------ */
    double x[12];
    const char *dir = "tests/data/ldpm-preprocessor/single-tet/";
    snprintf(path, sizeof path, "%s%s", lasr_test_source_path(dir), "LDPM_debugRegTet-para-mesh.000.vtk");
    CHECK(read_vtk_points(path, x) == 0);
    {
        /* Equal radii (any value: by symmetry the facet points do not depend on it). */
        const double d[4] = {0.4, 0.4, 0.4, 0.4};
        m = single_tet(ctx, x, d);
        CHECK(m != NULL);
        if (m) {
            snprintf(path, sizeof path, "%s%s", lasr_test_source_path(dir), "LDPM_debugRegTet-data-facets.dat");
            snprintf(p2, sizeof p2, "%s%s", lasr_test_source_path(dir),
                     "LDPM_debugRegTet-data-facetsVertices.dat");
            /* 10 printed digits of values below 1: 1e-9 absolute. */
            compare_facets(m, path, p2, 0.0, 1e-9, 1e-9, "regular tet");
        }
        lasr_mesh_destroy(&m);
    }
    snprintf(path, sizeof path, "%s%s", lasr_test_source_path(dir), "LDPM_debugIrregTet-para-mesh.000.vtk");
    CHECK(read_vtk_points(path, x) == 0);
    {
        /* The diameters are not in the files.  The edge points of the facet-vertex file
         * fix the radius differences exactly ((L + r_a − r_b)/2 from x_a: r_1 − r_0 = 0.15,
         * r_2 − r_0 = 0.2, r_3 − r_0 = 0.3) and the tet point then fixes r_0 = 0.3, i.e.
         * diameters 0.6, 0.9, 1.0, 1.2. */
        const double d[4] = {0.6, 0.9, 1.0, 1.2};
        m = single_tet(ctx, x, d);
        CHECK(m != NULL);
        if (m) {
            snprintf(path, sizeof path, "%s%s", lasr_test_source_path(dir), "LDPM_debugIrregTet-data-facets.dat");
            snprintf(p2, sizeof p2, "%s%s", lasr_test_source_path(dir),
                     "LDPM_debugIrregTet-data-facetsVertices.dat");
            compare_facets(m, path, p2, 0.0, 1e-9, 1e-9, "irregular tet");
        }
        lasr_mesh_destroy(&m);
    }

    /* --- verification item 3: regular tet, unit edge, several equal radii ---------- */
    {
        const double s2 = sqrt(2.0), s3 = sqrt(3.0);
        /* a positively oriented regular tetrahedron with unit edges, tilted so that no
         * edge is axis-aligned */
        double y[12] = {0, 0, 0, 1, 0, 0, 0.5, s3 / 2, 0, 0.5, s3 / 6, s2 / s3};
        const double c = cos(0.3), s = sin(0.3);
        for (int p = 0; p < 4; p++) {
            double a = y[3 * p], b = y[3 * p + 1], z = y[3 * p + 2];
            y[3 * p] = c * a - s * z + 2.0;
            y[3 * p + 1] = b - 1.0;
            y[3 * p + 2] = s * a + c * z + 0.5;
        }
        const double radii[3] = {0.0, 0.1, 0.45};
        for (int k = 0; k < 3; k++) {
            double d[4];
            for (int a = 0; a < 4; a++)
                d[a] = 2.0 * radii[k];
            m = single_tet(ctx, y, d);
            CHECK(m != NULL);
            if (!m)
                continue;
            double ea = 0, ev = 0, elen = 0;
            for (int f = 0; f < 12; f++) {
                ea = fmax(ea, fabs(m->facet_area[f] - 0.0294627825));
                ev = fmax(ev, fabs(m->facet_vol[2 * f] + m->facet_vol[2 * f + 1] - 0.0098209275));
                elen = fmax(elen, fabs(m->facet_length[f] - 1.0));
            }
            /* The closed forms are quoted to 10 digits: 1e-10 absolute. */
            CHECK(ea < 1e-10);
            CHECK(ev < 1e-10);
            CHECK(elen < 1e-14);
            /* Exact value 1/(72 √2) = V_tet/12 to round-off. */
            CHECK_CLOSE(m->facet_vol[0] + m->facet_vol[1], 1.0 / (72.0 * s2), 1e-13, 0.0);
            /* Equal radii: the facet plane bisects the edge, so V_i = V_j. */
            CHECK_CLOSE(m->facet_vol[0], m->facet_vol[1], 1e-12, 0.0);
            CHECK_CLOSE(m->cell_volume[0] + m->cell_volume[1] + m->cell_volume[2] + m->cell_volume[3],
                        1.0 / (6.0 * s2), 1e-13, 0.0);
            lasr_mesh_destroy(&m);
        }
    }
    lasr_ctx_destroy(&ctx);
    return lasr_test_finish();
}
