#!/usr/bin/env bash
# Regenerates every picture under docs/images/ from the examples, with baft itself
# (those docs/lecture.md shows by running its commands: docs/lecture.sh).
#   bash docs/render-pictures.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
baft=target/release/baft
out=docs/images
mkdir -p "$out"
render() { "$baft" render "$@"; echo "  $out/$(basename "${@: -1}")"; }

"$baft" animate examples/orbit.toml --frames 60 --size 320x200 -o "$out/orbit.gif"; echo "  $out/orbit.gif"
# docs/images/viewer.png and glut-window.png are screenshots of windows under Xvfb:
# docs/viewer.md and docs/porting.md say how.
render examples/filtering.toml -o "$out/filtering.png"
render examples/inside-the-cube.toml -o "$out/inside-the-cube.png"
render examples/duck.toml -o "$out/duck.png"
render examples/dynamic-cubemap.toml -o "$out/dynamic-cubemap.png"
render examples/shadow-acne.toml -o "$out/shadow-acne-bias.png"
render examples/lines-and-points.toml -o "$out/lines-and-points.png"
render examples/reference/floor_mandrill_mipmap.toml --view uv -o "$out/view-uv.png"
render examples/spot.toml --view normals -o "$out/view-normals.png"
# Which thread takes which band differs from run to run: this picture does too.
render examples/spot.toml --view tiles --threads 2 -o "$out/view-tiles.png"
# The same scene without depth bias, to show the acne it prevents.
mkdir -p target/pictures
sed 's/bias = \[1.5, 2.0\]/bias = [0.0, 0.0]/' examples/shadow-acne.toml > examples/.acne-no-bias.toml
render examples/.acne-no-bias.toml -o "$out/shadow-acne-no-bias.png"
rm examples/.acne-no-bias.toml
for scene in quad_fakesphere cube_t0 floor_nearest floor_linear floor_mipmap floor_mandrill_mipmap wrap_modes sphere_modulate cylinder_wrap spheremap_env cubemap_reflect shadow_planar shadow_map; do
  render "examples/reference/$scene.toml" -o "$out/reference-$scene.png"
done
# Every picture of the walk through the lecture (docs/lecture.md: the lecture's
# figures, the learning views, the examples it shows), by running its commands.
bash docs/lecture.sh
# The speed chart is drawn from a saved run of bench/compare.sh (it is not rendered by baft).
python3 bench/chart.py bench/results/2026-12-13b.txt "$out/speed.png"; echo "  $out/speed.png"
