#!/usr/bin/env bash
# Builds the Debian packages (cpack) from build/ and installs them on this machine with apt, as a
# user would: then the installed command, the Python package and a C client built with
# pkg-config must work from /usr alone, and the packages are removed again. Meant for a fresh CI
# machine (root); it changes the system's packages.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-${root}/build}
out=$(mktemp -d)
trap 'rm -rf "${out}"' EXIT
cpack --config "${build_dir}/CPackConfig.cmake" -G DEB -B "${out}" >/dev/null
export DEBIAN_FRONTEND=noninteractive
apt-get install -y --no-install-recommends "${out}"/tsep_*.deb "${out}"/tsep-occt_*.deb >/dev/null
# The checks run in a shell of their own, so that the first failure stops them (set -e does not
# hold in a subshell whose status is tested) and the packages are still removed.
cat > "${out}/checks.sh" <<'CHECKS'
root=$1
cd "$(dirname "$0")"
# The command and its adapter, from /usr.
[[ "$(command -v tsep)" == /usr/bin/tsep ]]
tsep check "${root}/examples/2d/two_hands.json" --query oneshot | grep -q '^separable'
tsep cell "${root}/examples/cells/lemma10_step1.json" | grep -q '^unbounded'
rc=0; tsep check "${root}/tests/data/cad/Motor-c.brep" 2>err.txt || rc=$?
[[ ${rc} -eq 65 ]] && grep -q '"solid5" and "solid14"' err.txt
# The Python package, from Debian's path (Debian's own python3), with the installed library.
env -u PYTHONPATH -u TSEP_LIBRARY /usr/bin/python3 -c '
import sys, tsep
assert tsep.library_path().startswith("/usr/"), tsep.library_path()
with tsep.Context() as ctx:
    r = ctx.load(sys.argv[1]).check("oneshot")
assert r.verdict == "separable" and r.plan, r.document
' "${root}/examples/2d/two_hands.json"
# A C client from pkg-config alone.
cc -std=c99 -pedantic -Wall -Werror "${root}/examples/capi/check.c" -o check \
  $(pkg-config --cflags --libs tsep)
./check "${root}/examples/2d/fig2_6a.json" sequence | grep -q '^separable'
CHECKS
status=0
bash -euo pipefail -x "${out}/checks.sh" "${root}" 2>"${out}/trace.txt" || status=$?
apt-get remove -y tsep-occt tsep >/dev/null
if [[ ${status} -ne 0 ]]; then
  tail -n 5 "${out}/trace.txt" >&2
  echo "check_deb_install: the installed packages failed (status ${status})" >&2
  exit "${status}"
fi
echo "check_deb_install: tsep and tsep-occt installed with apt, used from /usr, removed"
