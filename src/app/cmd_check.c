/* cmd_check.c — `lasr check`: load and validate a scenario, write nothing. */
#include "cli.h"
#include "lasr/scenario.h"

#include <stdio.h>

int lasr_cmd_check(lasr_ctx *ctx, const lasr_cli *cli)
{
    lasr_scenario *s;
    int rc = lasr_scenario_load(ctx, cli->input, cli->n_set, cli->set, &s);
    if (rc != LASR_OK)
        return lasr_cli_fail(ctx, rc);
    if (!cli->quiet)
        printf("%s: ok (physics.mechanics: %s)\n", cli->input, lasr_scn_str(s, "physics.mechanics"));
    lasr_scenario_destroy(&s);
    return 0;
}
