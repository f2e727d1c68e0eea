#!/usr/bin/env bash
# Installs what the figures need, only the missing pieces (safe to run again): ParaView 5.11,
# Xvfb and xauth, matplotlib; then unpacks Debian's python3-paraview (same version as paraview)
# into a cache folder instead of installing it, because it Conflicts: python3-vtk9 and apt would
# remove libvtk9-dev, which the engine builds against (shared/docs/ecosystem.md, section 3); and
# builds there lib/expat_no_reparse_deferral.so (io/paraview/expat_no_reparse_deferral.cpp), without
# which ParaView 5.11 cannot read the frames on an up-to-date Debian 12.
# Prints, on stdout, that cache folder (scripts/pvbatch and scripts/paraview use it); everything
# else goes to stderr.
#   SPH_PARAVIEW_CACHE=DIR  where (default ${XDG_CACHE_HOME:-~/.cache}/sph/paraview_VERSION)
set -euo pipefail
exec 3>&1 1>&2

packages=(paraview xvfb xauth python3-matplotlib g++)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup_figures: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get -o DPkg::Lock::Timeout=600 update -qq
  # No recommends: they are python3-paraview (the conflict above), mpi-default-bin and the docs.
  $sudo apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}"
fi

version=$(dpkg-query -W -f='${Version}' paraview)
dest=${SPH_PARAVIEW_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/sph/paraview_${version}}
if [ ! -f "$dest/.unpacked" ]; then
  echo "setup_figures: unpacking python3-paraview $version into $dest"
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  chmod 777 "$tmp"  # apt-get download drops to user _apt, which must be able to write here
  if ! (cd "$tmp" && apt-get download -q "python3-paraview=$version"); then
    $sudo apt-get -o DPkg::Lock::Timeout=600 update -qq  # stale lists: the version moved on
    (cd "$tmp" && apt-get download -q "python3-paraview=$version")
  fi
  dpkg-deb -x "$tmp"/python3-paraview_*.deb "$tmp/root"
  mkdir -p "$(dirname "$dest")"
  rm -rf "$dest"
  mv "$tmp/root" "$dest"
  touch "$dest/.unpacked"
fi
[ -d "$dest/usr/lib/python3/dist-packages/paraview" ] || {
  echo "setup_figures: $dest has no usr/lib/python3/dist-packages/paraview; delete it and run again"; exit 1; }
shim_src="$(cd "$(dirname "$0")/.." && pwd)/io/paraview/expat_no_reparse_deferral.cpp"
shim="$dest/lib/expat_no_reparse_deferral.so"
if [ ! -f "$shim" ] || [ "$shim_src" -nt "$shim" ]; then
  mkdir -p "$dest/lib"
  # A private temporary name: parallel tests may rebuild it at the same moment (mv is atomic).
  c++ -shared -fPIC -O2 -o "$shim.tmp.$$" "$shim_src" -ldl
  mv "$shim.tmp.$$" "$shim"
fi
echo "$dest" >&3
