#!/usr/bin/env bash
# The main job on the bundled sample: sets up, builds, and writes its outputs to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ik=build/cli/indoorkit
sample=samples/worlds/din-E-12mp
out=out/demo
mkdir -p "$out"
echo "== the main job: the photographed plan of $sample to a georeferenced model"
$ik plan "$sample/photo.jpg" --osm "$sample/neighbourhood.osm" --storey "$(sed -n 's/^ "plan_storey": \([0-9]*\),/\1/p' "$sample/world.json")" -o "$out"
ls -l "$out"
echo "== how close it is to the truth of that sample"
$ik eval "$out/model.indoor.json" --truth "$sample/truth.indoor.json" --predicted-storeys --json "$out/eval.json"
echo "== the truth, exported to GeoJSON, validated"
$ik validate "$sample/truth.indoor.json" | tail -n 1
$ik export "$sample/truth.indoor.json" --format geojson -o "$out/truth.geojson"
echo "== the model in the standard formats (docs/exports.md)"
$ik -q export "$out/model.indoor.json" -f citygml2 -f citygml3 -f cityjson -f indoorgml -f osm -f gltf -f graphml -o "$out/exports"
echo "== evacuation routes on the model, compared with the escape routes drawn on the plan (docs/routing.md)"
$ik -q evacuate "$out/model.indoor.json" -o "$out/evacuation.geojson" | grep -E "^longest|^plan escape|disagree" | head -n 6
echo "outputs in $out/: model.indoor.json, model.geojson, overlay.png, report.json, eval.json, truth.geojson, exports/, evacuation.geojson"
