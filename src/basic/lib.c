/* lib.c - registers the library's commands and functions in a new VM. */
#include "lib.h"

int bas_lib_register(bas_vm *vm)
{
    if (bas_lib_str_register(vm) || bas_lib_time_register(vm))
        return -1;
    return 0;
}
