// A closed tube around a closed polyline, as src/htloops/render/tubes.cpp builds it for
// the PNG pictures: mitred rings (the tube keeps its width through bends), a parallel-
// transported frame whose closing twist is spread over the loop, and a small sphere
// over each joint that turns by more than 100 degrees.
import * as THREE from 'three';

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => Math.sqrt(dot(a, a));
const unit = (a) => { const n = norm(a); return n > 0 ? scale(a, 1 / n) : [0, 0, 0]; };
const perpendicular = (t) => {
  const a = Math.abs(t[0]) < 0.6 ? [1, 0, 0] : [0, 1, 0];
  return unit(sub(a, scale(t, dot(a, t))));
};

const SPHERE = new THREE.IcosahedronGeometry(1, 1);

export function tubeGeometry(input, radius, sides) {
  const c = [];
  for (const p of input) if (c.length === 0 || norm(sub(p, c[c.length - 1])) > 0) c.push(p);
  while (c.length > 1 && norm(sub(c[0], c[c.length - 1])) === 0) c.pop();
  const n = c.length;
  const positions = [], normals = [], index = [];
  const sphere = (centre) => {
    const base = positions.length / 3;
    const p = SPHERE.getAttribute('position');
    for (let i = 0; i < p.count; ++i) {
      const d = [p.getX(i), p.getY(i), p.getZ(i)];
      positions.push(...add(centre, scale(d, radius)));
      normals.push(...d);
    }
    // IcosahedronGeometry is not indexed: consecutive triples are triangles.
    for (let i = 0; i < p.count; ++i) index.push(base + i);
  };
  if (n < 2) {
    if (n === 1) sphere(c[0]);
  } else {
    const dir = c.map((p, i) => unit(sub(c[(i + 1) % n], p)));
    const tangent = [], bend = [], stretch = [];
    const sharp = Math.cos((100 * Math.PI) / 180);
    for (let i = 0; i < n; ++i) {
      const inc = dir[(i + n - 1) % n], out = dir[i];
      const cosTurn = dot(inc, out), sum = add(inc, out);
      if (cosTurn < sharp || norm(sum) < 1e-9) {
        tangent.push(out); bend.push([0, 0, 0]); stretch.push(1);
        sphere(c[i]);
      } else {
        tangent.push(unit(sum)); bend.push(unit(sub(out, inc))); stretch.push(1 / Math.sqrt((1 + cosTurn) / 2));
      }
    }
    const u = [perpendicular(tangent[0])];
    for (let i = 1; i <= n; ++i) {
      const t = tangent[i % n];
      // u[i - 1] along t (a right-angle turn between rings) leaves nothing to transport.
      const projected = sub(u[i - 1], scale(t, dot(u[i - 1], t)));
      const next = norm(projected) > 1e-6 ? unit(projected) : perpendicular(t);
      if (i < n) {
        u.push(next);
      } else {
        const closing = Math.atan2(dot(cross(next, u[0]), t), dot(next, u[0]));
        for (let k = 1; k < n; ++k) {
          const a = (closing * k) / n;
          u[k] = add(scale(u[k], Math.cos(a)), scale(cross(tangent[k], u[k]), Math.sin(a)));
        }
      }
    }
    const base = positions.length / 3;
    for (let i = 0; i < n; ++i) {
      const v = cross(tangent[i], u[i]);
      for (let k = 0; k < sides; ++k) {
        const a = (2 * Math.PI * k) / sides;
        const d = add(scale(u[i], Math.cos(a)), scale(v, Math.sin(a)));
        let offset = scale(d, radius);
        if (stretch[i] !== 1) offset = add(offset, scale(bend[i], radius * (stretch[i] - 1) * dot(d, bend[i])));
        positions.push(...add(c[i], offset));
        normals.push(...d);
      }
    }
    for (let i = 0; i < n; ++i) {
      const r0 = base + i * sides, r1 = base + ((i + 1) % n) * sides;
      for (let k = 0; k < sides; ++k) {
        const k1 = (k + 1) % sides;
        index.push(r0 + k, r0 + k1, r1 + k1, r0 + k, r1 + k1, r1 + k);
      }
    }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  g.setAttribute('normal', new THREE.Float32BufferAttribute(normals, 3));
  g.setIndex(index);
  g.computeBoundingSphere();
  return g;
}
