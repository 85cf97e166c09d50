#!/usr/bin/env bash
# Rebuild the second corpus of hunt J (24 crates no session had read) at
# the versions it was read at: vendor this manifest with its lock, keep
# the listed crates' .rs, .wgsl and Cargo.toml files.
#   usage: bash triage/corpus2/make.sh [DIR]   (default /tmp/halfpixel-corpus2)
set -euo pipefail
out="${1:-/tmp/halfpixel-corpus2}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work="$(mktemp -d)"
cp "$here/Cargo.toml" "$here/Cargo.lock" "$work/"
mkdir -p "$work/src" && echo 'fn main() {}' > "$work/src/main.rs"
(cd "$work" && cargo vendor --locked --versioned-dirs "$work/vendor" > /dev/null)
mkdir -p "$out"
for c in libblur-0.24.0 femtovg-0.28.0 embedded-graphics-0.8.2 embedded-graphics-core-0.4.1 \
    plotters-0.3.7 plotters-bitmap-0.3.7 macroquad-0.4.16 speedy2d-3.1.0 noise-0.9.0 \
    vek-0.14.1 photon-rs-0.3.3 qrcode-0.15.0 fontdue-0.9.5 raqote-0.8.5 imagequant-4.4.1 \
    rusttype-0.9.3 dssim-core-3.5.1 sw-composite-0.7.16 line_drawing-1.0.1 earcutr-0.2.0 \
    pathfinder_geometry-0.5.1 blurhash-0.2.3 euc-0.5.3 resize-0.8.9; do
    cp -r "$work/vendor/$c" "$out/"
done
find "$out" -type f ! -name '*.rs' ! -name '*.wgsl' ! -name Cargo.toml -delete
rm -rf "$work"
echo "$out: $(find "$out" -name '*.rs' | wc -l) .rs files"
