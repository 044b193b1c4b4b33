#!/usr/bin/env bash
# The main job on the bundled sample: sets up, builds, and writes its outputs to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ik=build/cli/indoorkit
sample=samples/worlds/din-rect
out=out/demo
mkdir -p "$out"
echo "== the sample: $sample"
$ik info "$sample/truth.indoor.json"
$ik info "$sample/neighbourhood.osm"
echo "== validate"
$ik validate "$sample/truth.indoor.json" | tail -n 1
echo "== export"
$ik export "$sample/truth.indoor.json" --format geojson --format native -o "$out"
echo "== evaluate the exported GeoJSON against the truth"
$ik eval "$out/truth.geojson" --truth "$sample/truth.indoor.json" --json "$out/eval.json"
echo "== a fresh world"
$ik simulate --seed 42 --photo-mp 2 -o "$out/world-42"
echo "outputs in $out/"
