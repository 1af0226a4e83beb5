#!/usr/bin/env bash
# The ParaView GUI under Xvfb (run by xvfb-run): it starts with the plugin auto-loaded from
# PV_PLUGIN_PATH, gui_script.py remeshes the kitten and shows it coloured by Quality, then the
# whole screen is saved (PIL) and the GUI closed. Usage: test_gui.sh SCREENSHOT.png
set -euo pipefail
out=$1
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$(dirname "$out")"
rm -f "$out"
export SRMESH_GUI_MARKER
SRMESH_GUI_MARKER=$(mktemp -u /tmp/srmesh-gui.XXXXXX)
trap 'rm -f "$SRMESH_GUI_MARKER"' EXIT
# A private HOME: no settings of earlier runs, and no welcome dialog over the view.
export HOME
HOME=$(mktemp -d /tmp/srmesh-gui-home.XXXXXX)
trap 'rm -f "$SRMESH_GUI_MARKER"; rm -rf "$HOME"' EXIT
mkdir -p "$HOME/.config/ParaView"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=false\n' >"$HOME/.config/ParaView/ParaView5.11.0.ini"
paraview --script="$here/gui_script.py" &
pid=$!
for _ in $(seq 240); do
  [[ -s "$SRMESH_GUI_MARKER" ]] && break
  kill -0 "$pid" 2>/dev/null || { echo "paraview ended before the script ran"; exit 1; }
  sleep 0.5
done
sleep 3  # let the GUI paint
/usr/bin/python3 -c "from PIL import ImageGrab; im = ImageGrab.grab(); im.crop(im.getbbox()).save('$out')"
kill "$pid"; wait "$pid" 2>/dev/null || true
echo "gui: $(cat "$SRMESH_GUI_MARKER")"
grep -q '^ok ' "$SRMESH_GUI_MARKER"
echo "screenshot: $out"
