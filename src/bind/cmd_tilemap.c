/* cmd_tilemap.c - the TILEMAP command and TILEMAP() function
 * (docs/TILEMAP_User_Manual.md of the firmware): argument counts, ranges
 * and the order of the checks as the firmware's TileMap.c makes them, the
 * map and attribute DATA read from a label, the tile sets from the flash
 * slots (bind_flash.h); the engine is src/gfx/tilemap.c. */
#include "bind_int.h"
#include "bind_flash.h"

#include <stdlib.h>

#include "gfx_tilemap.h"

/* What a program may hold in maps and attribute tables at once: the
 * device's heap (MAX_PROG_SIZE of the RP2350 VGA edition); more is the
 * firmware's "Not enough memory". */
#define TM_HEAP_BYTES (168 * 1024)

static bind_ctx *ctx(void *ud)
{
    return ud;
}

/* An argument count the firmware's getcsargs would refuse: SyntaxError. */
static void count_is(bas_vm *vm, bas_args *a, int lo, int hi)
{
    int n = bas_arg_count(a);
    if (n < lo || n > hi)
        bas_error(vm, "Invalid syntax");
}

static gfx_tilemap *map_arg(bas_vm *vm, bas_args *a, int i, bind_ctx *b, int *id)
{
    *id = (int)bas_arg_int(a, i, 1, GFX_TILEMAPS) - 1;
    gfx_tilemap *m = &b->tilemaps.map[*id];
    if (!m->active)
        bind_fail(vm, "Tilemap % not created", *id + 1);
    return m;
}

static int sprite_arg(bas_vm *vm, bas_args *a, int i, bind_ctx *b)
{
    int id = (int)bas_arg_int(a, i, 1, GFX_TM_SPRITES) - 1;
    if (!b->tilemaps.spr[id].active)
        bind_fail(vm, "Sprite % not created", id + 1);
    return id;
}

/* L, F, N or T as a bare letter (the firmware's checkstring). */
static gfx_buf dest_arg(bas_vm *vm, bas_args *a, int i)
{
    size_t len = 0;
    const char *t = bas_arg_is_word(a, i) ? bas_arg_text(a, i, &len) : NULL;
    if (t && len == 1)
        switch (*t) {
        case 'L': case 'l': return GFX_BUF_L;
        case 'F': case 'f': return GFX_BUF_F;
        case 'N': case 'n': return GFX_BUF_N;
        case 'T': case 't': return GFX_BUF_T;
        }
    bas_error(vm, "Invalid syntax");
}

/* A whole-number argument as the firmware's getinteger gives it to an int,
 * saturated instead of wrapped (bind_arg_coord). */
static int int_arg(bas_args *a, int i)
{
    return bind_arg_coord(a, i);
}

/* The label must come first as a bare name ("Expected label"). */
static void label_first(bas_vm *vm, bas_args *a)
{
    size_t len = 0;
    const char *t = bas_arg_text(a, 0, &len);
    if (!t || !((*t >= 'A' && *t <= 'Z') || (*t >= 'a' && *t <= 'z') || *t == '_'))
        bas_error(vm, "Expected label");
    if (!bas_arg_is_word(a, 0))
        bas_error(vm, "Invalid syntax");
}

/* n integers of DATA from the label in argument 0, in b->tm_data (kept
 * there, freed by the next read and at program end, so an error raised
 * while the DATA is read loses nothing). Raises the firmware's text when
 * the DATA runs out. */
static int64_t *read_data(bas_vm *vm, bas_args *a, bind_ctx *b, size_t n)
{
    free(b->tm_data);
    b->tm_data = malloc(n * sizeof *b->tm_data);
    if (!b->tm_data)
        bas_error(vm, "Not enough memory");
    size_t got = bas_arg_data_ints(a, 0, b->tm_data, n);
    if (got < n)
        bind_fail(vm, "Not enough DATA for tilemap (need %, found %)", (int)n, (int)got);
    return b->tm_data;
}

static size_t heap_used(const gfx_tilemaps *t, int except)
{
    size_t used = 0;
    for (int i = 0; i < GFX_TILEMAPS; i++) {
        const gfx_tilemap *m = &t->map[i];
        if (i == except || !m->active)
            continue;
        used += 2 * ((size_t)m->cols * (size_t)m->rows + (size_t)m->nattrs);
    }
    return used;
}

/* Slot n read as the firmware's TILEMAP reads it: the header's width
 * (1..3840) and height (1..2160) little-endian words, then the pixels,
 * read with rows (w + 1) / 2 bytes apart as blit121 does (FLASH LOAD IMAGE
 * stores w / 2: an odd width reads askew, as on the device); rows beyond
 * the slot's end are cut off. 0 when the header is not an image's. */
static int flash_image(bind_ctx *b, int n, gfx_tileset *ts)
{
    const uint8_t *d = bind_flash_slot(b, n);
    if (!d)
        bas_error(b->vm, "Not enough memory");
    uint32_t w = (uint32_t)d[0] | (uint32_t)d[1] << 8 | (uint32_t)d[2] << 16 | (uint32_t)d[3] << 24;
    uint32_t h = (uint32_t)d[4] | (uint32_t)d[5] << 8 | (uint32_t)d[6] << 16 | (uint32_t)d[7] << 24;
    if (w < 1 || w > 3840 || h < 1 || h > 2160)
        return 0;
    uint32_t rows = (BIND_FLASH_SLOT_BYTES - 8) / ((w + 1) / 2);
    ts->w = (int)w;
    ts->h = (int)(h < rows ? h : rows);
    ts->pixels = d + 8;
    return 1;
}

/* TILEMAP CREATE label, id, slot, tileW, tileH, tilesPerRow, cols, rows */
static void tm_create(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    label_first(vm, a);
    count_is(vm, a, 8, 8);
    int id = (int)bas_arg_int(a, 1, 1, GFX_TILEMAPS) - 1;
    int slot = (int)bas_arg_int(a, 2, 1, BIND_FLASH_SLOTS);
    int tw = (int)bas_arg_int(a, 3, 1, 256);
    int th = (int)bas_arg_int(a, 4, 1, 256);
    int tpr = (int)bas_arg_int(a, 5, 1, 1024);
    int cols = (int)bas_arg_int(a, 6, 1, 10000);
    int rows = (int)bas_arg_int(a, 7, 1, 10000);
    gfx_tileset ts;
    if (!flash_image(b, slot, &ts))
        bind_fail(vm, "Invalid flash image in slot %", slot);
    gfx_tilemap_destroy(&b->tilemaps, id); /* before the DATA, as the firmware */
    size_t cells = (size_t)cols * (size_t)rows;
    bas_arg_data_ints(a, 0, NULL, 0); /* the label is looked up first */
    if (2 * cells > TM_HEAP_BYTES - heap_used(&b->tilemaps, id))
        bas_error(vm, "Not enough memory");
    int64_t *v = read_data(vm, a, b, cells);
    gfx_status s = gfx_tilemap_create(&b->tilemaps, id, slot, tw, th, tpr, cols, rows, v);
    bind_gfx_check(vm, s);
}

/* TILEMAP ATTR label, id, numTiles */
static void tm_attr(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    label_first(vm, a);
    count_is(vm, a, 3, 3);
    int id;
    gfx_tilemap *m = map_arg(vm, a, 1, b, &id);
    int n = (int)bas_arg_int(a, 2, 1, 65535);
    bas_arg_data_ints(a, 0, NULL, 0);
    size_t other = heap_used(&b->tilemaps, id) + 2 * (size_t)m->cols * (size_t)m->rows;
    if (2 * (size_t)n > TM_HEAP_BYTES - other)
        bas_error(vm, "Not enough memory");
    int64_t *v = read_data(vm, a, b, (size_t)n);
    gfx_status s = gfx_tilemap_attr(&b->tilemaps, id, v, n);
    bind_gfx_check(vm, s);
}

/* TILEMAP SET id, col, row, tile */
static void tm_set(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    count_is(vm, a, 4, 4);
    int id;
    gfx_tilemap *m = map_arg(vm, a, 0, b, &id);
    int col = (int)bas_arg_int(a, 1, 0, m->cols - 1);
    int row = (int)bas_arg_int(a, 2, 0, m->rows - 1);
    int tile = (int)bas_arg_int(a, 3, 0, 65535);
    m->cells[col + (size_t)row * (size_t)m->cols] = (uint16_t)tile;
}

/* The tile set of a slot for drawing (NULL when the slot no longer holds
 * an image: [compat] the device would draw whatever the slot holds). */
typedef struct ts_cache {
    bind_ctx *b;
    gfx_tileset ts;
} ts_cache;

static const gfx_tileset *tileset_of(void *c, int slot)
{
    ts_cache *tc = c;
    return flash_image(tc->b, slot, &tc->ts) ? &tc->ts : NULL;
}

/* TILEMAP DRAW id, dest, viewX, viewY, screenX, screenY, viewW, viewH [, transparent] */
static void tm_draw(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    count_is(vm, a, 8, 9);
    int id;
    gfx_tilemap *m = map_arg(vm, a, 0, b, &id);
    gfx_buf dest = dest_arg(vm, a, 1);
    int vx = int_arg(a, 2), vy = int_arg(a, 3);
    int sx = int_arg(a, 4), sy = int_arg(a, 5);
    int vw = (int)bas_arg_int(a, 6, 1, 3840);
    int vh = (int)bas_arg_int(a, 7, 1, 2160);
    int tr = bas_arg_count(a) == 9 ? (int)bas_arg_int(a, 8, -1, 15) : -1;
    ts_cache tc = {b, {0, 0, NULL}};
    gfx_tilemap_draw(&b->gfx, &b->tilemaps, id, dest, tileset_of(&tc, m->slot), vx, vy, sx,
                     sy, vw, vh, tr);
}

/* TILEMAP SCROLL id, dx, dy / TILEMAP VIEW id, x, y */
static void tm_scroll(bas_vm *vm, bas_args *a, bind_ctx *b, int absolute)
{
    count_is(vm, a, 3, 3);
    int id;
    gfx_tilemap *m = map_arg(vm, a, 0, b, &id);
    int x = int_arg(a, 1), y = int_arg(a, 2);
    if (absolute) {
        m->view_x = x;
        m->view_y = y;
    } else {
        gfx_tilemap_scroll(&b->tilemaps, id, x, y, b->gfx.hres, b->gfx.vres);
    }
}

static int16_t int16_arg(bas_args *a, int i)
{
    /* the firmware's (int16_t)getinteger(): the low 16 bits */
    return (int16_t)(uint16_t)(uint64_t)bas_arg_int(a, i, INT64_MIN, INT64_MAX);
}

static void tm_sprite(bas_vm *vm, bas_args *a, bind_ctx *b)
{
    gfx_tilemaps *t = &b->tilemaps;
    if (bas_arg_word(a, "CREATE")) {
        count_is(vm, a, 5, 5);
        int id = (int)bas_arg_int(a, 0, 1, GFX_TM_SPRITES) - 1;
        int ref = (int)bas_arg_int(a, 1, 1, GFX_TILEMAPS) - 1;
        int tile = (int)bas_arg_int(a, 2, 1, 65535);
        int16_t x = int16_arg(a, 3), y = int16_arg(a, 4);
        if (!t->map[ref].active)
            bind_fail(vm, "Tilemap % not created", ref + 1);
        gfx_tm_sprite sp = {true, x, y, (uint16_t)tile, (uint8_t)ref};
        t->spr[id] = sp;
    } else if (bas_arg_word(a, "MOVE")) {
        count_is(vm, a, 3, 3);
        int id = sprite_arg(vm, a, 0, b);
        t->spr[id].x = int16_arg(a, 1);
        t->spr[id].y = int16_arg(a, 2);
    } else if (bas_arg_word(a, "SET")) {
        count_is(vm, a, 2, 2);
        int id = sprite_arg(vm, a, 0, b);
        t->spr[id].tile = (uint16_t)bas_arg_int(a, 1, 1, 65535);
    } else if (bas_arg_word(a, "DRAW")) {
        count_is(vm, a, 2, 2);
        gfx_buf dest = dest_arg(vm, a, 0);
        int tr = (int)bas_arg_int(a, 1, -1, 15);
        ts_cache tc = {b, {0, 0, NULL}};
        gfx_tm_sprites_draw(&b->gfx, t, dest, tileset_of, &tc, tr);
    } else if (bas_arg_word(a, "DESTROY")) {
        count_is(vm, a, 1, 1);
        int id = (int)bas_arg_int(a, 0, 1, GFX_TM_SPRITES) - 1;
        gfx_tm_sprite none = {0};
        t->spr[id] = none;
    } else if (bas_arg_word(a, "CLOSE")) {
        for (int i = 0; i < GFX_TM_SPRITES; i++) {
            gfx_tm_sprite none = {0};
            t->spr[i] = none;
        }
    } else {
        bas_error(vm, "Invalid syntax");
    }
}

static void cmd_tilemap(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    /* every form needs a 16-colour screen first, as on the device */
    if (b->gfx.bpp != 4)
        bas_error(vm, "Requires RGB121 mode (MODE 2/3)");
    if (bas_arg_word(a, "CREATE"))
        tm_create(vm, a, b);
    else if (bas_arg_word(a, "ATTR"))
        tm_attr(vm, a, b);
    else if (bas_arg_word(a, "DESTROY")) {
        count_is(vm, a, 1, 1);
        gfx_tilemap_destroy(&b->tilemaps, (int)bas_arg_int(a, 0, 1, GFX_TILEMAPS) - 1);
    } else if (bas_arg_word(a, "SET"))
        tm_set(vm, a, b);
    else if (bas_arg_word(a, "DRAW"))
        tm_draw(vm, a, b);
    else if (bas_arg_word(a, "SCROLL"))
        tm_scroll(vm, a, b, 0);
    else if (bas_arg_word(a, "VIEW"))
        tm_scroll(vm, a, b, 1);
    else if (bas_arg_word(a, "CLOSE"))
        gfx_tilemaps_close(&b->tilemaps); /* [compat] text after CLOSE is ignored, as there */
    else if (bas_arg_word(a, "SPRITE"))
        tm_sprite(vm, a, b);
    else
        bas_error(vm, "Invalid syntax");
}

static bas_value fun_tilemap(bas_vm *vm, bas_args *a, void *ud)
{
    bind_ctx *b = ctx(ud);
    const gfx_tilemaps *t = &b->tilemaps;
    int id;
    if (bas_arg_word(a, "TILE")) {
        count_is(vm, a, 3, 3);
        map_arg(vm, a, 0, b, &id);
        return bas_int(gfx_tilemap_tile(t, id, int_arg(a, 1), int_arg(a, 2)));
    }
    if (bas_arg_word(a, "COLLISION")) {
        count_is(vm, a, 5, 6);
        map_arg(vm, a, 0, b, &id);
        int x = int_arg(a, 1), y = int_arg(a, 2), w = int_arg(a, 3), h = int_arg(a, 4);
        int64_t mask = bas_arg_count(a) == 6 ? bas_arg_int(a, 5, INT64_MIN, INT64_MAX) : 0;
        return bas_int(gfx_tilemap_collision(t, id, x, y, w, h, mask));
    }
    if (bas_arg_word(a, "ATTR")) {
        count_is(vm, a, 2, 2);
        map_arg(vm, a, 0, b, &id);
        return bas_int(gfx_tilemap_attr_of(t, id, (int)bas_arg_int(a, 1, 1, 65535)));
    }
    static const char *const one[] = {"VIEWX", "VIEWY", "COLS", "ROWS"};
    for (int k = 0; k < 4; k++)
        if (bas_arg_word(a, one[k])) {
            count_is(vm, a, 1, 1);
            const gfx_tilemap *m = map_arg(vm, a, 0, b, &id);
            int v[4] = {m->view_x, m->view_y, m->cols, m->rows};
            return bas_int(v[k]);
        }
    if (bas_arg_word(a, "SPRITE")) {
        if (bas_arg_word(a, "HIT")) {
            count_is(vm, a, 2, 2);
            int p = (int)bas_arg_int(a, 0, 1, GFX_TM_SPRITES) - 1;
            int q = (int)bas_arg_int(a, 1, 1, GFX_TM_SPRITES) - 1;
            if (!t->spr[p].active)
                bind_fail(vm, "Sprite % not created", p + 1);
            if (!t->spr[q].active)
                bind_fail(vm, "Sprite % not created", q + 1);
            return bas_int(gfx_tm_sprite_hit(t, p, q));
        }
        static const char *const sw[] = {"X", "Y", "TILE", "W", "H"};
        for (int k = 0; k < 5; k++)
            if (bas_arg_word(a, sw[k])) {
                count_is(vm, a, 1, 1);
                const gfx_tm_sprite *sp = &t->spr[sprite_arg(vm, a, 0, b)];
                const gfx_tilemap *m = &t->map[sp->map];
                int v[5] = {sp->x, sp->y, sp->tile, m->tile_w, m->tile_h};
                return bas_int(v[k]);
            }
        bas_error(vm, "Invalid syntax");
    }
    bas_error(vm, "Invalid syntax");
}

int bind_tilemap_register(bind_ctx *b, bas_vm *vm)
{
    return bas_add_command(vm, "TILEMAP", cmd_tilemap, b) ||
           bas_add_function(vm, "TILEMAP", fun_tilemap, b, BAS_FN_BRACKETS);
}
