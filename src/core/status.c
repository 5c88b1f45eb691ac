/* status.c — names, messages and exit codes of lasr status codes (status.h); an
 * interrupted run exits with 128 + its signal number (interrupt.h). */
#include "lasr/status.h"
#include "lasr/interrupt.h"

const char *lasr_status_name(int status)
{
    switch (status) {
#define LASR_X_NAME(name, value, exit_code, msg) case value: return #name;
        LASR_STATUS_LIST(LASR_X_NAME)
#undef LASR_X_NAME
    }
    return status > 0 ? "LASR_RETRY" : "LASR_ERR_UNKNOWN";
}

const char *lasr_status_message(int status)
{
    switch (status) {
#define LASR_X_MSG(name, value, exit_code, msg) case value: return msg;
        LASR_STATUS_LIST(LASR_X_MSG)
#undef LASR_X_MSG
    }
    return "unknown status";
}

int lasr_status_exit_code(int status)
{
    if (status == LASR_INTERRUPTED)
        return lasr_interrupt_exit_code();
    switch (status) {
#define LASR_X_EXIT(name, value, exit_code, msg) case value: return exit_code;
        LASR_STATUS_LIST(LASR_X_EXIT)
#undef LASR_X_EXIT
    }
    return 3;
}
