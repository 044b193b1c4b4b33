#!/usr/bin/env bash
# Regenerates the committed sample worlds under samples/worlds/ (deterministic: the same
# build gives the same bytes) and the contact sheet docs/contact-sheet.jpg.
set -euo pipefail
cd "$(dirname "$0")/.."
ik=build/cli/indoorkit
gen() { $ik simulate --seed "$1" --style "$2" --shape "$3" --storeys "$4" --photo-mp 2 -o "samples/worlds/$5"; }
gen 101 din rect 2 din-rect
gen 102 fr L 1 fr-L
gen 103 ru courtyard 3 ru-courtyard
gen 104 cad U 2 cad-U
# The demo sample: a full 12-megapixel photo, as a phone takes it.
$ik simulate --seed 5 -o samples/worlds/din-E-12mp
if command -v montage >/dev/null; then
  montage -label '%d' samples/worlds/{din-rect,fr-L,ru-courtyard,cad-U}/photo.jpg \
    -geometry 800x600+6+6 -tile 2x2 -pointsize 22 -quality 85 docs/contact-sheet.jpg
  montage samples/worlds/{din-rect,fr-L,ru-courtyard,cad-U}/sheet.png \
    -geometry 800x566+6+6 -tile 2x2 -quality 85 docs/contact-sheet-sheets.jpg
fi
