' Collision reports as the firmware's engine makes them (expected values
' worked out by hand from SPRITE_User_Manual.md and the rules in
' docs/sprites.md): bounding boxes that overlap or touch collide, a
' one-pixel gap does not; other layers are ignored, layer 0 meets all;
' each contact and edge is reported once; edges &HF1 &HF2 &HF4 &HF8;
' static objects &H80 + n with a strict overlap; SPRITE(C, #0) after MOVE.
MODE 2
DIM a%(15)
FOR i = 0 TO 15 : a%(i) = RGB(WHITE) : NEXT
SPRITE LOADARRAY 1, 4, 4, a%()
SPRITE COPY 1, 2, 4
SPRITE SHOW 1, 100, 100, 1
SPRITE SHOW 2, 105, 100, 1
PRINT "gap"; SPRITE(C, 2); SPRITE(S); SPRITE(T, 2)
SPRITE SHOW 2, 104, 100, 1
PRINT "touch"; SPRITE(C, 2); SPRITE(C, 2, 1); SPRITE(S); SPRITE(T, 2); SPRITE(T, 1)
SPRITE SHOW 2, 103, 101, 1
PRINT "again"; SPRITE(C, 2); SPRITE(T, 2)
PRINT "D"; SPRITE(D, 1, 2); " V"; SPRITE(V, 1, 2)
SPRITE SHOW 3, 101, 101, 2
PRINT "layer 2"; SPRITE(C, 3); SPRITE(T, 3)
SPRITE SHOW 4, 101, 102, 0
PRINT "layer 0"; SPRITE(C, 4); SPRITE(C, 4, 1); SPRITE(C, 4, 2); SPRITE(C, 4, 3)
PRINT "counts"; SPRITE(N); SPRITE(N, 0); SPRITE(N, 1); SPRITE(N, 2); SPRITE(N, 3)
SPRITE HIDE 3 : SPRITE HIDE 4 : SPRITE HIDE 2
SPRITE SHOW 1, -1, -2, 1
PRINT "edges"; SPRITE(C, 1); SPRITE(C, 1, 1); SPRITE(C, 1, 2); SPRITE(E, 1)
SPRITE SHOW 1, -2, 5, 1
PRINT "still out"; SPRITE(C, 1); SPRITE(E, 1)
SPRITE SHOW 1, MM.HRES - 3, MM.VRES - 2, 1
PRINT "far edges"; SPRITE(C, 1); SPRITE(C, 1, 1); SPRITE(C, 1, 2); SPRITE(E, 1)
SPRITE STATIC 1, 200, 200, 10, 10
SPRITE SHOW 1, 196, 196, 1
PRINT "static gap"; SPRITE(C, 1); SPRITE(E, 1)
SPRITE SHOW 1, 197, 197, 1
PRINT "static"; SPRITE(C, 1); SPRITE(C, 1, 1); SPRITE(ST, COLLISION); SPRITE(ST, OBJECT)
PRINT SPRITE(ST, 1, X); SPRITE(ST, 1, Y); SPRITE(ST, 1, W); SPRITE(ST, 1, H); SPRITE(ST, 1, A); SPRITE(ST, 2, X); SPRITE(ST, 2, A)
SPRITE STATIC 1, OFF
PRINT SPRITE(ST, 1, A)
' a routine set after the collision still gets it, once
SPRITE INTERRUPT hit
PRINT "after set"
SPRITE SHOW 2, 50, 50, 1
SPRITE SHOW 3, 52, 52, 1
PAUSE 1
' MOVE: everything moved, SPRITE(C, #0) lists who hit something
SPRITE NOINTERRUPT
SPRITE NEXT 1, 20, 20
SPRITE NEXT 2, 23, 23
SPRITE MOVE
PRINT "move"; SPRITE(S); SPRITE(C, 0); SPRITE(C, 0, 1); SPRITE(C, 0, 2); SPRITE(C, 1); SPRITE(C, 1, 1)
END
SUB hit
  PRINT "hit by"; SPRITE(S); " count"; SPRITE(C, SPRITE(S)); " first"; SPRITE(C, SPRITE(S), 1)
END SUB
