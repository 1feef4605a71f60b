/* cli_common: the command-line conventions every scene command shares:
 * one SCENE argument, -o DIR, repeatable --set key.path=value, --quiet,
 * --help, plus a command's own options from a small table. Errors are
 * printed as "glidesim: ..." and mean exit status 2. */
#ifndef GS_CLI_COMMON_H
#define GS_CLI_COMMON_H

#include <stddef.h>

#include "../sim/error.h"

/* A command's own option. Exactly one of value / flag is set. */
typedef struct gs_cli_option {
    const char *name; /* "--frames" */
    const char *arg;  /* "N" for an option with an argument, NULL for a flag */
    const char *help;
    const char **value; /* receives the argument */
    int *flag;          /* set to 1 when given */
} gs_cli_option;

typedef struct gs_cli_desc {
    const char *command;          /* "run" */
    const char *summary;          /* one line for --help */
    const char *details;          /* paragraph after the options, or NULL */
    const gs_cli_option *options; /* extra options, NULL or ended by {NULL} */
    int no_scene;                 /* 1: the command takes no SCENE argument */
    int no_output;                /* 1: no -o (the command writes no files) */
    int no_set;                   /* 1: no --set (the command runs scenes as they are) */
    const char *output_help;      /* -o help text; NULL -> "output folder (default out/<scene name>...)" */
} gs_cli_desc;

typedef struct gs_cli {
    const char *scene_path; /* NULL only with no_scene */
    const char *out_dir;    /* NULL when -o was not given */
    const char **sets;      /* the --set arguments, in order */
    int nsets;
    int quiet;
} gs_cli;

enum { GS_CLI_OK = 0, GS_CLI_DONE = 1, GS_CLI_ERROR = -1 };

/* Parses argv (argv[0] is the command name). Returns GS_CLI_OK, GS_CLI_DONE
 * (--help was printed: exit 0) or GS_CLI_ERROR (message printed: exit 2). */
int gs_cli_parse(gs_cli *cli, const gs_cli_desc *d, int argc, char **argv);
void gs_cli_free(gs_cli *cli);
/* --help text on stdout. */
void gs_cli_print_help(const gs_cli_desc *d);

struct gs_scene;
/* Loads the command's SCENE with its --set overrides. 0, or prints the error
 * and returns 2 (the exit status for bad input). */
int gs_cli_load_scene(const gs_cli *cli, struct gs_scene *sc);

/* "out/<scene name>" unless -o was given. */
void gs_cli_output_dir(const gs_cli *cli, const char *scene_name, char *buf, size_t size);

/* "glidesim: FILE:LINE: KEY: message" on stderr. */
void gs_cli_print_error(const gs_error *err);
/* The exit status for a failure of this kind (2 bad input, else 1). */
int gs_cli_exit_status(const gs_error *err);

#endif
