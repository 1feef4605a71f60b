/* cli_common: see cli_common.h. Hand-rolled rather than getopt_long so the
 * options may come before or after SCENE on every platform, and so --set's
 * values (which may start with '-') are never mistaken for options. */
#include "cli_common.h"
#include "memory_limit.h"

#include "../scene/scene.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void gs_cli_print_error(const gs_error *err)
{
    char buf[1200];
    gs_error_format(err, buf, (int)sizeof buf);
    fprintf(stderr, "glidesim: %s\n", buf);
}

int gs_cli_exit_status(const gs_error *err) { return err->kind == GS_ERR_INPUT ? 2 : 1; }

void gs_cli_print_help(const gs_cli_desc *d)
{
    printf("usage: glidesim %s%s [options]\n\n%s\n\noptions:\n", d->command, d->no_scene ? "" : " SCENE", d->summary);
    if (!d->no_output)
        printf("  -o, --output DIR        %s\n",
               d->output_help ? d->output_help : "output folder (default out/<scene name>; created with parents)");
    if (!d->no_set)
        printf("  --set KEY.PATH=VALUE    override one scene key; VALUE is YAML, e.g.\n"
               "                          --set sim.duration_s=20 --set control.schedule='[[0,20],[100,-50]]'\n"
               "                          (repeatable; applied in order, checked like file values)\n");
    printf("  -q, --quiet             no progress output\n");
    for (const gs_cli_option *o = d->options; o && o->name; o++) {
        char left[64];
        snprintf(left, sizeof left, "%s%s%s", o->name, o->arg ? " " : "", o->arg ? o->arg : "");
        printf("  %-22s  %s\n", left, o->help);
    }
    printf("  -h, --help              this help\n");
    if (d->details) printf("\n%s\n", d->details);
    printf("\nexit status: 0 success, 1 the run failed, 2 bad input (scene, file, command line)\n");
}

static int fail(const gs_cli_desc *d, const char *fmt, const char *what)
{
    fprintf(stderr, "glidesim %s: ", d->command);
    fprintf(stderr, fmt, what);
    fprintf(stderr, " (see glidesim %s --help)\n", d->command);
    return GS_CLI_ERROR;
}

/* The value of "--opt VALUE" or "--opt=VALUE"; advances *i. */
static const char *option_value(int argc, char **argv, int *i, const char *name)
{
    const char *a = argv[*i];
    size_t len = strlen(name);
    if (a[len] == '=') return a + len + 1;
    if (*i + 1 >= argc) return NULL;
    return argv[++*i];
}

/* Does argv[i] name this option (alone or as --name=...)? */
static int is_option(const char *a, const char *name)
{
    size_t len = strlen(name);
    return !strncmp(a, name, len) && (a[len] == '\0' || a[len] == '=');
}

static int parse_extra(const gs_cli_desc *d, int argc, char **argv, int *i, int *matched)
{
    *matched = 0;
    for (const gs_cli_option *o = d->options; o && o->name; o++) {
        if (!is_option(argv[*i], o->name)) continue;
        *matched = 1;
        if (!o->arg) {
            if (argv[*i][strlen(o->name)] == '=') return fail(d, "option %s takes no value", o->name);
            if (o->flag) *o->flag = 1;
            return GS_CLI_OK;
        }
        const char *v = option_value(argc, argv, i, o->name);
        if (!v) return fail(d, "option %s needs a value", o->name);
        if (o->value) *o->value = v;
        return GS_CLI_OK;
    }
    return GS_CLI_OK;
}

static int parse_args(gs_cli *cli, const gs_cli_desc *d, int argc, char **argv)
{
    int only_args = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (only_args || a[0] != '-' || !a[1]) {
            if (d->no_scene) return fail(d, "unexpected argument '%s'", a);
            if (cli->scene_path) return fail(d, "more than one SCENE given ('%s')", a);
            cli->scene_path = a;
            continue;
        }
        if (!strcmp(a, "--")) {
            only_args = 1;
        } else if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            gs_cli_print_help(d);
            return GS_CLI_DONE;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            cli->quiet = 1;
        } else if (d->no_output && (!strcmp(a, "-o") || is_option(a, "--output"))) {
            return fail(d, "%s", "-o is not accepted: this command writes no files");
        } else if (d->no_set && is_option(a, "--set")) {
            return fail(d, "%s",
                        "--set is not accepted: this command runs the scenes as they are (copy and edit them, then use "
                        "--scenes DIR)");
        } else if (!strcmp(a, "-o") || is_option(a, "--output")) {
            const char *v =
                !strcmp(a, "-o") ? (i + 1 < argc ? argv[++i] : NULL) : option_value(argc, argv, &i, "--output");
            if (!v || !v[0]) return fail(d, "%s needs a folder", a);
            cli->out_dir = v;
        } else if (is_option(a, "--set")) {
            const char *v = option_value(argc, argv, &i, "--set");
            if (!v) return fail(d, "%s", "--set needs key.path=value");
            if (!strchr(v, '=')) return fail(d, "--set expects key.path=value, got '%s'", v);
            cli->sets[cli->nsets++] = v;
        } else {
            int matched;
            if (parse_extra(d, argc, argv, &i, &matched)) return GS_CLI_ERROR;
            if (!matched) return fail(d, "unknown option '%s'", a);
        }
    }
    if (!d->no_scene && !cli->scene_path) return fail(d, "%s", "missing SCENE (a scene .yaml file)");
    return GS_CLI_OK;
}

int gs_cli_parse(gs_cli *cli, const gs_cli_desc *d, int argc, char **argv)
{
    memset(cli, 0, sizeof *cli);
    cli->sets = calloc((size_t)(argc > 0 ? argc : 1), sizeof *cli->sets);
    if (!cli->sets) return fail(d, "%s", "out of memory");
    int rc = parse_args(cli, d, argc, argv);
    if (rc != GS_CLI_OK) gs_cli_free(cli);
    return rc;
}

void gs_cli_free(gs_cli *cli)
{
    free(cli->sets);
    cli->sets = NULL;
    cli->nsets = 0;
}

void gs_cli_output_dir(const gs_cli *cli, const char *scene_name, char *buf, size_t size)
{
    if (cli->out_dir)
        snprintf(buf, size, "%s", cli->out_dir);
    else
        snprintf(buf, size, "out/%s", scene_name);
}

int gs_cli_load_scene(const gs_cli *cli, gs_scene *sc)
{
    gs_error err;
    memset(&err, 0, sizeof err);
    if (gs_scene_load(sc, cli->scene_path, cli->sets, cli->nsets, &err) == 0) {
        if (gs_memory_check_scene(sc) == 0) return 0;
        gs_scene_free(sc);
        return 2;
    }
    gs_cli_print_error(&err);
    return 2;
}
