/* cmd_validate: `glidesim validate` — runs the paper's scenes over several
 * seeds and prints our figures beside the paper's as Markdown. */
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "cli_common.h"
#include "data_dir.h"
#include "commands.h"
#include "progress.h"
#include "validation.h"

/* scenes/paper here, else the program's shipped ones (so it runs from any
 * folder; data_dir.h). */
static const char *default_scene_dir(char *buf, size_t size)
{
    struct stat st;
    if (stat("scenes/paper", &st) == 0 && S_ISDIR(st.st_mode)) return "scenes/paper";
    gs_data_path(buf, size, "scenes/paper");
    return buf;
}

static int on_progress(void *user, int done, int total, const char *what)
{
    (void)what;
    (void)total;
    gs_progress_update((gs_progress *)user, done);
    return 0; /* writes nothing, so a signal may simply end it */
}

int gs_cmd_validate(int argc, char **argv)
{
    const char *seeds_s = NULL, *scenes = NULL;
    const gs_cli_option opts[] = {
        {"--seeds", "N", "seeds per scene (default 8); tables give mean ± spread over them", &seeds_s, NULL},
        {"--scenes", "DIR", "folder with the paper scenes (default scenes/paper, else the shipped ones)", &scenes,
         NULL},
        {NULL, NULL, NULL, NULL, NULL},
    };
    const gs_cli_desc desc = {
        .command = "validate",
        .summary = "run the paper's scenes and print our figures beside Li, Gu & Zhu (2025)",
        .details = "Runs longitudinal_A, turning_A..D and heading_A..D with seeds 1..N and prints\n"
                   "Markdown tables (Table 6, Table 7, derived checks) on stdout; progress on stderr.",
        .options = opts,
        .no_scene = 1,
        .no_output = 1,
        .no_set = 1,
    };
    gs_cli cli;
    int rc = gs_cli_parse(&cli, &desc, argc, argv);
    if (rc == GS_CLI_DONE) return 0;
    if (rc == GS_CLI_ERROR) return 2;
    char *end = NULL;
    long seeds = seeds_s ? strtol(seeds_s, &end, 10) : 8;
    if (seeds_s && (*end || seeds < 1 || seeds > GS_VAL_SEEDS_MAX)) {
        fprintf(stderr, "glidesim: --seeds: must be a whole number 1..%d, got '%s'\n", GS_VAL_SEEDS_MAX, seeds_s);
        gs_cli_free(&cli);
        return 2;
    }
    gs_progress_desc pd = {.label = "validate", .unit = "runs", .total = (double)seeds * 9, .quiet = cli.quiet};
    gs_progress pr = gs_progress_make(&pd);
    gs_validation v;
    gs_error err = {0};
    char scene_dir[4096];
    rc = gs_validation_run(&v, scenes ? scenes : default_scene_dir(scene_dir, sizeof scene_dir), (int)seeds,
                           on_progress, &pr, &err);
    gs_progress_finish(&pr, rc == 0);
    gs_cli_free(&cli);
    if (rc) {
        gs_cli_print_error(&err);
        return gs_cli_exit_status(&err);
    }
    gs_validation_write_markdown(&v, stdout);
    return 0;
}
