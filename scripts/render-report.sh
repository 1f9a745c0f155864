#!/usr/bin/env bash
# Renders an HTML report to PNG with headless Chromium, so that a person can look at it.
#   scripts/render-report.sh REPORT.html OUT.png [WIDTH] [HEIGHT]
# Without HEIGHT the picture is as tall as the page (measured by laying the page out first).
# Needs Debian's chromium (apt-get install -y chromium). Nothing is fetched from the network.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 REPORT.html OUT.png [WIDTH] [HEIGHT]" >&2
  exit 2
fi
report=$(realpath "$1")
out=$(realpath -m "$2")
width=${3:-1240}
height=${4:-}
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "$0: chromium not found (apt-get install -y chromium)" >&2
  exit 1
fi
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
flags=(--headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking
  --disable-component-update --disable-sync --disable-quic --user-data-dir="$profile" --hide-scrollbars)
if [ -z "$height" ]; then
  # Lay a copy of the page out at the width, with a script that writes its height into the DOM.
  probe="$profile/probe.html"
  cat "$report" > "$probe"
  echo '<script>document.documentElement.setAttribute("data-page-height", Math.ceil(document.documentElement.scrollHeight));</script>' >> "$probe"
  height=$("$browser" "${flags[@]}" --window-size="$width,800" --dump-dom "file://$probe" 2>/dev/null |
    grep -o 'data-page-height="[0-9]*"' | head -n 1 | grep -o '[0-9]*' || true)
  if [ -z "$height" ]; then
    echo "$0: could not measure the page; give HEIGHT" >&2
    exit 1
  fi
fi
"$browser" --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking \
  --disable-component-update --disable-sync --disable-quic --user-data-dir="$profile" \
  --hide-scrollbars --window-size="$width,$height" --screenshot="$out" "file://$report" >/dev/null 2>&1
test -s "$out" || { echo "$0: no screenshot written" >&2; exit 1; }
echo "wrote $out"
