/* The RAY command set's entry points for the PicoMite firmware (RP2350):
 * what AllCommands.h and CloseAllFiles() call. Built on the raymite engine. */
#ifndef RAYCASTER_H
#define RAYCASTER_H

/* RAY <sub-command> ...: reads the global cmdline; every failure is raised
 * through error() (it does not return). Command table entry:
 * {"Ray", T_CMD, 0, cmd_ray}. */
void cmd_ray(void);

/* RAY(<keyword> [args]): reads the global ep, leaves the result in iret
 * (targ = T_INT) or fret (targ = T_NBR). Function table entry:
 * {"Ray(", T_FUN | T_INT | T_NBR, 0, fun_ray}. */
void fun_ray(void);

/* Frees all raycaster memory (state, map, column arrays) and forgets the
 * state; RAY CLOSE does the same. Safe when nothing is open, and twice:
 * CloseAllFiles() calls it at program end and on NEW/RUN. */
void ray_close(void);

#endif
