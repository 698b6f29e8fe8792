/* make_fixtures.c OUTDIR - the sound files play_test.py plays: a FLAC and
 * an MP3 written with libsndfile (its encoders, not raymite's decoders),
 * a small 4-channel MOD built byte by byte, and libxmp's own render of
 * that MOD's first second (song_ref.raw, 44.1 kHz 16-bit stereo) to
 * compare raymite's playback with. */
#include <math.h>
#include <sndfile.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <xmp.h>

static char path[4096];

static const char *at(const char *dir, const char *name)
{
    snprintf(path, sizeof path, "%s/%s", dir, name);
    return path;
}

/* The pattern play_test.py also writes as st44.wav. */
static short pattern(int i, int side)
{
    return side == 0 ? (short)((i * 37) % 60000 - 30000)
                     : (short)(-((i * 53) % 60000 - 30000));
}

static int write_sf(const char *file, int format, int frames, int sine)
{
    SF_INFO info = {0};
    info.samplerate = 44100;
    info.channels = 2;
    info.format = format;
    SNDFILE *sf = sf_open(file, SFM_WRITE, &info);
    if (!sf) {
        fprintf(stderr, "cannot write %s: %s\n", file, sf_strerror(NULL));
        return -1;
    }
    short *buf = malloc((size_t)frames * 4);
    for (int i = 0; i < frames; i++) {
        short v = (short)(20000 * sin(2 * 3.14159265358979 * 440 * i / 44100.0));
        buf[2 * i] = sine ? v : pattern(i, 0);
        buf[2 * i + 1] = sine ? v : pattern(i, 1);
    }
    if (sine) {
        /* libsndfile 1.2.0's MP3 encoder garbles 16-bit input: floats */
        float *fl = malloc((size_t)frames * 8);
        for (int i = 0; i < 2 * frames; i++)
            fl[i] = (float)buf[i] / 32768.0f;
        sf_writef_float(sf, fl, frames);
        free(fl);
    } else {
        sf_writef_short(sf, buf, frames);
    }
    sf_close(sf);
    free(buf);
    return 0;
}

static void put16be(unsigned char *p, int v)
{
    p[0] = (unsigned char)(v >> 8);
    p[1] = (unsigned char)v;
}

/* One sample (a 32-byte square wave, looped), one pattern: C-2 on
 * channel 1 every 16 rows, G-2 on channel 2 at rows 8, 24, 40, 56. */
static int write_mod(const char *file)
{
    static unsigned char m[1084 + 1024 + 32];
    memset(m, 0, sizeof m);
    memcpy(m, "raymite test", 12);
    unsigned char *s = m + 20; /* sample 1 header */
    memcpy(s, "square", 6);
    put16be(s + 22, 16); /* length in words */
    s[24] = 0;           /* finetune */
    s[25] = 64;          /* volume */
    put16be(s + 26, 0);  /* loop start */
    put16be(s + 28, 16); /* loop length in words */
    for (int i = 1; i < 31; i++)
        put16be(m + 20 + 30 * i + 28, 1);
    m[950] = 1; /* song length */
    m[951] = 127;
    m[952] = 0; /* order 0: pattern 0 */
    memcpy(m + 1080, "M.K.", 4);
    unsigned char *pat = m + 1084;
    for (int row = 0; row < 64; row += 8) {
        int chn = (row / 8) % 2;
        int period = chn == 0 ? 428 : 285;
        unsigned char *c = pat + row * 16 + chn * 4;
        c[0] = (unsigned char)(0x00 | ((period >> 8) & 0x0F)); /* sample 1 high nibble 0 */
        c[1] = (unsigned char)period;
        c[2] = 0x10; /* sample 1 low nibble, no effect */
    }
    unsigned char *data = pat + 1024;
    for (int i = 0; i < 32; i++)
        data[i] = (unsigned char)(i < 16 ? 100 : -100);
    FILE *f = fopen(file, "wb");
    if (!f)
        return -1;
    fwrite(m, 1, sizeof m, f);
    return fclose(f);
}

static int render_mod(const char *mod, const char *raw)
{
    xmp_context x = xmp_create_context();
    if (xmp_load_module(x, (char *)mod) != 0 || xmp_start_player(x, 44100, 0) != 0) {
        fprintf(stderr, "libxmp cannot play %s\n", mod);
        return -1;
    }
    static short buf[44100 * 2];
    xmp_play_buffer(x, buf, (int)sizeof buf, 0);
    xmp_end_player(x);
    xmp_release_module(x);
    xmp_free_context(x);
    FILE *f = fopen(raw, "wb");
    if (!f)
        return -1;
    fwrite(buf, 1, sizeof buf, f);
    return fclose(f);
}

int main(int argc, char **argv)
{
    if (argc != 2)
        return 2;
    const char *dir = argv[1];
    if (write_sf(at(dir, "st44.flac"), SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 22050, 0))
        return 1;
    /* libsndfile writes MP3 through LAME when it was built with it */
    int mp3 = write_sf(at(dir, "sine.mp3"), SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III, 44100, 1);
    if (write_mod(at(dir, "song.mod")))
        return 1;
    char mod[4096];
    snprintf(mod, sizeof mod, "%s", at(dir, "song.mod"));
    if (render_mod(mod, at(dir, "song_ref.raw")))
        return 1;
    printf("fixtures written%s\n", mp3 ? " (no MP3 encoder in libsndfile)" : "");
    return 0;
}
