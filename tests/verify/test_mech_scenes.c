/* test_mech_scenes.c — `lasr run` of the two mechanics scenes end to end:
 *  - free_eigenstrain_prism (smaller prism via --set): series.csv has eps_axial = eps_lateral
 *    = e and eps_vol = 3e, summary max traction ≈ 0 (item 10 through the CLI), result.h5 and
 *    result.xdmf exist and name the per-step fields;
 *  - elastic_cube with solver.linear klu and cholmod: the same E and ν from both backends,
 *    E below the isotropic affine value and above 0.56 E0 (bands: test_mech_moduli.c);
 *  - glued (fixed) platens give a stiffer apparent modulus, reported as E_apparent_MPa;
 *  - an imposed strain without platens is an input error (exit code 2). */
#include "testlib.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int run(const char *args)
{
    const char *bin = getenv("LASR_BIN");
    char cmd[8192];
    snprintf(cmd, sizeof cmd, "'%s' run --quiet %s 2>/dev/null", bin ? bin : "lasr", args);
    int st = system(cmd);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    if (b)
        b[n] = '\0';
    fclose(f);
    return b;
}

/* Value of "key": number in a JSON text (first occurrence); NAN if absent. */
static double json_num(const char *js, const char *key)
{
    char pat[128];
    snprintf(pat, sizeof pat, "\"%s\":", key);
    const char *p = js ? strstr(js, pat) : NULL;
    return p ? strtod(p + strlen(pat), NULL) : NAN;
}

int main(void)
{
    const char *tmp = lasr_test_tmpdir();
    const char *src = getenv("LASR_SOURCE_DIR");
    char args[6000], path[4200];
    const double e = 1e-3, E0 = 43748, alpha = 0.25;

    snprintf(args, sizeof args,
             "'%s/scenarios/free_eigenstrain_prism.yaml' -o '%s/free' --set 'specimen.size_mm=[60,60,90]'",
             src ? src : ".", tmp);
    CHECK(run(args) == 0);
    snprintf(path, sizeof path, "%s/free/series.csv", tmp);
    char *csv = slurp(path);
    CHECK(csv && strncmp(csv, "t_days,eps_axial,eps_lateral,eps_vol", 36) == 0);
    double t = NAN, ea = NAN, el = NAN, ev = NAN;
    if (csv) {
        const char *l2 = strchr(csv, '\n');
        CHECK(l2 && sscanf(l2 + 1, "%lf,%lf,%lf,%lf", &t, &ea, &el, &ev) == 4);
    }
    /* exact up to the solver (backward error < 1e-9) and %.10g printing */
    CHECK_CLOSE(ea, e, 1e-8, 0);
    CHECK_CLOSE(el, e, 1e-8, 0);
    CHECK_CLOSE(ev, 3 * e, 1e-8, 0);
    snprintf(path, sizeof path, "%s/free/summary.json", tmp);
    char *js = slurp(path);
    CHECK(js && strstr(js, "\"status\": \"ok\""));
    CHECK(json_num(js, "max_abs_traction_MPa") < 1e-8 * E0 * e);
    CHECK(json_num(js, "newton_iterations") == 1);
    CHECK(js && strstr(js, "\"assembly\"") && strstr(js, "\"factorization\"") && strstr(js, "\"solve\""));
    free(js);
    free(csv);
    snprintf(path, sizeof path, "%s/free/result.xdmf", tmp);
    char *xd = slurp(path);
    CHECK(xd && strstr(xd, "/steps/000000/displacement") && strstr(xd, "/steps/000000/rotation") &&
          strstr(xd, "/steps/000000/traction"));
    free(xd);
    snprintf(path, sizeof path, "%s/free/result.h5", tmp);
    FILE *h5 = fopen(path, "rb");
    CHECK(h5 != NULL);
    if (h5)
        fclose(h5);

    double E[2] = {NAN, NAN}, nu[2] = {NAN, NAN};
    const char *solvers[2] = {"klu", "cholmod"};
    for (int k = 0; k < 2; k++) {
        snprintf(args, sizeof args, "'%s/scenarios/elastic_cube.yaml' -o '%s/cube_%s' --set solver.linear=%s",
                 src ? src : ".", tmp, solvers[k], solvers[k]);
        CHECK(run(args) == 0);
        snprintf(path, sizeof path, "%s/cube_%s/summary.json", tmp, solvers[k]);
        js = slurp(path);
        E[k] = json_num(js, "E_MPa");
        nu[k] = json_num(js, "nu");
        CHECK(js && strstr(js, solvers[k]));
        free(js);
    }
    printf("elastic_cube: E = %.1f MPa (%.4f E0), nu = %.4f\n", E[0], E[0] / E0, nu[0]);
    CHECK_CLOSE(E[1], E[0], 1e-8, 0); /* same system, two backends */
    CHECK_CLOSE(nu[1], nu[0], 1e-8, 0);
    CHECK(E[0] < E0 * (2 + 3 * alpha) / (4 + alpha) && E[0] > 0.56 * E0);
    CHECK(nu[0] > 0.15 && nu[0] < 0.21);

    /* glued platens restrain the lateral expansion at the ends: stiffer apparent modulus */
    snprintf(args, sizeof args, "'%s/scenarios/elastic_cube.yaml' -o '%s/cube_fixed' --set boundary.platens=fixed",
             src ? src : ".", tmp);
    CHECK(run(args) == 0);
    snprintf(path, sizeof path, "%s/cube_fixed/summary.json", tmp);
    js = slurp(path);
    double Ea = json_num(js, "E_apparent_MPa");
    printf("elastic_cube, fixed platens: E_apparent = %.1f MPa\n", Ea);
    CHECK(Ea > E[0]);
    CHECK(js && !strstr(js, "\"E_MPa\"")); /* not reported as the uniaxial modulus */
    free(js);

    snprintf(args, sizeof args, "'%s/scenarios/elastic_cube.yaml' -o '%s/bad' --set boundary.platens=none",
             src ? src : ".", tmp);
    CHECK(run(args) == 2);
    return lasr_test_finish();
}
