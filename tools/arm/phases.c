/* Per-phase instruction counts on the target: the render's four phase
 * functions are wrapped at link time (-Wl,--wrap=ray_phase_*), and each
 * wrapper adds the SysTick ticks its phase took. */
#include "phases.h"
#include "systick.h"

phase_ticks phase_totals;

void __real_ray_phase_cast(const ray_state *st, const ray_view *v);
void __real_ray_phase_floor(const ray_state *st, const ray_view *v);
void __real_ray_phase_walls(const ray_state *st, const ray_view *v);
void __real_ray_phase_sprites(const ray_state *st, const ray_view *v,
                              const ray_sprite_src *src);
void __wrap_ray_phase_cast(const ray_state *st, const ray_view *v);
void __wrap_ray_phase_floor(const ray_state *st, const ray_view *v);
void __wrap_ray_phase_walls(const ray_state *st, const ray_view *v);
void __wrap_ray_phase_sprites(const ray_state *st, const ray_view *v,
                              const ray_sprite_src *src);

/* SysTick counts down and a render is far shorter than its 2^24 range */
#define SPAN(field, call)                                                      \
    do {                                                                       \
        uint32_t a = systick_now();                                            \
        call;                                                                  \
        phase_totals.field += (a - systick_now()) & 0x00FFFFFFu;               \
    } while (0)

void __wrap_ray_phase_cast(const ray_state *st, const ray_view *v)
{
    SPAN(cast, __real_ray_phase_cast(st, v));
}

void __wrap_ray_phase_floor(const ray_state *st, const ray_view *v)
{
    SPAN(floor, __real_ray_phase_floor(st, v));
}

void __wrap_ray_phase_walls(const ray_state *st, const ray_view *v)
{
    SPAN(walls, __real_ray_phase_walls(st, v));
}

void __wrap_ray_phase_sprites(const ray_state *st, const ray_view *v,
                              const ray_sprite_src *src)
{
    SPAN(sprites, __real_ray_phase_sprites(st, v, src));
}
