#!/usr/bin/env bash
# `cmake --install BUILD --prefix P` puts polyview in P/bin and its image module in P/lib/polyview,
# and that polyview runs: `info` works, and a PNG render loads the module from P (not the build
# tree's, which the loader would also find). When the build has the Python module, the package
# installed into P/lib/python3.X/dist-packages/polyview imports with that folder on PYTHONPATH,
# renders, and writes a PNG through the image module beside it.
# Usage: run_install.sh BUILD_DIR PREFIX (emptied first).
set -euo pipefail
build="$1" prefix="$2"
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$prefix" && mkdir -p "$prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null || fail "cmake --install $build --prefix $prefix"
[ -x "$prefix/bin/polyview" ] || fail "no $prefix/bin/polyview"
[ -s "$prefix/lib/polyview/libpolyview_oiio.so" ] || fail "no $prefix/lib/polyview/libpolyview_oiio.so"
"$prefix/bin/polyview" info >"$prefix/info.txt" 2>&1 || fail "$prefix/bin/polyview info: $(cat "$prefix/info.txt")"
echo '{"output": {"width": 32, "height": 24}, "meshes": [{"procedural": "sphere"}]}' >"$prefix/scene.json"
# glibc's loader names every library it opens, dlopen()ed ones included.
LD_DEBUG=files "$prefix/bin/polyview" render "$prefix/scene.json" -o "$prefix/out.png" >/dev/null 2>"$prefix/ld.txt" ||
  fail "render from the prefix: $(grep -v '^ *[0-9]*:' "$prefix/ld.txt")"
[ -s "$prefix/out.png" ] || fail "render wrote no $prefix/out.png"
grep -q "file=$prefix/bin/../lib/polyview/libpolyview_oiio.so" "$prefix/ld.txt" ||
  fail "the image module did not come from $prefix/lib/polyview: $(grep -o 'file=[^ ]*oiio[^ ]*' "$prefix/ld.txt" | sort -u)"
echo "install: $prefix/bin/polyview runs info and renders with $prefix/lib/polyview/libpolyview_oiio.so"
compgen -G "$build/python/polyview/_polyview*.so" >/dev/null || exit 0  # built without the Python module
package=$(compgen -G "$prefix/lib/python3*/dist-packages/polyview" | head -1) || fail "no $prefix/lib/python3*/dist-packages/polyview"
[ -s "$package/libpolyview_oiio.so" ] && [ -s "$package/__init__.pyi" ] || fail "no image module or stubs in $package"
LD_DEBUG=files PYTHONPATH="$(dirname "$package")" /usr/bin/python3 -c "
import sys, polyview
assert polyview.__file__.startswith('$package'), polyview.__file__
rgba = polyview.Renderer().render('$prefix/scene.json')
assert rgba.shape == (24, 32, 4) and rgba[..., 3].max() > 0.5
polyview.write_image('$prefix/py.png', rgba)
" >/dev/null 2>"$prefix/py_ld.txt" || fail "the Python package from the prefix: $(grep -v '^ *[0-9]*:' "$prefix/py_ld.txt")"
grep -q "file=$package/libpolyview_oiio.so" "$prefix/py_ld.txt" ||
  fail "the Python package's image module did not come from $package: $(grep -o 'file=[^ ]*oiio[^ ]*' "$prefix/py_ld.txt" | sort -u)"
echo "install: the Python package in $package imports, renders and writes with the image module beside it"
