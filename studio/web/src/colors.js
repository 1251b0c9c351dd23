// Face colours by size, rule, material, generation, area or jaggedness: the palettes of the CLI's PNG pictures
// (io/colors.cpp), so that the page and `anygeo-run -o x.png --color-by ...` agree.

// Tableau's ten colours.
const CATEGORIES = [
  [0.306, 0.475, 0.655],
  [0.949, 0.557, 0.169],
  [0.882, 0.341, 0.349],
  [0.463, 0.718, 0.698],
  [0.349, 0.631, 0.31],
  [0.929, 0.788, 0.282],
  [0.69, 0.478, 0.631],
  [1.0, 0.616, 0.655],
  [0.612, 0.459, 0.373],
  [0.729, 0.69, 0.675],
];
// Viridis at six stops.
const RAMP = [
  [0.267, 0.005, 0.329],
  [0.255, 0.267, 0.529],
  [0.164, 0.471, 0.557],
  [0.134, 0.659, 0.518],
  [0.478, 0.82, 0.318],
  [0.993, 0.906, 0.144],
];
const START_FACE = 4294967295;

export const COLOR_MODES = ['size', 'rule', 'material', 'generation', 'area', 'jaggedness'];

export function ramp(t) {
  t = Math.min(1, Math.max(0, t)) * 5;
  const i = Math.min(4, Math.floor(t));
  const u = t - i;
  return RAMP[i].map((c, k) => c + (RAMP[i + 1][k] - c) * u);
}

const SIZE_NAMES = { 3: 'triangles', 4: 'quads', 5: 'pentagons', 6: 'hexagons', 7: 'heptagons', 8: 'octagons' };
export const sizeName = (size) => SIZE_NAMES[size] || `${size}-gons`;

const css = ([r, g, b]) => `rgb(${Math.round(r * 255)}, ${Math.round(g * 255)}, ${Math.round(b * 255)})`;

// The smallest and largest positive finite value: the log scale's ends, as the PNG's legend gives them.
function range(values) {
  let lo = Infinity,
    hi = -Infinity;
  for (const v of values)
    if (v > 0 && v < Infinity) {
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  return lo <= hi ? [lo, hi] : [1, 1];
}

// For each face a colour index, and the colours those indices name: {colorOf(f), legend}.
function scheme(mode, mesh) {
  const { arrays, header } = mesh;
  const faces = arrays.face_sizes.length;
  const present = (keyOf) => {
    const seen = new Set();
    for (let f = 0; f < faces; ++f) seen.add(keyOf(f));
    return seen;
  };
  switch (mode) {
    case 'size': {
      const seen = [...present((f) => arrays.face_sizes[f])].sort((a, b) => a - b);
      return {
        colorOf: (f) => CATEGORIES[(arrays.face_sizes[f] + 7) % 10],
        legend: { title: 'faces by size', entries: seen.map((s) => [sizeName(s), css(CATEGORIES[(s + 7) % 10])]) },
      };
    }
    case 'rule': {
      const keyOf = (f) => (arrays.face_rule[f] === START_FACE ? -1 : arrays.face_rule[f]);
      const colorOfKey = (k) => (k < 0 ? CATEGORIES[9] : CATEGORIES[k % 9]);
      const seen = [...present(keyOf)].sort((a, b) => a - b);
      return {
        colorOf: (f) => colorOfKey(keyOf(f)),
        legend: {
          title: 'made by rule',
          entries: seen.map((k) => [k < 0 ? 'start shape' : header.rule_names[k], css(colorOfKey(k))]),
        },
      };
    }
    case 'material': {
      // io/colors.cpp's material_color: none grey, then the categories in turn.
      const colorOfKey = (m) => (m === 0 ? CATEGORIES[9] : CATEGORIES[(m - 1) % 9]);
      const seen = [...present((f) => arrays.face_material[f])].sort((a, b) => a - b);
      return {
        colorOf: (f) => colorOfKey(arrays.face_material[f]),
        legend: {
          title: 'material',
          entries: seen.map((m) => [m === 0 ? 'no material' : header.materials[m], css(colorOfKey(m))]),
        },
      };
    }
    case 'generation': {
      const seen = [...present((f) => arrays.face_generation[f])].sort((a, b) => a - b);
      return {
        colorOf: (f) => CATEGORIES[arrays.face_generation[f] % 10],
        legend: { title: 'generation', entries: seen.map((g) => [String(g), css(CATEGORIES[g % 10])]) },
      };
    }
    default: {
      const values = mode === 'area' ? arrays.face_area : arrays.face_jaggedness;
      const [lo, hi] = range(values);
      const span = Math.log(hi) - Math.log(lo);
      const at = (v) => (!(v > 0) ? 0 : v === Infinity ? 1 : span > 0 ? (Math.log(v) - Math.log(lo)) / span : 0.5);
      return {
        colorOf: (f) => ramp(at(values[f])),
        legend: {
          title: mode === 'area' ? 'area (log scale)' : 'jaggedness, perimeter / area (log scale)',
          ramp: [0, 0.2, 0.4, 0.6, 0.8, 1].map((t) => css(ramp(t))),
          entries: [
            [lo.toPrecision(3), ''],
            [hi.toPrecision(3), ''],
          ],
        },
      };
    }
  }
}

// One colour per corner (every corner of a face the face's), as bytes for a normalized attribute,
// and the legend that explains them.
export function cornerColors(mode, mesh, target) {
  const { colorOf, legend } = scheme(mode, mesh);
  const sizes = mesh.arrays.face_sizes;
  const bytes =
    target && target.length === mesh.arrays.positions.length ? target : new Uint8Array(mesh.arrays.positions.length);
  for (let f = 0, c = 0; f < sizes.length; ++f) {
    const [r, g, b] = colorOf(f);
    const R = Math.round(r * 255),
      G = Math.round(g * 255),
      B = Math.round(b * 255);
    for (const end = c + sizes[f] * 3; c < end; c += 3) {
      bytes[c] = R;
      bytes[c + 1] = G;
      bytes[c + 2] = B;
    }
  }
  return { bytes, legend };
}
