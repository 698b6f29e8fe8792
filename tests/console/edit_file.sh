#!/bin/sh
# edit_file.sh RAYMITE OUTDIR - EDIT FILE f$ and EDIT f$ in a real terminal
# (tmux, 60 x 12), as the manual's EDIT entry and the firmware's edit():
# the file is edited as it is (no Title case, blanks kept); F1 writes it
# with lines ending CR LF and none after the last, the old contents kept
# as NAME.bak; a name without an extension that is not there is NAME.bas;
# EDIT FILE in a program edits and the program goes on with its variables;
# EDIT f$ in a program is "Invalid in a program". Expected screens and
# bytes are written by hand.
set -u
r=$1
out=$2
command -v tmux >/dev/null 2>&1 || { echo "SKIP: tmux is not installed"; exit 77; }
d="$out/edit_file.d"
rm -rf "$d"
a="$d/data/raymite/A"
mkdir -p "$a"
printf 'print x  \r\nhello\r\n' >"$a/notes.txt"
cp "$a/notes.txt" "$d/notes.orig"
s="raymite-editfile-$$"
export TMUX_TMPDIR="$out"
tmux -f /dev/null new-session -d -s "$s" -x 60 -y 12 \
    "cd '$d' && XDG_STATE_HOME='$d/state' XDG_DATA_HOME='$d/data' XDG_CONFIG_HOME='$d/config' '$r' --headless"
trap 'tmux kill-session -t "$s" 2>/dev/null' EXIT
keys() { tmux send-keys -t "$s" "$@"; sleep 0.15; }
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
file_is() { # FILE: its bytes must be stdin's
    cat >"$d/file.want"
    cmp -s "$d/file.want" "$1" || { echo "FAIL: $1 differs"; od -c "$1"; fail=1; }
}
sleep 0.3
keys 'edit file "notes.txt"' Enter
screen_is open <<'W'
print x
hello









F1:Save F2:Run F3:Find F4:Mrk F5:Pst ^A:Btfy     L:1 C:1 INS
W
# End: after the two blanks the file keeps
keys End '!'
screen_is typed <<'W'
print x  !
hello









F1:Save F2:Run F3:Find F4:Mrk F5:Pst ^A:Btfy    L:1 C:11 INS
W
keys F1
sleep 0.3
printf 'print x  !\r\nhello' | file_is "$a/notes.txt"
file_is "$a/notes.txt.bak" <"$d/notes.orig"
# a new file without an extension: NAME.bas
keys 'edit "prog"' Enter
keys '? 1'
keys F1
sleep 0.3
printf '? 1' | file_is "$a/prog.bas"
# EDIT FILE in a program: ESC without a change leaves the file alone and
# the program goes on; EDIT f$ in a program is refused
keys 'autosave' Enter 'x = 5' Enter 'edit file "notes.txt"' Enter 'print "after"; x' Enter C-z
keys 'run' Enter
sleep 0.5
keys Escape
screen_is went_on <<'W'
after 5
>
W
keys F5
keys 'autosave' Enter 'edit "prog"' Enter C-z
keys F5
keys 'run' Enter
screen_is refused <<'W'
> run
[1] edit "prog"
Error : Invalid in a program
>
W
printf 'print x  !\r\nhello' | file_is "$a/notes.txt"
file_is "$a/notes.txt.bak" <"$d/notes.orig"
exit $fail
