/* Loads a parsed scene into the engine and renders its poses; see
 * scene_run.h. The only code that turns scene fields into ray_* calls. */
#include "scene_run.h"

static bool get_image(void *ctx, int buffer, ray_image *img)
{
    const scene *sc = ctx;
    if (buffer < 1 || buffer > RAY_MAX_BUFFERS || !sc->images[buffer].w)
        return false;
    img->w = sc->images[buffer].w;
    img->h = sc->images[buffer].h;
    img->pixels = sc->images[buffer].pixels;
    return true;
}

void scene_sprite_source(const scene *sc, ray_sprite_src *src)
{
    src->get = get_image;
    /* The const goes back on in get_image: the engine only reads. */
    src->ctx = (void *)sc;
    src->transparent = 0;
}

static int get_row(void *ctx, int row, const char **chars)
{
    const scene *sc = ctx;
    *chars = sc->map + (size_t)row * (size_t)sc->map_w;
    return sc->map_w;
}

ray_status scene_load(const scene *sc, ray_state *st,
                      const ray_sprite_src *src, const char **step)
{
    const char *dummy;
    if (!step)
        step = &dummy;
    *step = "map";
    ray_status s = ray_map_rows(st, sc->map_w, sc->map_h, sc->map_h, get_row,
                                (void *)sc, NULL);
    if (s != RAY_OK)
        return s;
    *step = "colour";
    const int *c = sc->colour;
    if (sc->colour_count == 2)
        s = ray_colour(st, c[0], c[1]);
    else if (sc->colour_count == 6)
        s = ray_colour_pattern(st, c[0], c[1], c[2], c[3], c[4], c[5]);
    if (s != RAY_OK)
        return s;
    *step = "door";
    for (int i = 0; i < sc->door_count; i++) {
        s = ray_door_set(st, sc->doors[i].x, sc->doors[i].y,
                         sc->doors[i].offset);
        if (s != RAY_OK)
            return s;
    }
    *step = "sprite";
    for (int i = 0; i < sc->sprite_count; i++) {
        const scene_sprite *sp = &sc->sprites[i];
        s = ray_sprite_set(st, sp->id, sp->buffer, sp->x, sp->y, src);
        if (s != RAY_OK)
            return s;
    }
    *step = "columns";
    return ray_reserve_columns(st, sc->screen_w);
}

ray_status scene_pose_set(const scene *sc, int i, ray_state *st)
{
    const scene_pose *p = &sc->poses[i];
    return ray_camera(st, p->x, p->y, p->angle_deg, true, p->fov_deg);
}

size_t scene_frame_bytes(const scene *sc)
{
    return (size_t)(sc->screen_w + 1) / 2 * (size_t)sc->screen_h;
}

ray_fb scene_frame_view(const scene *sc, uint8_t *pixels)
{
    ray_fb fb = {pixels, sc->screen_w, sc->screen_h, (sc->screen_w + 1) / 2};
    return fb;
}

uint32_t scene_fnv1a(uint32_t h, const uint8_t *bytes, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        h ^= bytes[i];
        h *= 16777619u; /* the 32-bit FNV prime */
    }
    return h;
}
