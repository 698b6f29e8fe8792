/* The reference renderer; see ref_render.h. Conventions (the engine's
 * contract): column x looks through camera-plane offset (2x + 1 - W) / W;
 * a wall of perpendicular distance p spans the rows whose centres lie within
 * H / (2p) of the horizon H / 2; floor row y shows the floor at distance
 * (H / 2) / (y + 0.5 - H / 2); texels are 1/16 of a cell. */
#include "ref_render.h"
#include "internal.h" /* ray_sincos_deg: compare rendering, not trigonometry */

#include <math.h>

static int cell(const ray_state *st, int x, int y)
{
    if (x < 0 || y < 0 || x >= st->map_w || y >= st->map_h)
        return -1;
    return st->cells[(y + 1) * (st->map_w + 2) + x + 1];
}

static float door_offset(const ray_state *st, int x, int y)
{
    for (int i = 0; i < RAY_MAX_DOORS; i++)
        if (st->doors[i].active && st->doors[i].x == x && st->doors[i].y == y)
            return st->doors[i].offset;
    return 0.0f;
}

float ref_cast(const ray_state *st, float x, float y, float dx, float dy,
               int *wall, int *side, float *wall_x)
{
    int mx = (int)floorf(x), my = (int)floorf(y);
    float ddx = dx == 0 ? 1e30f : fabsf(1 / dx), ddy = dy == 0 ? 1e30f : fabsf(1 / dy);
    int sx = dx < 0 ? -1 : 1, sy = dy < 0 ? -1 : 1;
    float sdx = dx < 0 ? (x - mx) * ddx : (mx + 1 - x) * ddx;
    float sdy = dy < 0 ? (y - my) * ddy : (my + 1 - y) * ddy;
    for (;;) {
        int s;
        if (sdx < sdy) {
            sdx += ddx;
            mx += sx;
            s = 0;
        } else {
            sdy += ddy;
            my += sy;
            s = 1;
        }
        int c = cell(st, mx, my);
        if (c == 0)
            continue;
        float d = s == 0 ? sdx - ddx : sdy - ddy;
        float wx = s == 0 ? y + d * dy : x + d * dx;
        wx -= floorf(wx);
        if (c > 0 && st->walls[c].door) {
            float off = door_offset(st, mx, my);
            if (off >= 1.0f || (off > 0.0f && wx < off))
                continue;
        }
        *wall = c < 0 ? 1 : c;
        *side = s;
        *wall_x = wx;
        return d;
    }
}

static void put(const ray_fb *fb, int x, int y, int c)
{
    uint8_t *p = fb->pixels + y * fb->stride + x / 2;
    *p = (x & 1) ? (uint8_t)((*p & 0x0F) | c << 4) : (uint8_t)((*p & 0xF0) | c);
}

static int bit(int pattern, int u, int v)
{
    return (ray_patterns[pattern][v & 7] >> (7 - (u & 7))) & 1;
}

static int dim(int c)
{
    int g = (c >> 1) & 3;
    return (c & 9) | (g ? g - 1 : 0) << 1;
}

static int px_of(const ray_image *img, long i)
{
    return (img->pixels[i / 2] >> ((i & 1) * 4)) & 15;
}

void ref_render(const ray_state *st, const ray_fb *fb,
                const ray_sprite_src *src, float *dist, int *wall)
{
    const int W = fb->width, H = fb->height;
    const float half = H * 0.5f;
    float dirx, diry, hs, hc;
    ray_sincos_deg(st->cam_angle, &diry, &dirx);
    ray_sincos_deg(st->fov * 0.5f, &hs, &hc);
    float t = hs / hc;
    float plx = -diry * t, ply = dirx * t;
    float px = st->cam_x, py = st->cam_y;
    bool inside = px >= 0 && py >= 0 && px < st->map_w && py < st->map_h;
    for (int x = 0; x < W; x++) {
        float cam = (float)(2 * x + 1 - W) / (float)W;
        float rx = dirx + plx * cam, ry = diry + ply * cam;
        int w = 1, side = 0;
        float wx = 0, d = 0;
        if (inside)
            d = ref_cast(st, px, py, rx, ry, &w, &side, &wx);
        dist[x] = d;
        wall[x] = w;
        float pd = d > 1e-4f ? d : 1e-4f;
        float span = H / pd, top = half - span / 2;
        const ray_wall_def *def = &st->walls[w];
        int u = (int)(wx * 16) & 7;
        int fg = side ? dim(def->fg) : def->fg, bg = side ? dim(def->bg) : def->bg;
        for (int y = 0; y < H; y++) {
            float off = y + 0.5f - half;
            if (fabsf(off) < span / 2) {
                int v = (int)((y + 0.5f - top) * 16 / span);
                put(fb, x, y, bit(def->pattern, u, v) ? fg : bg);
            } else if (off > 0) {
                float fd = half / off;
                float fx = px + fd * rx, fy = py + fd * ry;
                int fu = (int)floorf(fx * 16), fv = (int)floorf(fy * 16);
                put(fb, x, y, bit(st->floor_pat, fu, fv) ? st->floor_fg : st->floor_bg);
                put(fb, x, H - 1 - y,
                    bit(st->ceil_pat, fu, fv) ? st->ceil_fg : st->ceil_bg);
            }
        }
    }
    if (!src || !src->get)
        return;
    int order[RAY_MAX_SPRITES], n = 0;
    float d2[RAY_MAX_SPRITES];
    for (int id = 0; id < RAY_MAX_SPRITES; id++) {
        if (!st->sprites[id].active)
            continue;
        float dx = st->sprites[id].x - px, dy = st->sprites[id].y - py;
        d2[id] = dx * dx + dy * dy;
        int i = n++;
        while (i > 0 && d2[order[i - 1]] < d2[id]) {
            order[i] = order[i - 1];
            i--;
        }
        order[i] = id;
    }
    for (int k = 0; k < n; k++) {
        const ray_sprite_slot *sp = &st->sprites[order[k]];
        ray_image img;
        if (!src->get(src->ctx, sp->buffer, &img))
            continue;
        float rx = sp->x - px, ry = sp->y - py;
        float inv = 1.0f / (plx * diry - dirx * ply);
        float tx = inv * (diry * rx - dirx * ry);
        float depth = inv * (-ply * rx + plx * ry);
        if (!(depth > 0.05f))
            continue;
        float sh = H / depth, sw = sh * img.w / img.h;
        float cx = 0.5f * W * (1 + tx / depth);
        float left = cx - sw / 2, top = half - sh / 2;
        for (int x = 0; x < W; x++) {
            if (!(x + 0.5f >= left && x + 0.5f < left + sw) || !(depth < dist[x]))
                continue;
            int u = (int)((x + 0.5f - left) * img.w / sw);
            if (u >= img.w)
                u = img.w - 1;
            for (int y = 0; y < H; y++) {
                if (!(y + 0.5f >= top && y + 0.5f < top + sh))
                    continue;
                int v = (int)((y + 0.5f - top) * img.h / sh);
                if (v >= img.h)
                    v = img.h - 1;
                int c = px_of(&img, (long)v * img.w + u);
                if (c != src->transparent)
                    put(fb, x, y, c);
            }
        }
    }
}

typedef struct ref_view {
    float dirx, diry, plx, ply, px, py;
} ref_view;

static ref_view view_of(const ray_state *st)
{
    ref_view v;
    float hs, hc;
    ray_sincos_deg(st->cam_angle, &v.diry, &v.dirx);
    ray_sincos_deg(st->fov * 0.5f, &hs, &hc);
    float t = hs / hc;
    v.plx = -v.diry * t;
    v.ply = v.dirx * t;
    v.px = st->cam_x;
    v.py = st->cam_y;
    return v;
}

/* distance and colour of the wall or floor/ceiling at (sx, sy) */
static float scene_at(const ray_state *st, const ref_view *v, int W, int H,
                      float sx, float sy, int *colour)
{
    float half = H * 0.5f, cam = 2.0f * sx / W - 1.0f;
    float rx = v->dirx + v->plx * cam, ry = v->diry + v->ply * cam;
    int w = 1, side = 0;
    float wx = 0, d = 0;
    if (v->px >= 0 && v->py >= 0 && v->px < st->map_w && v->py < st->map_h)
        d = ref_cast(st, v->px, v->py, rx, ry, &w, &side, &wx);
    float pd = d > 1e-4f ? d : 1e-4f;
    float span = H / pd, off = sy - half;
    if (fabsf(off) < span / 2) {
        const ray_wall_def *def = &st->walls[w];
        int u = (int)(wx * 16) & 7;
        int vv = (int)((sy - (half - span / 2)) * 16 / span);
        int fg = side ? dim(def->fg) : def->fg, bg = side ? dim(def->bg) : def->bg;
        *colour = bit(def->pattern, u, vv) ? fg : bg;
    } else {
        float fd = half / fabsf(off);
        int fu = (int)floorf((v->px + fd * rx) * 16);
        int fv = (int)floorf((v->py + fd * ry) * 16);
        if (off > 0)
            *colour = bit(st->floor_pat, fu, fv) ? st->floor_fg : st->floor_bg;
        else
            *colour = bit(st->ceil_pat, fu, fv) ? st->ceil_fg : st->ceil_bg;
    }
    return d;
}

int ref_sample(const ray_state *st, int W, int H, const ray_sprite_src *src,
               float sx, float sy)
{
    ref_view v = view_of(st);
    int colour;
    float wall_d = scene_at(st, &v, W, H, sx, sy, &colour);
    if (!src || !src->get)
        return colour;
    int order[RAY_MAX_SPRITES], n = 0;
    float d2[RAY_MAX_SPRITES];
    for (int id = 0; id < RAY_MAX_SPRITES; id++) {
        if (!st->sprites[id].active)
            continue;
        float dx = st->sprites[id].x - v.px, dy = st->sprites[id].y - v.py;
        d2[id] = dx * dx + dy * dy;
        int i = n++;
        while (i > 0 && d2[order[i - 1]] < d2[id]) {
            order[i] = order[i - 1];
            i--;
        }
        order[i] = id;
    }
    float half = H * 0.5f;
    for (int k = 0; k < n; k++) {
        const ray_sprite_slot *sp = &st->sprites[order[k]];
        ray_image img;
        if (!src->get(src->ctx, sp->buffer, &img))
            continue;
        float rx = sp->x - v.px, ry = sp->y - v.py;
        float inv = 1.0f / (v.plx * v.diry - v.dirx * v.ply);
        float tx = inv * (v.diry * rx - v.dirx * ry);
        float depth = inv * (-v.ply * rx + v.plx * ry);
        if (!(depth > 0.05f) || !(depth < wall_d))
            continue;
        float sh = H / depth, sw = sh * img.w / img.h;
        float left = 0.5f * W * (1 + tx / depth) - sw / 2, top = half - sh / 2;
        if (!(sx >= left && sx < left + sw && sy >= top && sy < top + sh))
            continue;
        int u = (int)((sx - left) * img.w / sw), vv = (int)((sy - top) * img.h / sh);
        u = u >= img.w ? img.w - 1 : u;
        vv = vv >= img.h ? img.h - 1 : vv;
        int c = px_of(&img, (long)vv * img.w + u);
        if (c != src->transparent)
            colour = c;
    }
    return colour;
}
