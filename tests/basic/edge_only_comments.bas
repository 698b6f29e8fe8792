' nothing
REM nothing

