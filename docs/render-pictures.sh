#!/usr/bin/env bash
# Regenerates every picture under docs/images/ from the examples, with baft itself.
#   bash docs/render-pictures.sh
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
baft=target/release/baft
out=docs/images
mkdir -p "$out"
render() { "$baft" render "$@"; echo "  $out/$(basename "${@: -1}")"; }

render examples/textbook-cube.toml -o "$out/textbook-cube.png"
"$baft" animate examples/spinning-cube.toml --frames 120 --size 320x240 -o "$out/spinning-cube.gif"; echo "  $out/spinning-cube.gif"
"$baft" animate examples/orbit.toml --frames 60 --size 320x200 -o "$out/orbit.gif"; echo "  $out/orbit.gif"
# docs/images/viewer.png is a screenshot of the window under Xvfb: docs/viewer.md says how.
render examples/fake-sphere.toml -o "$out/fake-sphere.png"
render examples/wrap-modes.toml -o "$out/wrap-modes.png"
render examples/filtering.toml -o "$out/filtering.png"
render examples/texture-environments.toml -o "$out/texture-environments.png"
render examples/lighting.toml -o "$out/lighting.png"
render examples/inside-the-cube.toml -o "$out/inside-the-cube.png"
render examples/surface-of-revolution.toml -o "$out/surface-of-revolution.png"
render examples/octant-sphere.toml -o "$out/octant-sphere.png"
render examples/mappings.toml -o "$out/mappings.png"
render examples/spot.toml -o "$out/spot.png"
render examples/duck.toml -o "$out/duck.png"
render examples/environment-map.toml -o "$out/environment-map.png"
render examples/chrome.toml -o "$out/chrome.png"
render examples/dynamic-cubemap.toml -o "$out/dynamic-cubemap.png"
render examples/reflection-vs-texture.toml --frame 0 -o "$out/reflection-vs-texture-0.png"
render examples/reflection-vs-texture.toml --frame 40 -o "$out/reflection-vs-texture-40.png"
render examples/shadows.toml -o "$out/shadows.png"
render examples/shadows.toml --view shadow-map=0 -o "$out/shadows-buffer-spot.png"
render examples/shadow-acne.toml -o "$out/shadow-acne-bias.png"
render examples/reference/floor_mandrill_mipmap.toml --view uv -o "$out/view-uv.png"
render examples/reference/floor_mandrill_mipmap.toml --view mip -o "$out/view-mip.png"
render examples/shadows.toml --view depth -o "$out/view-depth.png"
render examples/reference/floor_mipmap.toml -o "$out/view-perspective.png"
render examples/reference/floor_mipmap.toml --view affine -o "$out/view-affine.png"
render examples/spot.toml --view overdraw -o "$out/view-overdraw.png"
render examples/spot.toml --view normals -o "$out/view-normals.png"
render examples/clipping.toml --view wireframe -o "$out/view-wireframe.png"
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
# The lecture's figures.
for figure in perspective g-of-f pipeline subrect cube-layout filtering shadow-buffer; do
  "$baft" explain "$figure" -o "$out/explain-$figure.png"; echo "  $out/explain-$figure.png"
done
# The speed chart is drawn from a saved run of bench/compare.sh (it is not rendered by baft).
python3 bench/chart.py bench/results/2026-12-13b.txt "$out/speed.png"; echo "  $out/speed.png"
