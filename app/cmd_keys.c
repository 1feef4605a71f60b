/* cmd_keys: `glidesim keys` lists every scene key with its type and the
 * range the loader enforces; `--check FILE` compares the Range column of a
 * Markdown file (docs/scenes.md) with it and `--update FILE` rewrites that
 * column, so the documented ranges are generated from the loader's table
 * (scene/key_docs.h) and never drift from it. */
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "../scene/key_docs.h"

static void keys_usage(FILE *f)
{
    fprintf(f, "usage: glidesim keys [--check FILE.md | --update FILE.md]\n\n"
               "Without options: every scene key (vehicle.* from the vehicle file's table) as\n"
               "  name<TAB>type<TAB>range\n"
               "with the range exactly as the loader checks it and docs/scenes.md writes it.\n"
               "  --check FILE    compare FILE's key tables with the loader's (exit 1 on a difference)\n"
               "  --update FILE   rewrite the Range cells of FILE from the loader's table\n"
               "exit status: 0 in agreement, 1 differences (each printed), 2 bad usage or unreadable file\n");
}

int gs_cmd_keys(int argc, char **argv)
{
    if (argc == 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        keys_usage(stdout);
        return 0;
    }
    if (argc == 1) {
        gs_key_docs_list(stdout);
        return fflush(stdout) ? 1 : 0;
    }
    if (argc == 3 && (!strcmp(argv[1], "--check") || !strcmp(argv[1], "--update"))) {
        int problems = gs_key_docs_check(argv[2], !strcmp(argv[1], "--update"), stderr);
        if (problems < 0) return 2;
        return problems ? 1 : 0;
    }
    fprintf(stderr, "glidesim keys: expected no argument, --check FILE or --update FILE (see --help)\n");
    return 2;
}
