/* interrupt: SIGINT and SIGTERM as a request to stop, not a kill. The
 * handler only records the signal; long loops (simulation steps, frames)
 * poll gs_interrupted() and wind down: temporaries removed, the earlier
 * complete run left intact, exit status 128 + signal (130, 143). A second
 * signal of the same kind while winding down kills at once (the default
 * action), for a user who really means it; what that leaves is what
 * SIGKILL leaves (see docs/reliability.md). The recorded signal is the one
 * process-wide state in the program: a signal handler can reach nothing
 * else. */
#ifndef GS_INTERRUPT_H
#define GS_INTERRUPT_H

/* Installs the handlers (idempotent). */
void gs_interrupt_install(void);
/* The signal received (SIGINT, SIGTERM), or 0. */
int gs_interrupted(void);
/* 128 + the signal, the shell's convention for "killed by it". */
int gs_interrupt_exit_status(void);
/* "SIGINT" / "SIGTERM". */
const char *gs_interrupt_name(void);
/* Says on stderr that the command stopped at `at` (e.g. "t = 12.3 s") and
 * that dir was left as it was. */
void gs_interrupt_report(const char *dir, const char *at);

#endif
