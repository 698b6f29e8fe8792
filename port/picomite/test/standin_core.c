/* Firmware stand-in, core: the globals, error() with the firmware's format
 * language and a longjmp back to the test, the BASIC heap with accounting,
 * the framebuffer and the sprite buffers. */
#include "Draw.h"
#include "Hardware_Includes.h"
#include "MMBasic_Includes.h"
#include "standin.h"
#include "standin_internal.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

unsigned char *cmdline;
unsigned char *ep;
long long int iret;
MMFLOAT fret;
unsigned char *sret;
int targ;
unsigned char *WriteBuf;
short HRes, VRes;
struct spritebuffer *spritebuff[MAXBLITBUF + 1];
uint8_t sprite_transparent;

/* ---- errors --------------------------------------------------------------- */
#define MSG_MAX 63

static jmp_buf *catcher;
static char message[MSG_MAX + 1];

void error(char *msg, ...)
{
    char out[256] = "";
    size_t len = 0;
    va_list ap;
    va_start(ap, msg);
    for (const char *m = msg; *m; m++) {
        char piece[64];
        switch (*m) {
        case '%':
            snprintf(piece, sizeof piece, "%d", va_arg(ap, int));
            break;
        case '~':
            snprintf(piece, sizeof piece, "%lld", (long long)va_arg(ap, int64_t));
            break;
        case '\\':
            snprintf(piece, sizeof piece, "%llX", (unsigned long long)va_arg(ap, int64_t));
            break;
        case '$':
            snprintf(piece, sizeof piece, "%s", va_arg(ap, char *));
            break;
        case '@':
            piece[0] = (char)va_arg(ap, int);
            piece[1] = '\0';
            break;
        case '&':
            snprintf(piece, sizeof piece, "%g", va_arg(ap, double));
            break;
        case '|':
            fprintf(stderr, "standin: error() with a pin name (|) is not modelled\n");
            abort();
        default:
            piece[0] = *m;
            piece[1] = '\0';
            break;
        }
        for (const char *c = piece; *c && len + 1 < sizeof out; c++)
            out[len++] = *c;
        out[len] = '\0';
    }
    va_end(ap);
    size_t n = 0;
    while (n < MSG_MAX && out[n] && (unsigned char)out[n] < 127)
        n++;
    memcpy(message, out, n);
    message[n] = '\0';
    if (!catcher) {
        fprintf(stderr, "standin: error() outside standin_catch: %s\n", message);
        abort();
    }
    longjmp(*catcher, 1);
}

void SyntaxError(void)
{
    error("Invalid syntax");
}

const char *standin_catch(void (*fn)(void))
{
    jmp_buf here;
    if (catcher) {
        fprintf(stderr, "standin: standin_catch is not reentrant\n");
        abort();
    }
    if (setjmp(here)) {
        catcher = NULL;
        return message;
    }
    catcher = &here;
    fn();
    catcher = NULL;
    return NULL;
}

/* A statement's text after the command is shorter than STRINGSIZE on the
 * device (the input line's limit), which is what keeps getcsargs' argbuf
 * (STRINGSIZE * 3 / 2) from overflowing. */
static unsigned char text_buf[STRINGSIZE];

static void copy_text(const char *text)
{
    size_t n = strlen(text);
    if (n >= sizeof text_buf) {
        fprintf(stderr, "standin: statement text too long\n");
        abort();
    }
    memcpy(text_buf, text, n + 1);
}

const char *standin_cmd(void (*cmd)(void), const char *text)
{
    copy_text(text);
    cmdline = text_buf;
    return standin_catch(cmd);
}

const char *standin_fun(void (*fun)(void), const char *text)
{
    copy_text(text);
    ep = text_buf;
    /* the function's types from its token (core/MMBasic.c getvalue: targ =
     * TypeMask(tokentype)), "Ray(" being T_INT | T_NBR */
    targ = T_INT | T_NBR;
    iret = 0;
    fret = 0;
    sret = NULL;
    const char *err = standin_catch(fun);
    /* getvalue's check that the function returned one of its types */
    if (!err && !(targ & (T_INT | T_NBR))) {
        fprintf(stderr, "standin: Internal fault 2(sorry)\n");
        abort();
    }
    return err;
}

/* ---- heap ------------------------------------------------------------------ */
typedef struct block {
    void *addr;
    size_t size;
} block;

static block *blocks;
static int nblocks, cap_blocks;
static size_t heap_used;
static size_t heap_cap = (size_t)-1;

void *GetMemory(int size)
{
    if (size < 0 || (size_t)size > heap_cap - heap_used)
        error("Not enough Heap memory");
    if (nblocks == cap_blocks) {
        int cap = cap_blocks ? cap_blocks * 2 : 16;
        block *grown = realloc(blocks, (size_t)cap * sizeof *grown);
        if (!grown)
            error("Not enough Heap memory");
        blocks = grown;
        cap_blocks = cap;
    }
    /* size 0 still gets a distinct block, as a real heap would */
    void *p = calloc(1, size ? (size_t)size : 1);
    if (!p)
        error("Not enough Heap memory");
    blocks[nblocks].addr = p;
    blocks[nblocks].size = (size_t)size;
    nblocks++;
    heap_used += (size_t)size;
    return p;
}

/* [stand-in] strict: freeing anything GetMemory did not hand out (or twice)
 * aborts the test, where the firmware would ignore or corrupt. */
void FreeMemory(void *addr)
{
    if (!addr)
        return;
    for (int i = 0; i < nblocks; i++) {
        if (blocks[i].addr == addr) {
            heap_used -= blocks[i].size;
            free(addr);
            blocks[i] = blocks[--nblocks];
            return;
        }
    }
    fprintf(stderr, "standin: FreeMemory(%p) of a block not from GetMemory\n", addr);
    abort();
}

int standin_heap_blocks(void)
{
    return nblocks;
}

size_t standin_heap_bytes(void)
{
    return heap_used;
}

void standin_heap_limit(size_t bytes)
{
    heap_cap = bytes;
}

/* ---- display and sprites ------------------------------------------------ */
static void close_display(void)
{
    free(WriteBuf);
    WriteBuf = NULL;
}

void standin_display(int w, int h)
{
    close_display();
    WriteBuf = calloc(1, (size_t)w * (size_t)h / 2);
    if (!WriteBuf)
        abort();
    HRes = (short)w;
    VRes = (short)h;
}

void standin_display_none(int w, int h)
{
    close_display();
    HRes = (short)w;
    VRes = (short)h;
}

void standin_sprite_free(int n)
{
    if (n < 1 || n > MAXBLITBUF || !spritebuff[n])
        return;
    free(spritebuff[n]->spritebuffptr);
    free(spritebuff[n]);
    spritebuff[n] = NULL;
}

void standin_sprite_load(int n, int w, int h, const uint8_t *indexes)
{
    if (n < 1 || n > MAXBLITBUF || w < 1 || h < 1)
        abort();
    standin_sprite_free(n);
    struct spritebuffer *b = calloc(1, sizeof *b);
    size_t pixels = (size_t)w * (size_t)h;
    char *data = calloc(1, (pixels + 1) / 2);
    if (!b || !data)
        abort();
    for (size_t i = 0; i < pixels; i++) {
        unsigned v = indexes[i] & 15u;
        data[i / 2] = (char)(data[i / 2] | (i & 1 ? v << 4 : v));
    }
    b->spritebuffptr = data;
    b->w = (short)w;
    b->h = (short)h;
    spritebuff[n] = b;
}

void standin_reset(void)
{
    for (int n = 1; n <= MAXBLITBUF; n++)
        standin_sprite_free(n);
    sprite_transparent = 0;
    close_display();
    HRes = VRes = 0;
    heap_cap = (size_t)-1;
    standin_forget_vars();
}
