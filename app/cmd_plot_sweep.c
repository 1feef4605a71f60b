/* cmd_plot_sweep: `glidesim plot DIR --figure speed-map|speed-polar|sweep-scatter`,
 * the figures of a sweep folder (plot/sweep_figures.h). `glidesim plot`
 * hands over to it when the figure is one of these. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "plot_args.h"
#include "sweep_figures.h"

static int bad(const char *what, const char *arg)
{
    fprintf(stderr, "glidesim plot: %s%s%s (see glidesim plot --help)\n", what, arg ? " " : "", arg ? arg : "");
    return 2;
}

int gs_cmd_plot_sweep_is(int argc, char **argv)
{
    for (int i = 1; i + 1 < argc; i++)
        if (!strcmp(argv[i], "--figure") && gs_sweep_figure_from_name(argv[i + 1]) >= 0) return 1;
    return 0;
}

int gs_cmd_plot_sweep(int argc, char **argv)
{
    gs_sweep_plot_desc d;
    memset(&d, 0, sizeof d);
    gs_plot_file_desc file = {0, 0, 0};
    const char *out = NULL;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int has = i + 1 < argc;
        if (!strcmp(a, "--figure") && has)
            d.figure = (gs_sweep_figure)gs_sweep_figure_from_name(argv[++i]);
        else if (!strcmp(a, "-o") && has)
            out = argv[++i];
        else if (!strcmp(a, "--x") && has)
            d.x_key = argv[++i];
        else if (!strcmp(a, "--y") && has)
            d.y_col = argv[++i];
        else if (!strcmp(a, "--title") && has)
            d.title = argv[++i];
        else if (!strcmp(a, "--dpi") && has) {
            if (gs_plot_parse_dpi(argv[++i], &file.dpi))
                return bad("--dpi expects a number from 30 to 2400, got", argv[i]);
        } else if (!strcmp(a, "--size") && has) {
            if (gs_plot_parse_size(argv[++i], &file.width_mm, &file.height_mm))
                return bad("--size expects WxH in mm, each 20..2000, got", argv[i]);
        } else if (a[0] == '-')
            return bad("unknown option (or missing value) for a sweep figure:", a);
        else if (!d.dir)
            d.dir = a;
        else
            return bad("a sweep figure takes one sweep folder; got another:", a);
    }
    if (!d.dir) return bad("missing the sweep folder", NULL);
    if (!out) return bad("missing -o FILE", NULL);
    if (gs_plot_check_png_size(out, &file)) return 2;
    gs_error err;
    memset(&err, 0, sizeof err);
    if (gs_sweep_plot_write(out, &file, &d, &err)) {
        char buf[1200];
        gs_error_format(&err, buf, (int)sizeof buf);
        fprintf(stderr, "glidesim: %s\n", buf);
        return err.kind == GS_ERR_INPUT ? 2 : 1;
    }
    return 0;
}
