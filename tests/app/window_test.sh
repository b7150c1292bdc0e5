#!/bin/sh
# The real viewer window under a virtual X server (Xvfb): it must open, render frames and show
# what the headless renderer shows for the same scene and size.
# Usage: window_test.sh RADLAB OUTPUT_DIR. Exit 77 (CTest: skipped) only when Xvfb is absent.
set -u
radlab=$1
out=$2
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "SKIPPED: xvfb-run is not installed (apt-get install xvfb xauth); the window is untested"
  exit 77
fi
mkdir -p "$out"
rm -f "$out/window.png" "$out/headless.png" "$out/headless-diff.png"
xvfb-run -a -s "-screen 0 800x600x24" "$radlab" view --size 320x240 --frames 10 \
  --screenshot "$out/window.png" || { echo "FAILED: the viewer exited with $?"; exit 1; }
[ -s "$out/window.png" ] || { echo "FAILED: the viewer wrote no screenshot"; exit 1; }
# Same picture as the headless renderer (the viewer shows the albedo view until live
# refinement lands); --compare exits 3 (and writes a diff) otherwise.
"$radlab" render --mode albedo --size 320x240 -o "$out/headless.png" --compare "$out/window.png"
