? "hi"; 5
IF 1 THEN ? "then"
