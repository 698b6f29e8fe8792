#!/bin/sh
# edit_scroll.sh RAYMITE OUTDIR - the editor's sideways scroll of a line
# longer than the screen, Enter's indent and Backspace to a tab stop, in a
# real terminal (tmux, 60 x 12), as the firmware's Editor.c does them
# (SCROLLCHARS 3: the cursor's line scrolls when the cursor passes the
# fourth column from either edge; End puts the line's end there; Up and
# Down show the line from its start and aim for the screen column of the
# last sideways move). The expected screens are written by hand from those
# rules; the 78-character line is 'Print "' + 0123456789 x 7 + '"'.
set -u
r=$1
out=$2
command -v tmux >/dev/null 2>&1 || { echo "SKIP: tmux is not installed"; exit 77; }
mkdir -p "$out/edit_scroll.d"
s="raymite-hscroll-$$"
export TMUX_TMPDIR="$out"
tmux -f /dev/null new-session -d -s "$s" -x 60 -y 12 \
    "cd '$out/edit_scroll.d' && XDG_STATE_HOME='$out/edit_scroll.d/state' XDG_DATA_HOME='$out/edit_scroll.d/data' XDG_CONFIG_HOME='$out/edit_scroll.d/config' '$r' --headless"
trap 'tmux kill-session -t "$s" 2>/dev/null' EXIT
keys() { tmux send-keys -t "$s" "$@"; sleep 0.15; }
screen() { tmux capture-pane -t "$s" -p | sed -e 's/ *$//' | sed -e :a -e '/^\n*$/{$d;N;ba' -e '}'; }
fail=0
screen_is() {
    cat >"$out/edit_scroll.$1.want"
    i=0
    while [ $i -lt 50 ]; do
        screen >"$out/edit_scroll.$1.got"
        cmp -s "$out/edit_scroll.$1.want" "$out/edit_scroll.$1.got" && return 0
        sleep 0.1
        i=$((i + 1))
    done
    echo "FAIL $1: the screen differs"
    diff -u "$out/edit_scroll.$1.want" "$out/edit_scroll.$1.got"
    fail=1
}
d10=0123456789
d50=$d10$d10$d10$d10$d10
d70=$d50$d10$d10
legend='F1:Save F2:Run F3:Find F4:Mrk F5:Pst ^A:Btfy'
# the status row: the legend, the position at the right edge (60 columns)
status() { printf '%s%*s\n' "$legend" $((60 - ${#legend})) "$1"; }
blank7() { printf '\n\n\n\n\n\n\n'; }
sleep 0.3
keys 'clear' Enter
keys 'autosave' Enter
keys 'x = 1' Enter "print \"$d70\"" Enter '  for i = 1 to 2' Enter '  next' Enter C-z
keys 'edit' Enter
keys Down End
# End: column 78 is past the edge, so the line shows from column 78 - 56 = 22
{ printf 'x = 1\n56789%s"\n  For i = 1 To 2\n  Next\n' "$d50"; blank7; status 'L:2 C:79 INS'; } |
    screen_is end
# 54 x Left: the cursor walks back to screen column 3 without a scroll
# (53 moves), the 54th scrolls by one: from column 21, the cursor at 24
i=0
while [ $i -lt 54 ]; do tmux send-keys -t "$s" Left; i=$((i + 1)); done
sleep 0.2
{ printf 'x = 1\n456789%s"\n  For i = 1 To 2\n  Next\n' "$d50"; blank7; status 'L:2 C:25 INS'; } |
    screen_is left
# Up: to screen column 3 of the line above; the long line from its start
keys Up
{ printf 'x = 1\nPrint "%s012\n  For i = 1 To 2\n  Next\n' "$d50"; blank7; status 'L:1 C:4 INS'; } |
    screen_is up
# Down (column 3), End, then typing at the edge scrolls by one: from 23
keys Down End 'x'
{ printf 'x = 1\n6789%s"x\n  For i = 1 To 2\n  Next\n' "$d50"; blank7; status 'L:2 C:80 INS'; } |
    screen_is typed
# Down aims for screen column 56: the end of the short line; Enter there
# indents the new line as this one (2 blanks; not when more keys are
# already waiting, as in a paste, so each key is sent alone); at a line of blanks only
# Backspace goes back to the tab stop (OPTION TAB 2): both blanks
keys Down
keys Enter
keys '? i'
keys Enter
keys BSpace
{ printf 'x = 1\nPrint "%s012\n  For i = 1 To 2\n  ? i\n\n  Next\n' "$d50"; printf '\n\n\n\n\n'; status 'L:5 C:1 INS'; } |
    screen_is indent
keys Escape
sleep 0.2
keys 'y' Enter
keys F5
keys 'list' Enter
screen_is kept <<W
> list
x = 1
Print "${d50}012
3456789$d10"
  For i = 1 To 2
  Next
>
W
exit $fail
