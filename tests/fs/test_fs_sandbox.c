/* test_fs_sandbox.c - src/fs on real folders: every escape attempt is
 * refused and nothing outside the drive folders is read, written or
 * removed; B: finds names without case, A: does not; the operations. */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "fs.h"

static char top[256], dira[300], dirb[300], outside[300];
static fs_ctx fs;

static void put(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static char *slurp(const char *path)
{
    static char buf[4096];
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = 0;
    fclose(f);
    return buf;
}

static int rm_tree(const char *p)
{
    struct stat st;
    if (lstat(p, &st) != 0)
        return 0;
    if (S_ISDIR(st.st_mode)) {
        DIR *d = opendir(p);
        struct dirent *de;
        while (d && (de = readdir(d))) {
            if (!strcmp(de->d_name, ".") || !strcmp(de->d_name, ".."))
                continue;
            char c[1024];
            snprintf(c, sizeof c, "%s/%s", p, de->d_name);
            rm_tree(c);
        }
        if (d)
            closedir(d);
        return rmdir(p);
    }
    return unlink(p);
}

static int setup(void **state)
{
    (void)state;
    const char *t = getenv("TMPDIR");
    snprintf(top, sizeof top, "%s/rmfsXXXXXX", t && *t ? t : "/tmp");
    if (!mkdtemp(top))
        return -1;
    snprintf(dira, sizeof dira, "%s/A", top);
    snprintf(dirb, sizeof dirb, "%s/B", top);
    snprintf(outside, sizeof outside, "%s/outside", top);
    mkdir(dira, 0777);
    mkdir(dirb, 0777);
    mkdir(outside, 0777);
    char p[600];
    snprintf(p, sizeof p, "%s/secret", outside);
    put(p, "secret\n");
    fs_init(&fs);
    fs_set_root(&fs, 0, dira, 0);
    fs_set_root(&fs, 1, dirb, 0);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    fs_free(&fs);
    rm_tree(top);
    return 0;
}

static fs_path path(const char *s)
{
    fs_path p;
    assert_int_equal(fs_parse(&fs, s, strlen(s), &p), FS_OK);
    return p;
}

static char *in(const char *dir, const char *name)
{
    static char b[2][700];
    static int k;
    k ^= 1;
    snprintf(b[k], sizeof b[k], "%s/%s", dir, name);
    return b[k];
}

/* The outside folder still holds exactly "secret" with its text. */
static void outside_untouched(void)
{
    assert_string_equal(slurp(in(outside, "secret")), "secret\n");
    DIR *d = opendir(outside);
    int n = 0;
    struct dirent *de;
    while ((de = readdir(d)))
        n += de->d_name[0] != '.';
    closedir(d);
    assert_int_equal(n, 1);
}

static void dot_dot_cannot_climb_out(void **state)
{
    (void)state;
    fs_err e;
    fs_path p = path("../outside/secret");
    assert_string_equal(p.rel, "/outside/secret");
    assert_null(fs_open(&fs, &p, "r", &e));
    assert_int_equal(e, FS_ERR_NO_PATH);
    p = path("../../../../../../etc/passwd");
    assert_null(fs_open(&fs, &p, "r", &e));
    assert_true(e == FS_ERR_NO_PATH || e == FS_ERR_NO_FILE);
    /* writing there makes nothing outside either */
    p = path("../new.txt");
    FILE *f = fs_open(&fs, &p, "w", &e);
    assert_non_null(f);
    fclose(f);
    assert_int_equal(access(in(dirb, "new.txt"), F_OK), 0);
    assert_int_equal(access(in(top, "new.txt"), F_OK), -1);
    outside_untouched();
}

static void absolute_host_paths_are_drive_relative(void **state)
{
    (void)state;
    char name[600];
    snprintf(name, sizeof name, "%s/secret", outside);
    fs_path p = path(name);
    fs_err e;
    assert_null(fs_open(&fs, &p, "r", &e));
    assert_int_equal(e, FS_ERR_NO_PATH);
    outside_untouched();
}

static void symlinks_out_are_refused(void **state)
{
    (void)state;
    fs_err e;
    assert_int_equal(symlink(outside, in(dirb, "out")), 0);
    assert_int_equal(symlink(in(outside, "secret"), in(dirb, "s.txt")), 0);
    assert_int_equal(symlink(in(outside, "made"), in(dirb, "dangling")), 0);
    fs_path p = path("out/secret");
    assert_null(fs_open(&fs, &p, "r", &e));
    assert_int_equal(e, FS_ERR_DENIED);
    assert_null(fs_open(&fs, &p, "w", &e));
    assert_int_equal(e, FS_ERR_DENIED);
    assert_int_equal(fs_remove(&fs, &p), FS_ERR_DENIED);
    p = path("s.txt");
    assert_null(fs_open(&fs, &p, "r", &e));
    assert_int_equal(e, FS_ERR_DENIED);
    assert_null(fs_open(&fs, &p, "a", &e));
    assert_int_equal(e, FS_ERR_DENIED);
    assert_null(fs_host_path(&fs, &p, 1, &e));
    /* a link whose target does not exist yet is not created through */
    p = path("dangling");
    assert_null(fs_open(&fs, &p, "w", &e));
    assert_int_equal(e, FS_ERR_DENIED);
    p = path("out/newfile");
    assert_null(fs_open(&fs, &p, "w", &e));
    assert_int_equal(e, FS_ERR_DENIED);
    p = path("out/newdir");
    assert_int_equal(fs_mkdir(&fs, &p), FS_ERR_DENIED);
    p = path("out");
    assert_int_equal(fs_chdir(&fs, &p), FS_ERR_DENIED);
    fs_path to = path("copied");
    p = path("s.txt");
    assert_int_equal(fs_copy(&fs, &p, &to), FS_ERR_DENIED);
    fs_path from = path("x.txt");
    put(in(dirb, "x.txt"), "x");
    to = path("out/moved");
    assert_int_equal(fs_rename(&fs, &from, &to), FS_ERR_DENIED);
    /* a listing does not show them */
    fs_path root = path("/");
    fs_list l;
    assert_int_equal(fs_list_dir(&fs, &root, "*", FS_LIST_FILES | FS_LIST_DIRS, &l), FS_OK);
    assert_int_equal(l.n, 1);
    assert_string_equal(l.e[0].name, "x.txt");
    fs_list_free(&l);
    outside_untouched();
}

static void symlinks_inside_are_followed(void **state)
{
    (void)state;
    mkdir(in(dirb, "real"), 0777);
    put(in(dirb, "real/f.txt"), "inside");
    assert_int_equal(symlink("real", in(dirb, "alias")), 0);
    fs_err e;
    fs_path p = path("alias/f.txt");
    FILE *f = fs_open(&fs, &p, "r", &e);
    assert_non_null(f);
    char buf[16] = {0};
    assert_int_equal(fread(buf, 1, sizeof buf, f), 6);
    fclose(f);
    assert_string_equal(buf, "inside");
}

static void fifos_and_devices_are_refused(void **state)
{
    (void)state;
    assert_int_equal(mkfifo(in(dirb, "pipe"), 0666), 0);
    fs_err e;
    fs_path p = path("pipe");
    assert_null(fs_open(&fs, &p, "r", &e)); /* and does not hang */
    assert_int_equal(e, FS_ERR_DENIED);
    assert_null(fs_open(&fs, &p, "w", &e));
    assert_int_equal(e, FS_ERR_DENIED);
    /* a device reached by a link is outside anyway; also refused as a device */
    assert_int_equal(symlink("/dev/zero", in(dirb, "zero")), 0);
    p = path("zero");
    assert_null(fs_open(&fs, &p, "r", &e));
    assert_int_equal(e, FS_ERR_DENIED);
}

static void b_ignores_case_a_does_not(void **state)
{
    (void)state;
    put(in(dirb, "Hello.TXT"), "b");
    put(in(dira, "Hello.TXT"), "a");
    mkdir(in(dirb, "Levels"), 0777);
    put(in(dirb, "Levels/One.dat"), "1");
    fs_err e;
    fs_path p = path("hello.txt");
    FILE *f = fs_open(&fs, &p, "r", &e);
    assert_non_null(f);
    fclose(f);
    p = path("LEVELS/one.DAT");
    f = fs_open(&fs, &p, "r", &e);
    assert_non_null(f);
    fclose(f);
    /* writing a name in another case rewrites the same file */
    p = path("HELLO.txt");
    f = fs_open(&fs, &p, "w", &e);
    assert_non_null(f);
    fputs("new", f);
    fclose(f);
    assert_string_equal(slurp(in(dirb, "Hello.TXT")), "new");
    assert_int_equal(access(in(dirb, "HELLO.txt"), F_OK), -1);
    p = path("A:hello.txt");
    assert_null(fs_open(&fs, &p, "r", &e));
    assert_int_equal(e, FS_ERR_NO_FILE);
    p = path("A:Hello.TXT");
    f = fs_open(&fs, &p, "r", &e);
    assert_non_null(f);
    fclose(f);
}

static void operations(void **state)
{
    (void)state;
    fs_path d = path("sub");
    assert_int_equal(fs_mkdir(&fs, &d), FS_OK);
    assert_int_equal(fs_mkdir(&fs, &d), FS_ERR_EXISTS);
    assert_int_equal(fs_chdir(&fs, &d), FS_OK);
    char cwd[FS_NAME_MAX + 4];
    fs_cwd_text(&fs, cwd);
    assert_string_equal(cwd, "B:/sub");
    fs_err e;
    fs_path f = path("f.txt");
    assert_string_equal(f.rel, "/sub/f.txt");
    FILE *fp = fs_open(&fs, &f, "w", &e);
    fputs("12345", fp);
    fclose(fp);
    fs_info st;
    assert_int_equal(fs_stat(&fs, &f, &st), FS_OK);
    assert_int_equal(st.size, 5);
    assert_false(st.is_dir);
    fs_path g = path("/g.txt");
    assert_int_equal(fs_copy(&fs, &f, &g), FS_OK);
    assert_string_equal(slurp(in(dirb, "g.txt")), "12345");
    assert_int_equal(fs_copy(&fs, &f, &f), FS_ERR_SAME);
    fs_path h = path("/h.txt");
    assert_int_equal(fs_rename(&fs, &g, &h), FS_OK);
    assert_int_equal(fs_rename(&fs, &f, &h), FS_ERR_EXISTS);
    fs_path up = path("..");
    assert_int_equal(fs_chdir(&fs, &up), FS_OK);
    assert_int_equal(fs_rmdir(&fs, &d), FS_ERR_NOT_EMPTY);
    assert_int_equal(fs_remove(&fs, &f), FS_OK);
    assert_int_equal(fs_remove(&fs, &f), FS_ERR_NO_FILE);
    assert_int_equal(fs_rmdir(&fs, &d), FS_OK);
    fs_path missing = path("nope/x.txt");
    assert_null(fs_open(&fs, &missing, "w", &e));
    assert_int_equal(e, FS_ERR_NO_PATH);
    fs_path file_as_dir = path("h.txt/x");
    assert_null(fs_open(&fs, &file_as_dir, "r", &e));
    assert_int_equal(e, FS_ERR_NO_PATH);
    assert_int_equal(fs_chdir(&fs, &h), FS_ERR_NO_PATH);
    /* a copy onto an existing file that fails leaves it as it was */
    put(in(dirb, "keep.txt"), "old");
    fs_path keep = path("keep.txt"), none = path("none.txt");
    assert_int_equal(fs_copy(&fs, &none, &keep), FS_ERR_NO_FILE);
    assert_string_equal(slurp(in(dirb, "keep.txt")), "old");
}

static void listing_sorted_and_filtered(void **state)
{
    (void)state;
    put(in(dirb, "b.bas"), "");
    put(in(dirb, "A.bas"), "");
    put(in(dirb, "c.txt"), "");
    put(in(dirb, "README"), "");
    mkdir(in(dirb, "dir.bas"), 0777);
    fs_path root = path("/");
    fs_list l;
    assert_int_equal(fs_list_dir(&fs, &root, "*.bas", FS_LIST_FILES, &l), FS_OK);
    assert_int_equal(l.n, 2);
    assert_string_equal(l.e[0].name, "A.bas");
    assert_string_equal(l.e[1].name, "b.bas");
    fs_list_free(&l);
    assert_int_equal(fs_list_dir(&fs, &root, "*.*", FS_LIST_FILES | FS_LIST_DIRS, &l), FS_OK);
    assert_int_equal(l.n, 4); /* not README */
    fs_list_free(&l);
    assert_int_equal(fs_list_dir(&fs, &root, "*", FS_LIST_DIRS, &l), FS_OK);
    assert_int_equal(l.n, 1);
    assert_string_equal(l.e[0].name, "dir.bas");
    fs_list_free(&l);
}

static void format_empties_only_the_a_folder(void **state)
{
    (void)state;
    put(in(dira, "f"), "x");
    mkdir(in(dira, "d"), 0777);
    put(in(dira, "d/g"), "y");
    assert_int_equal(symlink(outside, in(dira, "link")), 0);
    put(in(dirb, "keep"), "z");
    assert_int_equal(fs_format(&fs, 0), FS_OK);
    DIR *d = opendir(dira);
    struct dirent *de;
    int n = 0;
    while ((de = readdir(d)))
        n += de->d_name[0] != '.';
    closedir(d);
    assert_int_equal(n, 0);
    assert_string_equal(slurp(in(dirb, "keep")), "z");
    outside_untouched();
}

static void missing_drive_folder(void **state)
{
    (void)state;
    fs_set_root(&fs, 0, in(top, "no/such"), 0);
    fs_path p = path("A:/x");
    fs_err e;
    assert_null(fs_open(&fs, &p, "w", &e));
    assert_int_equal(e, FS_ERR_NO_DRIVE);
    /* made on first use when asked */
    fs_set_root(&fs, 0, in(top, "made/A"), 1);
    FILE *f = fs_open(&fs, &p, "w", &e);
    assert_non_null(f);
    fclose(f);
    assert_int_equal(access(in(top, "made/A/x"), F_OK), 0);
}

int main(void)
{
#define T(f) cmocka_unit_test_setup_teardown(f, setup, teardown)
    const struct CMUnitTest tests[] = {
        T(dot_dot_cannot_climb_out),
        T(absolute_host_paths_are_drive_relative),
        T(symlinks_out_are_refused),
        T(symlinks_inside_are_followed),
        T(fifos_and_devices_are_refused),
        T(b_ignores_case_a_does_not),
        T(operations),
        T(listing_sorted_and_filtered),
        T(format_empties_only_the_a_folder),
        T(missing_drive_folder),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
