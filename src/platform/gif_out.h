/* Animated GIF output of 4bpp RGB121 frames (headless --record). The only
 * code that calls giflib. Frames are added with their presentation time;
 * each frame's delay is known when the next one arrives, so one frame is
 * always pending. */
#ifndef RAYMITE_GIF_OUT_H
#define RAYMITE_GIF_OUT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef struct plat_gif plat_gif;

/* Starts a GIF at `path`, written to a temporary in the same folder and
 * renamed by plat_gif_close (never a partial file under the final name).
 * Each pixel becomes scale x scale (1..16). The GIF's size is fixed by the
 * first frame. Returns NULL with a one-line reason in err (a directory, a
 * folder that does not exist or cannot be written). */
plat_gif *plat_gif_open(const char *path, int scale, char *err,
                        size_t err_len);

/* The same into an open stream the caller owns (tests: fmemopen). */
plat_gif *plat_gif_open_stream(FILE *f, int scale, char *err, size_t err_len);

/* Adds a frame shown from time t_cs (1/100 s, non-decreasing): w x h
 * pixels, 4 bits each, even x in the low nibble, rows `stride` bytes apart,
 * palette = display colours. A frame whose time equals the pending one's
 * replaces it (it would never be seen for a whole 1/100 s); a frame equal
 * to the pending one just extends it. Delays are differences of rounded
 * times, so rounding never accumulates. A frame of another size than the
 * first is drawn at the top-left, cropped or padded with black. Returns 0,
 * or -1 after a write or memory failure (reported again by close). */
int plat_gif_frame(plat_gif *g, const uint8_t *pixels, int w, int h,
                   int stride, int64_t t_cs);

/* Writes the pending frame with delay end_cs - its time (at least 1),
 * ends the file, and for plat_gif_open renames the temporary into place.
 * Returns 0, or -1 with one line in err ("cannot write rec.gif: No space
 * left on device"); the temporary is removed on failure. Frees g. */
int plat_gif_close(plat_gif *g, int64_t end_cs, char *err, size_t err_len);

/* Drops the GIF and its temporary. NULL is allowed. */
void plat_gif_abort(plat_gif *g);

/* Frames written so far (after merging). */
long plat_gif_frames(const plat_gif *g);

/* plat_gif_frame for a frame of 0x00RRGGBB pixels (rows w apart; the 8-
 * and 16-bit modes). The first frame chooses the GIF's one palette: a
 * 4-bit first frame the 16 display colours (later RGB frames take the
 * nearest), an RGB first frame the 256 colours of RGB332 (levels
 * k * 255 / 7, k * 255 / 3; each RGB pixel its RGB332 value; later 4-bit
 * frames are mapped the same way). */
int plat_gif_frame_rgb(plat_gif *g, const uint32_t *rgb, int w, int h,
                       int64_t t_cs);

#endif
