#!/bin/sh
# edit.sh RAYMITE OUTDIR - the full-screen editor in a real terminal
# (tmux, 60 x 12): a program typed in lower case with AUTOSAVE fails; EDIT
# opens at the failing line, shown as LIST shows it; the line is fixed with
# End, Backspace and typing, F1 saves; LIST shows the fix; EDIT reopens
# where the cursor was; Ctrl-E, Home, F4 mark,
# Down, F4 cut, Ctrl-X, F5 paste move a line; F3 finds; F2 saves and runs;
# ESC on a changed text asks before it discards. Each screen is compared
# with the text written below by hand (the status line's legend is the
# firmware's widest one that fits 60 columns beside "L:n C:n INS").
set -u
r=$1
out=$2
command -v tmux >/dev/null 2>&1 || { echo "SKIP: tmux is not installed"; exit 77; }
mkdir -p "$out/edit.d"
s="raymite-edit-$$"
export TMUX_TMPDIR="$out"
tmux -f /dev/null new-session -d -s "$s" -x 60 -y 12 \
    "cd '$out/edit.d' && XDG_STATE_HOME='$out/edit.d/state' XDG_DATA_HOME='$out/edit.d/data' XDG_CONFIG_HOME='$out/edit.d/config' '$r' --headless"
trap 'tmux kill-session -t "$s" 2>/dev/null' EXIT
keys() { tmux send-keys -t "$s" "$@"; sleep 0.15; }
screen() { tmux capture-pane -t "$s" -p | sed -e 's/ *$//' | sed -e :a -e '/^\n*$/{$d;N;ba' -e '}'; }
fail=0
# screen_is NAME: the screen must become the text on stdin (up to 5 s)
screen_is() {
    cat >"$out/edit.$1.want"
    i=0
    while [ $i -lt 50 ]; do
        screen >"$out/edit.$1.got"
        cmp -s "$out/edit.$1.want" "$out/edit.$1.got" && return 0
        sleep 0.1
        i=$((i + 1))
    done
    echo "FAIL $1: the screen differs"
    diff -u "$out/edit.$1.want" "$out/edit.$1.got"
    fail=1
}
sleep 0.3
keys 'clear' Enter
keys 'autosave' Enter
keys 'x = 5' Enter 'print "x is"; x' Enter 'y = 1/0' Enter 'print "done"' Enter C-z
keys F5
keys 'run' Enter
screen_is run <<'W'
> run
x is 5
[3] y = 1/0
Error : Divide by zero
>
W
keys 'edit' Enter
screen_is open <<'W'
x = 5
Print "x is"; x
y = 1/0
Print "done"







F1:Save F2:Run F3:Find F4:Mrk F5:Pst ^A:Btfy     L:3 C:1 INS
W
keys End BSpace '2'
screen_is fixed <<'W'
x = 5
Print "x is"; x
y = 1/2
Print "done"







F1:Save F2:Run F3:Find F4:Mrk F5:Pst ^A:Btfy     L:3 C:8 INS
W
keys F1
keys 'list' Enter
screen_is list <<'W'
> list
x = 5
Print "x is"; x
y = 1/2
Print "done"
>
W
keys 'edit' Enter
keys C-e Home F4 Down F4 C-x F5
screen_is moved <<'W'
x = 5
y = 1/2
Print "x is"; x
Print "done"







F1:Save F2:Run F3:Find F4:Mrk F5:Pst ^A:Btfy     L:4 C:1 INS
W
keys Home Home F3
keys 'DONE' Enter
screen_is found <<'W'
x = 5
y = 1/2
Print "x is"; x
Print "done"







F1:Save F2:Run F3:Find F4:Mrk F5:Pst ^A:Btfy     L:4 C:8 INS
W
keys F2
screen_is ran <<'W'
x is 5
done
>
W
keys 'edit' Enter
keys 'z'
keys Escape
sleep 0.2
screen_is ask <<'W'
x = 5
y = 1/2
Print "x is"; x
Print "zdone"







Exit and discard all changes (Y/N):
W
keys 'n' Enter
keys Escape
sleep 0.2
keys 'y' Enter
keys 'list' Enter
screen_is kept <<'W'
> list
x = 5
y = 1/2
Print "x is"; x
Print "done"
>
W
exit $fail
