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
# The window against the headless renderer, not the solver's accuracy: both solve the same
# smaller problem (coarser hemicubes, a looser tolerance) in a third of the default's time.
solve="--hemicube-res 64 --tolerance 1e-2"
rm -f "$out/window.png" "$out/headless.png" "$out/headless-diff.png"
xvfb-run -a -s "-screen 0 800x600x24" "$radlab" view $solve --size 320x240 --frames 3 --until-converged \
  --screenshot "$out/window.png" || { echo "FAILED: the viewer exited with $?"; exit 1; }
[ -s "$out/window.png" ] || { echo "FAILED: the viewer wrote no screenshot"; exit 1; }
# Once converged, the window shows the same solution, drawn the same way, as the headless
# renderer; --compare exits 3 (and writes a diff) otherwise.
"$radlab" render $solve --size 320x240 -o "$out/headless.png" --compare "$out/window.png"
[ $? -eq 0 ] || exit 1
# And the picture changes as it converges: after its first frame the window differs.
xvfb-run -a -s "-screen 0 800x600x24" "$radlab" view $solve --size 320x240 --frames 1 --steps 20 \
  --screenshot "$out/window-early.png" >/dev/null || { echo "FAILED: the viewer exited with $?"; exit 1; }
"$radlab" render $solve --size 320x240 -o "$out/headless.png" --compare "$out/window-early.png" >/dev/null
if [ $? -ne 3 ]; then echo "FAILED: the first frame already looks converged"; exit 1; fi
# The panels are drawn in the window, beside the picture: hidden (--hide-panels), the window
# holds exactly the rendered picture.
xvfb-run -a -s "-screen 0 800x600x24" "$radlab" view $solve --size 480x360 --frames 3 \
  --screenshot "$out/picture.png" --window-screenshot "$out/with-panels.png" >/dev/null \
  || { echo "FAILED: the viewer exited with $?"; exit 1; }
if cmp -s "$out/picture.png" "$out/with-panels.png"; then
  echo "FAILED: no panels in the window"; exit 1
fi
# The panels are docked beside the picture, never over it: the window is the picture (at
# --size) and a 396-pixel column to its left (PNG widths sit at bytes 16-19 of the header).
png_width() { python3 -c 'import struct,sys; print(struct.unpack(">I", open(sys.argv[1],"rb").read()[16:20])[0])' "$1"; }
[ "$(png_width "$out/picture.png")" = 480 ] || { echo "FAILED: the picture is not 480 wide"; exit 1; }
[ "$(png_width "$out/with-panels.png")" = 876 ] \
  || { echo "FAILED: the window is not the picture plus the panels' column"; exit 1; }
xvfb-run -a -s "-screen 0 800x600x24" "$radlab" view $solve --size 480x360 --frames 3 --hide-panels \
  --screenshot "$out/picture.png" --window-screenshot "$out/no-panels.png" >/dev/null \
  || { echo "FAILED: the viewer exited with $?"; exit 1; }
cmp -s "$out/picture.png" "$out/no-panels.png" || { echo "FAILED: hidden panels still drawn"; exit 1; }
# R switches to the ray-traced view: what is on screen changes, and it is not black.
xvfb-run -a -s "-screen 0 800x600x24" "$radlab" view $solve --size 320x240 --frames 4 --raytrace \
  --hide-panels --screenshot "$out/raytraced.png" >/dev/null \
  || { echo "FAILED: the ray-traced viewer exited with $?"; exit 1; }
"$radlab" render $solve --size 320x240 -o "$out/headless.png" --compare "$out/raytraced.png" >/dev/null
if [ $? -ne 3 ]; then echo "FAILED: the ray-traced view looks like the Gouraud one"; exit 1; fi
"$radlab" render $solve --size 320x240 --mode albedo --exposure -20 -o "$out/black.png" \
  --compare "$out/raytraced.png" >/dev/null
if [ $? -ne 3 ]; then echo "FAILED: the ray-traced view is black"; exit 1; fi
# A bad file dropped on the window (--open delivers it as a drop would) is reported in one
# line and the Cornell box stays: the converged picture still matches the headless one.
corpus=$(dirname "$0")/../corpus
xvfb-run -a -s "-screen 0 800x600x24" "$radlab" view $solve --size 320x240 --frames 3 --until-converged \
  --open "$corpus/buffer_view_overrun.gltf" --screenshot "$out/after-bad-drop.png" \
  >/dev/null 2>"$out/bad-drop.err" || { echo "FAILED: a bad drop ended the viewer"; exit 1; }
grep -q "^error: .*buffer_view_overrun.gltf: " "$out/bad-drop.err" \
  || { echo "FAILED: no one-line error for the bad drop"; cat "$out/bad-drop.err"; exit 1; }
"$radlab" render $solve --size 320x240 -o "$out/headless.png" --compare "$out/after-bad-drop.png" >/dev/null \
  || { echo "FAILED: the scene changed after a bad drop"; exit 1; }
# Final gathering at the vertices (--vertex-gather, the Display panel's checkbox): once
# converged the window shows what `render --vertex-gather` shows, which is not the plain view;
# the area lights' per-pixel direct light included: within 1e-4 on average (without it the two
# differ by 4e-4 on average, which --compare's per-pixel threshold of 0.05 would let through).
# The viewer's picture keeps the vertices' shadows (a moving camera has no shares per pixel),
# so render's are off here.
xvfb-run -a -s "-screen 0 800x600x24" "$radlab" view $solve --size 320x240 --frames 3 --until-converged \
  --vertex-gather 64 --screenshot "$out/gathered.png" >/dev/null \
  || { echo "FAILED: the viewer exited with $?"; exit 1; }
compared=$("$radlab" render $solve --size 320x240 --vertex-gather 64 --pixel-shadows off \
  -o "$out/headless.png" --compare "$out/gathered.png") \
  || { echo "FAILED: the gathered window differs from render --vertex-gather"; exit 1; }
echo "$compared" | grep -q "mean |difference| 0\.0000[0-9]" \
  || { echo "FAILED: the gathered window is not render --vertex-gather: $compared"; exit 1; }
"$radlab" render $solve --size 320x240 -o "$out/headless.png" --compare "$out/gathered.png" >/dev/null
if [ $? -ne 3 ]; then echo "FAILED: the gathered window looks like the plain one"; exit 1; fi
echo "window: converged picture matches headless, early picture differs, panels drawn over it,"
echo "        the ray-traced view differs from the Gouraud one and is not black, a bad drop"
echo "        is reported and keeps the scene, the final gather shows as render draws it"
