/* cmd_flash.c - FLASH: the three program slots (bind_flash.h, flash.c).
 * SAVE, LOAD, OVERWRITE, ERASE and ERASE ALL at the prompt only, CHAIN in
 * a program only, RUN and LIST in both; DISK LOAD and LOAD IMAGE put a
 * file's bytes or a BMP's RGB121 pixels into a slot for PEEK and TILEMAP.
 * Sub-commands, their order of checks and their texts are the firmware's
 * (cmd_flash in misc/FileIO.c). */
#include "bind_files.h"
#include "bind_int.h"
#include "flash_int.h"
#include "gfx_bmp.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static bind_ctx *ctx(void *ud)
{
    return ud;
}

static void say(bind_ctx *b, const char *s)
{
    bas_channel_write(b->vm, 0, s, strlen(s));
}

/* LIBRARY keeps its code in slot 3 (cmd_library.c). */
static int library_slot(void)
{
    return flash_kind(BIND_FLASH_SLOTS) == SLOT_LIBRARY;
}

static void not_library(bind_ctx *b, int n)
{
    if (library_slot() && n == BIND_FLASH_SLOTS)
        bas_error(b->vm, "Library is using Slot %d ", BIND_FLASH_SLOTS);
}

static void prompt_only(bind_ctx *b)
{
    if (!bas_at_prompt(b->vm))
        bas_error(b->vm, "Invalid in a program");
}

static void raise_if(bind_ctx *b, const char *msg)
{
    if (msg)
        bas_error(b->vm, "%s", msg);
}

/* The program in memory: the prompt's, else the one running. */
static const char *progmem(bind_ctx *b, size_t *len)
{
    bind_flash *fl = flash_of(b);
    if (fl->has_pm)
        return fl->pm.get(fl->pm.ctx, len);
    *len = b->prog_len;
    return b->prog_text ? b->prog_text : "";
}

/* The slot number argument i: lo..3. */
static int slot_arg(bas_args *a, int i, int lo)
{
    return (int)bas_arg_int(a, i, lo, BIND_FLASH_SLOTS);
}

/* The optional third argument O / OVERWRITE of LOAD IMAGE and DISK LOAD. */
static int overwrite_arg(bind_ctx *b, bas_args *a, int n)
{
    if (n != 3)
        return 0;
    size_t l;
    const char *t = bas_arg_text(a, 2, &l);
    if (bas_arg_is_word(a, 2) &&
        ((l == 1 && (t[0] == 'O' || t[0] == 'o')) ||
         (l == 9 && strncasecmp(t, "OVERWRITE", 9) == 0)))
        return 1;
    bas_error(b->vm, "Invalid syntax");
}

/* SAVE / OVERWRITE: the program in memory into slot n. An empty program
 * leaves what the firmware's NEW leaves in program flash (three zero
 * bytes): the slot is in use but holds no program. */
static void save_program(bind_ctx *b, int n)
{
    size_t len;
    const char *text = progmem(b, &len);
    if (len == 0)
        raise_if(b, flash_write(b, n, SLOT_BINARY, "\0\0\0", 3));
    else
        raise_if(b, flash_write(b, n, SLOT_PROGRAM, text, len));
}

/* The program in slot n (0: the program in memory), malloc'd; "Flash slot
 * empty" when the slot holds none. */
static char *slot_program(bind_ctx *b, int n, size_t *len)
{
    if (n == 0) {
        const char *t = progmem(b, len);
        if (*len == 0)
            bas_error(b->vm, "Flash slot empty");
        char *c = malloc(*len + 1);
        if (!c)
            bas_error(b->vm, "Not enough memory");
        memcpy(c, t, *len);
        c[*len] = 0;
        return c;
    }
    int kind;
    char *t = flash_read(n, &kind, len);
    if (!t || kind != SLOT_PROGRAM) {
        free(t);
        bas_error(b->vm, "Flash slot empty");
    }
    return t;
}

/* The first line of a program, as LIST shows it, skipping the loader's
 * '#file marker lines, into out (cap bytes). */
static void first_line(bind_ctx *b, const char *t, size_t len, char *out, size_t cap)
{
    size_t i = 0, j = 0;
    for (;;) {
        j = i;
        while (j < len && t[j] != '\n')
            j++;
        if (!(j - i >= 2 && t[i] == '\'' && t[i + 1] == '#') || j >= len)
            break;
        i = j + 1;
    }
    size_t n = j - i;
    if (n && t[i + n - 1] == '\r')
        n--;
    if (n > (cap - 1) / 2)
        n = (cap - 1) / 2;
    bind_flash *fl = flash_of(b);
    if (fl->has_pm && fl->pm.list_line) {
        fl->pm.list_line(fl->pm.ctx, t + i, n, out);
    } else {
        memcpy(out, t + i, n);
        out[n] = 0;
    }
}

void flash_list_text(bind_ctx *b, char *t, size_t len)
{
    bind_flash *fl = flash_of(b);
    char *out = malloc(2 * len + 2);
    if (!out) {
        free(t);
        bas_error(b->vm, "Not enough memory");
    }
    size_t i = 0;
    while (i < len) {
        size_t j = i;
        while (j < len && t[j] != '\n')
            j++;
        size_t k = j - i;
        if (k && t[i + k - 1] == '\r')
            k--;
        size_t o = k;
        if (fl->has_pm && fl->pm.list_line)
            o = fl->pm.list_line(fl->pm.ctx, t + i, k, out);
        else
            memcpy(out, t + i, k);
        out[o++] = '\n';
        bas_channel_write(b->vm, 0, out, o);
        i = j + 1;
    }
    free(out);
    free(t);
}

/* FLASH LIST n [, ALL]: the program in slot n, as LIST shows it.
 * [compat] without page breaks. */
static void list_slot(bind_ctx *b, int n)
{
    int kind;
    size_t len;
    char *t = flash_read(n, &kind, &len);
    if (!t || kind != SLOT_PROGRAM) {
        free(t);
        return; /* the firmware lists nothing */
    }
    flash_list_text(b, t, len);
}

/* FLASH LIST: what every slot holds. */
static void list_all(bind_ctx *b)
{
    int last = library_slot() ? BIND_FLASH_SLOTS - 1 : BIND_FLASH_SLOTS;
    char line[600], first[520];
    for (int i = 1; i <= last; i++) {
        int kind;
        size_t len;
        char *t = flash_read(i, &kind, &len);
        if (kind == SLOT_EMPTY) {
            snprintf(line, sizeof line, " Slot %d available\n", i);
        } else if (kind == SLOT_PROGRAM && t) {
            first_line(b, t, len, first, sizeof first);
            snprintf(line, sizeof line, " Slot %d in use: \"%s\"\n", i, first);
        } else {
            snprintf(line, sizeof line, " Slot %d in use\n", i);
        }
        free(t);
        say(b, line);
    }
    if (library_slot()) {
        snprintf(line, sizeof line, " Slot %d in use: Library\n", BIND_FLASH_SLOTS);
        say(b, line);
    }
}

/* FLASH LOAD IMAGE n, f$ [, O]: the BMP's pixels as RGB121 into slot n. */
static void load_image(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    int na = bas_arg_count(a);
    if (na != 2 && na != 3)
        bas_error(vm, "Invalid syntax");
    int n = slot_arg(a, 0, 1);
    int over = overwrite_arg(b, a, na);
    not_library(b, n);
    if (flash_kind(n) != SLOT_EMPTY && !over)
        bas_error(vm, "Already programmed");
    size_t nlen, len;
    const char *name = bas_arg_str(a, 1, &nlen);
    uint8_t *d = (uint8_t *)bind_file_read_all(b, name, nlen, ".bmp", &len);
    int w = 0, h = 0;
    const char *msg = gfx_bmp_size(d, len, &w, &h);
    if (msg) {
        free(d);
        bas_error(vm, "%s", msg);
    }
    if (bas_at_prompt(vm)) {
        char shown[FS_NAME_MAX + 8], line[FS_NAME_MAX + 64];
        snprintf(shown, sizeof shown, "%.*s", (int)nlen, name);
        if (!strrchr(shown, '.') ||
            strrchr(shown, '.') < strrchr(shown, '/') || strrchr(shown, '.') < strrchr(shown, '\\'))
            strcat(shown, ".bmp"); /* AppendDefaultExtension */
        snprintf(line, sizeof line, "Saving %s to flash slot %d\n", shown, n);
        say(b, line);
        snprintf(line, sizeof line, "Image is %d by %d RGB121 pixels\n", w, h);
        say(b, line);
    }
    msg = flash_erase(b, n);
    if (msg) {
        free(d);
        bas_error(vm, "%s", msg);
    }
    if ((long long)w * h / 2 > BIND_FLASH_SLOT_BYTES - 4) {
        free(d);
        say(b, "Error: Image too large for flash region\n"); /* the slot stays erased */
        return;
    }
    size_t bytes = 8 + (size_t)h * (size_t)(w / 2);
    uint8_t *img = malloc(bytes);
    if (!img) {
        free(d);
        bas_error(vm, "Not enough memory");
    }
    for (int k = 0; k < 4; k++) {
        img[k] = (uint8_t)((uint32_t)w >> (8 * k));
        img[4 + k] = (uint8_t)((uint32_t)h >> (8 * k));
    }
    gfx_bmp_rgb121(d, len, img + 8, bytes - 8);
    free(d);
    msg = flash_write(b, n, SLOT_BINARY, img, bytes);
    free(img);
    raise_if(b, msg);
}

/* FLASH DISK LOAD n, f$ [, O]: the file's bytes into slot n. */
static void disk_load(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    int na = bas_arg_count(a);
    if (na != 2 && na != 3)
        bas_error(vm, "Invalid syntax");
    int n = slot_arg(a, 0, 1);
    int over = overwrite_arg(b, a, na);
    not_library(b, n);
    if (flash_kind(n) != SLOT_EMPTY && !over)
        bas_error(vm, "Already programmed");
    size_t nlen, len;
    const char *name = bas_arg_str(a, 1, &nlen);
    char *d = bind_file_read_all(b, name, nlen, NULL, &len);
    if (len > BIND_FLASH_SLOT_BYTES) {
        free(d);
        bas_error(vm, "File size %zu cannot exceed %d", len, BIND_FLASH_SLOT_BYTES);
    }
    const char *msg = flash_write(b, n, SLOT_BINARY, d, len);
    free(d);
    raise_if(b, msg);
}

/* FLASH MODBUFF LOAD f$: the file into the MOD buffer, which OPTION
 * MODBUFF sizes. That option needs the device (docs/drives.md), so the
 * buffer is the firmware's default with MODBUFF disabled, 0 KB: a file
 * with any bytes is too large, an empty one changes nothing. */
static void modbuff_load(bind_ctx *b, bas_vm *vm, bas_args *a)
{
    if (bas_arg_count(a) != 1)
        bas_error(vm, "Invalid syntax");
    size_t nlen, len;
    const char *name = bas_arg_str(a, 0, &nlen);
    char *d = bind_file_read_all(b, name, nlen, NULL, &len);
    free(d);
    const size_t modbuff_bytes = 0; /* 1024 * Option.modbuffsize */
    if ((len + 4095) / 4096 * 4096 > modbuff_bytes)
        bas_error(vm, "File too large for modbuffer");
}

/* FLASH RUN n / FLASH CHAIN n: the program in slot n (0: in memory) runs
 * in place of this one, the program in memory unchanged. */
static void run_slot(bind_ctx *b, bas_vm *vm, bas_args *a, int keep)
{
    bas_arg_check(a, 1, 1);
    if (keep && bas_at_prompt(vm))
        bas_error(vm, "Invalid at command prompt");
    int n = slot_arg(a, 0, 0);
    not_library(b, n);
    size_t len;
    char *text = slot_program(b, n, &len);
    char err[128];
    size_t tlen;
    char *prog = bind_files_load_text(b, text, len, &tlen, err, sizeof err);
    free(text);
    if (!prog)
        bas_error(vm, "%s", err);
    free(b->prog_text);
    b->prog_text = prog;
    b->prog_len = tlen;
    flash_of(b)->loaded_from = n; /* MM.INFO(FLASH) */
    if (n)
        bind_set_current(b, NULL, 0, NULL);
    if (!keep) { /* ClearRuntime: files closed, a fresh start */
        b->cmdline[0] = 0;
        bind_files_close_all(b);
        bind_program_start(b);
    }
    bas_replace_program(vm, prog, tlen, keep);
}

static void cmd_flash(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    flash_of(b);
    if (bas_arg_words(a, "ERASE ALL")) {
        prompt_only(b);
        if (!bas_arg_empty(a))
            bas_error(vm, "Invalid syntax");
        int last = library_slot() ? BIND_FLASH_SLOTS - 1 : BIND_FLASH_SLOTS;
        for (int i = 1; i <= last; i++)
            raise_if(b, flash_erase(b, i));
    } else if (bas_arg_word(a, "ERASE")) {
        prompt_only(b);
        bas_arg_check(a, 1, 1);
        int n = slot_arg(a, 0, 1);
        not_library(b, n);
        raise_if(b, flash_erase(b, n));
    } else if (bas_arg_words(a, "LOAD IMAGE")) {
        load_image(b, vm, a);
    } else if (bas_arg_word(a, "OVERWRITE")) {
        prompt_only(b);
        bas_arg_check(a, 1, 1);
        int n = slot_arg(a, 0, 1);
        not_library(b, n);
        save_program(b, n);
    } else if (bas_arg_word(a, "LIST")) {
        int na = bas_arg_count(a);
        if (na == 0) {
            list_all(b);
            return;
        }
        int n = slot_arg(a, 0, 1);
        not_library(b, n);
        if (na == 2) {
            size_t l;
            const char *t = bas_arg_text(a, 1, &l);
            if (!(bas_arg_is_word(a, 1) && l == 3 && strncasecmp(t, "ALL", 3) == 0))
                bas_error(vm, "Invalid syntax");
        } else if (na != 1) {
            bas_error(vm, "Invalid syntax");
        }
        list_slot(b, n);
    } else if (bas_arg_words(a, "MODBUFF LOAD")) {
        modbuff_load(b, vm, a);
    } else if (bas_arg_words(a, "DISK LOAD")) {
        disk_load(b, vm, a);
    } else if (bas_arg_word(a, "SAVE")) {
        prompt_only(b);
        bas_arg_check(a, 1, 1);
        int n = slot_arg(a, 0, 1);
        not_library(b, n);
        if (flash_kind(n) != SLOT_EMPTY)
            bas_error(vm, "Already programmed");
        save_program(b, n);
    } else if (bas_arg_word(a, "LOAD")) {
        prompt_only(b);
        bas_arg_check(a, 1, 1);
        int n = slot_arg(a, 0, 1);
        size_t len;
        char *text = slot_program(b, n, &len);
        bind_flash *fl = b->flash;
        if (library_slot() && n == BIND_FLASH_SLOTS) {
            free(text);
            not_library(b, n);
        }
        if (!fl->has_pm) { /* no prompt: cannot be reached (prompt only) */
            free(text);
            bas_error(vm, "Invalid in a program");
        }
        int bad = fl->pm.set(fl->pm.ctx, vm, text, len); /* copied */
        free(text);
        fl->loaded_from = 0;
        if (bad)
            bas_error(vm, "Not enough memory");
    } else if (bas_arg_word(a, "CHAIN")) {
        run_slot(b, vm, a, 1);
    } else if (bas_arg_word(a, "RUN")) {
        run_slot(b, vm, a, 0);
    } else {
        bas_error(vm, "Invalid syntax");
    }
}

/* The RP2350 VGA build's flash slots: XIP_BASE + FLASH_TARGET_OFFSET
 * (1008K) + FLASH_ERASE_SIZE (4K) + SAVEDVARS_FLASH_SIZE (16K), then
 * MAX_PROG_SIZE a slot */
#define SLOT1_ADDRESS (0x10000000 + 1008 * 1024 + 4096 + 16384)

/* MM.INFO(FLASH ADDRESS n): where slot n is in the device's memory map.
 * PEEK and BLIT MEMORY read the slots there (flash_mem). */
static bas_value info_flash_address(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)ud;
    int n = (int)bas_arg_int(a, 0, 1, BIND_FLASH_SLOTS);
    return bas_int((int64_t)SLOT1_ADDRESS + (int64_t)(n - 1) * BIND_FLASH_SLOT_BYTES);
}

/* MM.INFO(FLASH): the slot the running program came from (FLASH RUN or
 * CHAIN n), 0 after FLASH LOAD or when it came from elsewhere. */
static bas_value info_flash(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    bind_ctx *b = ctx(ud);
    return bas_int(b->flash ? b->flash->loaded_from : 0);
}

/* The flash slots in the address model, read-only: PEEK and BLIT MEMORY
 * of MM.INFO(FLASH ADDRESS n) + offset read what FLASH DISK LOAD put in
 * slot n (0xFF where erased), as on the device. */
static const uint8_t *flash_mem(void *ud, uint32_t addr, size_t *avail)
{
    if (addr < SLOT1_ADDRESS)
        return NULL;
    uint32_t off = addr - SLOT1_ADDRESS;
    int n = (int)(off / BIND_FLASH_SLOT_BYTES) + 1;
    if (n > BIND_FLASH_SLOTS)
        return NULL;
    const uint8_t *slot = bind_flash_slot(ctx(ud), n);
    if (!slot)
        return NULL;
    off %= BIND_FLASH_SLOT_BYTES;
    *avail = BIND_FLASH_SLOT_BYTES - off;
    return slot + off;
}

int bind_flash_register(bind_ctx *b, bas_vm *vm)
{
    bas_set_mem_flash(vm, flash_mem, b);
    return bas_add_command(vm, "FLASH", cmd_flash, b) ||
           bas_add_info(vm, "FLASH ADDRESS", info_flash_address, b) ||
           bas_add_info(vm, "FLASH", info_flash, b);
}
