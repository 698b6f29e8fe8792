#!/bin/sh
# ray_cycle.sh RAYMITE OUTDIR - issue 16's "Done when" in a real terminal
# (tmux): a RAY program typed in lower case with AUTOSAVE, RUN fails with
# the firmware's error, EDIT opens at the failing line, End / Backspace /
# typing fix it, F2 saves and runs it, Ctrl-C breaks it, variables and
# RAY() are printed at the prompt, CONTINUE resumes it, Ctrl-C again, LIST
# shows it in Title case, SAVE, NEW, LOAD and RUN again (broken once more).
# The screens are written by hand from the manual and the firmware's texts.
# The words after a statement's first are typed as LIST shows them: the
# firmware's tokeniser only recognises a command at a statement's start
# (elsewhere functions and operators), so "ray map" lists as "Ray map";
# the VGA build's token table spells MODE in capitals.
set -u
r=$1
out=$2
command -v tmux >/dev/null 2>&1 || { echo "SKIP: tmux is not installed"; exit 77; }
d="$out/ray_cycle.d"
rm -rf "$d"
mkdir -p "$d/data/raymite/A"
s="raymite-raycycle-$$"
export TMUX_TMPDIR="$out"
tmux -f /dev/null new-session -d -s "$s" -x 60 -y 24 \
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
# a program runs: the prompt's terminal modes have ISIG off while it edits
wait_running() {
    tty=$(tmux display -p -t "$s" '#{pane_tty}')
    i=0
    while [ $i -lt 50 ]; do
        stty -F "$tty" -a 2>/dev/null | grep -qw -- '-isig' || return 0
        sleep 0.1
        i=$((i + 1))
    done
    echo "FAIL: the program did not start"
    tmux capture-pane -t "$s" -p
    exit 1
}
sleep 0.3
keys F5
keys 'autosave' Enter
keys 'MODE 2' Enter
keys 'dim Integer m%(15)' Enter 'm%() = 1,1,1,1, 1,0,0,1, 1,0,0,1, 1,1,1,1' Enter
keys 'ray Map 4, 4, m%()' Enter 'ray Camera 2.5, 2.5, 0, 66' Enter
keys 'z = 0' Enter 'n = 0' Enter 'do' Enter 't = 1 / z' Enter
keys 'ray Turn t' Enter 'ray Render' Enter 'n = n + 1' Enter 'loop' Enter C-z
keys F5
keys 'run' Enter
screen_is failed <<'W'
> run
[9] t = 1 / z
Error : Divide by zero
>
W
keys 'edit' Enter
screen_is edit <<'W'
MODE 2
Dim Integer m%(15)
m%() = 1,1,1,1, 1,0,0,1, 1,0,0,1, 1,1,1,1
Ray Map 4, 4, m%()
Ray Camera 2.5, 2.5, 0, 66
z = 0
n = 0
Do
t = 1 / z
Ray Turn t
Ray Render
n = n + 1
Loop










F1:Save F2:Run F3:Find F4:Mrk F5:Pst ^A:Btfy     L:9 C:1 INS
W
keys End BSpace '2'
keys F2
wait_running
sleep 0.3
keys C-c
keys 'print n > 0; ray(mapw); ray(camx); t' Enter
screen_is broken <<'W'
> print n > 0; ray(mapw); ray(camx); t
 1 4 2.5 0.5
>
W
keys 'continue' Enter
wait_running
sleep 0.3
keys C-c
keys F5
keys 'list' Enter
screen_is list <<'W'
> list
MODE 2
Dim Integer m%(15)
m%() = 1,1,1,1, 1,0,0,1, 1,0,0,1, 1,1,1,1
Ray Map 4, 4, m%()
Ray Camera 2.5, 2.5, 0, 66
z = 0
n = 0
Do
t = 1 / 2
Ray Turn t
Ray Render
n = n + 1
Loop
>
W
keys 'save "spin"' Enter 'new' Enter 'list' Enter 'load "spin"' Enter F5
keys 'run' Enter
wait_running
sleep 0.3
keys C-c
keys 'print n > 0; ray(mapw)' Enter
screen_is again <<'W'
> run
> print n > 0; ray(mapw)
 1 4
>
W
printf 'MODE 2\nDim Integer m%%(15)\nm%%() = 1,1,1,1, 1,0,0,1, 1,0,0,1, 1,1,1,1\nRay Map 4, 4, m%%()\nRay Camera 2.5, 2.5, 0, 66\nz = 0\nn = 0\nDo\nt = 1 / 2\nRay Turn t\nRay Render\nn = n + 1\nLoop\n' >"$d/spin.want"
tr -d '\r' <"$d/data/raymite/A/spin.bas" | cmp -s - "$d/spin.want" || { echo "FAIL: SAVE wrote something else"; cat "$d/data/raymite/A/spin.bas"; fail=1; }
exit $fail
