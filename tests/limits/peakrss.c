/* peakrss.c - runs a command and reports its peak resident set size, for
 * the soak run (scripts/soak): `limits_peakrss OUT CMD [ARGS...]` writes the
 * child's ru_maxrss in KB to the file OUT and exits with the child's exit
 * status (128 + the signal if it was killed). Address-space randomisation
 * is switched off for the child where the system allows it, so that two
 * runs of the same program touch the same pages and their peaks compare to
 * within a page or two. */
#define _GNU_SOURCE /* wait4, personality */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/personality.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

int main(int argc, char **argv)
{
    if (argc < 3) {
        fprintf(stderr, "usage: limits_peakrss OUT CMD [ARGS...]\n");
        return 2;
    }
    pid_t pid = fork();
    if (pid < 0) {
        fprintf(stderr, "limits_peakrss: fork: %s\n", strerror(errno));
        return 2;
    }
    if (pid == 0) {
        /* best effort: without it the peaks are only noisier */
        int pers = personality(0xffffffff);
        if (pers != -1)
            personality((unsigned long)pers | ADDR_NO_RANDOMIZE);
        execvp(argv[2], argv + 2);
        fprintf(stderr, "limits_peakrss: cannot run %s: %s\n", argv[2], strerror(errno));
        _exit(127);
    }
    int status = 0;
    struct rusage ru;
    while (wait4(pid, &status, 0, &ru) < 0) {
        if (errno != EINTR) {
            fprintf(stderr, "limits_peakrss: wait: %s\n", strerror(errno));
            return 2;
        }
    }
    FILE *out = fopen(argv[1], "w");
    if (!out || fprintf(out, "%ld\n", ru.ru_maxrss) < 0 || fclose(out) != 0) {
        fprintf(stderr, "limits_peakrss: cannot write %s\n", argv[1]);
        return 2;
    }
    if (WIFEXITED(status))
        return WEXITSTATUS(status);
    return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}
