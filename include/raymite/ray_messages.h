/* The RAY command set's error texts: one place for the desktop binding
 * (src/bind/cmd_ray.c) and the firmware adapter (port/picomite/Raycaster.c).
 * Written in the firmware's error() format language, not printf: `%`
 * inserts an int, `$` a C string, `@` a character; everything else is
 * literal. The desktop binding formats them with the same language.
 * [compat] the firmware writes `%d`, which its format language prints as
 * the number followed by a stray `d` ("Sprite buffer 7d not loaded"); these
 * texts say what was meant. */
#ifndef RAYMITE_RAY_MESSAGES_H
#define RAYMITE_RAY_MESSAGES_H

/* The firmware's generic range message (getint): value, low, high. */
#define RAY_MSG_RANGE "% is invalid (valid is % to %)"

#define RAY_MSG_NOT_INITIALISED "Raycaster not initialised"
#define RAY_MSG_NO_MAP "No map defined"
#define RAY_MSG_NO_MEMORY "Not enough memory"
/* A NaN or infinite coordinate, angle, speed or offset. */
#define RAY_MSG_NOT_FINITE "Number is not finite"
/* RAY MAP, integer form: element count needed. */
#define RAY_MSG_MAP_TOO_SMALL "Map array too small: need % elements"
/* RAY MAP, integer form: the value, then its element index. */
#define RAY_MSG_MAP_VALUE "Map value % at element % is invalid (valid is 0 to 31)"
/* RAY MAP with an array that is neither INTEGER nor STRING (argument 3). */
#define RAY_MSG_MAP_ARRAY "Argument 3 must be an integer or string array"
/* RAY MAP, string form: rows needed. */
#define RAY_MSG_MAP_ROWS "String array too small: need % rows"
/* RAY MAP, string form: row index (0-based), characters needed. */
#define RAY_MSG_MAP_ROW_SHORT "Row % string too short: need % chars"
/* RAY MAP, string form: the character, row (0-based), column (0-based). */
#define RAY_MSG_MAP_CHAR "Invalid map character @ at row % column %"
/* A one-character wall type string that is not 0-9, A-V or a-v. */
#define RAY_MSG_WALL_CHAR "Invalid wall type character @"
/* A wall type string that is not exactly one character long. */
#define RAY_MSG_WALL_STRING "Wall type string must be one character"
#define RAY_MSG_NOT_A_DOOR "Cell %,% is not a door (wall type % has no door flag)"
#define RAY_MSG_TOO_MANY_DOORS "Maximum % active doors exceeded"
#define RAY_MSG_SPRITE_NOT_LOADED "Sprite buffer % not loaded"
/* RAY RENDER / RAY MINIMAP with nowhere 4-bit to draw. */
#define RAY_MSG_NO_FRAMEBUFFER "No framebuffer: use FRAMEBUFFER CREATE first"
/* RAY RENDER / RAY MINIMAP in a 1-bit display mode (desktop MODE 1). */
#define RAY_MSG_MODE "RAY needs a 16-colour mode: use MODE 2 or MODE 3"
/* RAY(DIST col) / RAY(WALL col) before any RAY RENDER. */
#define RAY_MSG_NO_RENDER "No columns: use RAY RENDER first"

#endif
