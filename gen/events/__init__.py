"""Event recordings: `stereovp import-events REC.aedat4 -o OUT.svpevt` converts a
DV (iniVation) aedat4 stereo recording to the event file of docs/EVENTS.md."""
