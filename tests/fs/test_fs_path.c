/* test_fs_path.c - BASIC names to drive paths (no host access): the
 * firmware's rules from misc/FileIO.c and core/MMBasic.c getFstring, and
 * the manual's wildcard examples. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <string.h>

#include "fs.h"

static fs_ctx fs;

static int setup(void **state)
{
    (void)state;
    fs_init(&fs);
    return 0;
}

static fs_err parse(const char *s, fs_path *p)
{
    return fs_parse(&fs, s, strlen(s), p);
}

static void expect_path(const char *in, int drive, const char *rel)
{
    fs_path p;
    fs_err e = parse(in, &p);
    if (e != FS_OK)
        fail_msg("%s: error %d", in, (int)e);
    assert_int_equal(p.drive, drive);
    assert_string_equal(p.rel, rel);
}

static void starts_on_b_root(void **state)
{
    (void)state;
    char buf[FS_NAME_MAX + 4];
    fs_cwd_text(&fs, buf);
    assert_string_equal(buf, "B:/");
    expect_path("x.txt", 1, "/x.txt");
}

static void back_slashes_are_slashes(void **state)
{
    (void)state;
    expect_path("dir\\sub\\f.bas", 1, "/dir/sub/f.bas");
    expect_path("\\f.bas", 1, "/f.bas");
}

static void drive_prefixes(void **state)
{
    (void)state;
    expect_path("A:x", 0, "/x");
    expect_path("a:/x", 0, "/x");
    expect_path("A:", 0, "/");
    expect_path("b:\\dir", 1, "/dir");
}

static void dots_resolve_and_clamp_at_the_root(void **state)
{
    (void)state;
    expect_path("a/./b/../c", 1, "/a/c");
    expect_path("../../etc/passwd", 1, "/etc/passwd");
    expect_path("/../../../..", 1, "/");
    expect_path("A:/../../x", 0, "/x");
    expect_path("a//b///c/", 1, "/a/b/c");
    expect_path(".", 1, "/");
}

static void relative_names_start_at_the_drives_cwd(void **state)
{
    (void)state;
    strcpy(fs.cwd[1], "/games/maze");
    strcpy(fs.cwd[0], "/data");
    expect_path("lvl1.dat", 1, "/games/maze/lvl1.dat");
    expect_path("..", 1, "/games");
    expect_path("../../../..", 1, "/");
    expect_path("/top", 1, "/top");
    /* getFstring makes "A:f" "A:/f": a drive prefix always means its root */
    expect_path("A:f", 0, "/f");
    expect_path("A:", 0, "/");
    expect_path("A:/f", 0, "/f");
}

static void refused_characters(void **state)
{
    (void)state;
    fs_path p;
    const char *bad[] = {"ab:c", "x\"y", "x<y", "x>y", "x|y", "D:/x", "12:30:00.log"};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++)
        assert_int_equal(parse(bad[i], &p), FS_ERR_NAME_CHAR);
    assert_int_equal(fs_parse(&fs, "ab\0c", 4, &p), FS_ERR_NAME_CHAR);
    /* a C: drive exists only on USB builds */
    assert_int_equal(parse("C:/x", &p), FS_ERR_BAD_DISK);
}

static void name_length_limits(void **state)
{
    (void)state;
    char name[300];
    fs_path p;
    memset(name, 'n', 127);
    name[127] = 0;
    /* 127 characters is the limit of the string (FF_MAX_LFN) */
    assert_int_equal(parse(name, &p), FS_OK);
    assert_int_equal(strlen(p.rel), 128);
    memset(name, 'n', 128);
    name[128] = 0;
    assert_int_equal(parse(name, &p), FS_ERR_NAME_LONG);
    /* "A:x" grows to "A:/x" before the count */
    memset(name, 'n', 127);
    memcpy(name, "A:", 2);
    name[126] = 0;
    assert_int_equal(parse(name, &p), FS_OK);
    name[126] = 'n';
    name[127] = 0;
    assert_int_equal(parse(name, &p), FS_ERR_NAME_LONG);
    /* the cwd counts: a deep cwd and a short name */
    memset(fs.cwd[1], 'd', 120);
    fs.cwd[1][0] = '/';
    fs.cwd[1][120] = 0;
    assert_int_equal(parse("abcdefgh", &p), FS_ERR_PATH_LONG);
    assert_int_equal(parse("abcdefg", &p), FS_OK);
    /* the folder with "B:" must fit in 127 */
    memset(fs.cwd[1], 'd', 126);
    fs.cwd[1][0] = '/';
    fs.cwd[1][126] = 0;
    assert_int_equal(parse("x", &p), FS_ERR_PATH_LONG);
    fs.cwd[1][125] = 0;
    assert_int_equal(parse("x", &p), FS_OK);
    assert_int_equal(parse("/abcdefgh", &p), FS_OK);
}

static void patterns_split_at_the_last_slash(void **state)
{
    (void)state;
    fs_path d;
    char pat[FS_NAME_MAX + 1];
    assert_int_equal(fs_parse_pattern(&fs, "*.bas", 5, &d, pat), FS_OK);
    assert_string_equal(d.rel, "/");
    assert_string_equal(pat, "*.bas");
    assert_int_equal(fs_parse_pattern(&fs, "mydir/*", 7, &d, pat), FS_OK);
    assert_string_equal(d.rel, "/mydir");
    assert_string_equal(pat, "*");
    assert_int_equal(fs_parse_pattern(&fs, "A:/*.txt", 8, &d, pat), FS_OK);
    assert_int_equal(d.drive, 0);
    assert_string_equal(d.rel, "/");
    assert_string_equal(pat, "*.txt");
    assert_int_equal(fs_parse_pattern(&fs, "A:", 2, &d, pat), FS_OK);
    assert_int_equal(d.drive, 0);
    assert_string_equal(pat, "*");
    assert_int_equal(fs_parse_pattern(&fs, "/sub/", 5, &d, pat), FS_OK);
    assert_string_equal(d.rel, "/sub");
    assert_string_equal(pat, "*");
    /* the manual: wildcards in the path are an error */
    assert_int_equal(fs_parse_pattern(&fs, "d*/x", 4, &d, pat), FS_ERR_BAD_NAME);
}

static void wildcards_as_the_manual_lists_them(void **state)
{
    (void)state;
    assert_true(fs_match("*", "anything.txt"));
    assert_true(fs_match("*.TXT", "notes.txt"));
    assert_false(fs_match("*.TXT", "notes.txt.bak"));
    assert_true(fs_match("E*.*", "elf.bas"));
    assert_false(fs_match("E*.*", "elf"));
    assert_true(fs_match("X?X.*", "xax.dat"));
    assert_false(fs_match("X?X.*", "xaax.dat"));
    /* "*.*" does not find names without an extension */
    assert_false(fs_match("*.*", "README"));
    assert_true(fs_match("*.*", "a.b"));
    assert_true(fs_match("a*b*c", "aXXbYYc"));
    assert_false(fs_match("a*b*c", "aXXbYY"));
    assert_true(fs_match("??", "ab"));
    assert_false(fs_match("??", "a"));
    assert_false(fs_match("??", "abc"));
}

static void error_texts_follow_the_drive(void **state)
{
    (void)state;
    assert_string_equal(fs_message(&fs, FS_ERR_NO_FILE, 0), "Could not find the file");
    assert_string_equal(fs_message(&fs, FS_ERR_NO_FILE, 1), "Could not find the file");
    assert_string_equal(fs_message(&fs, FS_ERR_EXISTS, 0), "Entry already exists");
    assert_string_equal(fs_message(&fs, FS_ERR_EXISTS, 1),
                        "Access denied due to prohibited access");
    assert_string_equal(fs_message(&fs, FS_ERR_NOT_EMPTY, 0), "Dir is not empty");
    assert_string_equal(fs_message(&fs, FS_ERR_NAME_LONG, 1), "Filename > 127 characters");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(starts_on_b_root, setup),
        cmocka_unit_test_setup(back_slashes_are_slashes, setup),
        cmocka_unit_test_setup(drive_prefixes, setup),
        cmocka_unit_test_setup(dots_resolve_and_clamp_at_the_root, setup),
        cmocka_unit_test_setup(relative_names_start_at_the_drives_cwd, setup),
        cmocka_unit_test_setup(refused_characters, setup),
        cmocka_unit_test_setup(name_length_limits, setup),
        cmocka_unit_test_setup(patterns_split_at_the_last_slash, setup),
        cmocka_unit_test_setup(wildcards_as_the_manual_lists_them, setup),
        cmocka_unit_test_setup(error_texts_follow_the_drive, setup),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
