#!/usr/bin/env bash
# The browser test's two steps, for ctest (tests/CMakeLists.txt):
#   run.sh install                              npm install of the committed lock file, here
#   run.sh test SLASIM SOURCE_DIR WORK_DIR [PNG] the test itself (serve_browser_test.js)
# Missing tools fail with a message that says where they come from.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
need() {
  command -v "$1" >/dev/null || { echo "browser test: $1 not found; scripts/install-deps.sh installs it ($2)"; exit 1; }
}
case "${1:-}" in
  install)
    need node "Debian package nodejs"
    need npm "Debian package npm"
    cd "$here"
    # The lock file pins puppeteer-core and everything under it; no install scripts run (and
    # puppeteer-core has none: it never downloads a browser).
    npm install --no-audit --no-fund --ignore-scripts --loglevel=error
    ;;
  test)
    shift
    need node "Debian package nodejs"
    [ -x /usr/bin/chromium ] || { echo "browser test: /usr/bin/chromium not found; scripts/install-deps.sh installs it (Debian package chromium)"; exit 1; }
    [ -d "$here/node_modules/puppeteer-core" ] || { echo "browser test: puppeteer-core missing; run: bash $here/run.sh install"; exit 1; }
    exec node "$here/serve_browser_test.js" "$@"
    ;;
  *)
    echo "usage: run.sh install | run.sh test SLASIM SOURCE_DIR WORK_DIR [SCREENSHOT.png]" >&2
    exit 2
    ;;
esac
