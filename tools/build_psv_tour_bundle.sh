#!/usr/bin/env bash
# Build tour/formats/vendor/psv/: what the page of `tour export --to psv`
# loads, Photo Sphere Viewer 5 with its virtual-tour plugin
# (tools/build_psv_bundle.sh). Unlike tour/web/vendor (tools/build_web_bundle.sh),
# this bundle has the virtual-tour plugin: the export is a PSV virtual tour,
# shown by the plugin that reads it.
set -euo pipefail
cd "$(dirname "$0")/.."
CALLER=tools/build_psv_tour_bundle.sh exec bash tools/build_psv_bundle.sh tour/formats/vendor/psv virtual-tour-plugin
