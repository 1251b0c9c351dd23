// A TypeScript user's script: tsc checks it against the package's declarations (it is not run).
import { compile, CompileError, FaceLimitError, init, readMesh, type Diagnostic, type Mesh } from 'anygeo';
import { catalog } from 'anygeo/catalog';

await init();
const path = 'rules/q12_t9_p2_o10.rules';
const program = compile(catalog[path], { name: path, files: catalog, defines: { w1: 0.5 } });
const mesh: Mesh = program.run(6, { seed: 7n, maxFaces: 1e6, weld: 'global' });
const corners: Uint32Array = mesh.faceCorners;
const faces: bigint = program.count(6)[6].faces;
const obj: Uint8Array = program.write('obj', 6, { colorBy: 'rule' });
const files: Record<string, Uint8Array> = program.files('glb', 6, { name: 'x.glb' });
const start = readMesh('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
program.run(2, { start, frame: 'direction', direction: [0, 1, 0] });
const first: string = program.params[0].name;
try {
  compile('rule', { name: 'x.rules' });
} catch (e) {
  if (e instanceof CompileError) {
    const d: Diagnostic = e.diagnostics[0];
    console.log(d.line, d.column, d.end_column ?? 0, d.message, d.notes.length);
  } else if (e instanceof FaceLimitError) {
    console.log(e.limit, e.bound);
  }
}
console.log(corners.length, faces, obj.length, Object.keys(files), first, program.check().text);
program.dispose();
