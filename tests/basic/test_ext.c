/* test_ext.c - the extension API seen by an embedder: a fake command and
 * fake functions registered on a VM, argument parsing, errors raised from
 * handlers (and trapped by ON ERROR), whole-array access, statement budget,
 * break, and two programs run one after the other in one process. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "bas.h"

typedef struct capture {
    char out[4096];
    size_t nout;
    char err[1024];
    size_t nerr;
    int polls;
    bas_vm *vm;
    int break_after_polls;
} capture;

static void cap_out(void *ctx, const char *s, size_t n)
{
    capture *c = ctx;
    if (c->nout + n < sizeof c->out) {
        memcpy(c->out + c->nout, s, n);
        c->nout += n;
        c->out[c->nout] = 0;
    }
}

static void cap_err(void *ctx, const char *s, size_t n)
{
    capture *c = ctx;
    if (c->nerr + n < sizeof c->err) {
        memcpy(c->err + c->nerr, s, n);
        c->nerr += n;
        c->err[c->nerr] = 0;
    }
}

static void cap_poll(void *ctx)
{
    capture *c = ctx;
    c->polls++;
    if (c->break_after_polls && c->polls >= c->break_after_polls)
        bas_break(c->vm);
}

static double zero_clock(void *ctx)
{
    (void)ctx;
    return 0;
}

static bas_vm *new_vm(capture *c)
{
    memset(c, 0, sizeof *c);
    bas_host h;
    memset(&h, 0, sizeof h);
    h.ctx = c;
    h.out = cap_out;
    h.err = cap_err;
    h.poll = cap_poll;
    h.now_ms = zero_clock;
    c->vm = bas_new(&h);
    assert_non_null(c->vm);
    return c->vm;
}

/* FAKE: prints what it parsed, so tests can compare text. */
static void fake_cmd(bas_vm *vm, bas_args *a, void *ud)
{
    char line[512];
    int n = 0;
    int *calls = ud;
    (*calls)++;
    if (bas_arg_word(a, "DOOR")) {
        int close = bas_arg_word(a, "CLOSE");
        bas_arg_check(a, 2, 2);
        n = snprintf(line, sizeof line, "door%s %lld %lld", close ? " close" : "",
                     (long long)bas_arg_int(a, 0, 0, 255), (long long)bas_arg_int(a, 1, 0, 255));
    } else if (bas_arg_word(a, "COUNT")) {
        int k = bas_arg_count(a);
        n = snprintf(line, sizeof line, "count %d:", k);
        for (int i = 0; i < k; i++)
            n += snprintf(line + n, sizeof line - (size_t)n, "%d", bas_arg_present(a, i));
    } else if (bas_arg_word(a, "TEXT")) {
        size_t len;
        const char *t = bas_arg_text(a, 3, &len);
        size_t sl;
        const char *s = bas_arg_str(a, 2, &sl);
        n = snprintf(line, sizeof line, "text %.*s word=%d [%.*s] float=%g", (int)len, t,
                     bas_arg_is_word(a, 3), (int)sl, s, bas_arg_float(a, 0));
    } else if (bas_arg_word(a, "HASH")) {
        n = snprintf(line, sizeof line, "hash %d %lld", bas_arg_hash(a, 0),
                     (long long)bas_arg_int(a, 0, 1, 64));
    } else if (bas_arg_word(a, "ANY")) {
        bas_value v = bas_arg_value(a, 0);
        n = snprintf(line, sizeof line, "any %d", (int)v.type);
    } else if (bas_arg_word(a, "ARR")) {
        bas_array arr;
        if (!bas_arg_array(a, 0, &arr))
            bas_error(vm, "Argument %d must be an array", 1);
        n = snprintf(line, sizeof line, "arr %s type=%d ndim=%d dim0=%d count=%zu base=%d",
                     arr.name, (int)arr.type, arr.ndim, arr.dim[0], arr.count, arr.base);
        if (arr.type == BAS_INTEGER)
            for (size_t k = 0; k < arr.count; k++)
                arr.ints[k] = (int64_t)k * 10;
        if (arr.type == BAS_STRING) {
            size_t l;
            const char *s = bas_array_str(&arr, 0, &l);
            n += snprintf(line + n, sizeof line - (size_t)n, " first=%.*s cap=%zu", (int)l, s,
                          arr.stride - 1);
            bas_array_set_str(vm, &arr, 1, "xyz", 3);
        }
    } else if (bas_arg_word(a, "FAIL")) {
        bas_error(vm, "Fake failure %d", 42);
    } else {
        n = snprintf(line, sizeof line, "empty=%d", bas_arg_empty(a));
    }
    line[n++] = '\n';
    (void)vm;
    bas_value v = bas_string(line, (size_t)n);
    /* reuse PRINT's path: the embedder would draw it; here we capture it */
    capture *c = bas_userdata(vm);
    cap_out(c, v.s, v.len);
}

static bas_value fake_fn(bas_vm *vm, bas_args *a, void *ud)
{
    (void)ud;
    if (bas_arg_word(a, "DIST"))
        return bas_float(bas_arg_float(a, 0) / 2);
    bas_arg_check(a, 1, 2);
    if (bas_arg_is_word(a, 0)) {
        size_t len;
        const char *t = bas_arg_text(a, 0, &len);
        if (len == 3 && memcmp(t, "RED", 3) == 0)
            return bas_int(0xFF0000);
        bas_error(vm, "Invalid colour: %.*s", (int)len, t);
    }
    return bas_int(bas_arg_int(a, 0, 0, 255) * 2);
}

static bas_value bare_fn(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a;
    const char *s = ud;
    return bas_string(s, strlen(s));
}

static bas_status run(bas_vm *vm, const char *src)
{
    bas_status st = bas_load(vm, src, strlen(src), "test");
    if (st != BAS_OK)
        return st;
    return bas_run(vm);
}

static int calls;

static bas_vm *fake_vm(capture *c)
{
    bas_vm *vm = new_vm(c);
    bas_set_userdata(vm, c);
    calls = 0;
    assert_int_equal(bas_add_command(vm, "fake", fake_cmd, &calls), 0);
    assert_int_equal(bas_add_function(vm, "FAKE", fake_fn, NULL, BAS_FN_BRACKETS), 0);
    assert_int_equal(bas_add_function(vm, "KEY$", bare_fn, "k", BAS_FN_BARE), 0);
    return vm;
}

static void command_words_and_ranges(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = fake_vm(&c);
    assert_int_equal(run(vm, "FAKE DOOR 1, 2.5\nfake door close 4, 5\n"), BAS_OK);
    assert_string_equal(c.out, "door 1 3\ndoor close 4 5\n");
    assert_int_equal(calls, 2);
    bas_free(vm);
}

static void empty_arguments_count(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = fake_vm(&c);
    assert_int_equal(run(vm, "FAKE COUNT 0,0,100,100,,FAKE(RED)\nFAKE COUNT\nFAKE\n"), BAS_OK);
    assert_string_equal(c.out, "count 6:111101\ncount 0:\nempty=1\n");
    bas_free(vm);
}

static void range_error_is_reported_in_firmware_form(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = fake_vm(&c);
    assert_int_equal(run(vm, "x = 1\nFAKE DOOR 300, 1\n"), BAS_ERROR);
    assert_string_equal(c.err, "[2] FAKE DOOR 300, 1\nError : 300 is invalid (valid is 0 to 255)\n");
    assert_string_equal(bas_error_message(vm), "300 is invalid (valid is 0 to 255)");
    assert_int_equal(bas_error_line(vm), 2);
    bas_free(vm);
}

static void argument_count_error(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = fake_vm(&c);
    assert_int_equal(run(vm, "FAKE DOOR 1\n"), BAS_ERROR);
    assert_string_equal(c.err, "[1] FAKE DOOR 1\nError : Argument count\n");
    bas_free(vm);
}

static void raw_text_words_and_strings(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = fake_vm(&c);
    assert_int_equal(run(vm, "s$ = \"hi\"\nFAKE TEXT 1.5, 2, s$ + \"!\",  CM\nFAKE HASH #7\nFAKE ANY \"a\"\n"), BAS_OK);
    assert_string_equal(c.out, "text CM word=1 [hi!] float=1.5\nhash 1 7\nany 4\n");
    bas_free(vm);
}

static void expected_string_error(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = fake_vm(&c);
    assert_int_equal(run(vm, "FAKE TEXT 1, 2, 3, CM\n"), BAS_ERROR);
    assert_string_equal(c.err, "[1] FAKE TEXT 1, 2, 3, CM\nError : Expected a string\n");
    bas_free(vm);
}

static void whole_arrays(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = fake_vm(&c);
    assert_int_equal(run(vm, "DIM INTEGER m%(3)\nFAKE ARR m%()\nPRINT m%(3)\n"
                             "DIM s$(2) LENGTH 4\ns$(0) = \"ab\"\nFAKE ARR s$()\nPRINT s$(1)\n"),
                     BAS_OK);
    assert_string_equal(c.out, "arr M type=1 ndim=1 dim0=4 count=4 base=0\n 30\n"
                               "arr S type=4 ndim=1 dim0=3 count=3 base=0 first=ab cap=4\nxyz\n");
    bas_free(vm);
}

static void undeclared_array_and_non_array(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = fake_vm(&c);
    assert_int_equal(run(vm, "FAKE ARR nope()\n"), BAS_ERROR);
    assert_string_equal(c.err, "[1] FAKE ARR nope()\nError : NOPE is not declared\n");
    c.nerr = 0;
    assert_int_equal(run(vm, "x = 1\nFAKE ARR x\n"), BAS_ERROR);
    assert_string_equal(c.err, "[2] FAKE ARR x\nError : Argument 1 must be an array\n");
    bas_free(vm);
}

static void handler_error_is_trapped(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = fake_vm(&c);
    assert_int_equal(run(vm, "ON ERROR SKIP\nFAKE FAIL\nPRINT MM.ERRMSG$\nFAKE FAIL\n"), BAS_ERROR);
    assert_string_equal(c.out, "Fake failure 42\n");
    assert_string_equal(c.err, "[4] FAKE FAIL\nError : Fake failure 42\n");
    bas_free(vm);
}

static void functions_bracketed_and_bare(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = fake_vm(&c);
    assert_int_equal(run(vm, "PRINT fake(21); FAKE(DIST 5); HEX$(FAKE(RED)); \" \"; key$; KEY$ + \"!\"\n"), BAS_OK);
    assert_string_equal(c.out, " 42 2.5FF0000 kk!\n");
    c.nout = 0;
    assert_int_equal(run(vm, "PRINT FAKE(BLUE)\n"), BAS_ERROR);
    assert_string_equal(c.err, "[1] PRINT FAKE(BLUE)\nError : Invalid colour: BLUE\n");
    bas_free(vm);
}

static void unknown_command_only_when_run(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = new_vm(&c);
    assert_int_equal(run(vm, "IF 0 THEN FRAMEBUFFER CREATE\nPRINT \"ok\"\nFRAMEBUFFER CREATE\n"), BAS_ERROR);
    assert_string_equal(c.out, "ok\n");
    assert_string_equal(c.err, "[3] FRAMEBUFFER CREATE\nError : Unknown command\n");
    bas_free(vm);
}

static void registration_after_load(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = new_vm(&c);
    bas_set_userdata(vm, &c);
    const char *src = "FAKE COUNT 1, 2\n";
    assert_int_equal(bas_load(vm, src, strlen(src), NULL), BAS_OK);
    calls = 0;
    assert_int_equal(bas_add_command(vm, "Fake", fake_cmd, &calls), 0);
    assert_int_equal(bas_run(vm), BAS_OK);
    assert_string_equal(c.out, "count 2:11\n");
    assert_int_equal(bas_add_command(vm, "BAD NAME", fake_cmd, &calls), -1);
    assert_int_equal(bas_add_function(vm, "9X", fake_fn, NULL, BAS_FN_BARE), -1);
    bas_free(vm);
}

static void two_programs_share_nothing(void **state)
{
    (void)state;
    capture c1, c2;
    bas_vm *a = new_vm(&c1);
    assert_int_equal(run(a, "OPTION BASE 1\nDIM q(3)\nx = 5\nPRINT x\n"), BAS_OK);
    bas_free(a);
    bas_vm *b = new_vm(&c2);
    assert_int_equal(run(b, "PRINT x\nDIM q(0)\n"), BAS_ERROR);
    assert_string_equal(c2.out, " 0\n");
    assert_string_equal(c2.err, "[2] DIM q(0)\nError : Dimensions\n");
    bas_free(b);
    /* a second RUN of the same VM starts afresh too */
    bas_vm *v = new_vm(&c1);
    assert_int_equal(run(v, "x = x + 1\nPRINT x\n"), BAS_OK);
    assert_int_equal(bas_run(v), BAS_OK);
    assert_string_equal(c1.out, " 1\n 1\n");
    bas_free(v);
}

static void budget_and_statement_count(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = new_vm(&c);
    bas_set_budget(vm, 1000);
    assert_int_equal(run(vm, "DO\n  x = x + 1\nLOOP\n"), BAS_BUDGET);
    assert_true(bas_statements(vm) >= 1000 && bas_statements(vm) <= 1001);
    assert_true(c.polls >= 3);
    bas_free(vm);
}

static void break_stops_the_program(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = new_vm(&c);
    c.break_after_polls = 5;
    assert_int_equal(run(vm, "ON ERROR IGNORE\nDO\nLOOP\n"), BAS_BREAK);
    assert_int_equal(c.nerr, 0);
    bas_free(vm);
}

static void prerun_error_form(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = new_vm(&c);
    assert_int_equal(run(vm, "SUB a\nEND SUB\nSUB A\nEND SUB\n"), BAS_ERROR);
    assert_string_equal(c.err, "[3] SUB A\nError: Duplicate name\n");
    bas_free(vm);
}

/* MM.INFO properties: FOO alone, FOO BAR n (the longer name wins) */
static bas_value info_foo(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)a, (void)ud;
    return bas_int(7);
}

static bas_value info_foo_bar(bas_vm *vm, bas_args *a, void *ud)
{
    (void)vm, (void)ud;
    return bas_int(100 + bas_arg_int(a, 0, 0, 99));
}

static void info_properties_longest_name_wins(void **state)
{
    (void)state;
    capture c;
    bas_vm *vm = new_vm(&c);
    assert_int_equal(bas_add_info(vm, "FOO", info_foo, NULL), 0);
    assert_int_equal(bas_add_info(vm, "foo bar", info_foo_bar, NULL), 0);
    assert_int_equal(bas_add_info(vm, "bad  name", info_foo, NULL), -1);
    assert_int_equal(bas_add_info(vm, "", info_foo, NULL), -1);
    assert_int_equal(bas_add_info(vm, "X-Y", info_foo, NULL), -1);
    assert_int_equal(run(vm, "PRINT MM.INFO(foo); MM.INFO$(FOO BAR 5); MM.INFO(Foo Bar 2 + 3)\n"
                             "PRINT MM.INFO(DEVICE)\nPRINT MM.INFO(BAR)\n"),
                     BAS_ERROR);
    assert_string_equal(c.out, " 7 105 105\nPicoMiteVGA\n");
    assert_string_equal(c.err, "[3] PRINT MM.INFO(BAR)\nError : Invalid syntax\n");
    bas_free(vm);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(command_words_and_ranges),
        cmocka_unit_test(empty_arguments_count),
        cmocka_unit_test(range_error_is_reported_in_firmware_form),
        cmocka_unit_test(argument_count_error),
        cmocka_unit_test(raw_text_words_and_strings),
        cmocka_unit_test(expected_string_error),
        cmocka_unit_test(whole_arrays),
        cmocka_unit_test(undeclared_array_and_non_array),
        cmocka_unit_test(handler_error_is_trapped),
        cmocka_unit_test(functions_bracketed_and_bare),
        cmocka_unit_test(unknown_command_only_when_run),
        cmocka_unit_test(registration_after_load),
        cmocka_unit_test(two_programs_share_nothing),
        cmocka_unit_test(budget_and_statement_count),
        cmocka_unit_test(break_stops_the_program),
        cmocka_unit_test(prerun_error_form),
        cmocka_unit_test(info_properties_longest_name_wins),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
