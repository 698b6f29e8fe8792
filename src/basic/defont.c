/* defont.c - DEFINEFONT #n ... END DEFINEFONT blocks, read by the loader
 * as the firmware reads them when a program is saved: the block's lines
 * are data, never run; the hex words become the font's bytes (each
 * 8-digit word little-endian, as the RP2350 stores it), handed to the
 * embedder's font hook after the load. Errors are the firmware's, in the
 * pre-run form. */
#include "bas_int.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* s[*i..n) starts with word (any case) ending there or at a blank, '#'
 * or a comment; moves *i past it */
static int word_at(const char *s, int n, int *i, const char *word)
{
    int w = (int)strlen(word);
    if (*i + w > n)
        return 0;
    for (int k = 0; k < w; k++)
        if (toupper((unsigned char)s[*i + k]) != word[k])
            return 0;
    int j = *i + w;
    if (j < n && s[j] != ' ' && s[j] != '#' && s[j] != '\'')
        return 0;
    *i = j;
    return 1;
}

static void skip_blanks(const char *s, int n, int *i)
{
    while (*i < n && s[*i] == ' ')
        (*i)++;
}

int bas_font_start(bas_vm *vm, int li, const char *s, int n, bas_font_block *fb)
{
    int i = 0;
    skip_blanks(s, n, &i);
    if (!word_at(s, n, &i, "DEFINEFONT"))
        return 0;
    skip_blanks(s, n, &i);
    if (i < n && s[i] == '#')
        i++;
    skip_blanks(s, n, &i);
    /* the firmware's getint(p, 1, FONT_TABLE_SIZE); the rest of the line
     * is skipped */
    if (i >= n || !isdigit((unsigned char)s[i]))
        return bas_prerun_error(vm, li, "Invalid syntax"), -1;
    long v = 0;
    while (i < n && isdigit((unsigned char)s[i])) {
        if (v < 1000000000)
            v = v * 10 + (s[i] - '0');
        i++;
    }
    if (v < 1 || v > BAS_FONT_SLOTS) {
        char msg[64];
        snprintf(msg, sizeof msg, "%ld is invalid (valid is 1 to %d)", v, BAS_FONT_SLOTS);
        return bas_prerun_error(vm, li, msg), -1;
    }
    /* font 6 borrows glyphs from font 1; 7 is the MODE 2 start font */
    if (v == 1 || v == 6 || v == 7)
        return bas_prerun_error(vm, li, "Cannot redefine fonts 1, 6 or 7"), -1;
    fb->active = 1;
    fb->slot = (int)v;
    fb->len = 0;
    fb->line = li;
    return 1;
}

static int hexval(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    c = (char)toupper((unsigned char)c);
    return c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
}

static int put_word(bas_vm *vm, bas_font_block *fb, uint32_t w)
{
    if (fb->len + 4 > fb->cap) {
        size_t c = fb->cap ? fb->cap * 2 : 256;
        if (c > BAS_FONT_MAX_BYTES)
            return -1;
        uint8_t *d = realloc(fb->data, c);
        if (!d)
            return -1;
        fb->data = d;
        fb->cap = c;
    }
    (void)vm;
    for (int k = 0; k < 4; k++)
        fb->data[fb->len++] = (uint8_t)(w >> (8 * k));
    return 0;
}

/* the block's end: the slot takes the words (a later block of the same
 * number replaces an earlier one, as the firmware's font table does) */
static int finish(bas_vm *vm, bas_font_block *fb)
{
    int n = fb->slot;
    free(vm->fonts[n]);
    vm->fonts[n] = fb->data;
    vm->font_len[n] = fb->len;
    fb->data = NULL;
    fb->len = fb->cap = 0;
    fb->active = 0;
    return 0;
}

int bas_font_data(bas_vm *vm, int li, const char *s, int n, bas_font_block *fb)
{
    int i = 0;
    skip_blanks(s, n, &i);
    int e = i;
    if (word_at(s, n, &e, "END")) {
        skip_blanks(s, n, &e);
        if (word_at(s, n, &e, "DEFINEFONT"))
            return finish(vm, fb);
    }
    while (i < n && s[i] != '\'') {
        uint32_t w = 0;
        for (int k = 0; k < 8; k++) {
            int h = i < n ? hexval(s[i]) : -1;
            if (h < 0)
                return bas_prerun_error(vm, li, "Invalid hex word"), -1;
            w = w << 4 | (uint32_t)h;
            i++;
        }
        if (fb->len == 0 && ((w >> 16) & 0xff) < 0x20)
            return bas_prerun_error(vm, li, "Can't define non-printing characters"), -1;
        if (put_word(vm, fb, w))
            return bas_prerun_error(vm, li, "Not enough memory"), -1;
        skip_blanks(s, n, &i);
    }
    return 0;
}

int bas_font_end_of_program(bas_vm *vm, bas_font_block *fb)
{
    int li = vm->nlines - 1;
    free(fb->data);
    fb->data = NULL;
    fb->len = fb->cap = 0;
    if (!fb->active)
        return 0;
    fb->active = 0;
    return bas_prerun_error(vm, li < 0 ? 0 : li, "Missing END declaration"), -1;
}

void bas_fonts_clear(bas_vm *vm)
{
    if (vm->font_hook)
        vm->font_hook(vm->font_ctx, 0, NULL, 0);
    for (int n = 0; n <= BAS_FONT_SLOTS; n++) {
        free(vm->fonts[n]);
        vm->fonts[n] = NULL;
        vm->font_len[n] = 0;
    }
}

void bas_fonts_publish(bas_vm *vm)
{
    if (!vm->font_hook)
        return;
    for (int n = 1; n <= BAS_FONT_SLOTS; n++)
        if (vm->fonts[n])
            vm->font_hook(vm->font_ctx, n, vm->fonts[n], vm->font_len[n]);
}

void bas_set_font_hook(bas_vm *vm, bas_font_fn fn, void *ctx)
{
    vm->font_hook = fn;
    vm->font_ctx = ctx;
    if (fn && vm->loaded)
        bas_fonts_publish(vm);
}
