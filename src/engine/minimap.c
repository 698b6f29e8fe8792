/* RAY MINIMAP: the whole map, scaled to fit, with doors, sprites, the camera
 * and a border, clipped to the framebuffer. */
#include "internal.h"

enum { BLACK = 0, MYRTLE = 2, YELLOW = 14, WHITE = 15 };

typedef struct area {
    const ray_fb *fb;
    int x, y, w, h; /* the map's pixels, before clipping */
} area;

static void plot(const area *a, int x, int y, uint8_t c)
{
    if (x >= 0 && y >= 0 && x < a->fb->width && y < a->fb->height)
        put_px(a->fb, x, y, c);
}

static uint8_t cell_colour(const ray_state *st, int cx, int cy)
{
    int t = *map_at(st, cx, cy);
    if (t == 0)
        return BLACK;
    const ray_wall_def *def = &st->walls[t];
    if (def->door) {
        const ray_door_slot *d = ray_find_door(st, cx, cy);
        if (d && d->offset >= 1.0f)
            return BLACK;
        if (d && d->offset > 0.0f)
            return YELLOW;
    }
    return def->fg;
}

/* Map coordinate -> pixel inside the map area, or false when it falls
 * outside it (or is not a usable number). */
static bool to_area(const area *a, int n, int size, float wx, float wy,
                    int *px, int *py)
{
    float fx = floorf(wx * (float)size / (float)n);
    float fy = floorf(wy * (float)size / (float)n);
    if (!(fx >= 0.0f && fx < (float)a->w && fy >= 0.0f && fy < (float)a->h))
        return false;
    *px = a->x + (int)fx;
    *py = a->y + (int)fy;
    return true;
}

ray_status ray_minimap(const ray_state *st, const ray_fb *fb, int x, int y,
                       int size)
{
    const ray_status status = ray_check_drawing(st, fb);
    if (status != RAY_OK)
        return status;
    if (size < RAY_MINIMAP_MIN || size > RAY_MINIMAP_MAX)
        return RAY_ERR_MINIMAP_SIZE;
    /* keep every coordinate well inside int range */
    if (x < -RAY_SCREEN_MAX * 2 || x > RAY_SCREEN_MAX * 2 ||
        y < -RAY_SCREEN_MAX * 2 || y > RAY_SCREEN_MAX * 2)
        return RAY_OK;

    const int n = st->map_w > st->map_h ? st->map_w : st->map_h;
    area a = {fb, x, y, st->map_w * size / n, st->map_h * size / n};
    if (a.w < 1)
        a.w = 1;
    if (a.h < 1)
        a.h = 1;

    /* the cells and, one pixel around them, the border */
    for (int j = -1; j <= a.h; j++) {
        int py = y + j;
        if (py < 0 || py >= fb->height)
            continue;
        int cy = j * n / size;
        for (int i = -1; i <= a.w; i++) {
            bool border = i < 0 || j < 0 || i == a.w || j == a.h;
            plot(&a, x + i, py,
                 border ? MYRTLE : cell_colour(st, i * n / size, cy));
        }
    }

    int px, py;
    for (int id = 0; id < RAY_MAX_SPRITES; id++) {
        const ray_sprite_slot *sp = &st->sprites[id];
        if (sp->active && to_area(&a, n, size, sp->x, sp->y, &px, &py))
            plot(&a, px, py, YELLOW);
    }
    if (to_area(&a, n, size, st->cam_x, st->cam_y, &px, &py)) {
        float c, s;
        ray_sincos_deg(st->cam_angle, &s, &c);
        for (int k = 1; k <= 2; k++) {
            int hx = px + (int)lroundf((float)k * c);
            int hy = py + (int)lroundf((float)k * s);
            if (hx >= a.x && hx < a.x + a.w && hy >= a.y && hy < a.y + a.h)
                plot(&a, hx, hy, WHITE);
        }
        plot(&a, px, py, WHITE);
    }
    return RAY_OK;
}
