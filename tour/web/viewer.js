/* tour web: the page's viewer. Photo Sphere Viewer 5 shows each node's cube;
 * this script holds the tour: faces loaded on demand as <script> elements
 * (the only way a page opened from file:// may load them), link hotspots on
 * the floor, the plan per floor with its tabs, the list of nodes and the deep
 * link #node=ID&yaw=Y&pitch=P&fov=F (degrees: yaw clockwise from north, pitch
 * up, fov vertical, as everywhere in tour). A classic script, no modules. */
(function () {
  'use strict';
  var T = window.TOUR, P = window.PhotoSphereViewer;
  var RAD = Math.PI / 180;
  var faces = {}, waiting = {}, requested = {};
  var plans = window.TOUR_PLANS || {};
  var current = null, shownFloor = null, viewer, markers, map, hashTimer = 0;

  /* Called by each node's face script. */
  window.tourFaces = function (id, f) {
    faces[id] = f;
    (waiting[id] || []).forEach(function (w) { w.resolve(f); });
    delete waiting[id];
  };

  function load(id) {
    if (faces[id]) return Promise.resolve(faces[id]);
    return new Promise(function (resolve, reject) {
      (waiting[id] = waiting[id] || []).push({ resolve: resolve, reject: reject });
      if (requested[id]) return;
      requested[id] = true;
      var s = document.createElement('script');
      s.src = T.nodes[id].script;
      s.onerror = function () {
        delete requested[id];
        (waiting[id] || []).forEach(function (w) { w.reject(new Error('cannot load ' + s.src)); });
        delete waiting[id];
      };
      document.head.appendChild(s);
    });
  }

  function panorama(f) {
    return { type: 'separate', paths: f, flipTopBottom: false };
  }

  /* The neighbours' faces, fetched and decoded ahead (PSV keeps the last ten
   * panoramas' images), so a jump only uploads textures. */
  function prefetch(id) {
    T.nodes[id].links.forEach(function (l) {
      if (T.nodes[l.to].kind === 'object') return;  /* frames, not a panorama */
      load(l.to).then(function (f) {
        if (current === id) return viewer.textureLoader.preloadPanorama(panorama(f));
      }).catch(function () {});
    });
  }

  function zoomOf(fov) {
    fov = Math.min(T.fovMax, Math.max(T.fovMin, fov));
    return (T.fovMax - fov) / (T.fovMax - T.fovMin) * 100;
  }

  function fovOf(level) {
    return T.fovMax - level / 100 * (T.fovMax - T.fovMin);
  }

  function wrap(deg) { return ((deg + 180) % 360 + 360) % 360 - 180; }

  /* The view now, in our degrees. */
  function view() {
    var p = viewer.getPosition();
    return { yaw: wrap(p.yaw / RAD), pitch: p.pitch / RAD, fov: fovOf(viewer.getZoomLevel()) };
  }

  function parseHash() {
    var out = {};
    location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
      var i = kv.indexOf('=');
      if (i > 0) out[decodeURIComponent(kv.slice(0, i))] = decodeURIComponent(kv.slice(i + 1));
    });
    var v = {};
    if (out.node !== undefined && T.nodes[out.node]) v.node = out.node;
    ['yaw', 'pitch', 'fov'].forEach(function (k) {
      var x = parseFloat(out[k]);
      if (isFinite(x)) v[k] = x;
    });
    return v;
  }

  function hashOf(id, v) {
    return '#node=' + encodeURIComponent(id) + '&yaw=' + v.yaw.toFixed(2) +
      '&pitch=' + v.pitch.toFixed(2) + '&fov=' + v.fov.toFixed(2);
  }

  function writeHash() {
    hashTimer = 0;
    if (!current) return;
    var h = hashOf(current, view());
    if (h === location.hash) return;
    try { history.replaceState(null, '', h); } catch (e) { location.replace(h); }
  }

  function hashSoon() {
    if (!hashTimer) hashTimer = setTimeout(writeHash, 150);
  }

  function goto(id, v, transition) {
    var n = T.nodes[id];
    v = v || {};
    var here = current ? view() : null;
    var yaw = v.yaw !== undefined ? v.yaw : here ? here.yaw : n.view.yaw;
    var pitch = v.pitch !== undefined ? v.pitch : here ? here.pitch : n.view.pitch;
    var fov = v.fov !== undefined ? v.fov : here ? here.fov : n.view.fov;
    current = id;
    document.body.dataset.loading = id;
    if (n.kind === 'object') {   /* an object node: tour-object.js swaps its frames */
      return load(id).then(function (f) {
        if (current !== id) return false;
        window.tourObject.show(id, f.frames, n.object, function (to) { goto(to, {}, true); });
        shown(id);
        return true;
      }).catch(function (e) {
        if (current === id) viewer.showError(n.title + ': ' + (e && e.message ? e.message : e));
        return false;
      });
    }
    return load(id).then(function (f) {
      if (current !== id) return false;
      window.tourObject.hide();
      return viewer.setPanorama(panorama(f), {
        position: { yaw: yaw * RAD, pitch: pitch * RAD },
        zoom: zoomOf(fov),
        caption: n.title,
        showLoader: false,
        transition: transition && T.transition === 'fade' ? { effect: 'fade', speed: 400, rotation: false } : false
      }).then(function (done) {
        if (done === false || current !== id) return false;
        shown(id);
        return true;
      });
    }).catch(function (e) {
      /* a face script missing from the folder: say so on the page */
      if (current === id) viewer.showError(n.title + ': ' + (e && e.message ? e.message : e));
      return false;
    });
  }

  function shown(id) {
    var n = T.nodes[id];
    markers.setMarkers(n.kind === 'object' ? [] : hotspots(id));
    showFloor(n.floor);
    document.getElementById('node-title').textContent = n.title;
    document.getElementById('node-floor').textContent = n.floor ? T.floors[n.floor].name : '';
    document.querySelectorAll('#nodes button').forEach(function (b) {
      b.setAttribute('aria-current', b.dataset.node === id ? 'true' : 'false');
    });
    delete document.body.dataset.loading;
    document.body.dataset.node = id;
    writeHash();
    prefetch(id);
  }

  function hotspots(id) {
    var out = [];
    T.nodes[id].links.forEach(function (l, i) {
      out.push({
        id: 'link-' + i, polygon: l.polygon, data: { to: l.to },
        svgStyle: { fill: 'rgba(255, 217, 51, 0.85)', stroke: 'rgba(26, 22, 5, 0.9)',
                    strokeWidth: '3px', cursor: 'pointer' },
        tooltip: { content: escapeHtml(l.title) }
      });
      out.push({
        id: 'label-' + i, html: escapeHtml(l.title), data: { to: l.to },
        position: { yaw: l.label[0], pitch: l.label[1] }, anchor: 'bottom center',
        className: 'tour-label'
      });
    });
    return out;
  }

  function escapeHtml(s) {
    return String(s).replace(/[&<>"']/g, function (c) {
      return { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' }[c];
    });
  }

  /* The plan of a floor, its node dots, the current node and its tab. */
  function showFloor(floor) {
    var n = current ? T.nodes[current] : null;
    var centre = n && n.floor === floor ? { x: n.plan[0], y: n.plan[1] } : null;
    if (floor !== shownFloor) {
      shownFloor = floor;
      var f = T.floors[floor];
      map.setImage(plans[floor], centre || { x: f.width / 2, y: f.height / 2 });
    } else if (centre) {
      map.setCenter(centre);
    }
    var spots = [];
    T.order.forEach(function (id) {
      var m = T.nodes[id];
      if (m.floor !== floor) return;
      var here = id === current;
      spots.push({ id: id, x: m.plan[0], y: m.plan[1], size: here ? 18 : 14,
                   color: here ? '#ffd933' : '#ffffff', borderSize: 2, borderColor: '#1e3c8c',
                   tooltip: escapeHtml(m.title) });
    });
    map.setHotspots(spots);
    document.querySelectorAll('#floors button').forEach(function (b) {
      b.setAttribute('aria-selected', b.dataset.floor === floor ? 'true' : 'false');
    });
    document.body.dataset.floor = floor;
  }

  function tabs() {
    var box = document.getElementById('floors');
    var ids = Object.keys(T.floors);
    if (ids.length < 2) { box.hidden = true; return; }
    ids.forEach(function (f) {
      var b = document.createElement('button');
      b.type = 'button';
      b.setAttribute('role', 'tab');
      b.dataset.floor = f;
      b.textContent = T.floors[f].name;
      b.addEventListener('click', function () { showFloor(f); });
      box.appendChild(b);
    });
  }

  function nodeList() {
    var nav = document.getElementById('nodes'), toggle = document.getElementById('nodes-toggle');
    T.order.forEach(function (id) {
      var b = document.createElement('button');
      b.type = 'button';
      b.dataset.node = id;
      var n = T.nodes[id];
      b.textContent = n.title + (n.floor && Object.keys(T.floors).length > 1 ? ' (' + T.floors[n.floor].name + ')' : '');
      b.addEventListener('click', function () { goto(id, {}, true); });
      nav.appendChild(b);
    });
    toggle.addEventListener('click', function () {
      nav.hidden = !nav.hidden;
      toggle.setAttribute('aria-expanded', String(!nav.hidden));
    });
  }

  function start() {
    document.title = T.title;
    viewer = new P.Viewer({
      container: document.getElementById('viewer'),
      adapter: P.CubemapAdapter,
      minFov: T.fovMin, maxFov: T.fovMax,
      navbar: ['zoom', 'move', 'caption', 'fullscreen'],
      keyboard: 'always',
      mousewheelCtrlKey: false,
      loadingTxt: '',
      plugins: [
        [P.MarkersPlugin, {}],
        [P.MapPlugin, { shape: 'square', size: '240px', position: 'bottom left',
                        static: true, coneColor: '#e8590c', coneSize: 50, pinSize: 0,
                        buttons: { maximize: true, close: true, reset: true, north: false } }]
      ]
    });
    markers = viewer.getPlugin(P.MarkersPlugin);
    map = viewer.getPlugin(P.MapPlugin);
    markers.addEventListener('select-marker', function (e) {
      if (e.marker.data && e.marker.data.to) goto(e.marker.data.to, {}, true);
    });
    map.addEventListener('select-hotspot', function (e) {
      if (T.nodes[e.hotspotId] && e.hotspotId !== current) goto(e.hotspotId, {}, true);
    });
    viewer.addEventListener('position-updated', hashSoon);
    viewer.addEventListener('zoom-updated', hashSoon);
    window.addEventListener('hashchange', function () {
      var h = parseHash();
      if (h.node && h.node !== current) goto(h.node, h, true);
      else if (current && (h.yaw !== undefined || h.pitch !== undefined || h.fov !== undefined)) {
        var v = view();
        var yaw = h.yaw !== undefined ? h.yaw : v.yaw, pitch = h.pitch !== undefined ? h.pitch : v.pitch;
        if (Math.abs(wrap(yaw - v.yaw)) > 0.01 || Math.abs(pitch - v.pitch) > 0.01)
          viewer.rotate({ yaw: yaw * RAD, pitch: pitch * RAD });
        if (h.fov !== undefined && Math.abs(h.fov - v.fov) > 0.01) viewer.zoom(zoomOf(h.fov));
      }
    });
    tabs();
    nodeList();
    var h = parseHash(), id = h.node || T.start, v = T.nodes[id].view;
    goto(id, { yaw: h.yaw !== undefined ? h.yaw : v.yaw, pitch: h.pitch !== undefined ? h.pitch : v.pitch,
               fov: h.fov !== undefined ? h.fov : v.fov }, false);
  }

  window.tourWeb = { goto: goto, view: view, current: function () { return current; },
                     viewer: function () { return viewer; } };
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
  else start();
})();
