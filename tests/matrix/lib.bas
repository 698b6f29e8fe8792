' lib.bas - appended to every program the matrix generates: state dumps
' taken before and after a rejected call, so the driver can check that a
' rejected call changed nothing. Every query traps its own error, so a dump
' works in any state (closed raycaster, no map, MODE 1, ...). Dumps collect
' their lines in MxOut$() (DIMmed by the generated program) instead of
' printing them: PRINT draws on the screen console, which would change the
' very pixels the display dump hashes.

' One dump line.
SUB MxPut(t$)
  MxN = MxN + 1
  MxOut$(MxN) = t$
END SUB

' Every collected line, to stdout, after a marker line that starts on a
' line of its own whatever the program printed before.
SUB MxPrintAll
  LOCAL INTEGER MxI
  PRINT
  PRINT "@@dump"
  FOR MxI = 1 TO MxN
    PRINT MxOut$(MxI)
  NEXT MxI
  MxN = 0
END SUB

' A number as STR$ writes it, after a blank (the dumps' separator).
FUNCTION MxF$(v)
  MxF$ = " " + STR$(v)
END FUNCTION

' The raycaster: camera, last cast, sprite slots, wall definitions, the map
' (cells and door offsets, the first 40 x 40 cells) and the column buffer.
SUB MxDumpRay
  LOCAL INTEGER mw, mh, mx, my, mi
  LOCAL FLOAT mv
  LOCAL ms$
  MxPut "-- ray"
  ON ERROR SKIP
  mv = RAY(CAMX)
  IF MM.ERRNO THEN
    MxPut "state: " + MM.ERRMSG$
    EXIT SUB
  ENDIF
  MxPut "camera" + MxF$(RAY(CAMX)) + MxF$(RAY(CAMY)) + MxF$(RAY(CAMA))
  MxPut "cast" + MxF$(RAY(CASTDIST)) + MxF$(RAY(CASTWALL)) + MxF$(RAY(CASTSIDE)) + MxF$(RAY(CASTX)) + MxF$(RAY(CASTY))
  MxPut "sprites" + MxF$(RAY(SPRITES))
  FOR mi = 0 TO 31
    MxPut "slot" + MxF$(mi) + MxF$(RAY(SPRITEX mi)) + MxF$(RAY(SPRITEY mi))
  NEXT mi
  FOR mi = 1 TO 31
    MxPut "define" + MxF$(mi) + MxF$(RAY(DEFINE mi, 0)) + MxF$(RAY(DEFINE mi, 1)) + MxF$(RAY(DEFINE mi, 2)) + MxF$(RAY(DEFINE mi, 3))
  NEXT mi
  ON ERROR SKIP
  mw = RAY(MAPW)
  IF MM.ERRNO THEN
    MxPut "map: " + MM.ERRMSG$
  ELSE
    mh = RAY(MAPH)
    MxPut "map" + MxF$(mw) + MxF$(mh)
    FOR my = 0 TO MIN(mh, 40) - 1
      ms$ = ""
      FOR mx = 0 TO MIN(mw, 40) - 1
        ms$ = ms$ + MID$("0123456789ABCDEFGHIJKLMNOPQRSTUV", RAY(CELL mx, my) + 1, 1)
        mv = RAY(DOOR mx, my)
        IF mv <> -1 THEN MxPut "door" + MxF$(mx) + MxF$(my) + MxF$(mv)
      NEXT mx
      MxPut ms$
    NEXT my
  ENDIF
  FOR mi = 0 TO 640 STEP 40
    ON ERROR SKIP
    mv = RAY(DIST mi)
    IF MM.ERRNO THEN
      MxPut "column" + MxF$(mi) + ": " + MM.ERRMSG$
    ELSE
      MxPut "column" + MxF$(mi) + MxF$(mv) + MxF$(RAY(WALL mi))
    ENDIF
  NEXT mi
END SUB

' The display: mode size, colours, cursor, font, and hashes of every third
' pixel of every third row of the write target, one per 24-row band (so a
' difference points at the rows).
SUB MxDumpGfx
  LOCAL INTEGER gx, gy, gh
  LOCAL gs$
  MxPut "-- gfx" + MxF$(MM.HRES) + MxF$(MM.VRES) + MxF$(MM.INFO(FCOLOUR)) + MxF$(MM.INFO(BCOLOUR)) + MxF$(MM.INFO(HPOS)) + MxF$(MM.INFO(VPOS)) + MxF$(MM.INFO(FONTWIDTH)) + MxF$(MM.INFO(FONTHEIGHT))
  FOR gy = 0 TO MM.VRES - 1
    IF gy MOD 24 = 0 THEN gh = gy
    IF gy MOD 3 = 1 THEN
      FOR gx = (gy MOD 9) \ 3 TO MM.HRES - 1 STEP 3
        gh = (gh * 31 + PIXEL(gx, gy)) AND &HFFFFFFF
      NEXT gx
    ENDIF
    IF gy MOD 24 = 23 OR gy = MM.VRES - 1 THEN gs$ = gs$ + " " + HEX$(gh)
  NEXT gy
  MxPut "pixels" + gs$
END SUB

' The picture RAY RENDER draws now (floor and ceiling colours and patterns
' are seen only there): a render, then the display dump. Rendering twice
' from an unchanged state draws the same picture, so before and after
' agree unless the call changed something.
SUB MxDumpRender
  MxPut "-- render"
  ON ERROR SKIP
  RAY RENDER
  IF MM.ERRNO THEN
    MxPut "render: " + MM.ERRMSG$
  ELSE
    MxDumpGfx
  ENDIF
END SUB

' Which framebuffers exist: creating one that exists fails and changes
' nothing; one that did not exist is created and closed again at once.
SUB MxDumpFb
  LOCAL fs$
  ON ERROR SKIP
  FRAMEBUFFER CREATE
  IF MM.ERRNO THEN
    fs$ = "F"
  ELSE
    FRAMEBUFFER CLOSE F
    fs$ = "-"
  ENDIF
  ON ERROR SKIP
  FRAMEBUFFER CREATE 2
  IF MM.ERRNO THEN
    fs$ = fs$ + "2"
  ELSE
    FRAMEBUFFER CLOSE 2
    fs$ = fs$ + "-"
  ENDIF
  ON ERROR SKIP
  FRAMEBUFFER LAYER
  IF MM.ERRNO THEN
    fs$ = fs$ + "L"
  ELSE
    FRAMEBUFFER CLOSE L
    fs$ = fs$ + "-"
  ENDIF
  ON ERROR SKIP
  FRAMEBUFFER LAYER TOP
  IF MM.ERRNO THEN
    fs$ = fs$ + "T"
  ELSE
    FRAMEBUFFER CLOSE T
    fs$ = fs$ + "-"
  ENDIF
  MxPut "-- framebuffers " + fs$
END SUB

' The pixels of F, 2, L and T (those that exist): each is made the write
' target in turn and hashed, every sixth pixel of every sixth row; then N
' is the write target again. For tables whose programs draw into N: a
' rejected call that changed the target has already shown in the display
' dump taken before this one.
SUB MxDumpBuffers
  LOCAL INTEGER bx, by, bh, bi
  LOCAL bs$
  FOR bi = 1 TO 4
    bs$ = MID$("F2LT", bi, 1)
    ON ERROR SKIP
    FRAMEBUFFER WRITE bs$
    IF MM.ERRNO THEN
      MxPut "buffer " + bs$ + ": " + MM.ERRMSG$
    ELSE
      bh = bi
      FOR by = 2 TO MM.VRES - 1 STEP 6
        FOR bx = (by MOD 4) TO MM.HRES - 1 STEP 6
          bh = (bh * 31 + PIXEL(bx, by)) AND &HFFFFFFF
        NEXT bx
      NEXT by
      MxPut "buffer " + bs$ + " " + HEX$(bh)
    ENDIF
  NEXT bi
  FRAMEBUFFER WRITE N
END SUB

' Sprite buffers 1-64: which are loaded (a one-pixel LOADARRAY fails on a
' loaded buffer and is undone on an empty one), and for buffers 1-3 a hash
' of the billboard the raycaster draws from them (pixels, size and the
' transparent colour). Uses the raycaster and draws on the write target,
' so only the sprite table dumps it (and it dumps neither of those).
SUB MxDumpSprites
  LOCAL INTEGER sb, sx, sy, sh
  LOCAL ss$
  LOCAL INTEGER sp%(1)
  LOCAL INTEGER sm%(24)
  FOR sb = 1 TO 64
    ON ERROR SKIP
    SPRITE LOADARRAY sb, 1, 1, sp%()
    IF MM.ERRNO THEN
      ss$ = ss$ + "#"
    ELSE
      SPRITE CLOSE sb
      ss$ = ss$ + "."
    ENDIF
  NEXT sb
  MxPut "-- sprites " + ss$
  FOR sx = 0 TO 24
    IF sx < 5 OR sx > 19 OR sx MOD 5 = 0 OR sx MOD 5 = 4 THEN sm%(sx) = 1
  NEXT sx
  FOR sb = 1 TO 3
    IF MID$(ss$, sb, 1) = "#" THEN
      RAY MAP 5, 5, sm%()
      RAY CAMERA 1.5, 2.5, 0, 60
      RAY SPRITE 0, sb, 2.5, 2.5
      ON ERROR SKIP
      RAY RENDER
      IF MM.ERRNO THEN
        MxPut "billboard" + MxF$(sb) + ": " + MM.ERRMSG$
      ELSE
        sh = 0
        FOR sy = 0 TO MM.VRES - 1 STEP 5
          FOR sx = 0 TO MM.HRES - 1 STEP 5
            sh = (sh * 31 + PIXEL(sx, sy)) AND &HFFFFFFF
          NEXT sx
        NEXT sy
        MxPut "billboard" + MxF$(sb) + " " + HEX$(sh)
      ENDIF
      RAY CLOSE
    ENDIF
  NEXT sb
END SUB
