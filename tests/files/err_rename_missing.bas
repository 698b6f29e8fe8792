' RENAME of a name that is not there
RENAME "x" AS "y"
