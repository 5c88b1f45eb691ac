/* testlib.h — minimal assertion helpers for lasr's C tests.
 * Every check counts as passed or failed; lasr_test_finish() prints
 * "N passed, N failed" and returns the process exit code. */
#ifndef LASR_TESTLIB_H
#define LASR_TESTLIB_H

#include <math.h>
#include <stdio.h>

extern int lasr_test_passed, lasr_test_failed;

/* Record one check; prints the failing condition with file:line. */
int lasr_test_check(int ok, const char *file, int line, const char *what);
/* |a − b| <= atol + rtol |b|; prints both values on failure. */
int lasr_test_close(double a, double b, double rtol, double atol, const char *file, int line,
                    const char *what);
int lasr_test_finish(void);
/* Scratch folder from $LASR_TEST_TMP (or /tmp/lasr-test), emptied and created. */
const char *lasr_test_tmpdir(void);
/* $LASR_SOURCE_DIR (or ".") joined with `rel`; static buffer. */
const char *lasr_test_source_path(const char *rel);

#define CHECK(cond) lasr_test_check(!!(cond), __FILE__, __LINE__, #cond)
#define CHECK_CLOSE(a, b, rtol, atol) \
    lasr_test_close((a), (b), (rtol), (atol), __FILE__, __LINE__, #a " ~ " #b)

#endif
