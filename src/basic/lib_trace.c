/* lib_trace.c - the debugging and software-interrupt commands.
 * TRACE ON / OFF / LIST nn (manual: the line numbers, counted
 * from the start of the program, in square brackets as lines run) and the
 * log of the lines entered that TRACE LIST reads. The statement loop calls
 * bas_trace_line (bas_int.h) at every token marked TF_LSTART by the loader,
 * so a line counts when execution enters it at its start, as the firmware
 * counts it when its loop passes the line's T_NEWLINE: a jump back into the
 * middle of a line (NEXT of a one-line FOR) does not count it again. */
#include "lib.h"

#include <stdio.h>
#include <string.h>
#include <strings.h>

static void print_line(bas_vm *vm, int pc)
{
    int li = bas_line_of(vm, pc);
    char b[24];
    int n = snprintf(b, sizeof b, "[%d]", li >= 0 ? (int)vm->lines[li].src_no : 0);
    bas_output(vm, b, (size_t)n);
}

void bas_trace_print(bas_vm *vm, int pc)
{
    print_line(vm, pc);
    /* the firmware waits 1 ms after each traced line (uSec(1000)) */
    bas_flush(vm);
    if (vm->host.pause_ms)
        vm->host.pause_ms(vm->host.ctx, 1.0);
    else
        bas_default_pause(vm, 1.0);
}

int bas_trace_forget(bas_vm *vm, const char *src, size_t len)
{
    memset(vm->trace_ring, 0, sizeof vm->trace_ring);
    vm->trace_at = 0;
    if (vm->trace_prompt)
        return 1;
    for (size_t i = 0; i + 5 <= len; i++)
        if ((src[i] | 0x20) == 't' && !strncasecmp(src + i, "TRACE", 5))
            return 1;
    return 0;
}

/* TRACE ON | TRACE OFF | TRACE LIST [nn]: the firmware's checks, in its
 * order; anything else is "Unknown command" as there. */
static void cmd_trace(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    if (bas_arg_word(a, "ON")) {
        vm->trace_on = 1;
    } else if (bas_arg_word(a, "OFF")) {
        vm->trace_on = 0;
    } else if (bas_arg_word(a, "LIST")) {
        int n = BAS_TRACE_LINES - 1;
        if (!bas_arg_empty(a))
            n = (int)bas_arg_int(a, 0, 0, BAS_TRACE_LINES - 1);
        /* the n lines entered last, oldest first, one "[N]" each with no
         * separator and no new line after them (as the firmware prints) */
        for (int i = (vm->trace_at - n + BAS_TRACE_LINES) % BAS_TRACE_LINES; i != vm->trace_at;
             i = (i + 1) % BAS_TRACE_LINES)
            if (vm->trace_ring[i] > 0)
                print_line(vm, vm->trace_ring[i] - 1);
    } else {
        bas_raise(vm, "Unknown command");
    }
}

/* INTERRUPT target | INTERRUPT 0 | INTERRUPT (manual: a software
 * interrupt). The bare form sets the routine off: it runs at the next
 * statement boundary as every interrupt does, once however often it was
 * set off before; with no routine named nothing runs (and, as the
 * firmware's flag, naming one afterwards clears the request). */
static void cmd_interrupt(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    if (bas_arg_empty(a)) {
        if (vm->soft_int >= 0)
            bas_post_interrupt(vm, vm->soft_int, 0);
        return;
    }
    if (bas_arg_count(a) > 1) /* the firmware's getcsargs(&cmdline, 1) */
        bas_lib_syntax(vm);
    size_t n;
    const char *t = bas_arg_text(a, 0, &n);
    if (vm->soft_int >= 0)
        bas_cancel_interrupt(vm, vm->soft_int);
    if (n == 1 && t[0] == '0')
        vm->soft_int = -1;
    else
        vm->soft_int = bas_arg_interrupt(a, 0);
}

int bas_lib_trace_register(bas_vm *vm)
{
    return bas_add_command(vm, "TRACE", cmd_trace, NULL) |
           bas_add_command(vm, "INTERRUPT", cmd_interrupt, NULL);
}
