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

#endif
