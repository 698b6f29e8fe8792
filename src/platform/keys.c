/* The key state both platforms feed: the INKEY$ queue and the ordered list
 * of held keys for KEYDOWN. */
#include "plat_internal.h"

void plat_keys_push(plat_keys *k, int code)
{
    if (k->count == PLAT_KEY_QUEUE)
        return;
    k->queue[(k->head + k->count) % PLAT_KEY_QUEUE] = code;
    k->count++;
}

int plat_keys_pop(plat_keys *k)
{
    if (k->count == 0)
        return -1;
    int c = k->queue[k->head];
    k->head = (k->head + 1) % PLAT_KEY_QUEUE;
    k->count--;
    return c;
}

void plat_keys_flush(plat_keys *k)
{
    k->head = k->count = 0;
}

void plat_keys_press(plat_keys *k, int id, int code)
{
    for (int i = 0; i < k->held; i++)
        if (k->held_id[i] == id)
            return;
    if (k->held == PLAT_HELD_MAX)
        return;
    k->held_id[k->held] = id;
    k->held_code[k->held] = code;
    k->held++;
}

void plat_keys_release(plat_keys *k, int id)
{
    for (int i = 0; i < k->held; i++)
        if (k->held_id[i] == id) {
            for (int j = i + 1; j < k->held; j++) {
                k->held_id[j - 1] = k->held_id[j];
                k->held_code[j - 1] = k->held_code[j];
            }
            k->held--;
            return;
        }
}

int plat_keys_down(const plat_keys *k, int n)
{
    if (n == 0)
        return k->held;
    if (n >= 1 && n <= PLAT_HELD_MAX)
        return n <= k->held ? k->held_code[n - 1] : 0;
    if (n == 7)
        return k->modifiers;
    if (n == 8)
        return k->locks;
    return 0;
}
