/* The viewer: RAY CAMERA, RAY TURN and RAY MOVE with box collision and wall
 * sliding. */
#include "internal.h"

ray_status ray_camera(ray_state *st, double x, double y, double angle_deg,
                      bool fov_given, double fov_deg)
{
    if (!isfinite(x) || !isfinite(y) || !isfinite(angle_deg) ||
        (fov_given && !isfinite(fov_deg)))
        return RAY_ERR_NOT_FINITE;
    if (!st->open)
        ray_open_defaults(st);
    st->cam_x = ray_to_float(x);
    st->cam_y = ray_to_float(y);
    /* [compat] the firmware stores the angle as given; folding it here keeps
     * RAY(CAMA) in the same [0, 360) range RAY TURN produces. */
    st->cam_angle = ray_wrap_degrees(angle_deg);
    if (fov_given) {
        float f = ray_to_float(fov_deg);
        st->fov = f < RAY_FOV_MIN ? RAY_FOV_MIN
                  : f > RAY_FOV_MAX ? RAY_FOV_MAX
                                    : f;
    }
    return RAY_OK;
}

ray_status ray_turn(ray_state *st, double degrees)
{
    ray_status s = ray_need_map(st);
    if (s != RAY_OK)
        return s;
    if (!isfinite(degrees))
        return RAY_ERR_NOT_FINITE;
    /* [compat] the firmware normalises with a subtraction loop that never
     * ends for 1e30; fmod is exact and bounded. */
    st->cam_angle = ray_wrap_degrees((double)st->cam_angle + degrees);
    return RAY_OK;
}

/* Whether the collision box centred on (x, y) touches a blocking cell. The
 * box is smaller than a cell, so its four corners find every cell it
 * overlaps. */
static bool box_blocked(const ray_state *st, float x, float y)
{
    const float r = RAY_BOX_HALF;
    const float xs[2] = {x - r, x + r}, ys[2] = {y - r, y + r};
    for (int i = 0; i < 2; i++) {
        for (int j = 0; j < 2; j++) {
            int cx = floor_in(xs[i], 0, st->map_w - 1);
            int cy = floor_in(ys[j], 0, st->map_h - 1);
            if (cx < 0 || cy < 0 || ray_cell_blocks(st, cx, cy))
                return true;
        }
    }
    return false;
}

/* One collision-checked step: full, else X only, else Y only. Returns
 * whether the camera moved. */
static bool step(ray_state *st, float dx, float dy)
{
    float nx = st->cam_x + dx, ny = st->cam_y + dy;
    if (!box_blocked(st, nx, ny)) {
        st->cam_x = nx;
        st->cam_y = ny;
        return dx != 0.0f || dy != 0.0f;
    }
    if (dx != 0.0f && !box_blocked(st, nx, st->cam_y)) {
        st->cam_x = nx;
        return true;
    }
    if (dy != 0.0f && !box_blocked(st, st->cam_x, ny)) {
        st->cam_y = ny;
        return true;
    }
    return false;
}

ray_status ray_move(ray_state *st, double forward, double strafe)
{
    ray_status s = ray_need_map(st);
    if (s != RAY_OK)
        return s;
    if (!isfinite(forward) || !isfinite(strafe))
        return RAY_ERR_NOT_FINITE;
    float cf, sf;
    ray_sincos_deg(st->cam_angle, &sf, &cf);
    double c = cf, sn = sf;
    double diag = sqrt((double)st->map_w * st->map_w +
                       (double)st->map_h * st->map_h);
    /* a move longer than the map is clamped below anyway: scaling both
     * speeds down first keeps their sum from overflowing (1e308 - -1e308) */
    double big = fmax(fabs(forward), fabs(strafe));
    if (big > 4.0 * diag) {
        forward *= 4.0 * diag / big;
        strafe *= 4.0 * diag / big;
    }
    /* strafe right is the heading turned 90 degrees clockwise (y is down) */
    double dx = c * forward - sn * strafe;
    double dy = sn * forward + c * strafe;
    double len = sqrt(dx * dx + dy * dy);
    /* [compat] the firmware checks only the end point, so a fast move jumps
     * through walls; a long move here is clamped to the map diagonal and
     * taken in equal steps no longer than the collision box is wide (one
     * step when it is that short: never past the diagonal, which is at
     * least 1.4). */
    if (len > diag) {
        dx *= diag / len;
        dy *= diag / len;
        len = diag;
    }
    int n = len <= RAY_MOVE_STEP ? 1 : (int)ceil(len / RAY_MOVE_STEP);
    float sx = (float)(dx / n), sy = (float)(dy / n);
    for (int i = 0; i < n; i++)
        if (!step(st, sx, sy))
            break;
    return RAY_OK;
}

ray_status ray_camera_get(const ray_state *st, float *x, float *y,
                          float *angle_deg, float *fov_deg)
{
    if (!st->open)
        return RAY_ERR_NOT_INITIALISED;
    if (x)
        *x = st->cam_x;
    if (y)
        *y = st->cam_y;
    if (angle_deg)
        *angle_deg = st->cam_angle;
    if (fov_deg)
        *fov_deg = st->fov;
    return RAY_OK;
}
