#!/usr/bin/env bash
# Installs plunge's dependencies from Debian 12 (idempotent; quiet when all are present).
set -euo pipefail
packages=(cmake g++ make ccache trilinos-all-dev libptscotch-dev libhdf5-openmpi-dev openmpi-bin
          libgtest-dev python3-numpy python3-scipy python3-matplotlib python3-h5py)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
