/* insets: the figure-style video layout's live panels (see plot.h): a
 * column of small figures of the run being rendered, each cut at the
 * frame's time. Trajectory so far, heading with its target and umbilical
 * tension are the default set: where it is, where it points, what the cable
 * feels. */
#include <math.h>

#include "plot.h"

int gs_plot_insets_draw(cairo_t *cr, double x, double y, double w, double h, const gs_plot_insets_desc *desc,
                        gs_error *err)
{
    static const gs_plot_figure DEFAULTS[3] = {GS_FIG_TRAJECTORY, GS_FIG_HEADING, GS_FIG_TENSION};
    const gs_plot_figure *figs = desc->n_figures > 0 ? desc->figures : DEFAULTS;
    int n = desc->n_figures > 0 ? desc->n_figures : 3;
    if (n > GS_PLOT_INSETS_MAX) n = GS_PLOT_INSETS_MAX;
    if (!desc->run) return gs_error_set(err, GS_ERR_INPUT, NULL, 0, NULL, "insets need a run");
    double font = desc->font_size;
    if (font <= 0) font = fmin(fmax(h / n / 20.0, 7.0), 16.0);
    double gap = desc->gap > 0 ? desc->gap : font;
    double ph = (h - gap * (n - 1)) / n;
    const gs_run_data *runs[1] = {desc->run};
    for (int i = 0; i < n; i++) {
        gs_plot_desc d = {
            .figure = figs[i],
            .runs = runs,
            .n_runs = 1,
            .font_size_pt = font,
            .line_width_pt = font / 8.0,
            .until = 1,
            .until_s = desc->t_s,
            .info = desc->infos ? &desc->infos[i] : NULL,
        };
        /* a heading-error panel of a run without heading control has nothing to show */
        if (figs[i] == GS_FIG_HEADING_ERROR && !desc->run->has_heading_target) continue;
        cairo_save(cr);
        cairo_translate(cr, x, y + i * (ph + gap));
        int rc = gs_plot_draw(cr, w, ph, &d, err);
        cairo_restore(cr);
        if (rc) return -1;
    }
    return 0;
}
