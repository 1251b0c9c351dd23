// anygeo's JavaScript API (index.js). Counts are BigInt: Subdivision 43 passes 2^53 faces at generation 19.

export function init(options?: { wasmBinary?: ArrayBuffer | Uint8Array }): Promise<void>;

export type Severity = 'error' | 'warning' | 'note';

// A diagnostic as the library records it (the --diagnostics json document's).
export interface Diagnostic {
  severity: Severity;
  file: string;
  line: number;
  column: number;
  end_column: number | null;
  message: string;
  notes: Diagnostic[];
  imported_from: { file: string; line: number; column: number }[];
  /** Edits that mend it, in its file: on one line, column to end_column replaced (inserted where equal). */
  fixes: { title: string; file: string; line: number; column: number; end_column: number; replacement: string }[];
}

export class CompileError extends Error {
  readonly file: string;
  readonly errors: number;
  readonly diagnostics: Diagnostic[];
}

export class FaceLimitError extends Error {
  readonly subject: string;
  readonly faces: bigint | string;
  readonly limit: number;
  readonly bound: boolean;
  readonly expected?: number;
}

export interface CompileOptions {
  // The file's path, as imports are resolved from it and diagnostics name it; ending .facade: a facade.
  name?: string;
  // The texts (or a mesh's bytes) of the files it names, by path.
  files?: Record<string, string | Uint8Array>;
  defines?: Record<string, number>;
}

export interface StartMesh {
  positions: Float32Array | ArrayLike<number>;
  faceSizes: Uint8Array | ArrayLike<number>;
  faceCorners: Uint32Array | ArrayLike<number>;
}

export interface RunOptions {
  seed?: number | bigint;
  maxFaces?: number;
  unmatched?: 'keep' | 'drop';
  start?: StartMesh;
  frame?: 'face' | 'world' | 'direction';
  direction?: [number, number, number];
  weld?: 'unit' | 'global' | 'none';
}

export interface MeshOptions extends RunOptions {
  // A mesh an earlier run returned, whose arrays' memory this run reuses where it is large enough.
  into?: Mesh;
}

export interface WriteOptions extends RunOptions {
  name?: string;
  colorBy?: 'size' | 'generation' | 'rule' | 'material' | 'area' | 'jaggedness';
  night?: boolean;
  outlines?: boolean;
}

export interface Mesh {
  positions: Float32Array;
  faceSizes: Uint8Array;
  faceCorners: Uint32Array;
  rule: Uint32Array;
  root: Uint32Array;
  material: Uint32Array;
  generation: Uint8Array;
  faceCount: number;
}

export interface GenerationCounts {
  bySize: Record<string, bigint>;
  faces: bigint;
  corners: bigint;
  exact: boolean;
  overflow: boolean;
  expected?: { bySize: Record<string, number>; faces: number; corners: number };
}

export interface Param {
  name: string;
  value: number;
  default: number;
  min: number;
  max: number;
  range_declared: boolean;
  line: number;
}

export interface Panel {
  file: string;
  generation: number;
  faces: bigint;
  corners: bigint;
  exact: boolean;
}

export type Format = 'obj' | 'ply' | 'glb' | 'svg';

export class Program {
  readonly name: string;
  readonly kind: 'rules' | 'facade';
  readonly rules: string[];
  readonly materials: string[];
  readonly params: Param[];
  readonly panels: Panel[];
  readonly generation: number | undefined;
  readonly diagnostics: Diagnostic[];
  run(generations?: number, options?: MeshOptions): Mesh;
  count(generations: number, options?: RunOptions): GenerationCounts[];
  // anygeo-run --stats --format json's document.
  stats(
    generations: number,
    options?: RunOptions,
  ): { document: 'stats'; file: string; generations: object[]; [key: string]: unknown };
  // anygeo-run --check --format json's document, and its text.
  check(options?: { seed?: number | bigint; maxFaces?: number }): { text: string; [key: string]: unknown };
  disassemble(): string;
  files(format: Format, generations?: number, options?: WriteOptions): Record<string, Uint8Array>;
  write(format: Format, generations?: number, options?: WriteOptions): Uint8Array;
  dispose(): void;
}

export function compile(text: string, options?: CompileOptions): Program;

// The command line's --max-faces, every run's limit unless its options give another.
export const defaultMaxFaces: number;

export function readMesh(
  contents: string | Uint8Array,
  options?: { name?: string },
): StartMesh & {
  positions: Float32Array;
  faceSizes: Uint8Array;
  faceCorners: Uint32Array;
};
