#!/usr/bin/env bash
# Installs the built hevdp (build/) into a prefix that is also a Python venv,
# by default .venv in the repository: the program in bin/, the libraries,
# headers and CMake package, and the Python module in its site-packages.
#   bash scripts/install.sh [PREFIX]; then: source PREFIX/bin/activate; python -c 'import hevdp'
# The venv is Debian's /usr/bin/python3 with its system packages visible: the
# module is built for that interpreter (Debian's pybind11), and numpy, pandas
# and matplotlib come from Debian. A python3 from pyenv or elsewhere on PATH
# is deliberately not used.
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=${1:-.venv}
python=$(sed -n 's/^Python_EXECUTABLE:FILEPATH=//p' build/CMakeCache.txt)
if [ -z "$python" ]; then
  echo "install: build/ has no Python module; run scripts/build.sh first" >&2
  exit 1
fi
if [ ! -x "$prefix/bin/python" ]; then
  "$python" -m venv --system-site-packages "$prefix"
fi
cmake --install build --prefix "$prefix" > /dev/null
"$prefix/bin/python" -c 'import hevdp' || {
  echo "install: the installed module does not import with $prefix/bin/python" >&2
  exit 1
}
echo "installed into $prefix: source $prefix/bin/activate, then hevdp ... or python -c 'import hevdp'"
