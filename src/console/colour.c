/* colour.c - OPTION COLOURCODE: which colour the editor gives each
 * character of a line. The rules are the firmware 6.03 editor's, seen from
 * outside: a comment (' or REM) runs to the end of the line, a string from
 * its opening to its closing quote, a number (a digit, &, or a sign or
 * point before a digit, where no name is being typed) through its digits,
 * hex letters, O, H and points, a keyword (a command or function word, the
 * firmware's few extra words, an MM. name) through its name characters and
 * '$'. The character that ends a number or a keyword is plain and starts
 * nothing itself; inside a name (after a letter) no keyword or number
 * starts; a name character keeps the colour before it, anything else is
 * plain. A line starting with slash-star opens a block comment that ends
 * after star-slash. */
#include "console_int.h"

#include <ctype.h>
#include <string.h>
#include <strings.h>

static int namechar(int ch)
{
    return isalnum(ch) || ch == '_' || ch == '.';
}

/* Words coloured as keywords that are not in the command and function
 * tables: the firmware's list of common words, the functions the
 * tokeniser folds into others, and the MM. names. */
static const char *const extra[] = {
    "SELECT", "INTEGER", "FLOAT", "STRING", "DISPLAY", "SDCARD", "OUTPUT",
    "APPEND", "WRITE", "SLAVE", "TARGET", "PROGRAM", "BIN$", "OCT$", "HEX$",
    "LCASE$", "UCASE$", "LEFT$", "RIGHT$", "MIN", "MAX", "MM.INFO$",
    "MM.HRES", "MM.VRES", "MM.VER", "MM.I2C", "MM.FONTHEIGHT", "MM.FONTWIDTH",
    "MM.PS2", "MM.HPOS", "MM.VPOS", "MM.ONEWIRE", "MM.ERRNO", "MM.ERRMSG$",
    "MM.WATCHDOG", "MM.DEVICE$", "MM.CMDLINE$", "MM.FLAGS", "MM.DISPLAY",
    "MM.WIDTH", "MM.HEIGHT", "MM.PERSISTENT", "MM.CODE",
};

/* The words after OPTION or GUI that are keywords there. */
static const char *const second[] = {
    "BASE", "EXPLICIT", "DEFAULT", "BREAK", "AUTORUN", "BAUDRATE", "DISPLAY",
};

static int in_list(const char *const *list, size_t n, const char *w, size_t len)
{
    for (size_t i = 0; i < n; i++)
        if (strlen(list[i]) == len && strncasecmp(list[i], w, len) == 0)
            return 1;
    return 0;
}

/* Is w (len bytes) a keyword: with its '$' (has_dollar) or without it. */
static int keyword(const char *w, size_t len, int second_word)
{
    if (con_keyword(w, len) || in_list(extra, sizeof extra / sizeof *extra, w, len))
        return 1;
    return second_word && in_list(second, sizeof second / sizeof *second, w, len);
}

void con_colour_line(const char *s, size_t n, unsigned char *cls, int *block)
{
    int cur = CC_NORMAL, intext = 0;
    size_t second_at = (size_t)-1; /* where OPTION's / GUI's second word starts */
    size_t i = 0;
    if (!*block && n >= 2 && s[0] == '/' && s[1] == '*')
        *block = 1;
    while (i < n) {
        unsigned char ch = (unsigned char)s[i];
        if (*block) {
            cls[i] = CC_COMMENT;
            if (ch == '*' && i + 1 < n && s[i + 1] == '/') {
                cls[++i] = CC_COMMENT;
                *block = 0;
                cur = CC_COMMENT; /* until something resets it */
            }
            i++;
            continue;
        }
        if (ch == '\'') { /* a comment: the rest of the line */
            while (i < n)
                cls[i++] = CC_COMMENT;
            break;
        }
        if (ch == '"') { /* a string, both quotes included */
            cls[i++] = CC_QUOTE;
            while (i < n && s[i] != '"')
                cls[i++] = CC_QUOTE;
            if (i < n)
                cls[i++] = CC_QUOTE;
            cur = CC_QUOTE;
            continue;
        }
        if (!intext) {
            int num = isdigit(ch) || ch == '&' ||
                      ((ch == '-' || ch == '+' || ch == '.') && i + 1 < n &&
                       isdigit((unsigned char)s[i + 1]));
            if (!num) { /* eight hex digits alone (a CFunction's data) */
                size_t k = 0;
                while (k < 8 && i + k < n && isxdigit((unsigned char)s[i + k]))
                    k++;
                num = k == 8 && (i + 8 == n || s[i + 8] == ' ' || s[i + 8] == '\'');
            }
            if (num) {
                cls[i++] = CC_NUMBER;
                while (i < n && (isxdigit((unsigned char)s[i]) || s[i] == '.' ||
                                 toupper((unsigned char)s[i]) == 'O' ||
                                 toupper((unsigned char)s[i]) == 'H'))
                    cls[i++] = CC_NUMBER;
                cur = CC_NORMAL;
                if (i < n && s[i] != '"' && s[i] != '\'')
                    cls[i++] = CC_NORMAL; /* the end of the number starts nothing */
                continue;
            }
        }
        if (namechar(ch) && !intext) {
            size_t e = i;
            while (e < n && namechar((unsigned char)s[e]))
                e++;
            size_t we = e < n && s[e] == '$' ? e + 1 : e;
            int kw = keyword(s + i, we - i, i == second_at) ||
                     (we != e && keyword(s + i, e - i, i == second_at));
            if (kw && e - i == 3 && strncasecmp(s + i, "REM", 3) == 0) {
                while (i < n)
                    cls[i++] = CC_COMMENT;
                break;
            }
            if (kw) {
                if ((e - i == 6 && strncasecmp(s + i, "OPTION", 6) == 0) ||
                    (e - i == 3 && strncasecmp(s + i, "GUI", 3) == 0)) {
                    second_at = e;
                    while (second_at < n && s[second_at] == ' ')
                        second_at++;
                }
                while (i < n && (namechar((unsigned char)s[i]) || s[i] == '$'))
                    cls[i++] = CC_KEYWORD;
                cur = CC_NORMAL;
                if (i < n && s[i] != '"' && s[i] != '\'')
                    cls[i++] = CC_NORMAL; /* the end of the keyword starts nothing */
                continue;
            }
        }
        if (namechar(ch)) {
            intext = 1; /* a name: its characters keep the colour before them */
        } else {
            intext = 0;
            cur = CC_NORMAL;
        }
        cls[i++] = (unsigned char)cur;
    }
}
