/* flashmem.c - the prompt's program memory as FLASH sees it (bind_flash.h):
 * FLASH SAVE / OVERWRITE take it, FLASH LOAD replaces it (the prompt then
 * starts afresh, as after LOAD), FLASH LIST shows slots as LIST does. */
#include "console_int.h"

#include "bind_flash.h"

static const char *pm_get(void *ctx, size_t *len)
{
    console *c = ctx;
    *len = c->prog_len;
    return c->prog ? c->prog : "";
}

static int pm_set(void *ctx, bas_vm *vm, const char *text, size_t len)
{
    console *c = ctx;
    if (con_set_program(c, text, len))
        return -1;
    c->cmdline[0] = 0;
    c->action = ACT_CLEARED;
    bas_break(vm); /* the interpreter stops right after FLASH LOAD */
    return 0;
}

static size_t pm_list_line(void *ctx, const char *s, size_t n, char *out)
{
    console *c = ctx;
    return con_list_line(s, n, out, c->opt.listcase);
}

void con_flash_install(console *c)
{
    bind_progmem pm = {c, pm_get, pm_set, pm_list_line};
    bind_set_progmem(c->cfg.bind, &pm);
}
