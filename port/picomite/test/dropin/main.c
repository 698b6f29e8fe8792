/* The stand-in firmware image of the drop-in check: runs a short RAY program
 * through the installed graphics/Raycaster.c and the engine compiled by
 * raymite.cmake, then ray_close() twice as CloseAllFiles() would. */
#include "Hardware_Includes.h"
#include "MMBasic_Includes.h"
#include "graphics/Raycaster.h"
#include "standin.h"

#include <stdio.h>
#include <string.h>

static int run(const char *text)
{
    const char *err = standin_cmd(cmd_ray, text);
    if (err)
        printf("RAY %s: %s\n", text, err);
    return err != NULL;
}

int main(void)
{
    const char *rows[] = {"11111", "10001", "10G01", "11111"};
    standin_str_array("m$", rows, 4, 5);
    standin_display(320, 240);
    int failed = run("MAP 5, 4, m$()") + run("CAMERA 1.5, 1.5, 30, 66") +
                 run("COLOUR 12, 3, 8, 1, 1, 3") + run("RENDER") +
                 run("MINIMAP 2, 2, 40");
    const char *err = standin_fun(fun_ray, "CELL 2, 2");
    if (err || targ != T_INT || iret != 16) {
        printf("RAY(CELL 2, 2): %s, %lld\n", err ? err : "", iret);
        failed++;
    }
    long drawn = 0;
    for (int i = 0; i < 320 * 240 / 2; i++)
        drawn += WriteBuf[i] != 0;
    if (drawn < 320 * 240 / 4) {
        printf("RENDER drew only %ld bytes\n", drawn);
        failed++;
    }
    err = standin_cmd(cmd_ray, "SPRITE 0, 9, 1, 1");
    if (!err || strcmp(err, "Sprite buffer 9 not loaded") != 0) {
        printf("RAY SPRITE: %s\n", err ? err : "no error");
        failed++;
    }
    ray_close();
    ray_close();
    if (standin_heap_blocks() != 0) {
        printf("%d heap blocks left\n", standin_heap_blocks());
        failed++;
    }
    puts(failed ? "dropin FAILED" : "dropin ok");
    return failed != 0;
}
