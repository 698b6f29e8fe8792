#!/bin/sh
# autorun.sh RAYMITE OUTDIR - OPTION AUTORUN and OPTION DEFAULT MODE across
# restarts: several prompt sessions in a row sharing one state and config
# folder, each one's stdout compared with a transcript written by hand from
# the manual ("OPTION AUTORUN", "OPTION DEFAULT MODE") and the firmware's
# start-up (no banner when there is a program to run; an empty program or
# slot, or one that cannot be prepared, cancels the option; OPTION LIST's
# "OPTION AUTORUN n,NORESET" and "OPTION DEFAULT MODE n" lines).
set -u
r=$1
out=$2/autorun.d
rm -rf "$out"
mkdir -p "$out/data/raymite/A"
cd "$out" || exit 1
export XDG_STATE_HOME="$out/state" XDG_DATA_HOME="$out/data" XDG_CONFIG_HOME="$out/config"
fail=0
n=0
banner='PicoMiteVGA MMBasic RP2350A Edition V6.03.00
Copyright 2011-2026 Geoff Graham
Copyright 2016-2026 Peter Mather
'
# session INPUT EXPECTED [raymite options]: one start of raymite
session() {
    n=$((n + 1))
    input=$1
    want=$2
    shift 2
    printf '%s' "$input" | "$r" --headless --timeout 20 "$@" >"s$n.out" 2>"s$n.err"
    printf "%s\n" "$want" >"s$n.want" # the end of input ends the last prompt's line
    if ! diff -u "s$n.want" "s$n.out" >"s$n.diff"; then
        echo "FAIL session $n: stdout differs"
        cat "s$n.diff"
        fail=1
    fi
    [ -s "s$n.err" ] && { echo "FAIL session $n: stderr"; cat "s$n.err"; fail=1; }
}

# 1: a program in memory, one in slot 2; the forms of the option
session 'autosave
print "slot two"
'"$(printf '\032')"'flash save 2
new
autosave
print "in memory"
'"$(printf '\032')"'option autorun 2
option list
? mm.info(option autorun); " "; mm.info$(autorun)
option autorun on, noreset
option list
? mm.info(option autorun); " "; mm.info$(autorun)
option autorun 4
option autorun 1, reset
option autorun 1, noreset, 3
option autorun 2
' "$banner
> autosave
print \"slot two\"
> flash save 2
> new
> autosave
print \"in memory\"
> option autorun 2
> option list
PicoMiteVGA MMBasic RP2350A Edition V6.03.00
OPTION AUTORUN 2
> ? mm.info(option autorun); \" \"; mm.info\$(autorun)
2 On
> option autorun on, noreset
> option list
PicoMiteVGA MMBasic RP2350A Edition V6.03.00
OPTION AUTORUN ON,NORESET
> ? mm.info(option autorun); \" \"; mm.info\$(autorun)
On On
> option autorun 4
Error : 4 is invalid (valid is 0 to 3)
> option autorun 1, reset
Error : Invalid syntax
> option autorun 1, noreset, 3
Error : Argument count
> option autorun 2
> "

# 2: AUTORUN 2 runs slot 2 without the banner; the program in memory stays
session 'list
option autorun on
' "slot two
> list
Print \"in memory\"
> option autorun on
> "

# 3: AUTORUN ON runs the program in memory; NEW empties it
session 'new
' "in memory
> new
> "

# 4: nothing to run: the banner, and the option is cancelled
session 'option list
autosave
sub a
end sub
sub a
end sub
'"$(printf '\032')"'option autorun on
' "$banner
> option list
PicoMiteVGA MMBasic RP2350A Edition V6.03.00
> autosave
sub a
end sub
sub a
end sub
> option autorun on
> "

# 5: a program that cannot be prepared: its error, the option cancelled
session 'option list
' "[3] sub a
Error: Duplicate name
> option list
PicoMiteVGA MMBasic RP2350A Edition V6.03.00
> "

# 6: an empty slot: the banner, the option cancelled; then OPTION DEFAULT MODE
session 'option autorun 3
' "$banner
> option autorun 3
> "
session 'option list
option default mode 2
? mm.hres; mm.vres; mm.info(fontwidth); mm.info(fontheight)
option list
option default mode 0
option default mode 4
option disk save "opts"
' "$banner
> option list
PicoMiteVGA MMBasic RP2350A Edition V6.03.00
> option default mode 2
> ? mm.hres; mm.vres; mm.info(fontwidth); mm.info(fontheight)
 320 240 6 8
> option list
PicoMiteVGA MMBasic RP2350A Edition V6.03.00
OPTION DEFAULT MODE 2
> option default mode 0
Error : 0 is invalid (valid is 1 to 3)
> option default mode 4
Error : 4 is invalid (valid is 1 to 3)
> option disk save \"opts\"
> "
# the firmware's portable option file: SCREENMODE2 is 31, font 7 scale 1 97
printf '# PicoMite option configuration\r\n# Restored by name onto factory defaults; safe across firmware versions.\r\nDISPLAY_TYPE=31\r\nDefaultFont=97\r\n' >opts.want
cmp -s opts.want data/raymite/A/opts.opt || { echo "FAIL: OPTION DISK SAVE of DEFAULT MODE 2"; od -c data/raymite/A/opts.opt; fail=1; }

# 8: the next start is in MODE 2; in a program the option is refused; MODE 3
session '? mm.hres; mm.vres
autosave
option default mode 3
'"$(printf '\032')"'run
option default mode 3
? mm.hres; mm.vres; mm.info(fontwidth)
option reset
option list
' "$banner
> ? mm.hres; mm.vres
 320 240
> autosave
option default mode 3
> run
[1] option default mode 3
Error : Invalid in a program
> option default mode 3
> ? mm.hres; mm.vres; mm.info(fontwidth)
 640 480 8
> option reset
> option list
PicoMiteVGA MMBasic RP2350A Edition V6.03.00
> "

# 9: OPTION DISK LOAD brings DEFAULT MODE 2 and NORESET back
printf '# c\r\n# c\r\nAutorun=1\r\nDISPLAY_TYPE=31\r\nDefaultFont=97\r\nNoReset=1\r\n' >data/raymite/A/back.opt
session 'option disk load "back"
option list
option autorun off
option list
' "$banner
> option disk load \"back\"
> option list
PicoMiteVGA MMBasic RP2350A Edition V6.03.00
OPTION AUTORUN 1,NORESET
OPTION DEFAULT MODE 2
> option autorun off
> option list
PicoMiteVGA MMBasic RP2350A Edition V6.03.00
OPTION DEFAULT MODE 2
> "

# 10: the HDMI edition's banner and modes 4 and 5 as MODE allows them (at
# 1280x720 mode 5 is a quarter of it, mode 4 only at 640x480 / 720x400)
session 'option default mode 5
? mm.hres; mm.vres
option default mode 4
option default mode 1
option reset
' "PicoMiteHDMI MMBasic RP2350A Edition V6.03.00
Copyright 2011-2026 Geoff Graham
Copyright 2016-2026 Peter Mather

> option default mode 5
> ? mm.hres; mm.vres
 320 180
> option default mode 4
Error : Mode not available in this resolution
> option default mode 1
> option reset
> " --edition hdmi --resolution 1280x720
exit $fail
