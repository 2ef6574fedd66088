/* tour web: object nodes (QuickTime VR object movies). One <img> whose
 * source is swapped to the frame at (column, row): a drag of dragPixels
 * pixels turns one frame (right: pan grows; down: tilt grows), as in the
 * desktop viewer (tour/viewer/object_node.py); arrows step, Space spins, the wheel zooms up to the
 * frame's native size; hotspots are buttons placed where each frame sees
 * their 3D points (worked out by tour web). A classic script, no modules. */
(function () {
  'use strict';
  var box, img, spotsBox, state = null, spinTimer = 0;

  function el(tag, cls) {
    var e = document.createElement(tag);
    if (cls) e.className = cls;
    return e;
  }

  function build() {
    box = el('div');
    box.id = 'object';
    box.hidden = true;
    box.tabIndex = 0;
    img = el('img');
    img.alt = '';
    img.draggable = false;
    spotsBox = el('div', 'object-spots');
    box.appendChild(img);
    box.appendChild(spotsBox);
    document.body.appendChild(box);
    var from = null, carry = [0, 0];
    box.addEventListener('pointerdown', function (e) {
      if (e.target.closest('.object-spot')) return;
      from = [e.clientX, e.clientY];
      carry = [0, 0];               /* a drag of N pixels: trunc(N / dragPixels) frames */
      box.setPointerCapture(e.pointerId);
    });
    box.addEventListener('pointermove', function (e) {
      if (!from || !state) return;
      var o = state.o;
      carry[0] += (e.clientX - from[0]) / o.dragPixels * (o.panStep >= 0 ? 1 : -1);
      carry[1] += (e.clientY - from[1]) / o.dragPixels * (o.tiltStep >= 0 ? 1 : -1);
      from = [e.clientX, e.clientY];
      var dc = Math.trunc(carry[0]), dr = Math.trunc(carry[1]);
      carry[0] -= dc;
      carry[1] -= dr;
      if (dc || dr) go(state.column + dc, state.row + dr);
    });
    box.addEventListener('pointerup', function () { from = null; });
    box.addEventListener('wheel', function (e) {
      e.preventDefault();
      zoom(e.deltaY < 0 ? 1.25 : 0.8);
    }, { passive: false });
    box.addEventListener('keydown', function (e) {
      if (!state) return;
      var o = state.o, k = e.key;
      var sc = o.panStep >= 0 ? 1 : -1, sr = o.tiltStep >= 0 ? 1 : -1;
      if (k === 'ArrowRight') go(state.column + sc, state.row);
      else if (k === 'ArrowLeft') go(state.column - sc, state.row);
      else if (k === 'ArrowUp') go(state.column, state.row + sr);
      else if (k === 'ArrowDown') go(state.column, state.row - sr);
      else if (k === ' ') spin();
      else if (k === '+' || k === '=') zoom(1.25);
      else if (k === '-') zoom(0.8);
      else return;
      e.preventDefault();
    });
    window.addEventListener('resize', function () { if (state) place(); });
  }

  function go(column, row) {
    var o = state.o;
    column = o.wrap ? ((column % o.columns) + o.columns) % o.columns
      : Math.min(Math.max(column, 0), o.columns - 1);
    row = Math.min(Math.max(row, 0), o.rows - 1);
    state.column = column;
    state.row = row;
    draw();
  }

  function zoom(k) {
    state.zoom = Math.max(1, Math.min(state.maxZoom(), state.zoom * k));
    place();
  }

  function spin() {
    if (spinTimer) { clearInterval(spinTimer); spinTimer = 0; return; }
    spinTimer = setInterval(function () {
      if (state) go(state.column + 1, state.row);
    }, 1000 / state.o.spinRate);
  }

  /* The frame fitted to the window (never above its native size), zoomed
   * into its middle by the zoom factor; the spots follow it. */
  function place() {
    var W = box.clientWidth, H = box.clientHeight, w = img.naturalWidth, h = img.naturalHeight;
    if (!w || !h) return;
    var fit = Math.min(1, W / w, H / h), s = Math.min(1, fit * state.zoom);
    var dw = w * s, dh = h * s;
    var left = (W - dw) / 2, top = (H - dh) / 2;
    state.box = { left: left, top: top, width: dw, height: dh };
    img.style.cssText = 'left:' + left + 'px;top:' + top + 'px;width:' + dw + 'px;height:' + dh + 'px';
    drawSpots();
  }

  function drawSpots() {
    var b = state.box, i = state.row * state.o.columns + state.column;
    spotsBox.textContent = '';
    if (!b) return;
    state.o.spots[i].forEach(function (s) {
      var x = b.left + s[1] * b.width, y = b.top + s[2] * b.height;
      if (x < 0 || y < 0 || x >= box.clientWidth || y >= box.clientHeight) return;
      var a = el('button', 'object-spot');
      a.type = 'button';
      a.dataset.to = s[0];
      a.style.left = x + 'px';
      a.style.top = y + 'px';
      a.textContent = state.o.titles[s[0]] || s[0];
      a.addEventListener('click', function () { if (state && state.onSpot) state.onSpot(s[0]); });
      spotsBox.appendChild(a);
    });
  }

  function draw() {
    var i = state.row * state.o.columns + state.column;
    img.onload = place;
    img.src = state.frames[i];
    box.dataset.frame = state.column + ',' + state.row;
    if (img.complete) place();
  }

  window.tourObject = {
    /* Show object node ``id``: its frames (data: URIs, row by row) and its
     * configuration from tour web; ``onSpot(target)`` when a hotspot is clicked. */
    show: function (id, frames, o, onSpot) {
      if (!box) build();
      if (!state || state.id !== id) {
        state = { id: id, frames: frames, o: o, column: o.frame[0], row: o.frame[1], zoom: 1,
                  onSpot: onSpot, maxZoom: function () {
                    var fit = Math.min(1, box.clientWidth / img.naturalWidth,
                                       box.clientHeight / img.naturalHeight);
                    return fit > 0 ? 1 / fit : 1;
                  } };
      }
      box.hidden = false;
      draw();
      box.focus();
    },
    hide: function () {
      if (spinTimer) { clearInterval(spinTimer); spinTimer = 0; }
      if (box) box.hidden = true;
      state = null;
    },
    frame: function () { return state ? [state.column, state.row] : null; },
    go: function (c, r) { if (state) go(c, r); },
    spot: function (to) {
      var b = spotsBox && spotsBox.querySelector('[data-to="' + to + '"]');
      if (!b) return null;
      var r = b.getBoundingClientRect();
      return [r.left + r.width / 2, r.top + r.height / 2];
    }
  };
})();
