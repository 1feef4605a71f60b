/* commands: the glidesim sub-commands. Each takes the arguments after its
 * name and returns the process exit status: 0 success, 1 a run that failed
 * (diverged, could not write), 2 bad input (command line, scene, files). */
#ifndef GS_COMMANDS_H
#define GS_COMMANDS_H

typedef struct gs_command {
    const char *name;
    const char *summary;
    int (*main)(int argc, char **argv);
} gs_command;

int gs_cmd_run(int argc, char **argv);
int gs_cmd_render(int argc, char **argv);    /* app/cmd_render.c */
int gs_cmd_plot(int argc, char **argv);      /* app/cmd_plot.c */
int gs_cmd_report(int argc, char **argv);    /* app/cmd_report.c */
int gs_cmd_hash(int argc, char **argv);      /* app/cmd_hash.c */
int gs_cmd_compare(int argc, char **argv);   /* app/cmd_compare.c */
int gs_cmd_golden(int argc, char **argv);    /* app/cmd_golden.c */
int gs_cmd_validate(int argc, char **argv);  /* app/cmd_validate.c */
int gs_cmd_keys(int argc, char **argv);      /* app/cmd_keys.c */
int gs_cmd_umbilical(int argc, char **argv); /* app/cmd_umbilical.c */
int gs_cmd_sweep(int argc, char **argv);     /* app/cmd_sweep.c */
/* `glidesim plot` of a sweep folder (app/cmd_plot_sweep.c). */
int gs_cmd_plot_sweep_is(int argc, char **argv);
int gs_cmd_plot_sweep(int argc, char **argv);

#endif
