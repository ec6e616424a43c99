#!/usr/bin/env bash
# Installs the Debian packages of scripts/packages.txt (group given as $1, default "build").
# Idempotent: packages already installed are skipped, and apt is not touched when none is missing.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
group=${1:-build}
missing=()
while read -r g pkg; do
  [[ -z "${g}" || "${g}" == \#* ]] && continue
  [[ "${g}" == "${group}" ]] || continue
  if ! dpkg-query -W -f='${Status}' "${pkg}" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("${pkg}")
  fi
done < "${here}/packages.txt"
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup_deps: all ${group} packages present"
  exit 0
fi
echo "setup_deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
${SUDO} apt-get update -qq
${SUDO} apt-get install -y --no-install-recommends "${missing[@]}"
