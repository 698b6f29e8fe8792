/* lib.c - registers the library's commands and functions in a new VM. */
#include "lib.h"
#include "lib_marr.h"


int bas_lib_register(bas_vm *vm)
{
    if (bas_lib_str_register(vm) || bas_lib_time_register(vm) ||
        bas_lib_math_register(vm) || bas_lib_mathfn_register(vm) ||
        bas_lib_array_register(vm) || bas_lib_long_register(vm) || bas_lib_pins_register(vm) ||
        bas_lib_mem_register(vm) || bas_eval_register(vm) || bas_lib_struct_register(vm) ||
        bas_lib_trace_register(vm) || bas_lib_astro_register(vm))
        return -1;
    return 0;
}
