#!/bin/sh
# headless.sh - raymite with --headless first, so that tests/basic's runner
# (which takes one program path for raymite) runs the bind tests without a
# window even where a display is available. RAYMITE names the executable.
exec "$RAYMITE" --headless "$@"
