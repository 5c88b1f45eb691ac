/* test_cli_options.c — the command-line tables (src/app/cli_table.c) drive the parser and
 * the help texts (src/app/cli_parse.c): every option of the table is accepted, in each of
 * its spellings, by exactly the subcommands its mask names and refused by the others;
 * `lasr --help` shows every option and subcommand, `lasr COMMAND --help` exactly the
 * command's options; usage errors keep the messages of interface.md and exit code 2. */
#include "app/cli.h"
#include "testlib.h"

#include <stdlib.h>
#include <string.h>

static char err_text[8192];

/* Parse "lasr <cmd> args..." into cli; the usage error, if any, lands in err_text. */
static int parse(const char *cmd, lasr_cli *cli, int n, const char **args)
{
    char *argv[300];
    argv[0] = "lasr";
    argv[1] = (char *)cmd;
    for (int i = 0; i < n; i++)
        argv[2 + i] = (char *)args[i];
    FILE *err = tmpfile();
    const lasr_cli_command *c = lasr_cli_find_command(cmd);
    int rc = c ? lasr_cli_parse(c, 2 + n, argv, 2, cli, err) : -1;
    rewind(err);
    size_t len = fread(err_text, 1, sizeof err_text - 1, err);
    err_text[len] = '\0';
    fclose(err);
    return rc;
}

/* Exit code 2 with exactly one "lasr: error: <msg>" line. */
static int usage_fails(const char *cmd, int n, const char **args, const char *msg)
{
    lasr_cli cli;
    int rc = parse(cmd, &cli, n, args);
    char want[512];
    snprintf(want, sizeof want, "lasr: error: %s\n(see lasr --help)\n", msg);
    int ok = rc == 2 && strcmp(err_text, want) == 0;
    if (!ok)
        printf("  lasr %s %s...: rc %d, stderr '%s' (wanted '%s')\n", cmd, n ? args[0] : "", rc, err_text, want);
    return ok;
}

/* A value the option's store accepts. */
static const char *sample(const lasr_cli_option *o)
{
    if (strcmp(o->arg, "N") == 0)
        return "3";
    if (strcmp(o->arg, "MODE") == 0)
        return "never";
    return "value";
}

/* The text of a help printer. */
static char *help_text(const lasr_cli_command *cmd)
{
    static char buf[65536];
    FILE *f = tmpfile();
    if (cmd)
        lasr_cli_print_command_help(cmd, f);
    else
        lasr_cli_print_help(f);
    rewind(f);
    size_t len = fread(buf, 1, sizeof buf - 1, f);
    buf[len] = '\0';
    fclose(f);
    return buf;
}

/* The start of the option's help line, as a reader looks for it. */
static void option_label(const lasr_cli_option *o, char *buf, size_t size)
{
    snprintf(buf, size, "\n  %s%s%s%s%s", o->shortname ? o->shortname : "",
             o->shortname && o->longname ? ", " : "", o->longname ? o->longname : "",
             o->arg ? " " : "", o->arg ? o->arg : "");
}

int main(void)
{
    lasr_cli cli;
    int n_opt = 0, n_cmd = 0;
    for (const lasr_cli_option *o = lasr_cli_options; o->shortname || o->longname; o++)
        n_opt++;
    for (const lasr_cli_command *c = lasr_cli_commands; c->name; c++)
        n_cmd++;
    CHECK(n_opt >= 8 && n_cmd >= 6);

    /* The table itself: documented, stored, one meaning per spelling, every option of
     * some subcommand and every valued option able to say what it needs. */
    for (const lasr_cli_option *o = lasr_cli_options; o->shortname || o->longname; o++) {
        CHECK(o->doc && o->doc[0] && o->store && o->commands);
        CHECK(!o->arg || (o->needs && o->needs[0]));
        CHECK(!o->shortname || (o->shortname[0] == '-' && o->shortname[1] && !o->shortname[2]));
        CHECK(!o->longname || strncmp(o->longname, "--", 2) == 0);
        for (const lasr_cli_option *p = lasr_cli_options; p < o; p++) {
            CHECK(!o->shortname || !p->shortname || strcmp(o->shortname, p->shortname) != 0);
            CHECK(!o->longname || !p->longname || strcmp(o->longname, p->longname) != 0);
        }
    }
    for (const lasr_cli_command *c = lasr_cli_commands; c->name; c++)
        CHECK(lasr_cli_find_command(c->name) == c && c->fn && c->summary && c->input);
    CHECK(lasr_cli_find_command("frobnicate") == NULL);

    /* Every option, every spelling, every subcommand: accepted where its mask says (it
     * changes the parsed line and leaves the positional input alone), refused elsewhere
     * with the option and the subcommand named. */
    int accepted_ok = 1, refused_ok = 1;
    for (const lasr_cli_command *c = lasr_cli_commands; c->name; c++) {
        lasr_cli plain;
        const char *in[] = {"in.yaml"};
        CHECK(parse(c->name, &plain, 1, in) == 0 && plain.input && strcmp(plain.input, "in.yaml") == 0);
        for (const lasr_cli_option *o = lasr_cli_options; o->shortname || o->longname; o++) {
            const char *names[2] = {o->shortname, o->longname};
            for (int k = 0; k < 2; k++) {
                if (!names[k])
                    continue;
                char attached[256];
                const char *forms[2][3] = {{"in.yaml", names[k], o->arg ? sample(o) : NULL}, {NULL}};
                int n_forms = 1, len[2] = {o->arg ? 3 : 2, 2};
                if (o->arg) { /* "-oVALUE" or "--output=VALUE" */
                    snprintf(attached, sizeof attached, "%s%s%s", names[k], k ? "=" : "", sample(o));
                    forms[1][0] = "in.yaml";
                    forms[1][1] = attached;
                    n_forms = 2;
                }
                for (int f = 0; f < n_forms; f++) {
                    int rc = parse(c->name, &cli, len[f], forms[f]);
                    if (o->commands & c->bit) {
                        int ok = rc == 0 && cli.input && strcmp(cli.input, "in.yaml") == 0 &&
                                 memcmp(&cli, &plain, sizeof cli) != 0;
                        if (!ok)
                            printf("  lasr %s in.yaml %s %s: refused or no effect (rc %d): %s\n", c->name,
                                   forms[f][1], forms[f][2] && len[f] == 3 ? forms[f][2] : "", rc, err_text);
                        accepted_ok &= ok;
                    } else {
                        char want[256];
                        snprintf(want, sizeof want, "%s: not an option of lasr %s", names[k], c->name);
                        int ok = rc == 2 && strstr(err_text, want) != NULL;
                        if (!ok)
                            printf("  lasr %s %s: not refused as '%s' (rc %d): %s\n", c->name, forms[f][1], want,
                                   rc, err_text);
                        refused_ok &= ok;
                    }
                }
            }
        }
    }
    CHECK(accepted_ok);
    CHECK(refused_ok);

    /* The global help names every subcommand and every option with all its spellings;
     * a command's help lists exactly the options it takes. */
    char *all = help_text(NULL);
    char label[256];
    for (const lasr_cli_command *c = lasr_cli_commands; c->name; c++) {
        snprintf(label, sizeof label, "\n  lasr %s ", c->name);
        CHECK(strstr(all, label) != NULL);
    }
    for (const lasr_cli_option *o = lasr_cli_options; o->shortname || o->longname; o++) {
        option_label(o, label, sizeof label);
        int ok = strstr(all, label) != NULL;
        if (!ok)
            printf("  --help lacks '%s'\n", label + 1);
        CHECK(ok);
    }
    CHECK(strstr(all, "exit codes: 0 success, 2 bad input or usage") != NULL);
    int exact = 1;
    for (const lasr_cli_command *c = lasr_cli_commands; c->name; c++) {
        char *text = help_text(c);
        for (const lasr_cli_option *o = lasr_cli_options; o->shortname || o->longname; o++) {
            option_label(o, label, sizeof label);
            int listed = strstr(text, label) != NULL, takes = (o->commands & c->bit) != 0;
            if (listed != takes)
                printf("  lasr %s --help: '%s' %s\n", c->name, label + 1, takes ? "missing" : "listed but refused");
            exact &= listed == takes;
        }
    }
    CHECK(exact);

    /* Values: attached and separate, the last -o wins, --set accumulates in order. */
    const char *a1[] = {"-oA", "s.yaml", "--output", "B", "--set=x.y=1", "--set", "z=[1, 2]", "-j", "7",
                        "--progress=always", "-q"};
    CHECK(parse("sweep", &cli, 9, a1) == 0 && strcmp(cli.outdir, "B") == 0 && cli.n_set == 2 &&
          strcmp(cli.set[0], "x.y=1") == 0 && strcmp(cli.set[1], "z=[1, 2]") == 0 && cli.jobs == 7 &&
          strcmp(cli.input, "s.yaml") == 0);
    CHECK(parse("run", &cli, 3, (const char *[]){"s.yaml", "--progress=always", "-q"}) == 0 &&
          cli.progress == LASR_PROGRESS_ALWAYS && cli.quiet == 1);
    CHECK(parse("run", &cli, 2, (const char *[]){"--restart", "D"}) == 0 && !cli.input &&
          strcmp(cli.restart, "D") == 0);
    CHECK(parse("check", &cli, 1, (const char *[]){"-"}) == 0 && strcmp(cli.input, "-") == 0);
    /* --help ends the parse: what follows is not looked at. */
    CHECK(parse("run", &cli, 2, (const char *[]){"--help", "--bogus"}) == 0 && cli.help == 1);
    CHECK(parse("describe", &cli, 2, (const char *[]){"asr", "-h"}) == 0 && cli.help == 1);

    /* Usage errors: the messages scripts and tests rely on, exit code 2. */
    CHECK(usage_fails("check", 2, (const char *[]){"s.yaml", "--bogus"}, "unknown option '--bogus'"));
    CHECK(usage_fails("run", 1, (const char *[]){"--force=1"}, "unknown option '--force=1'"));
    CHECK(usage_fails("run", 1, (const char *[]){"--settings"}, "unknown option '--settings'"));
    CHECK(usage_fails("run", 2, (const char *[]){"a.yaml", "b.yaml"}, "unexpected argument 'b.yaml'"));
    CHECK(usage_fails("run", 1, (const char *[]){"-o"}, "-o needs a folder"));
    CHECK(usage_fails("mesh", 1, (const char *[]){"--output"}, "--output needs a folder"));
    CHECK(usage_fails("run", 1, (const char *[]){"--set"}, "--set needs KEY=VALUE"));
    CHECK(usage_fails("run", 1, (const char *[]){"--restart"}, "--restart needs a folder"));
    CHECK(usage_fails("run", 1, (const char *[]){"--progress"}, "--progress needs auto, always or never"));
    CHECK(usage_fails("run", 2, (const char *[]){"--progress", "bar"}, "--progress bar: expected auto, always or never"));
    CHECK(usage_fails("sweep", 1, (const char *[]){"-j"}, "-j needs a number of processes 1..1024"));
    CHECK(usage_fails("sweep", 2, (const char *[]){"-j", "0"}, "-j needs a number of processes 1..1024"));
    CHECK(usage_fails("sweep", 1, (const char *[]){"-j1025"}, "-j needs a number of processes 1..1024"));
    CHECK(usage_fails("sweep", 1, (const char *[]){"-j2x"}, "-j needs a number of processes 1..1024"));
    CHECK(usage_fails("sweep", 2, (const char *[]){"s.yaml", "--restart=D"}, "--restart: not an option of lasr sweep"));
    CHECK(usage_fails("study", 2, (const char *[]){"--restart", "D"}, "--restart: not an option of lasr study"));
    CHECK(usage_fails("check", 2, (const char *[]){"-o", "D"}, "-o: not an option of lasr check"));
    const char *many[258];
    for (int i = 0; i < 257; i++)
        many[i] = "--set=a=1";
    CHECK(parse("run", &cli, 256, many) == 0 && cli.n_set == 256);
    CHECK(usage_fails("run", 257, many, "too many --set options (at most 256)"));

    return lasr_test_finish();
}
