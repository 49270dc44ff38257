/* SPDX-License-Identifier: GPL-3.0-or-later */
/* flatride: headless ride-dynamics figures, data and reports. */
#include <errno.h>
#include <stdbool.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "help_docs.h"
#include "tune.h"

static const char usage[] =
    "usage: flatride COMMAND [OPTIONS]\n"
    "\n"
    "Ride-dynamics figures, data and course-style reports, rendered without a display.\n"
    "\n"
    "commands:\n"
    "  report  [-v VEHICLE] [--template report|slides] [-o DIR] [--self-contained] [--quiet]\n"
    "          [--set KEY=VALUE ...] [--templates DIR] [--figures png|svg]\n"
    "          [--profile course|review] [--sections A,B] [--skip A,B] [--stats] [--jobs N]\n"
    "                             write a design-review report (default out/report/)\n"
    "  report  -v BASE -v CANDIDATE [-o DIR] [--set KEY=VALUE ...] [--own-conditions]\n"
    "                             a comparison: verdicts, inputs changed, every result and\n"
    "                             its change, overlaid figures, both cars at the base's\n"
    "                             study conditions (default out/compare/)\n"
    "  figure  NAME [-v VEHICLE ...] [--set KEY=VALUE ...] [-o FILE.png|.svg|.pdf]\n"
    "          [--format png|svg|pdf] [--width PX] [--height PX] [--scale S]\n"
    "          [--units si|imperial] [--size WxH] [--font-size PT] [--dpi N]\n"
    "          [--no-title] [--legend auto|inside|outside|none] [--quiet]\n"
    "                             render one figure (default out/NAME.png); several -v\n"
    "                             (up to 8) compare vehicles in one figure\n"
    "  data    NAME [-v VEHICLE ...] [--set KEY=VALUE ...] [--format csv|json] [-o FILE]\n"
    "          [--tidy] [--table NAME]\n"
    "                             the numbers behind a figure or table (default stdout);\n"
    "                             several -v: a column (CSV) or an object (JSON) per vehicle\n"
    "  batch   [--shard K/N] [--jobs N] [--quiet] [--progress] FILE|-\n"
    "                             run one 'figure ...' or 'data ...' command per line in one\n"
    "                             process (one renderer for all)\n"
    "  sweep   KEY=FROM..TO[unit][:N|/STEP] [KEY2=...] --metric NAME[,NAME...] [-v VEHICLE]\n"
    "          [-o FILE.png|.csv|.json] [--shard K/N] [--map] [--width PX] [--height PX]\n"
    "          [--jobs N] [--progress] [--quiet]\n"
    "                             a parameter study: metrics vs one key, or a grid of two\n"
    "  sweep   --metrics [-v VEHICLE]\n"
    "                             every scalar that can be a metric, with its unit\n"
    "  merge   SHARD_OUTPUT... [--inputs LIST] [-o FILE]\n"
    "                             join the outputs of sweep --shard K/N into the unsharded one\n"
    "  check   [--manifest FILE] [--update] [--strict] [--baseline DIR] [-o DIR]\n"
    "          [-v VEHICLE ...] [--list FILE] [--stats] [-k|--select PATTERN]\n"
    "          [--junit FILE] [--json FILE] [--jobs N]\n"
    "                             compare every figure (or a list's) with the manifest\n"
    "  list                       figures, tables and built-in vehicles\n"
    "  vehicle list | show NAME|FILE | keys [--format text|json] | check FILE\n"
    "                             built-in vehicles; print one as an editable file; all keys\n"
    "  --version, -V              version and renderer fingerprint\n"
    "  help [COMMAND]             this text, or the options of one command\n"
    "  help --files               every option that names a file: command, option, role\n"    "  help --options             every option of every command, tab-separated\n"
    "  help --quantities          every quantity: id, kind, SI unit, name, meaning, reference\n"
    "  help --man                 the man page; help --completion bash|zsh: completions\n"
    "  --help                     this text\n"
    "\n"
    "VEHICLE is a built-in name (see 'flatride vehicle list') or a vehicle file (INI). A\n"
    "built-in name means the built-in even if a file of that name is in the current\n"
    "directory; write ./NAME or NAME.ini for the file. -o - writes to stdout.\n"
    "Long work (sweep, batch, check, report) shows progress on stderr when it is a terminal\n"
    "(--progress: also in a pipe or log; --quiet: never). Every command takes --quiet/-q\n"
    "(errors only on stderr). --jobs N (sweep, batch, check, report): N threads, by default\n"
    "one per core; the output is the same bytes for every N. Options may come in any order;\n"
    "'--' ends options; an option given twice that is not repeatable is an error.\n"
    "Exit status: 0 success, 1 the work failed, 2 usage error.\n";

/* help prints on stdout only; --quiet is accepted (one command line for every command in a
 * script) and, as there is nothing else on stderr, changes nothing. */
const fr_option fr_cli_help_options[] = {
    {"quiet", 'q', false, false, "no messages on stderr but errors (help prints none other)",
     FR_IO_NONE},
    {"help", 'h', false, false, "this text", FR_IO_NONE},
};
const size_t fr_cli_help_n_options = sizeof fr_cli_help_options / sizeof fr_cli_help_options[0];

/* flatride help [COMMAND | --options | --files | --man | --completion bash|zsh] [--quiet] */
int fr_cmd_help(int argc, char **argv)
{
    fr_error err = {0};
    const char *words[4];
    int n = 0;
    /* The words are help's own (a command, --options, ...), its table's options only counted:
     * given twice is the usage error it is on every command. */
    int given[sizeof fr_cli_help_options / sizeof fr_cli_help_options[0]] = {0};
    for (int i = 0; i < argc; i++) {
        size_t k = 0;
        for (; k < fr_cli_help_n_options; k++) {
            const fr_option *o = &fr_cli_help_options[k];
            if ((!strncmp(argv[i], "--", 2) && !strcmp(argv[i] + 2, o->long_name)) ||
                (argv[i][0] == '-' && argv[i][1] == o->short_name && !argv[i][2]))
                break;
        }
        if (k < fr_cli_help_n_options && given[k]++) {
            fr_error_set(&err, FR_ERR_USAGE, "%s given twice; give it once", argv[i]);
            return fr_cli_fail(&err);
        }
        if (!strcmp(argv[i], "--quiet") || !strcmp(argv[i], "-q"))
            continue;
        if (n == 3) {
            fr_error_set(&err, FR_ERR_USAGE, "usage: flatride help [COMMAND]");
            return fr_cli_fail(&err);
        }
        words[n++] = argv[i];
    }
    if (n == 0) {
        fputs(usage, stdout);
        return FR_EXIT_OK;
    }
    const char *cmd = words[0];
    if (!strcmp(cmd, "--completion")) {
        if (n != 2) {
            fr_error_set(&err, FR_ERR_USAGE, "usage: flatride help --completion bash|zsh");
            return fr_cli_fail(&err);
        }
        if (fr_cli_print_completion(stdout, words[1], &err) != FR_OK)
            return fr_cli_fail(&err);
        return FR_EXIT_OK;
    }
    if (n > 1) {
        fr_error_set(&err, FR_ERR_USAGE, "usage: flatride help [COMMAND]");
        return fr_cli_fail(&err);
    }
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h")) {
        puts("usage: flatride help [COMMAND | --options | --files | --quantities | --man | --completion "
             "bash|zsh]\nA command's help, or the option tables as a list, man page or "
             "completion.");
        fr_args_print_options(stdout, fr_cli_help_options, fr_cli_help_n_options);
        return FR_EXIT_OK;
    }
    if (!strcmp(cmd, "--files")) {
        fr_cli_print_files(stdout);
        return FR_EXIT_OK;
    }
    if (!strcmp(cmd, "--quantities")) {
        fr_cli_print_quantities(stdout);
        return FR_EXIT_OK;
    }
    if (!strcmp(cmd, "--options")) {
        fr_cli_print_option_list(stdout);
        return FR_EXIT_OK;
    }
    if (!strcmp(cmd, "--man")) {
        fr_cli_print_man(stdout);
        return FR_EXIT_OK;
    }
    const fr_cli_command *c = fr_cli_command_find(cmd);
    char help_flag[] = "--help";
    char *help_argv[1] = {help_flag};
    if (c)
        return c->run(1, help_argv);
    const char *near = fr_cli_command_nearest(cmd);
    if (near)
        fr_error_set(&err, FR_ERR_USAGE, "unknown command '%s' (did you mean '%s'?)", cmd, near);
    else
        fr_error_set(&err, FR_ERR_USAGE, "unknown command '%s' (see flatride --help)", cmd);
    return fr_cli_fail(&err);
}

int main(int argc, char **argv)
{
    fr_cli_tune_malloc(argc, argv);
    if (argc >= 2 && (fr_cli_command_draws(argv[1]) || !strcmp(argv[1], "sweep")))
        fr_cli_quiet_mesa_cache();
    /* Over a file-size limit (ulimit -f) a write must fail with EFBIG and be reported like a
     * full disk, with the temporary removed, instead of the signal killing the process. */
    signal(SIGXFSZ, SIG_IGN);
    if (argc < 2) {
        fputs("flatride: usage: flatride COMMAND [OPTIONS]; no command given (see flatride --help)\n", stderr);
        return FR_EXIT_USAGE;
    }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h")) {
        fputs(usage, stdout);
        return fr_cli_finish(FR_EXIT_OK);
    }
    const fr_cli_command *c = fr_cli_command_find(cmd);
    if (c)
        return fr_cli_finish(c->run(argc - 2, argv + 2));
    /* Through fr_error, which keeps control characters of the word off the terminal. */
    fr_error err = {0};
    const char *near = fr_cli_command_nearest(cmd);
    if (near)
        fr_error_set(&err, FR_ERR_USAGE, "unknown command '%s' (did you mean '%s'?)", cmd, near);
    else
        fr_error_set(&err, FR_ERR_USAGE, "unknown command '%s' (see flatride --help)", cmd);
    return fr_cli_fail(&err);
}
