# Sourced by scripts/setup.sh and scripts/build-paraview-plugin.sh: installs Debian packages,
# never removing one (libvtk9-dev and python3-vtk9 above all).
#   installed PACKAGE               true when PACKAGE is installed
#   install_missing WHO PACKAGE...  installs those of PACKAGE... that are missing (needs root or
#                                   sudo); refuses, with exit 1, an apt plan that would remove
#                                   any package. WHO prefixes the messages.
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }

install_missing() {
  local who=$1 p plan sudo=""
  shift
  local missing=()
  for p in "$@"; do installed "$p" || missing+=("$p"); done
  if ((${#missing[@]} == 0)); then
    echo "$who: all $# packages already installed"
    return 0
  fi
  if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
  echo "$who: installing ${missing[*]}"
  $sudo apt-get update -qq
  plan=$(apt-get install -s -y --no-install-recommends "${missing[@]}")
  if grep -q '^Remv' <<<"$plan"; then
    echo "$who: installing ${missing[*]} would remove packages:" >&2
    grep '^Remv' <<<"$plan" >&2
    exit 1
  fi
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
}
