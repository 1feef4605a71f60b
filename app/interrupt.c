/* interrupt: see interrupt.h. */
#define _POSIX_C_SOURCE 200809L
#include "interrupt.h"

#include <signal.h>
#include <stdio.h>
#include <string.h>

static volatile sig_atomic_t received;

static void on_signal(int sig)
{
    if (!received) received = sig;
    /* the next one of this kind takes the default action */
    signal(sig, SIG_DFL);
}

void gs_interrupt_install(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART; /* writes in progress complete; loops poll the flag */
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

int gs_interrupted(void) { return received; }

int gs_interrupt_exit_status(void) { return received ? 128 + received : 0; }

const char *gs_interrupt_name(void)
{
    return received == SIGINT ? "SIGINT" : received == SIGTERM ? "SIGTERM" : "signal";
}

void gs_interrupt_report(const char *dir, const char *at)
{
    fprintf(stderr, "glidesim: stopped by %s at %s; nothing of this run was kept, %s is as it was before\n",
            gs_interrupt_name(), at, dir);
}
