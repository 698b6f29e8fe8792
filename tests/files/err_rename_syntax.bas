' RENAME needs AS
RENAME "x", "y"
