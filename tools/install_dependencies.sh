#!/bin/sh
# Install the Debian packages dualcontact needs, if any is missing.
# Idempotent and quiet when everything is there (dpkg is asked first).
set -e
packages="cmake g++ make libdeal.ii-dev libfftw3-dev openmpi-bin python3-matplotlib numdiff"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "installing:$missing"
if [ "$(id -u)" -ne 0 ]; then
  sudo=sudo
fi
$sudo apt-get update
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends $missing
