/* lineedit.c - the console's input: bytes from stdin (the window kept alive
 * while it waits), VT100 key sequences decoded to the firmware's key
 * codes, and the command line editor with its history. The only file that
 * touches the terminal's modes. */
#define _POSIX_C_SOURCE 200809L
#include "console_int.h"

#include <errno.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define TIMEOUT (-3)

void con_term_open(console *c)
{
    c->tty = isatty(0) && isatty(1) && tcgetattr(0, &c->saved) == 0;
    c->insert = 1;
}

/* Raw (on = 1, editing): no line discipline, no echo, Ctrl-C a byte the
 * editor reads. Running (on = 0): no echo either (keys typed during a run
 * are not the prompt's), but Ctrl-C is SIGINT, which breaks the program.
 * Output processing stays on in both, so "\n" returns the carriage. */
void con_term_raw(console *c, int on)
{
    if (!c->tty || c->raw == on + 1)
        return;
    struct termios t = c->saved;
    t.c_lflag &= (tcflag_t) ~(ICANON | ECHO | IEXTEN);
    if (on) {
        t.c_lflag &= (tcflag_t) ~ISIG;
        t.c_iflag &= (tcflag_t) ~(IXON | ICRNL | INLCR);
    }
    t.c_cc[VMIN] = 1;
    t.c_cc[VTIME] = 0;
    tcsetattr(0, TCSADRAIN, &t);
    c->raw = on + 1;
}

void con_term_restore(console *c)
{
    if (c->tty && c->raw)
        tcsetattr(0, TCSADRAIN, &c->saved);
    c->raw = 0;
}

static int window_of(const console *c)
{
    return c->cfg.plat && plat_kind_of(c->cfg.plat) == PLAT_WINDOW;
}

/* The next byte from stdin, or (in the window) the next key code of the
 * window with c->win_key set; CON_EOF at the end of stdin (in the window:
 * when it is closed), TIMEOUT after timeout_ms (< 0: wait). */
static int rd(console *c, int timeout_ms)
{
    if (c->ipos < c->ilen)
        return c->ibuf[c->ipos++];
    int window = window_of(c);
    if (c->eof && !window)
        return CON_EOF;
    int waited = 0;
    for (;;) {
        if (window) {
            plat *p = c->cfg.plat;
            plat_poll(p); /* the window stays responsive, its keys come in */
            if (plat_window_closed(p))
                return CON_EOF;
            int k = plat_key_pop(p);
            if (k > 0 || plat_stop_reason(p) == PLAT_STOP_BREAK) {
                if (k <= 0) { /* the window's Ctrl-C is never queued */
                    plat_clear_break(p);
                    k = 3;
                }
                c->win_key = 1;
                return k;
            }
        }
        fflush(stdout);
        int slice = window ? 20 : timeout_ms;
        if (timeout_ms >= 0 && slice > timeout_ms - waited)
            slice = timeout_ms - waited;
        struct pollfd pf = {0, POLLIN, 0};
        int r = poll(&pf, c->eof ? 0 : 1, slice);
        if (r < 0 && errno == EINTR)
            continue;
        if (r > 0) {
            /* from a pipe one byte at a time: what follows the command
             * line stays in stdin for the command's own INPUT, KILL's Y/N
             * (console_host.c reads it there) */
            ssize_t n = read(0, c->ibuf, c->tty ? sizeof c->ibuf : 1);
            if (n < 0 && errno == EINTR)
                continue;
            if (n <= 0) {
                c->eof = 1;
                if (!window)
                    return CON_EOF;
                continue;
            }
            c->ipos = 1;
            c->ilen = (size_t)n;
            return c->ibuf[0];
        }
        if (r < 0) {
            c->eof = 1;
            if (!window)
                return CON_EOF;
        }
        waited += slice;
        if (timeout_ms >= 0 && waited >= timeout_ms)
            return TIMEOUT;
    }
}

/* After ESC "[": digits and a final byte. */
static int csi(console *c)
{
    int n = 0, b;
    while ((b = rd(c, 50)) >= '0' && b <= '9')
        n = n * 10 + (b - '0');
    int mod = 0;
    if (b == ';') { /* a modifier: Shift-F3 is ESC [ 1 ; 2 R or ESC [ 13 ; 2 ~ */
        while ((b = rd(c, 50)) >= '0' && b <= '9')
            mod = mod * 10 + (b - '0');
    }
    if (b < 0)
        return 27;
    if (mod == 2 && (b == 'R' || (b == '~' && n == 13)))
        return KEY_SF3;
    switch (b) {
    case 'A': return KEY_UP;
    case 'B': return KEY_DOWN;
    case 'C': return KEY_RIGHT;
    case 'D': return KEY_LEFT;
    case 'H': return KEY_HOME;
    case 'F': return KEY_END;
    case 'P': return KEY_F1;
    case 'Q': return KEY_F2;
    case 'R': return KEY_F3;
    case 'S': return KEY_F4;
    case '~':
        switch (n) {
        case 1: case 7: return KEY_HOME;
        case 2: return KEY_INSERT;
        case 3: return KEY_DEL;
        case 4: case 8: return KEY_END;
        case 5: return KEY_PGUP;
        case 6: return KEY_PGDN;
        case 11: return KEY_F1;
        case 12: return KEY_F2;
        case 13: return KEY_F3;
        case 14: return KEY_F4;
        case 15: return KEY_F5;
        case 17: return KEY_F6;
        case 18: return KEY_F7;
        case 19: return KEY_F8;
        case 20: return KEY_F9;
        case 25: return KEY_SF3; /* the Linux console's Shift-F3 */
        case 21: return KEY_F10;
        case 23: return KEY_F11;
        case 24: return KEY_F12;
        default: return 0; /* a key the console does not use */
        }
    default:
        return 0;
    }
}

int con_key(console *c)
{
    return con_key_timeout(c, -1);
}

int con_key_timeout(console *c, int timeout_ms)
{
    int b = rd(c, timeout_ms);
    if (b == TIMEOUT)
        return CON_TIMEOUT;
    if (c->win_key) { /* the window's keys come as the firmware's codes */
        c->win_key = 0;
        return b == 145 + 2 + 64 ? KEY_SF3 : b == 13 ? '\r' : b;
    }
    if (!c->tty && !c->decode)
        return b;
    if (b == 0x7f)
        return 8; /* a terminal's Backspace key sends DEL */
    if (b != 27)
        return b;
    int b2 = rd(c, 50);
    if (b2 == TIMEOUT || b2 == CON_EOF)
        return 27;
    if (b2 == '[')
        return csi(c);
    if (b2 == 'O') {
        int b3 = rd(c, 50);
        switch (b3) {
        case 'P': return KEY_F1;
        case 'Q': return KEY_F2;
        case 'R': return KEY_F3;
        case 'S': return KEY_F4;
        case 'H': return KEY_HOME;
        case 'F': return KEY_END;
        case 'A': return KEY_UP;
        case 'B': return KEY_DOWN;
        case 'C': return KEY_RIGHT;
        case 'D': return KEY_LEFT;
        default: return 0;
        }
    }
    return 0; /* Alt-something: ignored */
}

/* Plain lines from a pipe or file: bytes up to "\n" ("\r" and other
 * control bytes dropped); bytes
 * past the line limit are kept up to a bound so the interpreter can say the
 * line is too long, the rest of the line is dropped. */
static int plain_line(console *c, char *buf, int cap)
{
    int n = 0, b, any = 0;
    while ((b = rd(c, -1)) != CON_EOF) {
        any = 1;
        if (b == '\n')
            break;
        if (b == '\r')
            continue;
        /* control and 8-bit bytes are no part of a command line: dropped
         * (a NUL must not cut the line short) */
        if ((b < 32 && b != '\t') || b > 126)
            continue;
        if (n < cap)
            buf[n++] = (char)b;
    }
    buf[n] = 0;
    return (!any && b == CON_EOF) ? CON_EOF : n;
}

static void add_history(console *c, const char *s)
{
    if (!*s || (c->nhist && strcmp(c->hist[c->nhist - 1], s) == 0))
        return;
    char *d = strdup(s);
    if (!d)
        return;
    if (c->nhist == CON_HISTORY) {
        free(c->hist[0]);
        memmove(c->hist, c->hist + 1, (CON_HISTORY - 1) * sizeof c->hist[0]);
        c->nhist--;
    }
    c->hist[c->nhist++] = d;
}

/* Redraw the edited line after the prompt and put the cursor at pos: on
 * the terminal with VT100 moves, on the window's screen console by
 * printing the line again where it began (the screen has no cursor to
 * move, so pos is not shown there). */
static void redraw(console *c, const char *buf, int len, int pos, int promptlen)
{
    if (c->tty) {
        char seq[32];
        snprintf(seq, sizeof seq, "\r\033[%dC", promptlen);
        fputs(promptlen ? seq : "\r", stdout);
        fwrite(buf, 1, (size_t)len, stdout);
        fputs("\033[K", stdout);
        if (len > pos) {
            snprintf(seq, sizeof seq, "\033[%dD", len - pos);
            fputs(seq, stdout);
        }
    }
    if (window_of(c)) {
        bind_ctx *b = c->cfg.bind;
        bind_print_at(b, c->line_x, c->line_y);
        bind_print(b, buf, (size_t)len);
        for (int i = len; i < c->line_shown; i++)
            bind_print(b, " ", 1);
        c->line_shown = len;
    }
}

/* The end of an edited line: a new line on the terminal and the screen;
 * stdout that is no terminal gets the line itself (the window's keys),
 * so it reads as a transcript. */
static void line_done(console *c, const char *buf, int len)
{
    if (!c->tty)
        fwrite(buf, 1, (size_t)len, stdout);
    fputs("\n", stdout);
    if (window_of(c))
        bind_print(c->cfg.bind, "\n", 1);
}

/* The text function key k types: the firmware's fixed commands, or the
 * OPTION F1 / F5-F9 text ("" when there is none). */
static const char *function_key(const console *c, int k)
{
    switch (k) {
    case KEY_F2: return "RUN\r";
    case KEY_F3: return "LIST\r";
    case KEY_F4: return "EDIT\r";
    case KEY_F10: return "AUTOSAVE\r";
    case KEY_F11: return "XMODEM RECEIVE\r"; /* which says it needs the device */
    case KEY_F12: return "XMODEM SEND\r";
    default: return c->opt.fkey[k - KEY_F1 + 1];
    }
}

/* Queues s as typed keys ("\r\n" one Enter). */
static void inject(console *c, const char *s)
{
    int n = 0;
    char prev = 0;
    for (const char *p = s; *p && n < (int)sizeof c->inject; p++) {
        if (!(*p == '\n' && prev == '\r'))
            c->inject[n++] = *p == '\n' ? '\r' : *p;
        prev = *p;
    }
    c->inj_pos = 0;
    c->inj_len = n;
}

int con_readline(console *c, char *buf, int promptlen)
{
    if (!c->tty && !window_of(c)) {
        /* read a little past the limit: such a line is reported too long */
        static const int over = CON_LINE_MAX + 1;
        char tmp[CON_LINE_MAX + 2];
        int n = plain_line(c, tmp, over);
        if (n < 0)
            return n;
        memcpy(buf, tmp, (size_t)n + 1);
        return n;
    }
    con_term_raw(c, 1);
    c->line_x = c->cfg.bind->gfx.cursor_x; /* where the line starts on the screen */
    c->line_y = c->cfg.bind->gfx.cursor_y;
    c->line_shown = 0;
    int len = 0, pos = 0, h = c->nhist;
    char saved[CON_LINE_MAX + 1] = "";
    buf[0] = 0;
    for (;;) {
        int injected = c->inj_pos < c->inj_len; /* a function key's text: no keys in it */
        int k = injected ? (unsigned char)c->inject[c->inj_pos++] : con_key(c);
        if (k == CON_EOF || (k == 4 && len == 0)) {
            line_done(c, buf, 0);
            con_term_raw(c, 0);
            return CON_EOF;
        }
        if (k == 3) { /* Ctrl-C: the line is dropped */
            line_done(c, buf, 0);
            con_term_raw(c, 0);
            return CON_INTR;
        }
        if (k == '\r' || k == '\n')
            break;
        /* the function keys type their text (manual, Appendix H) */
        if (!injected && k >= KEY_F1 && k <= KEY_F12) {
            const char *fk = function_key(c, k);
            if (k == KEY_F5 && !*fk) { /* clear the screen; the caller shows the prompt */
                line_done(c, buf, 0);
                con_term_raw(c, 0);
                return CON_CLEAR;
            }
            inject(c, fk);
            continue;
        }
        switch (k) {
        case 8:
            if (pos > 0) {
                memmove(buf + pos - 1, buf + pos, (size_t)(len - pos));
                pos--, len--;
            }
            break;
        case KEY_DEL:
            if (pos < len) {
                memmove(buf + pos, buf + pos + 1, (size_t)(len - pos - 1));
                len--;
            }
            break;
        case KEY_LEFT:
            if (pos > 0)
                pos--;
            break;
        case KEY_RIGHT:
            if (pos < len)
                pos++;
            break;
        case KEY_HOME:
            pos = 0;
            break;
        case KEY_END:
            pos = len;
            break;
        case KEY_INSERT:
            c->insert = !c->insert;
            break;
        case KEY_UP:
        case KEY_DOWN:
            if (k == KEY_UP && h > 0) {
                if (h == c->nhist) {
                    memcpy(saved, buf, (size_t)len);
                    saved[len] = 0;
                }
                h--;
            } else if (k == KEY_DOWN && h < c->nhist) {
                h++;
            } else {
                break;
            }
            snprintf(buf, CON_LINE_MAX + 1, "%s", h < c->nhist ? c->hist[h] : saved);
            len = pos = (int)strlen(buf);
            break;
        default:
            if (k >= 32 && k < 127) {
                if (c->insert || pos == len) {
                    if (len >= CON_LINE_MAX)
                        break; /* the line is full: the key is ignored */
                    memmove(buf + pos + 1, buf + pos, (size_t)(len - pos));
                    len++;
                }
                buf[pos++] = (char)k;
            }
            break;
        }
        buf[len] = 0;
        redraw(c, buf, len, pos, promptlen);
    }
    buf[len] = 0;
    line_done(c, buf, len);
    con_term_raw(c, 0);
    add_history(c, buf);
    return len;
}
