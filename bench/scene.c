/* The *.scene parser: text in memory -> struct scene, or a message naming
 * the line. Checks every limit itself so that nothing downstream (the
 * engine, the C-data generator, the ARM runner) sees an out-of-range value.
 * Rows of `map` and `image` blocks are validated before anything is
 * allocated for them, so allocation never exceeds the input's size. */
#include "scene.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct span {
    const char *s;
    size_t n;
} span;

typedef struct parser {
    const char *cur, *end; /* unread input */
    int line;              /* 1-based number of the line last read */
    span text;             /* that line, without '\n', trailing '\r'/blanks */
    scene *sc;
    char *err;
    size_t err_len;
    int screen_line, map_line, colour_line;
    int pose_cap;
    scene_pose *poses; /* owned until scene_parse hands it over */
} parser;

static int fail(parser *ps, int line, const char *fmt, ...)
{
    if (ps->err && ps->err_len) {
        int n = snprintf(ps->err, ps->err_len, "line %d: ", line);
        if (n >= 0 && (size_t)n < ps->err_len) {
            va_list ap;
            va_start(ap, fmt);
            vsnprintf(ps->err + n, ps->err_len - (size_t)n, fmt, ap);
            va_end(ap);
        }
    }
    return line;
}

static bool blank(char c) { return c == ' ' || c == '\t'; }

/* Reads the next line into ps->text; false at the end of the input. */
static bool next_line(parser *ps)
{
    if (ps->cur >= ps->end)
        return false;
    const char *s = ps->cur;
    const char *nl = memchr(s, '\n', (size_t)(ps->end - s));
    const char *e = nl ? nl : ps->end;
    ps->cur = nl ? nl + 1 : ps->end;
    while (e > s && (blank(e[-1]) || e[-1] == '\r'))
        e--;
    ps->text.s = s;
    ps->text.n = (size_t)(e - s);
    ps->line++;
    return true;
}

/* Splits off the next blank-separated word of *rest; false when none. */
static bool word(span *rest, span *w)
{
    while (rest->n && blank(*rest->s)) {
        rest->s++;
        rest->n--;
    }
    if (!rest->n)
        return false;
    w->s = rest->s;
    while (rest->n && !blank(*rest->s)) {
        rest->s++;
        rest->n--;
    }
    w->n = (size_t)(rest->s - w->s);
    return true;
}

static bool is(span w, const char *lit)
{
    return w.n == strlen(lit) && memcmp(w.s, lit, w.n) == 0;
}

/* A word, made printable and shortened, for messages. */
static const char *shown(span w, char *buf, size_t len)
{
    size_t n = w.n < len - 1 ? w.n : len - 1;
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)w.s[i];
        buf[i] = (c >= 0x20 && c < 0x7f) ? (char)c : '?';
    }
    buf[n] = '\0';
    return buf;
}

static int map_value(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'A' && c <= 'V')
        return c - 'A' + 10;
    if (c >= 'a' && c <= 'v')
        return c - 'a' + 10;
    return -1;
}

static int hex_value(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    return -1;
}

/* Reads the arguments of a directive: `want` words (or `alt` when it is
 * non-zero and that many are given), as integers where `ints` has a 'i' and
 * as finite numbers where it has a 'f'. Returns the count read, or -1 after
 * reporting the problem. */
static int args(parser *ps, span rest, const char *usage, const char *kinds,
                int want, int alt, long *iv, double *fv)
{
    span w[8];
    int n = 0;
    span extra;
    while (n < 8 && word(&rest, &w[n]))
        n++;
    if (word(&rest, &extra) || (n != want && (alt == 0 || n != alt))) {
        fail(ps, ps->line, "expected %s", usage);
        return -1;
    }
    for (int i = 0; i < n; i++) {
        char buf[64], show[24];
        if (w[i].n >= sizeof buf) {
            fail(ps, ps->line, "number '%s...' is too long",
                 shown(w[i], show, sizeof show));
            return -1;
        }
        memcpy(buf, w[i].s, w[i].n);
        buf[w[i].n] = '\0';
        char *stop;
        errno = 0;
        if (kinds[i] == 'i') {
            long v = strtol(buf, &stop, 10);
            /* the whole word: a NUL inside it ("2\0004") ends buf early */
            if (stop == buf || stop != buf + w[i].n) {
                fail(ps, ps->line, "'%s' is not a whole number (expected %s)",
                     shown(w[i], show, sizeof show), usage);
                return -1;
            }
            if (errno == ERANGE || v < -1000000000L || v > 1000000000L) {
                fail(ps, ps->line, "%s is out of range",
                     shown(w[i], show, sizeof show));
                return -1;
            }
            iv[i] = v;
        } else {
            double v = strtod(buf, &stop);
            if (stop == buf || stop != buf + w[i].n) {
                fail(ps, ps->line, "'%s' is not a number (expected %s)",
                     shown(w[i], show, sizeof show), usage);
                return -1;
            }
            if (!isfinite(v) || errno == ERANGE) {
                fail(ps, ps->line, "'%s' is not a finite number",
                     shown(w[i], show, sizeof show));
                return -1;
            }
            fv[i] = v;
        }
    }
    return n;
}

static bool in_range(parser *ps, const char *what, long v, long lo, long hi)
{
    if (v >= lo && v <= hi)
        return true;
    fail(ps, ps->line, "%s %ld is outside %ld..%ld", what, v, lo, hi);
    return false;
}

static int once(parser *ps, int *seen, const char *name)
{
    if (*seen)
        return fail(ps, ps->line, "second '%s' (the first is on line %d)",
                    name, *seen);
    *seen = ps->line;
    return 0;
}

/* screen W H */
static int do_screen(parser *ps, span rest)
{
    long v[2];
    if (args(ps, rest, "screen W H", "ii", 2, 0, v, NULL) < 0)
        return ps->line;
    if (!in_range(ps, "screen width", v[0], 1, RAY_SCREEN_MAX) ||
        !in_range(ps, "screen height", v[1], 1, RAY_SCREEN_MAX))
        return ps->line;
    if (once(ps, &ps->screen_line, "screen"))
        return ps->line;
    ps->sc->screen_w = (int)v[0];
    ps->sc->screen_h = (int)v[1];
    return 0;
}

/* Checks the `rows` lines after a block header, each exactly `cols`
 * characters accepted by `value`, without consuming them. */
static int check_rows(parser *ps, const char *block, long rows, long cols,
                      int (*value)(char), const char *digits)
{
    parser probe = *ps;
    for (long r = 0; r < rows; r++) {
        if (!next_line(&probe))
            return fail(ps, probe.line + 1,
                        "the file ends after %ld of the %ld rows of the %s "
                        "on line %d",
                        r, rows, block, ps->line);
        for (size_t c = 0; c < probe.text.n && c < (size_t)cols; c++) {
            if (value(probe.text.s[c]) < 0) {
                unsigned char ch = (unsigned char)probe.text.s[c];
                return fail(ps, probe.line,
                            "row %ld of the %s: '%c' at column %zu is not %s",
                            r, block, (ch >= 0x20 && ch < 0x7f) ? ch : '?',
                            c + 1, digits);
            }
        }
        if (probe.text.n != (size_t)cols)
            return fail(ps, probe.line,
                        "row %ld of the %s has %zu characters, need %ld", r,
                        block, probe.text.n, cols);
    }
    return 0;
}

/* map W H, then H rows of W wall characters */
static int do_map(parser *ps, span rest)
{
    long v[2];
    if (args(ps, rest, "map W H", "ii", 2, 0, v, NULL) < 0)
        return ps->line;
    if (!in_range(ps, "map width", v[0], 1, RAY_MAP_MAX) ||
        !in_range(ps, "map height", v[1], 1, RAY_MAP_MAX))
        return ps->line;
    if (once(ps, &ps->map_line, "map"))
        return ps->line;
    int bad = check_rows(ps, "map", v[1], v[0], map_value,
                         "a wall type (0-9, A-V)");
    if (bad)
        return bad;
    char *cells = malloc((size_t)(v[0] * v[1]));
    if (!cells)
        return fail(ps, ps->line, "out of memory for the map");
    for (long r = 0; r < v[1]; r++) {
        next_line(ps);
        memcpy(cells + r * v[0], ps->text.s, (size_t)v[0]);
    }
    ps->sc->map = cells;
    ps->sc->map_w = (int)v[0];
    ps->sc->map_h = (int)v[1];
    return 0;
}

/* colour ff cf [fb cb fp cp] */
static int do_colour(parser *ps, span rest)
{
    long v[6];
    int n = args(ps, rest, "colour FLOOR CEILING [FB CB FP CP]", "iiiiii", 2,
                 6, v, NULL);
    if (n < 0)
        return ps->line;
    static const char *const names[6] = {
        "floor colour", "ceiling colour", "floor background",
        "ceiling background", "floor pattern", "ceiling pattern"};
    for (int i = 0; i < n; i++) {
        long hi = i < 4 ? RAY_COLOURS - 1 : RAY_PATTERNS - 1;
        if (!in_range(ps, names[i], v[i], 0, hi))
            return ps->line;
    }
    if (once(ps, &ps->colour_line, "colour"))
        return ps->line;
    ps->sc->colour_count = n;
    for (int i = 0; i < n; i++)
        ps->sc->colour[i] = (int)v[i];
    return 0;
}

/* door X Y OFFSET */
static int do_door(parser *ps, span rest)
{
    long v[3];
    double f[3];
    if (args(ps, rest, "door X Y OFFSET", "iif", 3, 0, v, f) < 0)
        return ps->line;
    if (!in_range(ps, "door x", v[0], 0, RAY_MAP_MAX - 1) ||
        !in_range(ps, "door y", v[1], 0, RAY_MAP_MAX - 1))
        return ps->line;
    if (f[2] < 0.0 || f[2] > 1.0)
        return fail(ps, ps->line, "door offset %g is outside 0..1", f[2]);
    scene *sc = ps->sc;
    for (int i = 0; i < sc->door_count; i++)
        if (sc->doors[i].x == v[0] && sc->doors[i].y == v[1])
            return fail(ps, ps->line, "door %ld,%ld is already set on line %d",
                        v[0], v[1], sc->doors[i].line);
    if (sc->door_count == RAY_MAX_DOORS)
        return fail(ps, ps->line, "more than %d doors", RAY_MAX_DOORS);
    scene_door *d = &sc->doors[sc->door_count++];
    d->x = (int)v[0];
    d->y = (int)v[1];
    d->offset = f[2];
    d->line = ps->line;
    return 0;
}

/* image N W H, then H rows of W hex digits */
static int do_image(parser *ps, span rest)
{
    long v[3];
    if (args(ps, rest, "image N W H", "iii", 3, 0, v, NULL) < 0)
        return ps->line;
    if (!in_range(ps, "image number", v[0], 1, RAY_MAX_BUFFERS) ||
        !in_range(ps, "image width", v[1], 1, RAY_SCREEN_MAX) ||
        !in_range(ps, "image height", v[2], 1, RAY_SCREEN_MAX))
        return ps->line;
    scene_image *img = &ps->sc->images[v[0]];
    if (img->w)
        return fail(ps, ps->line, "image %ld is already defined on line %d",
                    v[0], img->line);
    char block[32];
    snprintf(block, sizeof block, "image %ld", v[0]);
    int bad = check_rows(ps, block, v[2], v[1], hex_value,
                         "a hex digit (0-9, A-F)");
    if (bad)
        return bad;
    size_t count = (size_t)v[1] * (size_t)v[2];
    uint8_t *px = calloc((count + 1) / 2, 1);
    if (!px)
        return fail(ps, ps->line, "out of memory for image %ld", v[0]);
    img->line = ps->line;
    size_t i = 0;
    for (long r = 0; r < v[2]; r++) {
        next_line(ps);
        for (long c = 0; c < v[1]; c++, i++)
            px[i / 2] |= (uint8_t)(hex_value(ps->text.s[c]) << (i % 2 * 4));
    }
    img->w = (int)v[1];
    img->h = (int)v[2];
    img->pixels = px;
    return 0;
}

/* sprite ID N X Y */
static int do_sprite(parser *ps, span rest)
{
    long v[4];
    double f[4];
    if (args(ps, rest, "sprite ID N X Y", "iiff", 4, 0, v, f) < 0)
        return ps->line;
    if (!in_range(ps, "sprite id", v[0], 0, RAY_MAX_SPRITES - 1) ||
        !in_range(ps, "sprite image", v[1], 1, RAY_MAX_BUFFERS))
        return ps->line;
    scene *sc = ps->sc;
    for (int i = 0; i < sc->sprite_count; i++)
        if (sc->sprites[i].id == v[0])
            return fail(ps, ps->line, "sprite %ld is already placed on line %d",
                        v[0], sc->sprites[i].line);
    scene_sprite *s = &sc->sprites[sc->sprite_count++];
    s->id = (int)v[0];
    s->buffer = (int)v[1];
    s->x = f[2];
    s->y = f[3];
    s->line = ps->line;
    return 0;
}

/* pose X Y ANGLE FOV */
static int do_pose(parser *ps, span rest)
{
    double f[4];
    if (args(ps, rest, "pose X Y ANGLE FOV", "ffff", 4, 0, NULL, f) < 0)
        return ps->line;
    if (f[3] < RAY_FOV_MIN || f[3] > RAY_FOV_MAX)
        return fail(ps, ps->line, "field of view %g is outside %g..%g", f[3],
                    (double)RAY_FOV_MIN, (double)RAY_FOV_MAX);
    scene *sc = ps->sc;
    if (sc->pose_count == SCENE_MAX_POSES)
        return fail(ps, ps->line, "more than %d poses", SCENE_MAX_POSES);
    if (sc->pose_count == ps->pose_cap) {
        int cap = ps->pose_cap ? ps->pose_cap * 2 : 16;
        scene_pose *grown = realloc(ps->poses, (size_t)cap * sizeof *grown);
        if (!grown)
            return fail(ps, ps->line, "out of memory for the poses");
        ps->poses = grown;
        ps->pose_cap = cap;
    }
    scene_pose *p = &ps->poses[sc->pose_count++];
    p->x = f[0];
    p->y = f[1];
    p->angle_deg = f[2];
    p->fov_deg = f[3];
    return 0;
}

/* What can only be checked once the whole file is read. */
static int cross_check(parser *ps)
{
    scene *sc = ps->sc;
    int after = ps->line + 1;
    if (!ps->screen_line)
        return fail(ps, after, "the file has no 'screen W H' line");
    if (!ps->map_line)
        return fail(ps, after, "the file has no 'map W H' block");
    if (sc->pose_count == 0)
        return fail(ps, after, "the file has no 'pose' line");
    for (int n = 1; n <= RAY_MAX_BUFFERS; n++) {
        const scene_image *img = &sc->images[n];
        if (img->w > sc->screen_w || img->h > sc->screen_h)
            return fail(ps, img->line,
                        "image %d (%dx%d) is larger than the screen (%dx%d)",
                        n, img->w, img->h, sc->screen_w, sc->screen_h);
    }
    for (int i = 0; i < sc->door_count; i++) {
        const scene_door *d = &sc->doors[i];
        if (d->x >= sc->map_w || d->y >= sc->map_h)
            return fail(ps, d->line, "door %d,%d is outside the %dx%d map",
                        d->x, d->y, sc->map_w, sc->map_h);
        int type = map_value(sc->map[d->y * sc->map_w + d->x]);
        /* RAY MAP's defaults give the door flag to types 16-31 only. */
        if (type < 16)
            return fail(ps, d->line,
                        "door %d,%d: wall type %d there is not a door "
                        "(types 16-31 are)",
                        d->x, d->y, type);
    }
    for (int i = 0; i < sc->sprite_count; i++) {
        const scene_sprite *s = &sc->sprites[i];
        if (!sc->images[s->buffer].w)
            return fail(ps, s->line, "sprite %d uses image %d, which is not "
                                     "defined",
                        s->id, s->buffer);
    }
    return 0;
}

static int directive(parser *ps)
{
    span rest = ps->text, key;
    if (!word(&rest, &key) || key.s[0] == '#')
        return 0;
    if (is(key, "screen"))
        return do_screen(ps, rest);
    if (is(key, "map"))
        return do_map(ps, rest);
    if (is(key, "colour") || is(key, "color"))
        return do_colour(ps, rest);
    if (is(key, "door"))
        return do_door(ps, rest);
    if (is(key, "image"))
        return do_image(ps, rest);
    if (is(key, "sprite"))
        return do_sprite(ps, rest);
    if (is(key, "pose"))
        return do_pose(ps, rest);
    char show[24];
    return fail(ps, ps->line, "unknown directive '%s'",
                shown(key, show, sizeof show));
}

int scene_parse(const char *text, size_t len, scene *out, char *err,
                size_t err_len)
{
    memset(out, 0, sizeof *out);
    if (err && err_len)
        err[0] = '\0';
    parser ps = {.cur = text, .end = text + len, .sc = out, .err = err,
                 .err_len = err_len};
    int bad = 0;
    while (!bad && next_line(&ps))
        bad = directive(&ps);
    out->poses = ps.poses;
    if (!bad)
        bad = cross_check(&ps);
    if (bad)
        scene_free(out);
    return bad;
}

void scene_free(scene *sc)
{
    /* Only scene_parse's scenes reach here, so the const is ours to drop. */
    free((void *)sc->map);
    for (int n = 0; n <= RAY_MAX_BUFFERS; n++)
        free((void *)sc->images[n].pixels);
    free((void *)sc->poses);
    memset(sc, 0, sizeof *sc);
}
