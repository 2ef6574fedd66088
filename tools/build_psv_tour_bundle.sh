#!/usr/bin/env bash
# Build tour/formats/vendor/psv/: what the page of `tour export --to psv`
# loads. Photo Sphere Viewer 5 (core, cube-map adapter, virtual-tour plugin)
# and three.js bundled by esbuild into ONE classic script (an IIFE defining
# window.PhotoSphereViewer; classic, because a page opened from file:// may
# not load ES modules) and one stylesheet, with the licences of what they
# hold. Unlike tour/web/vendor (tools/build_web_bundle.sh), this bundle has
# the virtual-tour plugin: the export is a PSV virtual tour, shown by the
# plugin that reads it. Pinned versions: run it again after changing them,
# and commit the output.
set -euo pipefail
cd "$(dirname "$0")/.."
PSV=5.15.1
THREE=0.185.1     # the range @photo-sphere-viewer/core $PSV asks for: ^0.185.1
ESBUILD=0.28.2
OUT=tour/formats/vendor/psv

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
npm init -y >/dev/null
npm install --silent --no-audit --no-fund --save-exact \
    "@photo-sphere-viewer/core@$PSV" "@photo-sphere-viewer/cubemap-adapter@$PSV" \
    "@photo-sphere-viewer/virtual-tour-plugin@$PSV" "three@$THREE" "esbuild@$ESBUILD"
cat > entry.js <<'JS'
export * from '@photo-sphere-viewer/core';
export { CubemapAdapter } from '@photo-sphere-viewer/cubemap-adapter';
export { VirtualTourPlugin } from '@photo-sphere-viewer/virtual-tour-plugin';
JS
cat > entry.css <<'CSS'
@import '@photo-sphere-viewer/core/index.css';
@import '@photo-sphere-viewer/virtual-tour-plugin/index.css';
CSS
./node_modules/.bin/esbuild entry.js --bundle --format=iife --global-name=PhotoSphereViewer \
    --minify --legal-comments=none --target=es2020 --outfile=psv.js
./node_modules/.bin/esbuild entry.css --bundle --minify --outfile=psv.css
cd - >/dev/null
mkdir -p "$OUT"
cp "$work/psv.js" "$work/psv.css" "$OUT/"
{
    echo "tour/formats/vendor/psv/psv.js and psv.css bundle, unmodified, built by"
    echo "tools/build_psv_tour_bundle.sh with esbuild $ESBUILD:"
    for p in core cubemap-adapter virtual-tour-plugin; do
        echo "  @photo-sphere-viewer/$p $PSV (MIT, https://photo-sphere-viewer.js.org)"
    done
    echo "  three $THREE (MIT, https://threejs.org)"
    echo
    echo "=== Photo Sphere Viewer ==="
    cat "$work/node_modules/@photo-sphere-viewer/core/LICENSE"
    echo
    echo "=== Photo Sphere Viewer virtual-tour plugin ==="
    cat "$work/node_modules/@photo-sphere-viewer/virtual-tour-plugin/LICENSE"
    echo
    echo "=== three.js ==="
    cat "$work/node_modules/three/LICENSE"
} > "$OUT/LICENSES.txt"
ls -l "$OUT"
