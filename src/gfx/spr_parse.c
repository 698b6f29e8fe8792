/* The .spr sprite file parser (spec 10.2), from a memory buffer so it can
 * be fuzzed. Validates the whole file before any buffer changes. */
#include "internal.h"
#include "sprite_internal.h"

#include <string.h>

typedef struct line_reader {
    const char *p, *end;
    int number; /* 1-based number of the line last returned */
} line_reader;

/* The next line without its CR/LF; comment lines (first character ') are
 * skipped. Returns false at the end of the text. */
static bool next_line(line_reader *r, const char **s, size_t *len)
{
    while (r->p < r->end) {
        const char *start = r->p;
        const char *nl = memchr(start, '\n', (size_t)(r->end - start));
        const char *stop = nl ? nl : r->end;
        r->p = nl ? nl + 1 : r->end;
        r->number++;
        size_t n = (size_t)(stop - start);
        if (n && start[n - 1] == '\r')
            n--;
        if (n && start[0] == '\'')
            continue;
        *s = start;
        *len = n;
        return true;
    }
    return false;
}

static bool blank_line(const char *s, size_t len)
{
    for (size_t i = 0; i < len; i++)
        if (s[i] != ' ' && s[i] != '\t')
            return false;
    return true;
}

#define NUMBER_CAP 1000000000000LL /* larger values saturate here */

/* Header `w, count [, h]`: 2 or 3 decimal numbers separated by any mix of
 * commas and blanks ([compat] the firmware's splitter fails on ", "). */
static bool parse_header(const char *s, size_t len, long long v[3], int *n)
{
    size_t i = 0;
    *n = 0;
    for (;;) {
        while (i < len && (s[i] == ' ' || s[i] == '\t' || s[i] == ','))
            i++;
        if (i == len)
            break;
        if (*n == 3)
            return false;
        if (s[i] == '+')
            i++;
        if (i == len || s[i] < '0' || s[i] > '9')
            return false;
        long long x = 0;
        while (i < len && s[i] >= '0' && s[i] <= '9') {
            x = x * 10 + (s[i] - '0');
            if (x > NUMBER_CAP)
                x = NUMBER_CAP;
            i++;
        }
        if (i < len && s[i] != ' ' && s[i] != '\t' && s[i] != ',')
            return false;
        v[(*n)++] = x;
    }
    return *n == 2 || *n == 3;
}

static uint8_t pixel_index(char c, int mode)
{
    /* mode 0: the Colour Maximite digit order (1 blue, 2 green, 3 cyan,
     * 4 red, ...), each digit's colour then reduced to RGB121. */
    static const uint8_t cmm[16] = {0, 1, 6, 7, 8, 9, 14, 15,
                                    2, 3, 4, 5, 10, 11, 12, 13};
    int d;
    if (c >= '0' && c <= '9')
        d = c - '0';
    else if (c >= 'A' && c <= 'F')
        d = c - 'A' + 10;
    else if (c >= 'a' && c <= 'f')
        d = c - 'a' + 10;
    else
        return 0;
    return mode == 0 ? cmm[d] : (uint8_t)d;
}

static gfx_status fail(gfx_spr_error *err, gfx_status st, int line,
                       long long value, long long lo, long long hi)
{
    if (err) {
        err->line = line;
        err->value = value;
        err->lo = lo;
        err->hi = hi;
    }
    return st;
}

gfx_status gfx_sprite_load_spr(gfx_sprites *sp, const char *text, size_t len,
                               int start, int mode, int max_w, int max_h,
                               gfx_spr_error *err)
{
    if (err)
        memset(err, 0, sizeof *err);
    if (start < 1 || start > GFX_SPRITES || mode < 0 || mode > 1 ||
        max_w < 1 || max_h < 1)
        return GFX_ERR_RANGE;
    /* Sizes are bounded by the engine's largest screen whatever the
     * caller passes, so w * h stays small. */
    if (max_w > RAY_SCREEN_MAX)
        max_w = RAY_SCREEN_MAX;
    if (max_h > RAY_SCREEN_MAX)
        max_h = RAY_SCREEN_MAX;
    line_reader r = {text, text + len, 0};
    const char *s = NULL;
    size_t n = 0;
    bool got;
    while ((got = next_line(&r, &s, &n)) && blank_line(s, n))
        ;
    if (!got)
        return fail(err, GFX_ERR_SPR_SYNTAX, r.number ? r.number : 1, 0, 0, 0);
    long long v[3];
    int fields;
    if (!parse_header(s, n, v, &fields))
        return fail(err, GFX_ERR_SPR_SYNTAX, r.number, 0, 0, 0);
    int header_line = r.number;
    long long w = v[0], count = v[1], h = fields == 3 ? v[2] : v[0];
    if (w < 1 || w > max_w)
        return fail(err, GFX_ERR_SPR_SIZE, header_line, w, 1, max_w);
    if (h < 1 || h > max_h)
        return fail(err, GFX_ERR_SPR_SIZE, header_line, h, 1, max_h);
    if (count < 1)
        return fail(err, GFX_ERR_SPR_SIZE, header_line, count, 1,
                    GFX_SPRITES - start + 1);
    if (start + count - 1 > GFX_SPRITES)
        return fail(err, GFX_ERR_SPRITE_MAX, header_line, count, 1,
                    GFX_SPRITES - start + 1);

    for (long long k = 0; k < count; k++) {
        const gfx_sprite_buf *b = &sp->buf[start + k];
        if (b->copies || b->master) {
            /* [compat] the firmware reloads the shared image in place;
             * here a buffer shared with copies is refused */
            sp->err = b->copies ? "Copies still open" : "Can't read into a copy";
            sp->err_n = 0;
            return GFX_ERR_SPRITE_MSG;
        }
    }
    uint8_t *img[GFX_SPRITES] = {0};
    gfx_status st = GFX_OK;
    for (long long k = 0; k < count && st == GFX_OK; k++) {
        img[k] = gfx_sprite_alloc(sp, (int)w, (int)h);
        if (!img[k]) {
            st = GFX_ERR_NO_MEMORY;
            break;
        }
        for (long long y = 0; y < h; y++) {
            if (!next_line(&r, &s, &n)) {
                st = fail(err, GFX_ERR_SPR_SHORT, r.number + 1, 0, 0, 0);
                break;
            }
            for (long long x = 0; x < w && (size_t)x < n; x++)
                gfx_sprite_set_pixel(img[k], (long)(y * w + x),
                                     pixel_index(s[x], mode));
        }
    }
    if (st != GFX_OK) {
        for (long long k = 0; k < count; k++)
            if (img[k])
                sp->mem.release(sp->mem.ctx, img[k]);
        return st;
    }
    for (long long k = 0; k < count; k++)
        gfx_sprite_replace(sp, start + (int)k, (int)w, (int)h, img[k]);
    return GFX_OK;
}
