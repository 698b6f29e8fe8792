/* Parser of the headless key script (see keyscript.h). */
#include "keyscript.h"

#include <ctype.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

typedef struct key_name {
    const char *name;
    int code;
} key_name;

/* Codes of spec 11.1. */
static const key_name names[] = {
    {"ESC", 27},      {"ENTER", 13},   {"SPACE", 32},  {"TAB", 9},
    {"BACKSPACE", 8}, {"UP", 128},     {"DOWN", 129},  {"LEFT", 130},
    {"RIGHT", 131},   {"INSERT", 132}, {"HOME", 134},  {"END", 135},
    {"PGUP", 136},    {"PGDN", 137},   {"DELETE", 127}, {"F1", 145},
    {"F2", 146},      {"F3", 147},     {"F4", 148},    {"F5", 149},
    {"F6", 150},      {"F7", 151},     {"F8", 152},    {"F9", 153},
    {"F10", 154},     {"F11", 155},    {"F12", 156},
};

/* Gamepad buttons: the bit of the firmware's bitmap each name sets. */
static const key_name pad_buttons[] = {
    {"R1", 0},  {"RB", 0},       {"START", 1},   {"HOME", 2},   {"SELECT", 3},
    {"BACK", 3}, {"L1", 4},      {"LB", 4},      {"DOWN", 5},   {"RIGHT", 6},
    {"UP", 7},  {"LEFT", 8},     {"R2", 9},      {"RT", 9},     {"Y", 10},
    {"TRIANGLE", 10}, {"B", 11}, {"CIRCLE", 11}, {"X", 12},     {"SQUARE", 12},
    {"A", 13},  {"CROSS", 13},   {"L2", 14},     {"LT", 14},    {"TOUCH", 15},
};
static const char *const pad_axes[] = {"LX", "LY", "RX", "RY", "L", "R"};

static void bad(char *err, size_t err_len, const char *item, size_t len,
                const char *why)
{
    if (err && err_len)
        snprintf(err, err_len, "bad key script item '%.*s': %s",
                 (int)(len > 60 ? 60 : len), item, why);
}

/* A decimal number of s[0..len) into *v (at most max); false otherwise. */
static bool number(const char *s, size_t len, long max, long *v)
{
    if (len == 0)
        return false;
    long x = 0;
    for (size_t i = 0; i < len; i++) {
        if (!isdigit((unsigned char)s[i]))
            return false;
        x = x * 10 + (s[i] - '0');
        if (x > max)
            return false;
    }
    *v = x;
    return true;
}

static int compare(const void *a, const void *b)
{
    const plat_key_event *x = a, *y = b;
    if (x->tick != y->tick)
        return x->tick < y->tick ? -1 : 1;
    /* equal ticks keep script order: the hold field carries no order, so
     * the index is stashed in code's high bits during the sort */
    int i = x->code >> 16, j = y->code >> 16;
    return i < j ? -1 : i > j;
}

/* The bytes of a text item's "..." (escapes \n and \r for Enter, \t, \e for
 * ESC, \b for backspace, \\ and \"); -1 if malformed. */
static int text_codes(const char *k, size_t klen, int *codes, size_t *n)
{
    *n = 0;
    if (klen < 2 || k[0] != '"' || k[klen - 1] != '"')
        return -1;
    for (size_t i = 1; i + 1 < klen; i++) {
        int c = (unsigned char)k[i];
        if (c == '\\') {
            if (i + 2 >= klen)
                return -1;
            switch (k[++i]) {
            case 'n': case 'r': c = 13; break;
            case 't': c = 9; break;
            case 'e': c = 27; break;
            case 'b': c = 8; break;
            case '\\': c = '\\'; break;
            case '"': c = '"'; break;
            default: return -1;
            }
        } else if (c == '"' || c < 32 || c > 126) {
            return -1;
        }
        codes[(*n)++] = c;
    }
    return 0;
}

static bool word_is(const char *k, size_t n, const char *w)
{
    return strlen(w) == n && strncasecmp(k, w, n) == 0;
}

/* `PADn.` already seen at k - 5: the rest of a gamepad item. */
static int pad_item(const char *s, size_t len, const char *k, size_t klen,
                    plat_key_event *ev, char *err, size_t err_len)
{
    const char *eq = memchr(k, '=', klen);
    if (eq) {
        size_t n = (size_t)(eq - k);
        long v;
        for (int i = 0; i < 6; i++)
            if (word_is(k, n, pad_axes[i])) {
                if (!number(eq + 1, klen - n - 1, 255, &v))
                    return bad(err, err_len, s, len, "an axis value is 0..255"), -1;
                ev->pad_kind = PLAT_PAD_AXIS;
                ev->pad_what = i;
                ev->pad_value = (int)v;
                ev->hold = 0;
                return 0;
            }
        return bad(err, err_len, s, len, "unknown gamepad axis (LX LY RX RY L R)"), -1;
    }
    if (word_is(k, klen, "ON") || word_is(k, klen, "OFF")) {
        ev->pad_kind = word_is(k, klen, "ON") ? PLAT_PAD_ON : PLAT_PAD_OFF;
        ev->hold = 0;
        return 0;
    }
    const char *star = memchr(k, '*', klen);
    size_t n = star ? (size_t)(star - k) : klen;
    ev->hold = 1;
    if (star && (!number(star + 1, klen - n - 1, 1000000L, &ev->hold) || ev->hold < 1))
        return bad(err, err_len, s, len, "*N must be a number of ticks, at least 1"), -1;
    for (size_t i = 0; i < sizeof pad_buttons / sizeof pad_buttons[0]; i++)
        if (word_is(k, n, pad_buttons[i].name)) {
            ev->pad_kind = PLAT_PAD_BUTTON;
            ev->pad_what = pad_buttons[i].code;
            return 0;
        }
    return bad(err, err_len, s, len, "unknown gamepad button"), -1;
}

/* `MOUSE.` already seen: the rest of a mouse item. */
static int mouse_item(const char *s, size_t len, const char *k, size_t klen,
                      plat_key_event *ev, char *err, size_t err_len)
{
    static const char *const axes[] = {"X", "Y", "W"};
    static const char *const buttons[] = {"L", "R", "M"};
    const char *eq = memchr(k, '=', klen);
    if (eq) {
        size_t n = (size_t)(eq - k);
        const char *v = eq + 1;
        size_t vl = klen - n - 1;
        bool neg = vl > 0 && *v == '-';
        if (vl > 0 && (*v == '-' || *v == '+'))
            v++, vl--;
        long val;
        for (int i = 0; i < 3; i++)
            if (word_is(k, n, axes[i])) {
                long max = i == 2 ? 1000 : 4095;
                if (!number(v, vl, max, &val) || (neg && i < 2))
                    return bad(err, err_len, s, len,
                               i == 2 ? "a wheel turn is -1000..1000"
                                      : "a mouse position is 0..4095"), -1;
                ev->pad_kind = PLAT_PAD_AXIS;
                ev->pad_what = i;
                ev->pad_value = (int)(neg ? -val : val);
                ev->hold = 0;
                return 0;
            }
        return bad(err, err_len, s, len, "unknown mouse axis (X Y W)"), -1;
    }
    const char *star = memchr(k, '*', klen);
    size_t n = star ? (size_t)(star - k) : klen;
    ev->hold = 1;
    if (star && (!number(star + 1, klen - n - 1, 1000000L, &ev->hold) || ev->hold < 1))
        return bad(err, err_len, s, len, "*N must be a number of ticks, at least 1"), -1;
    for (int i = 0; i < 3; i++)
        if (word_is(k, n, buttons[i])) {
            ev->pad_kind = PLAT_PAD_BUTTON;
            ev->pad_what = i;
            return 0;
        }
    return bad(err, err_len, s, len, "unknown mouse button (L R M)"), -1;
}

static int item(const char *s, size_t len, plat_key_event *ev, char *err,
                size_t err_len)
{
    ev->pad = ev->pad_kind = ev->pad_what = ev->pad_value = 0;
    const char *colon = memchr(s, ':', len);
    if (!colon)
        return bad(err, err_len, s, len, "expected T:KEY"), -1;
    size_t tlen = (size_t)(colon - s);
    if (!number(s, tlen, 100000000L, &ev->tick))
        return bad(err, err_len, s, len, "T must be a number of ticks"), -1;
    const char *k = colon + 1;
    size_t klen = len - tlen - 1;
    if (klen == 0)
        return bad(err, err_len, s, len, "missing key"), -1;
    if (klen >= 5 && strncasecmp(k, "PAD", 3) == 0 && k[4] == '.') {
        if (k[3] < '1' || k[3] > '4')
            return bad(err, err_len, s, len, "gamepad channels are PAD1..PAD4"), -1;
        ev->pad = k[3] - '0';
        ev->code = 0;
        return pad_item(s, len, k + 5, klen - 5, ev, err, err_len);
    }
    if (klen >= 6 && strncasecmp(k, "MOUSE.", 6) == 0) {
        ev->pad = PLAT_EV_MOUSE;
        ev->code = 0;
        return mouse_item(s, len, k + 6, klen - 6, ev, err, err_len);
    }
    /* The key is one character (which may itself be '*') or a name; an
     * optional *N follows. */
    size_t key_len;
    const char *star = klen > 1 ? memchr(k + 1, '*', klen - 1) : NULL;
    key_len = star ? (size_t)(star - k) : klen;
    ev->hold = 1;
    if (star && !number(star + 1, klen - key_len - 1, 1000000L, &ev->hold))
        return bad(err, err_len, s, len, "*N must be a number of ticks"), -1;
    if (star && ev->hold < 1)
        return bad(err, err_len, s, len, "*N must be at least 1"), -1;
    if (key_len == 1) {
        unsigned char c = (unsigned char)k[0];
        if (c < 33 || c > 126)
            return bad(err, err_len, s, len, "unknown key"), -1;
        ev->code = c;
        return 0;
    }
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strlen(names[i].name) == key_len &&
            strncasecmp(names[i].name, k, key_len) == 0) {
            ev->code = names[i].code;
            return 0;
        }
    if (key_len == 6 && strncasecmp(k, "CTRL-", 5) == 0 && isalpha((unsigned char)k[5])) {
        ev->code = toupper((unsigned char)k[5]) - 'A' + 1; /* CTRL-C is 3 */
        return 0;
    }
    return bad(err, err_len, s, len, "unknown key"), -1;
}

/* Appends one event; its script index rides in code's high bits for the
 * stable sort. */
static int add_event(plat_key_script *out, size_t *cap, const plat_key_event *src,
                     char *err, size_t err_len)
{
    long tick = src->tick, hold = src->hold;
    int code = src->code;
    if (out->count >= 32768) {
        if (err && err_len)
            snprintf(err, err_len, "key script: more than 32768 items");
        return -1;
    }
    if (out->count == *cap) {
        size_t ncap = *cap ? *cap * 2 : 16;
        plat_key_event *ne = realloc(out->events, ncap * sizeof *ne);
        if (!ne) {
            if (err && err_len)
                snprintf(err, err_len, "key script: out of memory");
            return -1;
        }
        out->events = ne;
        *cap = ncap;
    }
    plat_key_event *ev = &out->events[out->count];
    ev->tick = tick;
    ev->code = code | (int)out->count << 16;
    ev->hold = hold;
    ev->pad = src->pad;
    ev->pad_what = src->pad_what;
    ev->pad_kind = src->pad_kind;
    ev->pad_value = src->pad_value;
    out->count++;
    return 0;
}

int plat_key_script_parse(const char *text, plat_key_script *out, char *err,
                          size_t err_len)
{
    out->events = NULL;
    out->count = 0;
    size_t cap = 0;
    const char *p = text ? text : "";
    for (;;) {
        while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')
            p++;
        if (!*p)
            break;
        const char *start = p;
        bool quoted = false;
        while (*p && (quoted || (*p != ' ' && *p != '\t' && *p != '\n' && *p != '\r'))) {
            if (*p == '\\' && quoted && p[1]) {
                p += 2;
                continue;
            }
            if (*p == '"')
                quoted = !quoted;
            p++;
        }
        size_t ilen = (size_t)(p - start);
        const char *colon = memchr(start, ':', ilen);
        if (colon && colon + 2 < p && colon[1] == '"') {
            /* (a lone '"' after the colon is the quote key itself) */
            /* a text item: one queued key per character, none held */
            int codes[512];
            size_t nc;
            long tick;
            size_t tl = (size_t)(colon - start);
            if (!number(start, tl, 100000000L, &tick)) {
                bad(err, err_len, start, ilen, "T must be a number of ticks");
                plat_key_script_free(out);
                return -1;
            }
            if ((size_t)(p - colon - 1) > 512 + 2 ||
                text_codes(colon + 1, (size_t)(p - colon - 1), codes, &nc) != 0 ||
                nc > 512) {
                bad(err, err_len, start, ilen,
                    "text must be \"...\" of at most 512 printable characters or escapes");
                plat_key_script_free(out);
                return -1;
            }
            for (size_t i = 0; i < nc; i++) {
                plat_key_event te = {tick, codes[i], 0, 0, 0, 0, 0};
                if (add_event(out, &cap, &te, err, err_len) != 0) {
                    plat_key_script_free(out);
                    return -1;
                }
            }
            continue;
        }
        plat_key_event ev;
        if (item(start, ilen, &ev, err, err_len) != 0 ||
            add_event(out, &cap, &ev, err, err_len) != 0) {
            plat_key_script_free(out);
            return -1;
        }
    }
    if (out->count)
        qsort(out->events, out->count, sizeof *out->events, compare);
    for (size_t i = 0; i < out->count; i++)
        out->events[i].code &= 0xFFFF;
    return 0;
}

void plat_key_script_free(plat_key_script *s)
{
    free(s->events);
    s->events = NULL;
    s->count = 0;
}
