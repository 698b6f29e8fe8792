' OPEN through a link that leads out of the drive
OPEN "out/canary" FOR INPUT AS #1
