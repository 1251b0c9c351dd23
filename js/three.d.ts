import type { BufferGeometry } from 'three';
import type { Mesh } from './index.js';

export function toBufferGeometry(mesh: Mesh): BufferGeometry;
