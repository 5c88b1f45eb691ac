/* testlib.c — see testlib.h. */
#include "testlib.h"
#include <stdlib.h>
#include <string.h>

int lasr_test_passed = 0, lasr_test_failed = 0;

int lasr_test_check(int ok, const char *file, int line, const char *what)
{
    if (ok) {
        lasr_test_passed++;
    } else {
        lasr_test_failed++;
        fprintf(stderr, "FAIL %s:%d: %s\n", file, line, what);
    }
    return ok;
}

int lasr_test_close(double a, double b, double rtol, double atol, const char *file, int line,
                    const char *what)
{
    int ok = isfinite(a) && isfinite(b) && fabs(a - b) <= atol + rtol * fabs(b);
    if (!ok)
        fprintf(stderr, "FAIL %s:%d: %s: got %.17g, expected %.17g (rtol %g, atol %g)\n", file,
                line, what, a, b, rtol, atol);
    if (ok)
        lasr_test_passed++;
    else
        lasr_test_failed++;
    return ok;
}

int lasr_test_finish(void)
{
    printf("%d passed, %d failed\n", lasr_test_passed, lasr_test_failed);
    return lasr_test_failed == 0 && lasr_test_passed > 0 ? 0 : 1;
}

const char *lasr_test_tmpdir(void)
{
    static char buf[4096];
    const char *t = getenv("LASR_TEST_TMP");
    snprintf(buf, sizeof buf, "%s", t && *t ? t : "/tmp/lasr-test");
    char cmd[8300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s' && mkdir -p '%s'", buf, buf);
    if (system(cmd) != 0)
        fprintf(stderr, "warning: could not prepare %s\n", buf);
    return buf;
}

const char *lasr_test_source_path(const char *rel)
{
    static char buf[4096];
    const char *s = getenv("LASR_SOURCE_DIR");
    snprintf(buf, sizeof buf, "%s/%s", s && *s ? s : ".", rel);
    return buf;
}
