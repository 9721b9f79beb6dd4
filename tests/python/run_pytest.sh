#!/usr/bin/env bash
# ctest python_module: runs tests/python with Debian's python3 against BUILD/python (the module
# as built) and the CLI POLYVIEW. Usage: run_pytest.sh BUILD_DIR POLYVIEW [pytest options]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$1" polyview="$2"
shift 2
. "$here/../skip_or_fail.sh"
python=/usr/bin/python3  # Debian's: python3-numpy and python3-pytest are its packages
compgen -G "$build/python/polyview/_polyview*.so" >/dev/null ||
  skip_or_fail "python_module: no $build/python/polyview/_polyview*.so (pybind11-dev missing at configure time)"
"$python" -c "import numpy, pytest" 2>/dev/null || skip_or_fail "python_module: no python3-numpy or python3-pytest"
export PYTHONPATH="$build/python${PYTHONPATH:+:$PYTHONPATH}" POLYVIEW_BINARY="$polyview"
cd "$here"
# -p no:cacheprovider: nothing written into the source tree. -rs lists skips, so none is silent.
exec "$python" -m pytest -q -p no:cacheprovider -rs "$@" .
