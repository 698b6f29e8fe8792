#!/bin/sh
# files.sh - raymite's files are safe: --screenshot / --record at a
# directory are refused (message, nonzero status, the directory untouched);
# writes that really fail (a file system that refuses new files, a full
# device, the file size limit) are reported in one line with exit status 1,
# and leave neither a partial file nor a temporary under or beside the
# final name (an older file there stays as it was); a capture is written
# under a temporary name and renamed when complete; the examples, run
# headless in an empty current directory with HOME and TMPDIR empty too,
# write nothing anywhere.
. "$(dirname "$0")/lib.sh"
: "${EXAMPLES:?}"
w="$OUT/files"
rm -rf "$w"
mkdir -p "$w"
cd "$w" || exit 1

# A picture that does not compress to nothing, and frames to record.
cat >prog.bas <<'EOF'
MODE 2
FOR i = 0 TO 2999
  PIXEL (i * 37) MOD 320, (i * 53) MOD 240, RGB((i * 7) AND 255, (i * 13) AND 255, (i * 29) AND 255)
NEXT i
FRAMEBUFFER CREATE
FOR i = 1 TO 5
  FRAMEBUFFER WAIT
  PIXEL i, i, RGB(WHITE)
NEXT i
EOF

# run NAME ARGS...: raymite headless on prog.bas; $st, $NAME.err. Output
# goes through a pipe, which the file size limit below does not cover.
run() {
    name=$1
    shift
    { "$RAYMITE" --headless --frames 4 "$@" prog.bas 2>&1 >/dev/null </dev/null
      echo "status $?"; } | cat >"$name.log"
    st=$(sed -n 's/^status //p' "$name.log")
    grep -v '^status ' "$name.log" >"$name.err"
}

# expect_err NAME STATUS MESSAGE: the run ended with STATUS (or any nonzero
# status for "nonzero") and printed exactly MESSAGE on stderr.
expect_err() {
    if [ "$2" = nonzero ]; then
        [ "$st" != 0 ] || fail "$1: exit status 0, expected an error"
    else
        [ "$st" = "$2" ] || fail "$1: exit status $st, expected $2"
    fi
    [ "$(cat "$1.err")" = "$3" ] || fail "$1: stderr '$(cat "$1.err")', expected '$3'"
}

# no_temp DIR NAME: no NAME.tmp* left in DIR
no_temp() {
    for t in "$1/$2".tmp*; do
        [ -e "$t" ] && fail "a temporary was left: $t"
    done
}

# --- a directory is refused, and stays as it was
mkdir shots
echo keep >shots/inside
for opt in --screenshot --record; do
    run "dir$opt" "$opt" shots
    expect_err "dir$opt" nonzero "raymite: cannot write shots: it is a directory"
    [ "$(ls -A shots)" = inside ] && [ "$(cat shots/inside)" = keep ] ||
        fail "dir$opt: the directory changed: $(ls -A shots)"
done

# --- an empty name: the same refusal from both options
for opt in --screenshot --record; do
    run "empty$opt" "$opt" ""
    expect_err "empty$opt" 2 "raymite: cannot write an empty file name"
done

# --- folders that cannot hold the file: refused before the program runs
run parent_file --screenshot prog.bas/x.png
expect_err parent_file nonzero "raymite: cannot write prog.bas/x.png: Not a directory"
run no_folder --record /proc/self/nonexistent/x.gif
expect_err no_folder nonzero "raymite: cannot write /proc/self/nonexistent/x.gif: No such file or directory"

# --- a file system that refuses new files even to root
# (sysfs says Permission denied; mounted read-only it says so instead: the
# reason expected is the one the shell gets)
if [ -d /sys ] && ! (: >/sys/raymite-probe) 2>/dev/null; then
    why=$( (: >/sys/raymite-probe) 2>&1 | sed 's/.*: //')
    run sys_png --screenshot /sys/raymite-x.png
    expect_err sys_png 2 "raymite: cannot write /sys/raymite-x.png: $why"
    run sys_gif --record /sys/raymite-x.gif
    expect_err sys_gif 2 "raymite: cannot write /sys/raymite-x.gif: $why"
    [ -e /sys/raymite-x.png ] || [ -e /sys/raymite-x.gif ] && fail "sys: a file appeared in /sys"
else
    echo "note: /sys is missing or writable here, that case is not run"
fi

# --- a full device: a node of our own like /dev/full (never the system's,
# which a regression would replace with a file)
if mknod -m 666 full c 1 7 2>/dev/null; then
    for opt in --screenshot --record; do
        run "full$opt" "$opt" full
        expect_err "full$opt" 1 "raymite: cannot write full: No space left on device"
        [ -c full ] || fail "full$opt: the device node was replaced: $(ls -l full)"
        no_temp . full
    done
    # a device that takes everything is written in place, not renamed over
    mknod -m 666 null c 1 3
    run null --screenshot null --record null
    expect_err null 0 ""
    [ -c null ] || fail "null: the device node was replaced: $(ls -l null)"
    no_temp . null
    rm -f full null
else
    echo "note: mknod is not allowed here, the full-device case is not run"
fi

# --- a named pipe is written in place at the end and not opened before
# (opening it waits for a reader; a probe at the start would hand the
# reader an empty file and leave the real write waiting for ever)
if mkfifo pipe.png 2>/dev/null; then
    timeout 20 cat pipe.png >piped.png &
    reader=$!
    timeout 20 "$RAYMITE" --headless --frames 4 --screenshot pipe.png prog.bas >/dev/null 2>pipe.err </dev/null
    st=$?
    wait "$reader"
    [ "$st" = 0 ] || fail "pipe: exit status $st ($(cat pipe.err))"
    [ "$(head -c 4 piped.png | tail -c 3)" = PNG ] || fail "pipe: the reader got no PNG"
    [ -p pipe.png ] || fail "pipe: the pipe was replaced"
    rm -f pipe.png piped.png pipe.err
else
    echo "note: mkfifo is not allowed here, the pipe case is not run"
fi

# --- the file size limit: the write fails part way (SIGXFSZ ignored, so
# write() returns EFBIG); the older file under the final name survives
for ext in png gif; do
    [ "$ext" = png ] && opt=--screenshot || opt=--record
    echo old >"old.$ext"
    (trap '' XFSZ; ulimit -f 2 && run "limit_$ext" "$opt" "old.$ext")
    st=$(sed -n 's/^status //p' "limit_$ext.log")
    expect_err "limit_$ext" 1 "raymite: cannot write old.$ext: File too large"
    [ "$(cat "old.$ext")" = old ] || fail "limit_$ext: the older file was overwritten"
    no_temp . "old.$ext"
done

# --- a capture is complete or absent: while a recording runs its final
# name does not exist and a temporary beside it does; Ctrl-C ends the run
# and the recording is renamed into place, the temporary gone.
printf 'FRAMEBUFFER CREATE\nFRAMEBUFFER WAIT\nPRINT "ready"\nPAUSE 1\nDO\n  FRAMEBUFFER WAIT\nLOOP\n' >endless.bas
if start rec --headless --record "$w/rec.gif" "$w/endless.bas"; then
    [ -e rec.gif ] && fail "rec: rec.gif exists while the recording runs"
    set -- rec.gif.tmp*
    [ -f "$1" ] || fail "rec: no temporary beside rec.gif while recording"
    kill -INT "$pid"
    finish_within rec 2000 130
    [ -s rec.gif ] || fail "rec: rec.gif missing after the run"
    [ "$(head -c 6 rec.gif)" = GIF89a ] || fail "rec: rec.gif is not a GIF"
    no_temp . rec.gif
fi
# the same through a symbolic link: the file it names is replaced, the
# link stays a link
ln -s rec.gif link.gif
run link --record link.gif --screenshot link.gif
expect_err link 0 ""
[ -L link.gif ] || fail "link: link.gif is no longer a link"
no_temp . rec.gif
no_temp . link.gif

# --- nothing written anywhere it was not asked to: every example headless
# in an empty current directory, HOME and TMPDIR empty folders too. The
# one thing an example may write is a flash slot (gemhunt.bas puts its
# tile set in slot 1 with FLASH LOAD IMAGE, as a device's flash keeps
# it): with XDG_STATE_HOME empty too, that is the only file that appears.
mkdir cwd home tmp state
for ex in "$EXAMPLES"/*.bas; do
    b=$(basename "$ex" .bas)
    (cd cwd && HOME="$w/home" TMPDIR="$w/tmp" XDG_STATE_HOME="$w/state" XDG_DATA_HOME= \
        "$RAYMITE" --headless --frames 30 \
        --keys "5:w 10:SPACE 15:ESC" "$ex" >"$w/ex_$b.out" 2>"$w/ex_$b.err" </dev/null)
    s=$?
    [ "$s" = 0 ] || fail "example $b: exit status $s: $(head -3 "$w/ex_$b.err")"
done
for d in cwd home tmp; do
    [ -z "$(ls -A "$d")" ] || fail "the examples wrote into $d: $(ls -A "$d")"
done
got=$(cd state && find . -type f | sort | tr '\n' ' ')
[ "$got" = "./raymite/flash/slot1.bin " ] ||
    fail "the examples wrote into their state folder: '$got', expected only the flash slot 1"
[ -z "$(ls -A "$EXAMPLES" | grep -v -E '\.(bas|spr|bmp)$')" ] ||
    fail "files appeared beside the examples: $(ls -A "$EXAMPLES")"
finish
