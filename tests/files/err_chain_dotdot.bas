' CHAIN cannot climb out of the drive: .. stops at B:/
CHAIN "../../outside/canary"
