// The page of `htloops view`: the surface, its handle and tunnel loops as tubes and its
// features, from the JSON in <script id="htloops-data">; orbit and zoom, toggles, click
// a loop for its kind, length and vertex count. Built by build.mjs into dist/viewer.js,
// which the htloops binary inlines into every HTML file it writes (no network needed).
//
// URL hash (for links and for the browser test): #handles=0&tunnels=0&features=0
// unticks a group's box, #xray=1 ticks the see-through box, #panel=0 hides the panel,
// #pick=I clicks loop I (at the screen position of one of its vertices in view).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { toCreasedNormals } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { tubeGeometry } from './tube.js';

function decode(base64, Type) {
  const bin = atob(base64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return new Type(bytes.buffer);
}

function hashOptions() {
  const o = {};
  for (const part of location.hash.replace(/^#/, '').split('&')) {
    const [k, v] = part.split('=');
    if (k) o[decodeURIComponent(k)] = v === undefined ? '' : decodeURIComponent(v);
  }
  return o;
}

const STYLE = `
html, body { margin: 0; height: 100%; overflow: hidden; font: 14px/1.4 system-ui, sans-serif; }
#htloops-canvas { display: block; width: 100vw; height: 100vh; }
#panel { position: absolute; top: 10px; left: 10px; background: rgba(255,255,255,0.88);
  border: 1px solid #bbb; border-radius: 6px; padding: 8px 10px; max-width: 340px; }
#panel h1 { font-size: 15px; margin: 0 0 6px; word-break: break-all; }
#panel label { display: block; white-space: nowrap; }
#panel .swatch { display: inline-block; width: 10px; height: 10px; margin: 0 4px; border-radius: 2px; }
#info { margin-top: 6px; min-height: 1.4em; font-weight: 600; }
#help { color: #555; font-size: 12px; margin-top: 4px; }
`;

function main() {
  const data = JSON.parse(document.getElementById('htloops-data').textContent);
  const options = hashOptions();
  const style = document.createElement('style');
  style.textContent = STYLE;
  document.head.appendChild(style);

  const positions = decode(data.positions, Float32Array);
  const triangles = decode(data.triangles, Uint32Array);
  const loopVertices = decode(data.loop_vertices, Int32Array);
  const featureFaces = decode(data.feature_faces, Int32Array);
  const diagonal = data.bbox_diagonal || 1;

  // Scene, camera, lights (a head light follows the camera).
  const canvas = document.createElement('canvas');
  canvas.id = 'htloops-canvas';
  document.body.appendChild(canvas);
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xffffff, 1);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(30, 1, diagonal * 1e-3, diagonal * 100);
  scene.add(camera);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 1.1));
  const head = new THREE.DirectionalLight(0xffffff, 1.6);
  head.position.set(-0.5, 0.7, 1);
  camera.add(head);

  // The surface: creased normals (sharp edges of mechanical parts stay sharp).
  const indexed = new THREE.BufferGeometry();
  indexed.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  indexed.setIndex(new THREE.BufferAttribute(triangles, 1));
  indexed.computeVertexNormals();  // smooth normals: tubes are lifted along them
  const vertexNormals = indexed.getAttribute('normal').array;
  const surfaceMaterial = new THREE.MeshPhongMaterial({
    color: new THREE.Color(data.surface_color), side: THREE.DoubleSide, shininess: 20,
    specular: 0x222222, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
  });
  const surface = new THREE.Mesh(toCreasedNormals(indexed, (55 * Math.PI) / 180), surfaceMaterial);
  scene.add(surface);

  // Features: their faces again, drawn over the surface in their colours.
  const features = new THREE.Group();
  for (const f of data.features) {
    const index = new Uint32Array(3 * f.count);
    for (let i = 0; i < f.count; ++i)
      for (let k = 0; k < 3; ++k) index[3 * i + k] = triangles[3 * featureFaces[f.start + i] + k];
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    g.setIndex(new THREE.BufferAttribute(index, 1));
    const m = new THREE.MeshPhongMaterial({ color: new THREE.Color(f.color), side: THREE.DoubleSide,
      polygonOffset: true, polygonOffsetFactor: 0.5, polygonOffsetUnits: 0.5 });
    features.add(new THREE.Mesh(toCreasedNormals(g, (55 * Math.PI) / 180), m));
  }
  scene.add(features);

  // Loops: tubes along the walks, lifted by half a radius along the surface normal.
  const handles = new THREE.Group(), tunnels = new THREE.Group();
  scene.add(handles, tunnels);
  const loopMeshes = [];
  let tubeScale = 1;
  function buildTubes() {
    for (const m of loopMeshes) { m.parent.remove(m); m.geometry.dispose(); }
    loopMeshes.length = 0;
    const radius = data.tube_radius * tubeScale;
    data.loops.forEach((l, i) => {
      const centres = [];
      for (let k = 0; k < l.count; ++k) {
        const v = loopVertices[l.start + k];
        centres.push([0, 1, 2].map((c) => positions[3 * v + c] + 0.5 * radius * vertexNormals[3 * v + c]));
      }
      const mesh = new THREE.Mesh(tubeGeometry(centres, radius, 10),
        new THREE.MeshPhongMaterial({ color: new THREE.Color(l.color), shininess: 60 }));
      mesh.userData.loop = i;
      (l.kind === 'handle' ? handles : tunnels).add(mesh);
      loopMeshes.push(mesh);
    });
  }
  buildTubes();

  // Panel: title, toggles, tube size, what was clicked.
  const count = (kind) => data.loops.filter((l) => l.kind === kind).length;
  const panel = document.createElement('div');
  panel.id = 'panel';
  panel.innerHTML = `<h1></h1>
    <label><input type="checkbox" id="toggle-handles"><span class="swatch" style="background:#1a9e2a"></span>handle loops (${count('handle')})</label>
    <label><input type="checkbox" id="toggle-tunnels"><span class="swatch" style="background:#db0d0d"></span>tunnel loops (${count('tunnel')})</label>
    <label><input type="checkbox" id="toggle-features"><span class="swatch" style="background:#2961eb"></span>features (${data.features.length})</label>
    <label><input type="checkbox" id="toggle-xray">see-through surface</label>
    <label>tube size <input type="range" id="tube-size" min="0.25" max="4" step="0.25" value="1"></label>
    <div id="info"></div>
    <div id="help">drag: turn · right drag: move · wheel: zoom · click a loop: its kind and length</div>`;
  document.body.appendChild(panel);
  panel.querySelector('h1').textContent = data.title;
  const info = panel.querySelector('#info');
  const groups = { handles, tunnels, features };
  const toggles = {};
  for (const name of Object.keys(groups)) {
    const box = panel.querySelector(`#toggle-${name}`);
    box.checked = true;
    box.addEventListener('change', () => { groups[name].visible = box.checked; render(); });
    toggles[name] = box;
  }
  const xray = panel.querySelector('#toggle-xray');
  xray.addEventListener('change', () => {
    surfaceMaterial.transparent = xray.checked;
    surfaceMaterial.opacity = xray.checked ? 0.35 : 1;
    surfaceMaterial.depthWrite = !xray.checked;
    surfaceMaterial.needsUpdate = true;
    render();
  });
  if (options.panel === '0') panel.style.display = 'none';
  panel.querySelector('#tube-size').addEventListener('input', (e) => {
    tubeScale = Number(e.target.value);
    buildTubes();
    highlight(selected);
    render();
  });

  // Camera framed on the bounding sphere, from the iso direction.
  indexed.computeBoundingSphere();
  const sphere = indexed.boundingSphere;
  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(sphere.center);
  const fit = () => sphere.radius / Math.sin((camera.fov * Math.PI) / 360) * 1.05;
  camera.position.copy(sphere.center).add(new THREE.Vector3(1, 1, 1).normalize().multiplyScalar(fit()));
  controls.update();
  controls.addEventListener('change', () => render());

  function resize() {
    const w = window.innerWidth, h = window.innerHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    // Keep the whole model in view when the window is narrower than tall.
    camera.updateProjectionMatrix();
    render();
  }

  // Picking: a click (not a drag) on a visible loop tube.
  let selected = -1;
  function highlight(i) {
    selected = i;
    for (const m of loopMeshes) m.material.emissive.setHex(m.userData.loop === i ? 0x444444 : 0x000000);
  }
  const raycaster = new THREE.Raycaster();
  // The loop under the pointer (nearest along the ray, among the shown ones), or -1.
  function loopAt(clientX, clientY) {
    const r = canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    const hit = raycaster.intersectObjects(loopMeshes.filter((m) => m.parent.visible), false)[0];
    return hit ? hit.object.userData.loop : -1;
  }
  function pickAt(clientX, clientY) {
    const i = loopAt(clientX, clientY);
    highlight(i);
    if (i < 0) {
      info.textContent = '';
      delete info.dataset.loop;
    } else {
      const l = data.loops[i];
      const nth = data.loops.slice(0, i).filter((o) => o.kind === l.kind).length;
      info.textContent = `${l.kind} loop ${nth} (component ${l.component}): length ${l.length.toPrecision(5)}, ${l.count} vertices`;
      info.dataset.loop = String(i);
    }
    render();
    return i;
  }
  let down = null;
  canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
  canvas.addEventListener('pointerup', (e) => {
    if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) < 4) pickAt(e.clientX, e.clientY);
    down = null;
  });

  function render() { renderer.render(scene, camera); }
  window.addEventListener('resize', resize);
  resize();

  // The hash's toggles click the checkboxes, as a user would.
  for (const name of Object.keys(toggles)) if (options[name] === '0') toggles[name].click();
  if (options.xray === '1') xray.click();

  // Test hook: #pick=I clicks loop I where a user would: at the first of its vertices in
  // view where it is the loop under the pointer (else at its first vertex in view).
  if (options.pick !== undefined && data.loops[Number(options.pick)]) {
    const i = Number(options.pick), l = data.loops[i];
    const r = canvas.getBoundingClientRect();
    let first = null, chosen = null;
    for (let k = 0; k < l.count && !chosen; ++k) {
      const v = loopVertices[l.start + k];
      const p = new THREE.Vector3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]).project(camera);
      if (Math.abs(p.x) > 0.98 || Math.abs(p.y) > 0.98) continue;
      const xy = [r.left + ((p.x + 1) / 2) * r.width, r.top + ((1 - p.y) / 2) * r.height];
      first = first || xy;
      if (loopAt(...xy) === i) chosen = xy;
    }
    if (chosen || first) pickAt(...(chosen || first));
  }
  window.htloops = { data, loopAt, pickAt, render, groups };
  document.body.dataset.ready = '1';
}

main();
