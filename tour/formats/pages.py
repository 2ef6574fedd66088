"""The index.html that makes a Pannellum, Marzipano or PSV export a tour one
can open: the real viewer (vendored in tour/formats/vendor/ with its licence,
copied into the export's vendor/), the configuration inline, and every face
or tile also as a ``data:`` URI in ``tour-faces.js``, a classic script, so
that the page works opened from ``file://`` (the viewers load images with
crossOrigin "anonymous", which file:// images fail) as well as over HTTP."""

from __future__ import annotations

import base64
import html
import json
from importlib import resources

#: What each viewer's page needs from the package, by name in vendor/.
VENDOR = {"pannellum": ("pannellum.js", "pannellum.css", "COPYING", "README"),
          "marzipano": ("marzipano.js", "LICENSE", "README"),
          "psv": ("psv.js", "psv.css", "LICENSES.txt")}
MIME = {".png": "image/png", ".jpg": "image/jpeg", ".jpeg": "image/jpeg"}


def script_json(value) -> str:
    """JSON safe inside a <script> element (no ``</script>``, no ``<!--``)."""
    return (json.dumps(value, ensure_ascii=True, allow_nan=False)
            .replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026"))


def write_page(out, viewer: str, title: str, body: str, images: list[str]) -> None:
    """Copy ``viewer``'s files into vendor/, write tour-faces.js with the
    images named (paths in the export) as data: URIs, and index.html."""
    root = resources.files(__package__) / "vendor" / viewer
    for name in VENDOR[viewer]:
        out.put(f"vendor/{viewer}/{name}", (root / name).read_bytes())
    faces = {}
    for name in images:
        data = (out.path / name).read_bytes()
        mime = MIME[name[name.rfind("."):].lower()]
        faces[name] = f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"
    out.put("tour-faces.js", ("// Every face of the tour as a data: URI, so that index.html\n"
                              "// works opened from file:// too.\nvar TOUR_FACES = "
                              + script_json(faces) + ";\n").encode("utf-8"))
    out.put("index.html", PAGE.format(title=html.escape(title), body=body).encode("utf-8"))


PAGE = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>html, body, #pano {{margin: 0; width: 100%; height: 100%; overflow: hidden;
  background: #000}}</style>
{body}
</body></html>
"""


def pannellum_page(out, doc: dict, title: str, images: list[str]) -> None:
    """index.html for a Pannellum export: ``doc`` is tour.json's content."""
    body = f"""<link rel="stylesheet" href="vendor/pannellum/pannellum.css">
</head><body><div id="pano"></div>
<script src="vendor/pannellum/pannellum.js"></script>
<script src="tour-faces.js"></script>
<script>
// The tour as tour.json holds it, faces taken from tour-faces.js if there.
var FACES = window.TOUR_FACES || {{}};
var config = {script_json(doc)};
Object.keys(config.scenes).forEach(function (id) {{
  var s = config.scenes[id];
  s.cubeMap = s.cubeMap.map(function (u) {{ return FACES[u] || u; }});
}});
window.viewer = pannellum.viewer('pano', config);
window.viewer.on('load', function () {{ window.viewerLoaded = true; }});
</script>"""
    write_page(out, "pannellum", title, body, images)


def marzipano_page(out, start: str, title: str, images: list[str]) -> None:
    """index.html for a Marzipano export: its data.js (APP_DATA), every
    scene with its link hotspots, opened at ``start`` (a scene id)."""
    body = f"""<style>.link {{width: 28px; height: 28px; margin: -14px 0 0 -14px;
  border-radius: 50%; background: rgba(240, 200, 40, 0.8); border: 2px solid #000;
  box-sizing: border-box; cursor: pointer}}</style>
</head><body><div id="pano"></div>
<script src="vendor/marzipano/marzipano.js"></script>
<script src="tour-faces.js"></script>
<script src="data.js"></script>
<script>
var FACES = window.TOUR_FACES || {{}};  // tiles from tour-faces.js if there
var START = {script_json(start)};
window.viewer = new Marzipano.Viewer(document.getElementById('pano'));
var limit = Marzipano.util.compose(Marzipano.RectilinearView.limit.vfov(0.17, 2.1),
  Marzipano.RectilinearView.limit.pitch(-Math.PI / 2, Math.PI / 2));
window.scenes = {{}};
APP_DATA.scenes.forEach(function (d) {{
  var source = new Marzipano.ImageUrlSource(function (tile) {{
    var u = 'tiles/' + d.id + '/' + tile.z + '/' + tile.face + '/' + tile.y + '/' + tile.x + '.jpg';
    return {{url: FACES[u] || u}};
  }});
  var view = new Marzipano.RectilinearView(d.initialViewParameters, limit);
  var scene = viewer.createScene({{source: source,
    geometry: new Marzipano.CubeGeometry(d.levels), view: view}});
  d.linkHotspots.forEach(function (h) {{
    var el = document.createElement('div');
    el.className = 'link'; el.title = h.target; el.dataset.target = h.target;
    el.addEventListener('click', function () {{ show(h.target); }});
    scene.hotspotContainer().createHotspot(el, {{yaw: h.yaw, pitch: h.pitch}});
  }});
  scenes[d.id] = {{scene: scene, view: view}};
}});
function show(id) {{ window.current = scenes[id]; scenes[id].scene.switchTo({{transitionDuration: 0}}); }}
show(scenes[START] ? START : APP_DATA.scenes[0].id);
</script>"""
    write_page(out, "marzipano", title, body, images)


def psv_page(out, doc: dict, title: str, images: list[str]) -> None:
    """index.html for a PSV export: ``doc`` is tour.json's content, shown by
    PSV's virtual-tour plugin (2d render mode: each link a disc where its
    ``position`` says, clicked to go to the node)."""
    body = f"""<link rel="stylesheet" href="vendor/psv/psv.css">
<style>.link {{width: 28px; height: 28px; border-radius: 50%; padding: 0;
  background: rgba(240, 200, 40, 0.8); border: 2px solid #000; box-sizing: border-box;
  cursor: pointer}}</style>
</head><body><div id="pano"></div>
<script src="vendor/psv/psv.js"></script>
<script src="tour-faces.js"></script>
<script>
// The tour as tour.json holds it, faces taken from tour-faces.js if there.
var FACES = window.TOUR_FACES || {{}};
var TOUR = {script_json(doc)};
function face(u) {{ return FACES[u] || u; }}
var nodes = TOUR.nodes.map(function (n) {{
  var p = n.panorama;
  if (typeof p === 'string') {{ p = face(p); }}
  else {{ p = {{}}; Object.keys(n.panorama).forEach(function (k) {{ p[k] = face(n.panorama[k]); }}); }}
  return {{id: n.id, name: n.name, panorama: p, sphereCorrection: n.sphereCorrection,
          links: n.links, data: n.data}};
}});
var start = nodes.filter(function (n) {{ return n.id === TOUR.startNodeId; }})[0] || nodes[0];
var view = (start.data && start.data.view) || {{yaw: 0, pitch: 0, fov: 90}};
var RAD = Math.PI / 180;
window.viewer = new PhotoSphereViewer.Viewer({{
  container: document.getElementById('pano'), adapter: PhotoSphereViewer.CubemapAdapter,
  defaultYaw: view.yaw * RAD, defaultPitch: view.pitch * RAD,
  defaultZoomLvl: Math.max(0, Math.min(100, (90 - view.fov) / 60 * 100)),
  plugins: [[PhotoSphereViewer.VirtualTourPlugin, {{
    nodes: nodes, startNodeId: start.id, renderMode: '2d',
    arrowStyle: {{element: function (link) {{
      var e = document.createElement('button'); e.className = 'link';
      e.dataset.target = link.nodeId; return e; }}, size: {{width: 28, height: 28}}}}}}]]}});
window.tour = viewer.getPlugin(PhotoSphereViewer.VirtualTourPlugin);
tour.addEventListener('node-changed', function (e) {{ window.currentNode = e.node.id; }});
</script>"""
    write_page(out, "psv", title, body, images)
