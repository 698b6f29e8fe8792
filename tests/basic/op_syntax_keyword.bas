x = TO
