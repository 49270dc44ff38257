/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "commands.h"

#include <string.h>

#include "cli.h"
#include "flatride/spell.h"

static const fr_cli_command commands[] = {
    {"figure", fr_cmd_figure, fr_cli_figure_options, &fr_cli_figure_n_options, FR_IO_NONE,
     "bench-gain --width 200 --height 150"},
    {"data", fr_cmd_data, fr_cli_figure_options, &fr_cli_figure_n_options, FR_IO_NONE,
     "frequencies"},
    {"batch", fr_cmd_batch, fr_cli_batch_options, &fr_cli_batch_n_options, FR_IO_IN_BATCH, ""},
    {"list", fr_cmd_list, fr_cli_list_options, &fr_cli_list_n_options, FR_IO_NONE, ""},
    {"vehicle", fr_cmd_vehicle, fr_cli_vehicle_options, &fr_cli_vehicle_n_options, FR_IO_NONE,
     "list"},
    {"--version", fr_cmd_version, NULL, NULL, FR_IO_NONE, ""},
    {"-V", fr_cmd_version, NULL, NULL, FR_IO_NONE, ""},
    {"version", fr_cmd_version, fr_cli_version_options, &fr_cli_version_n_options, FR_IO_NONE,
     ""},
    {"report", fr_cmd_report, fr_cli_report_options, &fr_cli_report_n_options, FR_IO_NONE, "-q"},
    {"check", fr_cmd_check, fr_cli_check_options, &fr_cli_check_n_options, FR_IO_NONE, ""},
    {"sweep", fr_cmd_sweep, fr_cli_sweep_options, &fr_cli_sweep_n_options, FR_IO_NONE,
     "front.ride_rate=20..40kN/m:3 --metric pitch_freq_hz"},
    {"merge", fr_cmd_merge, fr_cli_merge_options, &fr_cli_merge_n_options, FR_IO_IN_SHARD, ""},
    {"help", fr_cmd_help, fr_cli_help_options, &fr_cli_help_n_options, FR_IO_NONE, "--options"},
};

static const char *const role_names[FR_IO_ROLE_COUNT] = {
    [FR_IO_NONE] = "none",           [FR_IO_IN_VEHICLE] = "vehicle",
    [FR_IO_IN_BATCH] = "batch",      [FR_IO_IN_CHECK_LIST] = "check-list",
    [FR_IO_IN_MANIFEST] = "manifest", [FR_IO_IN_BASELINE] = "baseline",
    [FR_IO_IN_TEMPLATES] = "templates", [FR_IO_IN_SHARD] = "shard",
    [FR_IO_OUT_FILE] = "out-file",   [FR_IO_OUT_DIR] = "out-dir",
};

const fr_cli_command *fr_cli_command_find(const char *name)
{
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (strcmp(commands[i].name, name) == 0)
            return &commands[i];
    return NULL;
}

size_t fr_cli_command_count(void)
{
    return sizeof commands / sizeof commands[0];
}

const fr_cli_command *fr_cli_command_at(size_t i)
{
    return i < fr_cli_command_count() ? &commands[i] : NULL;
}

static const char *command_name_at(const void *ctx, size_t i)
{
    (void)ctx;
    return commands[i].name[0] == '-' ? NULL : commands[i].name;
}

const char *fr_cli_command_nearest(const char *name)
{
    return fr_spell_nearest(name, command_name_at, NULL, sizeof commands / sizeof commands[0]);
}

void fr_cli_print_files(FILE *f)
{
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++) {
        const fr_cli_command *c = &commands[i];
        fprintf(f, "%s\texample\t%s\n", c->name, c->example);
        if (c->positional != FR_IO_NONE)
            fprintf(f, "%s\t(positional)\t%s\n", c->name, role_names[c->positional]);
        for (size_t k = 0; c->options && k < *c->n_options; k++) {
            const fr_option *o = &c->options[k];
            if (o->io == FR_IO_NONE)
                continue;
            if (o->short_name)
                fprintf(f, "%s\t-%c\t%s\t%s\n", c->name, o->short_name, role_names[o->io],
                        o->repeatable ? "repeatable" : "once");
            else
                fprintf(f, "%s\t--%s\t%s\t%s\n", c->name, o->long_name, role_names[o->io],
                        o->repeatable ? "repeatable" : "once");
        }
    }
}
