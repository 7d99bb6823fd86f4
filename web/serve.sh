#!/usr/bin/env bash
# Build the site and serve it on localhost (default port 8080: PORT=… to change).
set -euo pipefail
cd "$(dirname "$0")"
./build.sh
PORT=${PORT:-8080}
echo "motioncone: open http://localhost:$PORT/" >&2
exec python3 -m http.server "$PORT" --bind 127.0.0.1 --directory dist
