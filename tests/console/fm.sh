#!/bin/sh
# fm.sh RAYMITE OUTDIR - FM, the file manager (docs/FM_User_Manual.md), in
# a real terminal (tmux): the two panels' layout and colours, entering a
# folder, copying a file to the other panel, making, renaming and
# recursively deleting folders, a filter, a sort, the help screen, running
# a program (its error on the status line), ESC back to the prompt and the
# panels kept for the next FM. The screen texts are written by hand from
# the manual and the firmware's layout (row 0 the key line, row 1 the
# headers "A:/path [filter]", "<DIR> name" and "%10u name" rows, "|"
# between the panels, the status line last); the files are checked on the
# drive.
set -u
r=$1
out=$2
command -v tmux >/dev/null 2>&1 || { echo "SKIP: tmux is not installed"; exit 77; }
w="$out/fm.d"
rm -rf "$w"
a="$w/data/raymite/A"
mkdir -p "$a/sub"
printf 'PRINT "hello"\nx = 1/0\n' >"$a/hello.bas"
printf 'some text\n' >"$a/notes.txt"
printf 'inner\n' >"$a/sub/in.txt"
s="raymite-fm-$$"
export TMUX_TMPDIR="$out"
tmux -f /dev/null new-session -d -s "$s" -x 80 -y 24 "cd '$w' && XDG_STATE_HOME='$w/state' XDG_DATA_HOME='$w/data' XDG_CONFIG_HOME='$w/config' '$r' --headless"
trap 'tmux kill-session -t "$s" 2>/dev/null' EXIT
fail() {
    echo "FAIL: $1"
    tmux capture-pane -t "$s" -p
    exit 1
}
screen() { tmux capture-pane -t "$s" -p | sed -e 's/ *$//'; }
# wait until row $1 (0-based) of the screen is exactly $2
row_is() {
    i=0
    while [ $i -lt 50 ]; do
        [ "$(screen | sed -n "$(($1 + 1))p")" = "$2" ] && return 0
        sleep 0.1
        i=$((i + 1))
    done
    fail "row $1 is '$(screen | sed -n "$(($1 + 1))p")', expected '$2'"
}
status_is() { row_is 23 "$1"; }
keys() { tmux send-keys -t "$s" "$@"; }
row_is 4 '>'
keys 'FM' Enter
row_is 0 'F1:Help  A/B/C:Drive  S:Sort  F3:List  SPACE:Mark  /:Type-select'
row_is 1 'A:/ [*]                                |A:/ [*]'
row_is 2 '  <DIR> sub                            |  <DIR> sub'
row_is 3 '          22 hello.bas                 |          22 hello.bas'
row_is 4 '          10 notes.txt                 |          10 notes.txt'
row_is 5 '                                       |'
row_is 22 '                                       |'
status_is 'FM ready'
# the active header and selection black on cyan, the inactive white
tmux capture-pane -t "$s" -p -e | sed -n 2p | grep -q "$(printf '\033\\[30m\033\\[46mA:/ \\[\\*\\]')" ||
    fail "the active header is not black on cyan"
tmux capture-pane -t "$s" -p -e | sed -n 2p | grep -q "$(printf '\033\\[30m\033\\[47mA:/ \\[\\*\\]')" ||
    fail "the inactive header is not black on white"
keys Enter
row_is 1 'A:/sub [*]                             |A:/ [*]'
row_is 2 '  [..]                                 |  <DIR> sub'
row_is 3 '           6 in.txt                    |          22 hello.bas'
keys Tab Down Down F5
status_is 'Copied notes.txt'
row_is 4 '          10 notes.txt                 |          10 notes.txt'
cmp -s "$a/notes.txt" "$a/sub/notes.txt" || fail "notes.txt was not copied"
keys Tab BSpace
row_is 1 'A:/ [*]                                |A:/ [*]'
keys k
row_is 23 'New directory name:'
keys 'newdir' Enter
status_is 'Created directory newdir'
row_is 2 '  <DIR> newdir                         |  <DIR> newdir'
[ -d "$a/newdir" ] || fail "newdir was not made"
keys r
status_is 'Rename newdir to: newdir'
keys BSpace BSpace BSpace BSpace BSpace 'd' Enter
status_is 'Renamed newdir -> nd'
[ -d "$a/nd" ] && [ ! -e "$a/newdir" ] || fail "newdir was not renamed"
keys Down x
status_is 'Recursive delete sub and contents? [Y/N]'
keys y Enter
status_is 'Final confirmation: permanently delete sub? [Y/N]'
keys y Enter
status_is 'Deleted sub (2 files, 1 dirs)'
[ ! -e "$a/sub" ] || fail "sub was not deleted"
row_is 3 '          22 hello.bas                 |          22 hello.bas'
keys f '*.txt' Enter
status_is 'Filter set to *.txt'
row_is 1 'A:/ [*.txt]                            |A:/ [*]'
row_is 3 '          10 notes.txt                 |          22 hello.bas'
keys w
status_is 'Filter cleared'
keys s
status_is 'Sort: datetime'
keys s s
status_is 'Sort: name'
keys F1
row_is 0 'FM HELP'
row_is 2 'Enter F2 Open / run                     L  F3    List file'
row_is 23 'Press any key to return to FM'
keys q
row_is 0 'F1:Help  A/B/C:Drive  S:Sort  F3:List  SPACE:Mark  /:Type-select'
keys Down Enter
status_is 'Error: Divide by zero'
keys Escape
row_is 0 '>'
keys 'FM' Enter
status_is 'FM context restored'
row_is 3 '          22 hello.bas                 |          22 hello.bas'
keys Escape
row_is 0 '>'
exit 0
