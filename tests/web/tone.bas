' tests/web/tone.bas - a 440 Hz tone for one second through Web Audio
PLAY TONE 440, 440, 1000
PAUSE 1200
