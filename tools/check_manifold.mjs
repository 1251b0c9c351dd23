// An independent check of a 3MF model's solids with the Manifold library (manifold-3d, its
// WebAssembly build): every shell (each connected set of triangles) is built as a Manifold, which
// refuses any mesh that is not a closed, consistently oriented 2-manifold. Prints, as JSON, the
// shells, those refused (with Manifold's status), and the volume of those accepted, added up;
// exits 1 when any is refused. Reads the model XML (3D/3dmodel.model), unzipped.
import { readFileSync } from 'node:fs';
import Module from 'manifold-3d/manifold';
const wasm = await Module();
wasm.setup();
const { Manifold, Mesh } = wasm;

const xml = readFileSync(process.argv[2], 'utf8');
let shells = 0, refused = 0, volume = 0;
const statuses = {};
for (const object of xml.matchAll(/<mesh><vertices>([\s\S]*?)<\/vertices><triangles>([\s\S]*?)<\/triangles>/g)) {
  const vertices = [...object[1].matchAll(/x="([^"]+)" y="([^"]+)" z="([^"]+)"/g)].map(m => m.slice(1, 4).map(Number));
  const triangles = [...object[2].matchAll(/v1="(\d+)" v2="(\d+)" v3="(\d+)"/g)].map(m => m.slice(1, 4).map(Number));
  // Shells apart: union-find over the vertices each triangle joins.
  const parent = vertices.map((_, i) => i);
  const find = i => { while (parent[i] !== i) i = parent[i] = parent[parent[i]]; return i; };
  for (const [a, b, c] of triangles) { parent[find(b)] = find(a); parent[find(c)] = find(a); }
  const byShell = new Map();
  for (const t of triangles) {
    const root = find(t[0]);
    if (!byShell.has(root)) byShell.set(root, []);
    byShell.get(root).push(t);
  }
  for (const shellTriangles of byShell.values()) {
    const index = new Map();
    const positions = [];
    const triVerts = [];
    for (const t of shellTriangles)
      for (const v of t) {
        if (!index.has(v)) { index.set(v, index.size); positions.push(...vertices[v]); }
        triVerts.push(index.get(v));
      }
    const mesh = new Mesh({ numProp: 3, vertProperties: new Float32Array(positions), triVerts: new Uint32Array(triVerts) });
    ++shells;
    try {
      const solid = new Manifold(mesh);
      const status = solid.status();
      if (status !== 'NoError') { ++refused; statuses[status] = (statuses[status] || 0) + 1; }
      else volume += solid.volume();
      solid.delete();
    } catch (e) {
      ++refused;
      const status = String(e.code || e.message || e);
      statuses[status] = (statuses[status] || 0) + 1;
    }
  }
}
console.log(JSON.stringify({ shells, refused, statuses, volume }));
process.exit(refused > 0 ? 1 : 0);
