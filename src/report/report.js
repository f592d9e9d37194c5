// The repair report's page (src/report/report_writer.cpp inlines it after the data). Everything
// is drawn here from the data: no network, no layout library. The page's state is the step
// shown: 0 is the product before the first step, k the bench after step k. `#step=K` in the
// address opens the page at step K (the browser tests use it for their screenshots).
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('aoplan-data').textContent);
  const steps = data.steps;
  const parts = data.parts;
  const phaseName = { disassembly: 'Disassembly', replacement: 'Replacement', reassembly: 'Reassembly', assembly: 'Assembly' };

  function el(tag, attrs, children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (k === 'text') e.textContent = v;
      else if (k === 'class') e.className = v;
      else e.setAttribute(k, v);
    }
    for (const c of children || []) e.appendChild(c);
    return e;
  }
  const svgNs = 'http://www.w3.org/2000/svg';
  function sv(tag, attrs, text) {
    const e = document.createElementNS(svgNs, tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function ids(list) { return list.map((i) => parts[i].id); }
  function brief(list, most) {
    const names = ids(list);
    if (names.length <= most) return names.join(' ');
    return names.slice(0, most - 1).join(' ') + ' \u2026 ' + names[names.length - 1] + ' (' + names.length + ')';
  }
  function seconds(x) { return (Math.round(x * 100) / 100).toString(); }

  // ---- The bench: which pieces lie apart after each step (pieces are labels per part). ----
  const faulty = new Set(data.faulty);
  const benchStates = [];
  {
    let piece = parts.map((_, i) => (data.kind === 'assembly' ? i : 0));
    let look = parts.map((_, i) => (faulty.has(i) ? 'faulty' : ''));
    let aside = new Set();
    let next = parts.length + 1;
    benchStates.push({ piece: piece.slice(), look: look.slice(), aside: new Set(aside) });
    for (const s of steps) {
      if (s.phase === 'disassembly') {
        const label = next++;
        for (const i of s.moving) piece[i] = label;
        const away = data.kind === 'repair' ? s.aside : s.moving;
        for (const i of away) aside.add(piece[i]);
      } else if (s.phase === 'replacement') {
        for (const i of s.piece) look[i] = 'new';
      } else {
        const label = piece[s.fixed[0]];
        for (const i of s.moving) { aside.delete(piece[i]); piece[i] = label; }
        aside.delete(label);
      }
      benchStates.push({ piece: piece.slice(), look: look.slice(), aside: new Set(aside) });
    }
  }

  // ---- Page skeleton ----
  const header = el('header', {}, [
    el('h1', { text: data.title }),
    el('div', { class: 'summary', id: 'summary' }),
  ]);
  const unit = data.criterion === 'tasks' ? (data.cost === 1 ? ' task' : ' tasks') : ' s';
  header.lastChild.textContent =
    steps.length + ' steps \u00b7 chosen by ' + data.criterion + ': ' + seconds(data.cost) + unit +
    (data.proven_optimal ? ' (optimal)' : ' (best found before the time limit)') +
    ' \u00b7 makespan ' + seconds(data.makespan) + ' s on ' + data.lanes + (data.lanes === 1 ? ' lane' : ' lanes') +
    ' \u00b7 ' + parts.length + ' parts';
  document.body.dataset.steps = steps.length;
  const main = el('main');
  document.body.appendChild(header);
  document.body.appendChild(main);

  const stepSection = el('section', { id: 'steps-section' }, [el('h2', { text: 'Step by step' })]);
  const prev = el('button', { id: 'prev', text: '\u25c0 Back' });
  const nextButton = el('button', { id: 'next', text: 'Next \u25b6' });
  const play = el('button', { id: 'play', text: 'Animate step' });
  const caption = el('span', { id: 'step-caption' });
  stepSection.appendChild(el('div', { class: 'controls' }, [prev, nextButton, play, caption]));
  const viewer = el('div', { id: 'viewer' });
  if (data.meshes) stepSection.appendChild(viewer);
  stepSection.appendChild(el('div', { id: 'bench' }));
  main.appendChild(stepSection);

  // ---- Work order ----
  const orderSection = el('section', { id: 'order-section' }, [el('h2', { text: 'Work order' })]);
  const table = el('table', { class: 'order', id: 'work-order' });
  table.appendChild(el('thead', {}, [el('tr', {}, ['#', 'Phase', 'Task', 'Direction', 'Fasteners', 'Tools', 'Time (s)', 'Start\u2013end (s)', 'Lane']
    .map((h) => el('th', { text: h })))]));
  const tbody = el('tbody');
  steps.forEach((s, k) => {
    const fasteners = (s.attachments || []).map((a) => a.id + (a.single_use ? ' (new)' : '')).join(', ');
    const tools = (s.tools || []).concat(Object.entries(s.quantities || {}).map(([q, v]) => q + ' ' + v)).join(', ');
    const direction = s.directions ? (s.directions.length ? s.directions[0] + (s.directions.length > 1 ? ' (or ' + s.directions.slice(1).join(', ') + ')' : '') : 'declared') : '';
    const row = el('tr', { class: 'phase-' + s.phase, 'data-step': k + 1 }, [
      el('td', { class: 'num', text: String(k + 1) }),
      el('td', { text: phaseName[s.phase] }),
      el('td', { text: s.text }),
      el('td', { text: direction }),
      el('td', { text: fasteners }),
      el('td', { text: tools }),
      el('td', { class: 'num', text: seconds(s.time) }),
      el('td', { class: 'num', text: seconds(s.start) + '\u2013' + seconds(s.end) }),
      el('td', { class: 'num', text: String(s.lane + 1) }),
    ]);
    row.addEventListener('click', () => show(k + 1, true));
    tbody.appendChild(row);
  });
  table.appendChild(tbody);
  orderSection.appendChild(table);
  main.appendChild(orderSection);

  // ---- Gantt chart of the schedule ----
  const ganttSection = el('section', { id: 'gantt-section' }, [el('h2', { text: 'Schedule' })]);
  ganttSection.appendChild(el('div', { class: 'legend' }, ['disassembly', 'replacement', data.kind === 'repair' ? 'reassembly' : 'assembly']
    .filter((p) => steps.some((s) => s.phase === p))
    .map((p) => el('span', {}, [el('span', { class: 'swatch', style: 'background: var(--' + (p === 'disassembly' ? 'dis' : p === 'replacement' ? 'rep' : 're') + ')' }), document.createTextNode(phaseName[p])]))));
  const gantt = sv('svg', { id: 'gantt' });
  {
    const lanes = Math.max(1, data.lanes);
    const left = 60, right = 20, rowH = 26, top = 8, axisH = 24;
    const width = Math.max(640, Math.min(1400, 60 + steps.length * 40));
    const span = data.makespan > 0 ? data.makespan : Math.max(1, steps.length);
    const x = (t) => left + (t / span) * (width - left - right);
    gantt.setAttribute('width', width);
    gantt.setAttribute('height', top + lanes * rowH + axisH);
    gantt.setAttribute('viewBox', '0 0 ' + width + ' ' + (top + lanes * rowH + axisH));
    for (let l = 0; l < lanes; ++l) {
      gantt.appendChild(sv('rect', { x: left, y: top + l * rowH, width: width - left - right, height: rowH, fill: l % 2 ? '#f6f7f9' : '#fff' }));
      gantt.appendChild(sv('text', { x: 4, y: top + l * rowH + rowH / 2 + 4 }, 'lane ' + (l + 1)));
    }
    // Ticks at a round step: 1, 2 or 5 times a power of ten, about eight of them.
    const raw = span / 8, mag = Math.pow(10, Math.floor(Math.log10(raw)));
    const tick = [1, 2, 5, 10].map((m) => m * mag).find((t) => t >= raw);
    for (let t = 0; t <= span + 1e-9; t += tick) {
      gantt.appendChild(sv('line', { x1: x(t), x2: x(t), y1: top, y2: top + lanes * rowH + 4, stroke: '#ccc' }));
      gantt.appendChild(sv('text', { x: x(t), y: top + lanes * rowH + 16, 'text-anchor': 'middle' }, seconds(t) + ' s'));
    }
    steps.forEach((s, k) => {
      const w = Math.max(2, x(s.end) - x(s.start));
      const g = sv('g', { class: 'bar-group', 'data-step': k + 1, style: 'cursor:pointer' });
      g.appendChild(sv('rect', { class: 'bar bar-' + s.phase, x: x(s.start), y: top + s.lane * rowH + 3, width: w, height: rowH - 6, rx: 3 }));
      if (w > 14) g.appendChild(sv('text', { x: x(s.start) + w / 2, y: top + s.lane * rowH + rowH / 2 + 4, 'text-anchor': 'middle', fill: '#fff' }, String(k + 1)));
      g.appendChild(sv('title', {}, (k + 1) + '. ' + s.text + ' (' + seconds(s.start) + '\u2013' + seconds(s.end) + ' s)'));
      g.addEventListener('click', () => show(k + 1, true));
      gantt.appendChild(g);
    });
  }
  ganttSection.appendChild(el('div', { class: 'gantt-wrap' }, [gantt]));
  main.appendChild(ganttSection);

  // ---- The AND/OR graph around the plan ----
  const graphSection = el('section', { id: 'graph-section' }, [el('h2', { text: 'AND/OR graph around the plan' })]);
  const fit = el('button', { text: 'Fit' });
  graphSection.appendChild(el('div', { class: 'controls' }, [fit, el('span', { text: 'Click a node with \u201c+\u201d for its other tasks (the alternatives); drag to pan, wheel to zoom.' })]));
  const graphSvg = sv('svg', { id: 'graph' });
  graphSection.appendChild(graphSvg);
  main.appendChild(graphSection);
  const graph = data.graph;
  const arcsOf = graph.nodes.map(() => []);
  graph.arcs.forEach((a, k) => arcsOf[a[0]].push(k));
  // The tree of the plan that holds a step: the reassembly is the second tree of a repair.
  const treeOfStep = (s) => (s.phase === 'reassembly' ? 1 : 0);
  const stepOfArc = graph.trees.map(() => new Map());  // per tree: arc -> step number
  steps.forEach((s, k) => { if (s.arc !== undefined) stepOfArc[treeOfStep(s)].set(s.arc, k + 1); });
  // Each tree of the plan: the arc chosen at each of its nodes, and its root (a parent that is
  // no arc's child).
  const trees = graph.trees.filter((t) => t.arcs.length > 0).map((t, index) => {
    const chosen = new Map();
    const children = new Set();
    for (const a of t.arcs) { chosen.set(graph.arcs[a][0], a); children.add(graph.arcs[a][1]); children.add(graph.arcs[a][2]); }
    const root = t.arcs.map((a) => graph.arcs[a][0]).find((n) => !children.has(n));
    return { label: t.label, chosen, root, index: graph.trees.indexOf(t) };
  });
  // What is shown: per tree, a tree of shown nodes. A shown node lists the arcs drawn under it:
  // the plan's (if any) and, once opened, its alternatives.
  function shownNode(node, tree, plan) {
    return { node, tree, plan, open: false, arcs: plan && tree.chosen.has(node) ? [shownArc(tree.chosen.get(node), tree, true)] : [] };
  }
  function shownArc(arc, tree, plan) {
    const a = graph.arcs[arc];
    return { arc, plan, children: [shownNode(a[1], tree, plan), shownNode(a[2], tree, plan)] };
  }
  const shownTrees = trees.map((t) => shownNode(t.root, t, true));
  const maxAlternatives = 24;
  function toggle(v) {
    if (!graph.nodes[v.node].expanded) return;
    v.open = !v.open;
    const planArc = v.plan && v.tree.chosen.has(v.node) ? v.tree.chosen.get(v.node) : undefined;
    if (v.open) {
      for (const a of arcsOf[v.node]) {
        if (a === planArc) continue;
        if (v.arcs.length > maxAlternatives) break;
        v.arcs.push(shownArc(a, v.tree, false));
      }
    } else {
      v.arcs = v.arcs.filter((s) => s.arc === planArc);
    }
    drawGraph(false);
  }
  const boxH = 22, levelH = 70, unitW = 12;
  function label(v) { return brief(graph.nodes[v.node].parts, 6); }
  function widthOf(v) {
    v.w = Math.max(label(v).length * 6.4 + 16 + (hasMore(v) ? 14 : 0), 40);
    let sum = 0;
    for (const a of v.arcs) { a.w = a.children.reduce((s, c) => s + widthOf(c) + unitW, 0); sum += a.w; }
    v.total = Math.max(v.w + unitW, sum);
    return v.total;
  }
  function hasMore(v) {
    const n = graph.nodes[v.node];
    return n.expanded && n.parts.length > 1 && arcsOf[v.node].length > (v.plan && v.tree.chosen.has(v.node) ? 1 : 0);
  }
  function place(v, x0, depth) {
    v.x = x0 + v.total / 2;
    v.y = depth * levelH;
    let x = x0 + (v.total - v.arcs.reduce((s, a) => s + a.w, 0)) / 2;
    for (const a of v.arcs) {
      a.x = x + a.w / 2;
      a.y = v.y + boxH + 18;
      let cx = x;
      for (const c of a.children) { place(c, cx, depth + 1); cx += c.total + unitW; }
      x += a.w;
    }
  }
  const viewport = sv('g');
  graphSvg.appendChild(viewport);
  let view = { x: 0, y: 0, k: 1 };
  let extent = { w: 1, h: 1 };
  function applyView() { viewport.setAttribute('transform', 'translate(' + view.x + ',' + view.y + ') scale(' + view.k + ')'); }
  function fitView() {
    const box = graphSvg.getBoundingClientRect();
    const k = Math.min(1.5, Math.min((box.width - 20) / extent.w, (box.height - 20) / extent.h));
    view = { k, x: (box.width - extent.w * k) / 2, y: 10 + 20 * k };
    applyView();
  }
  function drawGraph(refit) {
    while (viewport.firstChild) viewport.removeChild(viewport.firstChild);
    let x0 = 0, height = 0;
    shownTrees.forEach((root) => {
      widthOf(root);
      place(root, x0, 0);
      const title = sv('text', { x: root.x, y: -8, 'text-anchor': 'middle', 'font-weight': 'bold' }, root.tree.label);
      viewport.appendChild(title);
      drawShown(root);
      x0 += root.total + 40;
    });
    (function depth(vs) { for (const v of vs) { height = Math.max(height, v.y + boxH); for (const a of v.arcs) depth(a.children); } })(shownTrees);
    extent = { w: Math.max(x0, 1), h: height + 20 };
    if (refit) fitView();
    highlightGraph();
  }
  function drawShown(v) {
    const cls = 'tree-' + v.tree.index + (v.plan ? ' plan' : ' alt');
    for (const a of v.arcs) {
      const ec = 'edge tree-' + v.tree.index + (a.plan ? ' plan' : ' alt');
      viewport.appendChild(sv('path', { class: ec, d: 'M' + v.x + ',' + (v.y + boxH) + 'L' + a.x + ',' + a.y }));
      for (const c of a.children) viewport.appendChild(sv('path', { class: ec, d: 'M' + a.x + ',' + a.y + 'C' + a.x + ',' + (a.y + 20) + ' ' + c.x + ',' + (c.y - 20) + ' ' + c.x + ',' + c.y }));
      const j = sv('circle', { class: 'junction' + (a.plan ? ' plan' : ''), cx: a.x, cy: a.y, r: 4, 'data-arc': a.arc });
      const step = a.plan ? stepOfArc[v.tree.index].get(a.arc) : undefined;
      if (a.plan && step) {
        viewport.appendChild(sv('text', { x: a.x + 7, y: a.y + 4 }, String(step)));
        j.appendChild(sv('title', {}, step + '. ' + steps[step - 1].text));
      }
      viewport.appendChild(j);
      for (const c of a.children) drawShown(c);
    }
    const n = graph.nodes[v.node];
    const more = hasMore(v);
    const g = sv('g', { class: 'node ' + cls + (n.parts.length === 1 ? ' leaf' : '') + (more ? ' clickable' : ''), 'data-node': v.node });
    g.appendChild(sv('rect', { x: v.x - v.w / 2, y: v.y, width: v.w, height: boxH, rx: 4 }));
    g.appendChild(sv('text', { x: v.x - (more ? 7 : 0), y: v.y + 15, 'text-anchor': 'middle' }, label(v)));
    if (more) g.appendChild(sv('text', { x: v.x + v.w / 2 - 9, y: v.y + 15, 'font-weight': 'bold' }, v.open ? '\u2212' : '+'));
    const others = arcsOf[v.node].length - (v.plan && v.tree.chosen.has(v.node) ? 1 : 0);
    g.appendChild(sv('title', {}, ids(n.parts).join(' ') + (n.parts.length > 1 ? '\n' + (n.expanded ? others + ' other task' + (others === 1 ? '' : 's') : 'not expanded in this report') : '')));
    if (more) g.addEventListener('click', (e) => { e.stopPropagation(); toggle(v); });
    viewport.appendChild(g);
  }
  {
    let drag = null;
    graphSvg.addEventListener('pointerdown', (e) => { drag = { x: e.clientX - view.x, y: e.clientY - view.y, moved: false }; });
    graphSvg.addEventListener('pointermove', (e) => {
      if (!drag) return;
      view.x = e.clientX - drag.x; view.y = e.clientY - drag.y; applyView();
    });
    window.addEventListener('pointerup', () => { drag = null; });
    graphSvg.addEventListener('wheel', (e) => {
      e.preventDefault();
      const box = graphSvg.getBoundingClientRect();
      const px = e.clientX - box.left, py = e.clientY - box.top;
      const f = Math.exp(-e.deltaY * 0.0015);
      view.x = px - (px - view.x) * f; view.y = py - (py - view.y) * f; view.k *= f;
      applyView();
    }, { passive: false });
    fit.addEventListener('click', fitView);
  }
  function highlightGraph() {
    for (const e of viewport.querySelectorAll('.node.current')) e.classList.remove('current');
    const s = steps[current - 1];
    if (!s || s.arc === undefined) return;
    const parent = graph.arcs[s.arc][0];
    for (const e of viewport.querySelectorAll('.node.plan.tree-' + treeOfStep(s) + '[data-node="' + parent + '"]')) e.classList.add('current');
  }

  // ---- The 3D view (when the parts' meshes are in the data) ----
  let scene3d = null;
  function decode(b64, bytes) {
    const bin = atob(b64);
    const buf = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) buf[i] = bin.charCodeAt(i);
    return bytes === 2 ? new Uint16Array(buf.buffer) : new Uint32Array(buf.buffer);
  }
  function setUp3d() {
    if (!data.meshes || typeof THREE === 'undefined') return null;
    let renderer;
    try {
      renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (err) {
      viewer.appendChild(el('div', { class: 'note', text: 'This browser cannot show the 3D view (no WebGL); the steps are listed below.' }));
      return null;
    }
    const m = data.meshes;
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xeef1f4);
    scene.add(new THREE.AmbientLight(0xffffff, 0.55));
    const sun = new THREE.DirectionalLight(0xffffff, 0.6);
    scene.add(sun);
    const meshes = [];
    const boxes = [];
    m.parts.forEach((p, i) => {
      const q = decode(p.positions, 2);
      const pos = new Float32Array(q.length);
      for (let v = 0; v < q.length; ++v) pos[v] = m.origin[v % 3] + q[v] * m.step[v % 3];
      const geometry = new THREE.BufferGeometry();
      (geometry.setAttribute || geometry.addAttribute).call(geometry, 'position', new THREE.BufferAttribute(pos, 3));
      geometry.setIndex(new THREE.BufferAttribute(decode(p.indices, p.index_bytes), 1));
      geometry.computeVertexNormals();
      geometry.computeBoundingBox();
      const hue = (i * 0.618034) % 1;
      const base = new THREE.Color().setHSL(hue, 0.25, 0.72);
      const material = new THREE.MeshLambertMaterial({ color: base.clone(), side: THREE.DoubleSide });
      const mesh = new THREE.Mesh(geometry, material);
      mesh.userData.base = base;
      scene.add(mesh);
      meshes.push(mesh);
      boxes.push(geometry.boundingBox.clone());
    });
    const product = new THREE.Box3();
    boxes.forEach((b) => product.union(b));
    const size = product.getSize(new THREE.Vector3());
    const diagonal = size.length() || 1;
    function boxOf(list, offsets) {
      const b = new THREE.Box3();
      for (const i of list) b.union(boxes[i].clone().translate(offsets ? offsets[i] : new THREE.Vector3()));
      return b;
    }
    // Offsets of every part in each state, and the path of each step's moving pieces.
    // Pieces set aside go to rows beside the product, one place per piece, in step order; a
    // row is about as wide as the product, so that many pieces stay in view.
    const gap = diagonal * 0.08;
    const shelfStart = product.max.x + gap * 2;
    const rowWidth = 2.5 * Math.max(size.x, size.z, diagonal * 0.2);
    const shelf = { x: shelfStart, z: product.min.z, depth: 0 };
    function setAside(list, offsets) {
      const b = boxOf(list, offsets);
      const w = b.getSize(new THREE.Vector3());
      const c = b.getCenter(new THREE.Vector3());
      if (shelf.x > shelfStart && shelf.x + w.x > shelfStart + rowWidth) {
        shelf.x = shelfStart;
        shelf.z += shelf.depth + gap;
        shelf.depth = 0;
      }
      const target = new THREE.Vector3(shelf.x + w.x / 2, product.min.y + w.y / 2, shelf.z + w.z / 2);
      shelf.x += w.x + gap;
      shelf.depth = Math.max(shelf.depth, w.z);
      return target.sub(c);
    }
    function slide(list, vector, offsets) {
      const d = new THREE.Vector3().fromArray(vector).normalize();
      const b = boxOf(list, offsets);
      const s = b.getSize(new THREE.Vector3());
      return d.multiplyScalar(Math.abs(d.x) * s.x + Math.abs(d.y) * s.y + Math.abs(d.z) * s.z + diagonal * 0.15);
    }
    const zero = () => parts.map(() => new THREE.Vector3());
    const states = [];
    const paths = [];  // per step: [{list, points: [Vector3 offsets]}]
    let off = zero();
    if (data.kind === 'assembly') {
      // Backwards from the product: before step k its moving piece lay set aside.
      const before = [];
      let o = zero();
      for (let k = steps.length - 1; k >= 0; --k) {
        const s = steps[k];
        const delta = setAside(s.moving, o);
        o = o.map((v, i) => (s.moving.includes(i) ? v.clone().add(delta) : v.clone()));
        before.unshift(o);
      }
      off = before.length ? before[0] : zero();
    }
    states.push(off.map((v) => v.clone()));
    for (const s of steps) {
      const path = [];
      if (s.phase === 'disassembly') {
        const out = slide(s.moving, s.vector || [0, 1, 0], off);
        const moved = off.map((v, i) => (s.moving.includes(i) ? v.clone().add(out) : v.clone()));
        // The piece set aside goes to the row beside the product when it is the one that
        // moved; a fixed side stays where it is (it is held, or on the fixture), dimmed.
        const away = data.kind === 'repair' ? s.aside : s.moving;
        let after = moved;
        if (away.length && away.every((i) => s.moving.includes(i))) {
          const delta = setAside(away, moved);
          after = moved.map((v, i) => (away.includes(i) ? v.clone().add(delta) : v.clone()));
        }
        path.push({ list: s.moving, points: [off, moved, after] });
        off = after;
      } else if (s.phase === 'replacement') {
        path.push({ list: s.piece, points: [off, off] });
      } else {
        const target = off[s.fixed[0]];
        const v = new THREE.Vector3().fromArray(s.vector || [0, -1, 0]);
        const joined = off.map((p, i) => (s.moving.includes(i) ? target.clone() : p.clone()));
        const approach = slide(s.moving, v.clone().negate().toArray(), joined);
        const near = joined.map((p, i) => (s.moving.includes(i) ? p.clone().add(approach) : p.clone()));
        path.push({ list: s.moving, points: [off, near, joined] });
        off = joined;
      }
      paths.push(path);
      states.push(off.map((v) => v.clone()));
    }
    const everything = new THREE.Box3();
    states.forEach((st) => everything.union(boxOf(parts.map((_, i) => i), st)));
    const camera = new THREE.PerspectiveCamera(40, 1, diagonal / 100, diagonal * 100);
    const center = everything.getCenter(new THREE.Vector3());
    const reach = everything.getSize(new THREE.Vector3()).length();
    // Up is against gravity where the model has it, else +y (as the IKEA meshes have it); the
    // camera looks from above, a little to the side.
    const up = new THREE.Vector3().fromArray(data.up || [0, 1, 0]).normalize();
    const axis = [0, 1, 2].reduce((a, k) => (Math.abs(up.getComponent(k)) > Math.abs(up.getComponent(a)) ? k : a), 0);
    const side = new THREE.Vector3().setComponent((axis + 2) % 3, 0.55).setComponent((axis + 1) % 3, 1.0);
    camera.up.copy(up);
    camera.position.copy(center).add(side.add(up.clone().multiplyScalar(0.5)).normalize().multiplyScalar(reach * 1.25));
    sun.position.copy(camera.position).add(new THREE.Vector3(reach, reach, 0));
    viewer.appendChild(renderer.domElement);
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(center);
    controls.update();
    function resize() {
      const w = viewer.clientWidth || 800, h = viewer.clientHeight || 460;
      renderer.setSize(w, h);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
      render();
    }
    function render() { renderer.render(scene, camera); }
    controls.addEventListener('change', render);
    window.addEventListener('resize', resize);
    function pose(offsets, stepIndex) {
      const bench = benchStates[Math.min(stepIndex, benchStates.length - 1)];
      const moving = new Set(stepIndex > 0 && steps[stepIndex - 1].moving ? steps[stepIndex - 1].moving : (stepIndex > 0 && steps[stepIndex - 1].piece) || []);
      meshes.forEach((mesh, i) => {
        mesh.position.copy(offsets[i]);
        const look = bench.look[i];
        const c = moving.has(i) ? new THREE.Color(0xff8c00) : look === 'faulty' ? new THREE.Color(0xd04040) : look === 'new' ? new THREE.Color(0x50b050) : mesh.userData.base;
        mesh.material.color.copy(c);
        const aside = bench.aside.has(bench.piece[i]) && !moving.has(i);
        mesh.material.transparent = aside;
        mesh.material.opacity = aside ? 0.3 : 1;
        mesh.material.depthWrite = !aside;
      });
    }
    let animation = null;
    function animate(k) {
      const path = paths[k - 1];
      const started = performance.now();
      const duration = 1600;
      if (animation) cancelAnimationFrame(animation);
      pose(states[k - 1], k);
      const frame = (now) => {
        // A frame's time may come before `started` (it is when the frame began).
        const t = Math.max(0, Math.min(1, (now - started) / duration));
        for (const { list, points } of path) {
          const segs = points.length - 1;
          const u = t * segs, seg = Math.min(segs - 1, Math.floor(u)), f = u - seg;
          const ease = f * f * (3 - 2 * f);
          for (const i of list) meshes[i].position.copy(points[seg][i]).lerp(points[seg + 1][i], ease);
        }
        render();
        animation = t < 1 ? requestAnimationFrame(frame) : null;
        if (!animation) { pose(states[k], k); render(); }
      };
      animation = requestAnimationFrame(frame);
    }
    function showState(k) {
      if (animation) { cancelAnimationFrame(animation); animation = null; }
      pose(states[k], k);
      render();
    }
    function picture(k) { showState(k); return renderer.domElement.toDataURL('image/png'); }
    resize();
    return { showState, animate, picture, render };
  }

  // ---- Stepping ----
  let current = 0;
  function benchView(k) {
    const bench = document.getElementById('bench');
    while (bench.firstChild) bench.removeChild(bench.firstChild);
    const st = benchStates[k];
    const groups = new Map();
    parts.forEach((_, i) => { if (!groups.has(st.piece[i])) groups.set(st.piece[i], []); groups.get(st.piece[i]).push(i); });
    const moving = new Set(k > 0 ? steps[k - 1].moving || steps[k - 1].piece || [] : []);
    for (const [label, list] of groups) {
      const cls = 'piece' + (list.some((i) => moving.has(i)) ? ' moving' : '') + (st.aside.has(label) ? ' aside' : '');
      const box = el('div', { class: cls, title: st.aside.has(label) ? 'set aside' : 'on the bench' });
      for (const i of list) box.appendChild(el('span', { class: 'chip' + (st.look[i] ? ' ' + st.look[i] : ''), text: parts[i].id }));
      bench.appendChild(box);
    }
  }
  function show(k, animateIt) {
    current = Math.max(0, Math.min(steps.length, k));
    caption.textContent = current === 0
      ? (data.kind === 'assembly' ? 'Before step 1: the parts laid out' : 'Before step 1: the product assembled') + ' (' + steps.length + ' steps)'
      : 'Step ' + current + ' of ' + steps.length + ' (' + phaseName[steps[current - 1].phase] + '): ' + steps[current - 1].text;
    caption.dataset.step = current;
    prev.disabled = current === 0;
    nextButton.disabled = current === steps.length;
    play.disabled = current === 0;
    for (const r of tbody.querySelectorAll('tr')) r.classList.toggle('current', Number(r.dataset.step) === current);
    for (const b of gantt.querySelectorAll('.bar')) b.classList.toggle('current', Number(b.parentNode.dataset.step) === current);
    highlightGraph();
    benchView(current);
    if (scene3d) { if (animateIt && current > 0) scene3d.animate(current); else scene3d.showState(current); }
  }
  prev.addEventListener('click', () => show(current - 1, false));
  nextButton.addEventListener('click', () => show(current + 1, true));
  play.addEventListener('click', () => show(current, true));
  document.addEventListener('keydown', (e) => {
    if (e.key === 'ArrowRight') show(current + 1, true);
    if (e.key === 'ArrowLeft') show(current - 1, false);
  });

  // ---- Pictures for printing: one per step, from the 3D view ----
  const picturesSection = el('section', { id: 'pictures-section' }, [el('h2', { text: 'Pictures per step' })]);
  const makePictures = el('button', { id: 'make-pictures', text: 'Make the pictures (for printing)' });
  const pictures = el('div', { id: 'pictures' });
  picturesSection.appendChild(el('div', { class: 'controls' }, [makePictures]));
  picturesSection.appendChild(pictures);
  function fillPictures() {
    if (!scene3d || pictures.childElementCount) return;
    const back = current;
    for (let k = 0; k <= steps.length; ++k) {
      const text = k === 0 ? 'Before step 1' : 'Step ' + k + ': ' + steps[k - 1].text;
      pictures.appendChild(el('figure', {}, [el('img', { src: scene3d.picture(k), alt: text }), el('figcaption', { text })]));
    }
    show(back, false);
  }
  makePictures.addEventListener('click', fillPictures);
  window.addEventListener('beforeprint', fillPictures);

  scene3d = setUp3d();
  if (scene3d) main.appendChild(picturesSection);
  drawGraph(true);
  const wanted = /(?:^|[#&])step=(\d+)/.exec(location.hash);
  show(wanted ? Number(wanted[1]) : 0, false);
  // For scripts and the browser tests: the steps, and showing one without animation.
  window.aoplanReport = { steps: steps.length, show: (k) => show(k, false), current: () => current, has3d: !!scene3d };
  document.body.dataset.ready = 'true';
})();
