/* status.h — status codes shared by every lasr module.
 *
 * Convention (architecture.md): 0 success, > 0 recoverable (the caller may retry,
 * e.g. with a smaller step), < 0 fatal.  One X-macro list gives the enum, the
 * names and the default messages; the process exit code follows from the class.
 * LASR_INTERRUPTED is not a failure of the program: a runner returns it after a
 * clean stop on SIGINT/SIGTERM (interrupt.h), with its outputs complete; it is
 * negative so that every "stop on < 0" path propagates it unchanged.
 */
#ifndef LASR_STATUS_H
#define LASR_STATUS_H

/* X(name, value, exit_code, message) */
#define LASR_STATUS_LIST(X)                                                   \
    X(LASR_OK,              0, 0, "success")                                  \
    X(LASR_RETRY,           1, 3, "recoverable failure, retry with a smaller step") \
    X(LASR_ERR_INPUT,      -2, 2, "bad input")                                \
    X(LASR_ERR_NUMERIC,    -3, 3, "the numerics could not continue")          \
    X(LASR_ERR_IO,         -4, 4, "input/output failure")                     \
    X(LASR_ERR_NOMEM,      -5, 3, "out of memory")                            \
    X(LASR_ERR_INTERNAL,   -6, 3, "internal error")                           \
    X(LASR_ERR_NOT_IMPLEMENTED, -7, 2, "not implemented")                \
    X(LASR_INTERRUPTED,    -8, 130, "interrupted by a signal")

typedef enum {
#define LASR_X_ENUM(name, value, exit_code, msg) name = value,
    LASR_STATUS_LIST(LASR_X_ENUM)
#undef LASR_X_ENUM
} lasr_status;

/* Name of a status ("LASR_ERR_INPUT"), never NULL. */
const char *lasr_status_name(int status);
/* Default one-line message of a status, never NULL. */
const char *lasr_status_message(int status);
/* Process exit code for a status: 0, 2 (input), 3 (numerics), 4 (I/O), and for
 * LASR_INTERRUPTED 128 + the signal number (130 SIGINT, 143 SIGTERM). */
int lasr_status_exit_code(int status);

#endif
