' FILES pauses with PRESS ANY KEY ... every screen full: the heading and
' 20 entries on the first, 21 on the next (the firmware's ListCnt from 3,
' then 2, against 24 lines less 1). The key (x) goes on; when no key can
' come any more, the listing goes on without pausing.
FILES "f*.txt"
FILES "f*.txt"
