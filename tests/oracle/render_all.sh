#!/bin/sh
# Re-renders every oracle image tests/reference/oracle/<name>.png from its script
# tests/oracle/scripts/<name>.gl with glscript (Mesa llvmpipe through OSMesa), building
# glscript first if needed.  Usage: tests/oracle/render_all.sh [NAME ...]
# With no names it renders the scripts of every existing tests/scenes/<name>.toml pair, among them
# the imported-model pairs model_spot_replace, model_duck_replace and model_boxtextured_replace
# (their glTF models are drawn from tests/oracle/models/*.obj, made by gltf_to_obj.py; see README).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out="$root/tests/reference/oracle"
make -s -C "$here" build/glscript
mkdir -p "$out"
if [ $# -eq 0 ]; then
    set --
    for t in "$root"/tests/scenes/*.toml; do
        set -- "$@" "$(basename "$t" .toml)"
    done
fi
export GALLIUM_DRIVER=llvmpipe
unset GALLIVM_PERF
for name in "$@"; do
    script="$here/scripts/$name.gl"
    [ -f "$script" ] || { echo "render_all.sh: no script $script" >&2; exit 1; }
    "$here/build/glscript" "$script" "$out/$name.png.tmp"
    mv "$out/$name.png.tmp" "$out/$name.png"
    echo "rendered $name"
done
