// A run's mesh as a three.js BufferGeometry, for a page that draws with three (an optional peer
// dependency: only this entry point imports it).
//
//   import { toBufferGeometry } from 'anygeo/three';
//   scene.add(new THREE.Mesh(toBufferGeometry(program.run(6)), material));
import { BufferAttribute, BufferGeometry } from 'three';

// The faces fanned into triangles from their first corner (the seed's faces are convex, as
// subdivision keeps them), indexed into the run's welded positions, with vertex normals.
// `userData.triangleFace` gives each triangle's face, for picking a face under the cursor.
export function toBufferGeometry(mesh) {
  const { positions, faceSizes, faceCorners } = mesh;
  let triangles = 0;
  for (const size of faceSizes) triangles += size - 2;
  const index = new Uint32Array(3 * triangles);
  const triangleFace = new Uint32Array(triangles);
  let corner = 0;
  let t = 0;
  for (let face = 0; face < faceSizes.length; ++face) {
    const size = faceSizes[face];
    for (let k = 1; k + 1 < size; ++k, ++t) {
      index[3 * t] = faceCorners[corner];
      index[3 * t + 1] = faceCorners[corner + k];
      index[3 * t + 2] = faceCorners[corner + k + 1];
      triangleFace[t] = face;
    }
    corner += size;
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(positions, 3));
  geometry.setIndex(new BufferAttribute(index, 1));
  geometry.computeVertexNormals();
  geometry.userData.triangleFace = triangleFace;
  return geometry;
}
