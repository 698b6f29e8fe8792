/* LOAD JPG's decoder: libjpeg-turbo behind jpg_in.h. libjpeg reports
 * fatal errors through error_exit, which must not return: it jumps back
 * here (the only setjmp in the platform), and nothing of libjpeg's ever
 * reaches the interpreter. Warnings (a file cut short) are ignored, as
 * the firmware ignores them. The decoder is set to copy chroma samples
 * (no smoothing) as the firmware's picojpeg does. */
#include "jpg_in.h"

#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>

#include <jpeglib.h>

struct plat_jpg {
    struct jpeg_decompress_struct cinfo;
    struct jpeg_error_mgr jerr;
    jmp_buf fail;
    int started;
};

static void on_error(j_common_ptr c)
{
    plat_jpg *j = (plat_jpg *)c->client_data;
    longjmp(j->fail, 1);
}

static void on_message(j_common_ptr c, int level)
{
    (void)c, (void)level;
}

/* picojpeg's refusals, from the parsed header */
static int refused(const struct jpeg_decompress_struct *ci)
{
    if (ci->data_precision != 8)
        return 7;
    if (ci->image_height == 0 || ci->image_height > 16384)
        return 8;
    if (ci->image_width == 0 || ci->image_width > 16384)
        return 9;
    if (ci->num_components > 3)
        return 10;
    if (ci->arith_code)
        return 17;
    if (ci->num_components == 2)
        return 26;
    const jpeg_component_info *c = ci->comp_info;
    if (ci->num_components == 1)
        return c[0].h_samp_factor == 1 && c[0].v_samp_factor == 1 ? 0 : 27;
    for (int k = 1; k < 3; k++)
        if (c[k].h_samp_factor != 1 || c[k].v_samp_factor != 1)
            return 27;
    if (c[0].h_samp_factor > 2 || c[0].v_samp_factor > 2)
        return 27;
    if (ci->progressive_mode)
        return 37;
    return 0;
}

int plat_jpg_open(const uint8_t *d, size_t n, plat_jpg **out, int *w, int *h)
{
    *out = NULL;
    if (n < 2 || d[0] != 0xFF || d[1] != 0xD8)
        return 19;
    plat_jpg *j = calloc(1, sizeof *j);
    if (!j)
        return 34;
    j->cinfo.err = jpeg_std_error(&j->jerr);
    j->jerr.error_exit = on_error;
    j->jerr.emit_message = on_message;
    j->cinfo.client_data = j;
    if (setjmp(j->fail)) {
        plat_jpg_close(j);
        return 28;
    }
    jpeg_create_decompress(&j->cinfo);
    j->started = 1;
    jpeg_mem_src(&j->cinfo, d, (unsigned long)n);
    jpeg_read_header(&j->cinfo, TRUE);
    int st = refused(&j->cinfo);
    if (st) {
        plat_jpg_close(j);
        return st;
    }
    j->cinfo.out_color_space = JCS_RGB;
    j->cinfo.do_fancy_upsampling = FALSE;
    j->cinfo.dct_method = JDCT_ISLOW;
    jpeg_start_decompress(&j->cinfo);
    *w = (int)j->cinfo.output_width;
    *h = (int)j->cinfo.output_height;
    *out = j;
    return 0;
}

int plat_jpg_row(plat_jpg *j, uint8_t *rgb)
{
    if (setjmp(j->fail))
        return 28;
    JSAMPROW row = rgb;
    if (jpeg_read_scanlines(&j->cinfo, &row, 1) != 1)
        return 28;
    return 0;
}

void plat_jpg_close(plat_jpg *j)
{
    if (!j)
        return;
    if (j->started)
        jpeg_destroy_decompress(&j->cinfo);
    free(j);
}
