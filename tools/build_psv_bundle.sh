#!/usr/bin/env bash
# Build a Photo Sphere Viewer 5 bundle: core, the cube-map adapter, the
# plugins named, and three.js, bundled by esbuild into ONE classic script (an
# IIFE defining window.PhotoSphereViewer; classic, because a page opened from
# file:// may not load ES modules) and one stylesheet, with the licences of
# what they hold, into OUT. Pinned versions: run the callers again after
# changing them, and commit the output.
#
#     tools/build_psv_bundle.sh OUT PLUGIN...    # e.g. tour/web/vendor map-plugin
#
# Called by tools/build_web_bundle.sh (`tour web`) and
# tools/build_psv_tour_bundle.sh (`tour export --to psv`).
set -euo pipefail
cd "$(dirname "$0")/.."
PSV=5.15.1
THREE=0.185.1     # the range @photo-sphere-viewer/core $PSV asks for: ^0.185.1
ESBUILD=0.28.2
OUT=$1
shift
PLUGINS=("$@")
CALLER=${CALLER:-tools/build_psv_bundle.sh}

camel() {  # map-plugin -> MapPlugin
    local out="" part
    IFS=- read -ra parts <<<"$1"
    for part in "${parts[@]}"; do out+="${part^}"; done
    echo "$out"
}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
packages=("@photo-sphere-viewer/core@$PSV" "@photo-sphere-viewer/cubemap-adapter@$PSV")
for p in "${PLUGINS[@]}"; do packages+=("@photo-sphere-viewer/$p@$PSV"); done
cd "$work"
npm init -y >/dev/null
npm install --silent --no-audit --no-fund --save-exact "${packages[@]}" "three@$THREE" "esbuild@$ESBUILD"
{
    echo "export * from '@photo-sphere-viewer/core';"
    echo "export { CubemapAdapter } from '@photo-sphere-viewer/cubemap-adapter';"
    for p in "${PLUGINS[@]}"; do echo "export { $(camel "$p") } from '@photo-sphere-viewer/$p';"; done
} > entry.js
{
    echo "@import '@photo-sphere-viewer/core/index.css';"
    for p in "${PLUGINS[@]}"; do echo "@import '@photo-sphere-viewer/$p/index.css';"; done
} > entry.css
./node_modules/.bin/esbuild entry.js --bundle --format=iife --global-name=PhotoSphereViewer \
    --minify --legal-comments=none --target=es2020 --outfile=psv.js
./node_modules/.bin/esbuild entry.css --bundle --minify --outfile=psv.css
cd - >/dev/null
mkdir -p "$OUT"
cp "$work/psv.js" "$work/psv.css" "$OUT/"
{
    echo "$OUT/psv.js and psv.css bundle, unmodified, built by"
    echo "$CALLER with esbuild $ESBUILD:"
    for p in core cubemap-adapter "${PLUGINS[@]}"; do
        echo "  @photo-sphere-viewer/$p $PSV (MIT, https://photo-sphere-viewer.js.org)"
    done
    echo "  three $THREE (MIT, https://threejs.org)"
    echo
    echo "=== Photo Sphere Viewer ==="
    cat "$work/node_modules/@photo-sphere-viewer/core/LICENSE"
    for p in "${PLUGINS[@]}"; do
        lic="$work/node_modules/@photo-sphere-viewer/$p/LICENSE"
        echo
        echo "=== Photo Sphere Viewer $p ==="
        cat "$lic"
    done
    echo
    echo "=== three.js ==="
    cat "$work/node_modules/three/LICENSE"
} > "$OUT/LICENSES.txt"
ls -l "$OUT"
