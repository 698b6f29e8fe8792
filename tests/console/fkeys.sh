#!/bin/sh
# fkeys.sh RAYMITE OUTDIR - the function keys at the prompt in a real
# terminal (tmux, 60 x 16), and MM.PROMPT / MM.STARTUP. By the manual
# (Appendix H, OPTION FNKey, "MM.PROMPT", "MM.STARTUP"): OPTION F8 text is
# typed by F8 (its chr$(13) runs it); F2 types RUN, F3 LIST, F11 XMODEM
# RECEIVE (which says it needs the device); OPTION LIST shows OPTION F8;
# text of 64 characters is refused (Maximum 63 characters); a program's
# SUB MM.PROMPT prints the prompt; F5 clears the screen and shows the
# prompt at the top; at the next start SUB MM.STARTUP runs once and F8
# still types its text. Each screen is written here by hand. (A tmux
# argument that ends in ';' is a command separator: such lines get a space.)
set -u
r=$1
out=$2
command -v tmux >/dev/null 2>&1 || { echo "SKIP: tmux is not installed"; exit 77; }
d="$out/fkeys.d"
rm -rf "$d"
mkdir -p "$d"
s="raymite-fkeys-$$"
export TMUX_TMPDIR="$out"
start() {
    tmux -f /dev/null new-session -d -s "$s" -x 60 -y 16 \
        "cd '$d' && XDG_STATE_HOME='$d/state' XDG_DATA_HOME='$d/data' XDG_CONFIG_HOME='$d/config' '$r' --headless"
}
trap 'tmux kill-session -t "$s" 2>/dev/null' EXIT
keys() { tmux send-keys -t "$s" "$@"; sleep 0.2; }
screen() { tmux capture-pane -t "$s" -p | sed -e 's/ *$//' | sed -e :a -e '/^\n*$/{$d;N;ba' -e '}'; }
fail=0
screen_is() {
    cat >"$d/$1.want"
    i=0
    while [ $i -lt 50 ]; do
        screen >"$d/$1.got"
        cmp -s "$d/$1.want" "$d/$1.got" && return 0
        sleep 0.1
        i=$((i + 1))
    done
    echo "FAIL $1: the screen differs"
    diff -u "$d/$1.want" "$d/$1.got"
    fail=1
}
start
sleep 0.3
keys F5
keys -l 'option f8 "print 6*7" + chr$(13)'
keys Enter
keys F8
keys -l 'option f1 string$(64, "a")'
keys Enter
keys 'option list' Enter
screen_is f8 <<'W'
> option f8 "print 6*7" + chr$(13)
> print 6*7
 42
> option f1 string$(64, "a")
Error : Maximum 63 characters
> option list
PicoMiteVGA MMBasic RP2350A Edition V6.03.00
OPTION F8 print 6*7
>
W
keys F5
keys 'autosave' Enter
keys -l 'print "hello"'
keys Enter C-z
keys F2
keys F3
keys F11
screen_is f2 <<'W'
> autosave
print "hello"
> RUN
hello
> LIST
Print "hello"
> XMODEM RECEIVE
Error : XMODEM needs PicoMite hardware
>
W
keys F5
keys 'autosave' Enter
keys 'sub mm.prompt' Enter
keys -l '  print "ok> "; '
keys Enter 'end sub' Enter 'sub mm.startup' Enter
keys -l '  print "started"'
keys Enter 'end sub' Enter C-z
keys F5
keys 'print 1' Enter
screen_is prompt <<'W'
ok> print 1
 1
ok>
W
keys C-d
sleep 0.5
start
sleep 0.5
keys F8
screen_is startup <<'W'
PicoMiteVGA MMBasic RP2350A Edition V6.03.00
Copyright 2011-2026 Geoff Graham
Copyright 2016-2026 Peter Mather

started
ok> print 6*7
 42
ok>
W
exit $fail
