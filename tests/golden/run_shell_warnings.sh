#!/usr/bin/env bash
# The layout's check of eq. 4's transition shell on the Fig. 4 orbit: each frame's render must
# warn that the shell is drawn over the model (more than 2% of the shell's vertices in front of it)
# exactly when expected. Measured (shell_cover of the report): frames 0-3: 0, 0.041, 0.025, 0.0036
# after the side choice (0.012, 0.041, 0.025, 0.146 with the roomier side, as before).
# Usage: run_shell_warnings.sh POLYVIEW SCENES_DIR OUT_DIR "WARNING_FRAMES"  (e.g. "1 2")
set -euo pipefail
polyview="$1" scenes="$2" out_dir="$3" warn_frames=" $4 "
mkdir -p "$out_dir"
status=0
for f in 0 1 2 3; do
  log="$out_dir/orbit_$f.log"
  "$polyview" render "$scenes/widgets_fig4_orbit_$f.json" -o "$out_dir/orbit_$f.png" >"$log" 2>&1
  warned=no
  grep -q 'fall-off shell' "$log" && warned=yes
  want=no
  [[ "$warn_frames" == *" $f "* ]] && want=yes
  echo "shell_warnings: frame $f: warned $warned, expected $want"
  [ "$warned" = "$want" ] || status=1
done
[ "$status" -eq 0 ] || echo "shell_warnings: the layout's shell warnings differ from the measured ones; logs in $out_dir"
exit "$status"
