#!/usr/bin/env bash
# Build tour/web/vendor/: Photo Sphere Viewer 5 (core, cube-map adapter, map
# and markers plugins) and three.js in one classic script and one stylesheet
# (tools/build_psv_bundle.sh). The virtual-tour plugin is not bundled:
# tour/web/viewer.js keeps the tour graph itself (a plan per floor, faces
# loaded as scripts on demand, hotspot discs where the desktop puts them),
# where that plugin has one map image for all nodes and wants every panorama
# up front or from a server; 25 KB less to ship.
set -euo pipefail
cd "$(dirname "$0")/.."
CALLER=tools/build_web_bundle.sh exec bash tools/build_psv_bundle.sh tour/web/vendor map-plugin markers-plugin
