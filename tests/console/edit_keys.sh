#!/bin/sh
# edit_keys.sh RAYMITE OUTDIR - the editor's keys F6 to F12 in a real
# terminal (tmux, 80 x 24), as the firmware's editor has them: a program
# typed without indentation and with a stray blank line; F12 asks " KEEP
# BLANK LINES? (Y/N) ", N drops it and the program is indented two spaces
# a level (FOR / IF ... THEN / SUB / DO open, ELSE sits one level out,
# ENDIF / NEXT / LOOP / END SUB close, an empty line after END SUB); F9
# imports A:/imp.bas at the cursor; F3 finds, F7 asks for the replacement
# and replaces the text found; F6 finds again (NOT FOUND); F8 without a
# find says NOTHING TO REPLACE; F4 marks a line and F10 exports it (CR
# LF); F1 saves and LIST shows the result. Everything expected is written
# here by hand.
set -u
r=$1
out=$2
command -v tmux >/dev/null 2>&1 || { echo "SKIP: tmux is not installed"; exit 77; }
w="$out/edit_keys.d"
rm -rf "$w"
a="$w/data/raymite/A"
mkdir -p "$a"
printf "' imported\n" >"$a/imp.bas"
s="raymite-ekeys-$$"
export TMUX_TMPDIR="$out"
tmux -f /dev/null new-session -d -s "$s" -x 80 -y 24 "cd '$w' && XDG_STATE_HOME='$w/state' XDG_DATA_HOME='$w/data' XDG_CONFIG_HOME='$w/config' '$r' --headless"
trap 'tmux kill-session -t "$s" 2>/dev/null' EXIT
keys() { tmux send-keys -t "$s" "$@"; sleep 0.15; }
fail() {
    echo "FAIL: $1"
    tmux capture-pane -t "$s" -p
    exit 1
}
# wait until the last row is $1 (trailing blanks and the L:/C: part cut)
status_is() {
    i=0
    while [ $i -lt 50 ]; do
        [ "$(tmux capture-pane -t "$s" -p | tail -1 | sed -e 's/ *L:[0-9].*$//; s/ *$//')" = "$1" ] && return 0
        sleep 0.1
        i=$((i + 1))
    done
    fail "the status line is not '$1'"
}
# wait until rows $1.. are the lines on stdin
rows_are() {
    cat >"$out/edit_keys.want"
    n=$(wc -l <"$out/edit_keys.want")
    i=0
    while [ $i -lt 50 ]; do
        tmux capture-pane -t "$s" -p | sed -e 's/ *$//' | sed -n "$1,$(($1 + n - 1))p" >"$out/edit_keys.got"
        cmp -s "$out/edit_keys.want" "$out/edit_keys.got" && return 0
        sleep 0.1
        i=$((i + 1))
    done
    diff -u "$out/edit_keys.want" "$out/edit_keys.got"
    fail "rows from $1 differ"
}
sleep 0.3
keys 'autosave' Enter
for l in 'for i = 1 to 2' 'if i = 1 then' 'print "one"' 'else' 'print "two"' 'endif' 'next' \
    '' 'sub s' 'do' 'loop' 'end sub' 'sub t' 'end sub'; do
    if [ -n "$l" ]; then keys "$l" Enter; else keys Enter; fi
done
keys C-z
keys 'edit' Enter
status_is 'F1:Save F2:Run F3:Find F4:Mrk F5:Pst F9:In F10:Out ^A:Btfy'
keys F12
status_is ' KEEP BLANK LINES? (Y/N)'
keys n
rows_are 1 <<'T'
For i = 1 To 2
  If i = 1 Then
    Print "one"
  Else
    Print "two"
  EndIf
Next
Sub s
  Do
  Loop
End Sub

Sub t
End Sub

T
keys F9
status_is 'Import file:'
keys 'imp' Enter
status_is ' IMPORTED 11 CHARS'
rows_are 1 <<'T'
' imported
For i = 1 To 2
T
keys F3 'two' Enter F7
status_is 'Replace:'
keys '2' Enter
rows_are 6 <<'T'
    Print "2"
T
keys F6
status_is ' NOT FOUND'
keys F8
status_is ' NOTHING TO REPLACE'
keys C-u C-u F4 Down F10
status_is 'Export to file:'
keys 'out' Enter
status_is ' EXPORTED 11 CHARS'
printf "' imported\r\n" | cmp -s - "$a/out.bas" || fail "A:/out.bas is not the marked line with CR LF"
keys F1
sleep 0.3
keys F5
sleep 0.2
keys 'list' Enter
rows_are 2 <<'T'
' imported
For i = 1 To 2
  If i = 1 Then
    Print "one"
  Else
    Print "2"
  EndIf
Next
Sub s
  Do
  Loop
End Sub

Sub t
End Sub
>
T
exit 0
