// The 3D view: one indexed BufferGeometry for every face and one LineSegments for every outline,
// both on the positions exactly as the server sent them; the seed's mouse (left drag orbits, right
// drag zooms, middle drag pans); day and night as the CLI's pictures draw them (io/picture.cpp).
// The projection is orthographic, as the CLI's pictures are: the front elevation is an elevation,
// and a relief that grows towards the corners does not bulge them out of the square.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

// Colours are used as the CLI's Cairo pictures use them, without colour management, so that the
// page and a PNG of the same generation look the same.
THREE.ColorManagement.enabled = false;

// io/picture.cpp's palettes: background, outline, outline alpha, light, ambient.
const PALETTES = {
  day: { background: [1, 1, 1], outline: [0.05, 0.05, 0.08], outlineAlpha: 0.45, light: 0.55, ambient: 0.45 },
  night: {
    background: [0.035, 0.045, 0.07],
    outline: [1.0, 0.82, 0.5],
    outlineAlpha: 0.75,
    light: 0.25,
    ambient: 0.12,
  },
};

// Flat shading from the screen-space derivatives of the view position, lit as io/projection.cpp
// lights a face: from the upper left in front of the picture, whichever side faces the viewer.
const faceShader = {
  uniforms: {
    ambient: { value: 0.45 },
    light: { value: 0.55 },
    lightDirection: { value: new THREE.Vector3(-0.45, 0.55, 0.7).normalize() },
  },
  vertexShader: `
    attribute vec3 faceColor;
    varying vec3 vColor;
    varying vec3 vView;
    void main() {
      vColor = faceColor;
      vec4 view = modelViewMatrix * vec4(position, 1.0);
      vView = view.xyz;
      gl_Position = projectionMatrix * view;
    }`,
  fragmentShader: `
    uniform float ambient;
    uniform float light;
    uniform vec3 lightDirection;
    varying vec3 vColor;
    varying vec3 vView;
    void main() {
      vec3 n = normalize(cross(dFdx(vView), dFdy(vView)));
      gl_FragColor = vec4(vColor * (ambient + light * abs(dot(n, lightDirection))), 1.0);
    }`,
};

// Picking reads a GPU id buffer: the faces drawn once more, each in the colour that spells its index,
// into one pixel under the pointer. Its cost is one draw of the faces, whatever their number (a
// raycast would test all of 2 million faces' triangles on the CPU at every move).
const pickShader = {
  vertexShader: `
    attribute vec4 faceId;
    flat varying vec4 vId;
    void main() {
      vId = faceId;
      gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
    }`,
  fragmentShader: `
    flat varying vec4 vId;
    void main() { gl_FragColor = vId; }`,
};

// Multisampling costs a software rasterizer (SwiftShader or llvmpipe: a machine without a GPU, a
// headless test) more than the rest of a frame, twice the time at 190,696 faces; a GPU does it for
// next to nothing.
function softwareRendering() {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return false;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const renderer = `${gl.getParameter(gl.RENDERER)} ${info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : ''}`;
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|softpipe/i.test(renderer);
}

export class View3D {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: !softwareRendering(), preserveDrawingBuffer: true });
    this.renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.canvas = this.renderer.domElement;
    this.canvas.tabIndex = 0;
    container.appendChild(this.canvas);

    this.scene = new THREE.Scene();
    this.camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.001, 1000);
    this.halfHeight = 1;
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.mouseButtons = { LEFT: THREE.MOUSE.ROTATE, MIDDLE: THREE.MOUSE.PAN, RIGHT: THREE.MOUSE.DOLLY };
    this.controls.addEventListener('change', () => {
      this.clip();
      this.requestRender();
    });
    this.canvas.addEventListener('contextmenu', (event) => event.preventDefault());

    this.faceMaterial = new THREE.ShaderMaterial({
      ...faceShader,
      uniforms: THREE.UniformsUtils.clone(faceShader.uniforms),
      side: THREE.DoubleSide,
      polygonOffset: true,
      polygonOffsetFactor: 1,
      polygonOffsetUnits: 1,
    });
    this.lineMaterial = new THREE.LineBasicMaterial({ transparent: true, depthWrite: false });
    this.pickMaterial = new THREE.ShaderMaterial({ ...pickShader, side: THREE.DoubleSide, blending: THREE.NoBlending });
    this.pickTarget = new THREE.WebGLRenderTarget(1, 1);
    this.pickScene = new THREE.Scene();
    this.highlight = new THREE.LineLoop(
      new THREE.BufferGeometry(),
      new THREE.LineBasicMaterial({ color: 0xff2bd6, depthTest: false, transparent: true }),
    );
    this.highlight.renderOrder = 2;
    this.highlight.visible = false;
    this.scene.add(this.highlight);

    this.style = { night: false, outlines: true };
    this.applyStyle();
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const { clientWidth: w, clientHeight: h } = this.container;
    if (!w || !h) return;
    this.renderer.setSize(w, h, false);
    this.frame();
    this.applyStyle();
  }

  requestRender() {
    if (this.pending) return;
    this.pending = requestAnimationFrame(() => {
      this.pending = 0;
      this.renderer.render(this.scene, this.camera);
    });
  }

  // The mesh's arrays (views on the server's answer) become the geometry; `colors` is one RGB byte
  // triple per corner; `fit` looks at it anew (the first mesh is seen in front elevation).
  setMesh(mesh, colors, { fit } = {}) {
    this.dispose();
    const { positions, triangles, outline, face_sizes: sizes } = mesh.arrays;
    const position = new THREE.BufferAttribute(positions, 3);
    const faces = new THREE.BufferGeometry();
    faces.setAttribute('position', position);
    faces.setAttribute('faceColor', new THREE.BufferAttribute(colors, 3, true));
    faces.setIndex(new THREE.BufferAttribute(triangles, 1));
    const lines = new THREE.BufferGeometry();
    lines.setAttribute('position', position);
    lines.setIndex(new THREE.BufferAttribute(outline, 1));
    faces.computeBoundingSphere();
    faces.computeBoundingBox();
    lines.boundingSphere = faces.boundingSphere;
    this.faces = new THREE.Mesh(faces, this.faceMaterial);
    this.lines = new THREE.LineSegments(lines, this.lineMaterial);
    this.lines.renderOrder = 1;
    this.scene.add(this.faces, this.lines);
    this.pickScene.add(new THREE.Mesh(faces, this.pickMaterial));
    this.starts = new Uint32Array(sizes.length + 1);
    for (let f = 0; f < sizes.length; ++f) this.starts[f + 1] = this.starts[f] + sizes[f];
    this.pickIds = null;
    this.faceCount = sizes.length;
    this.setHighlight(-1);
    this.applyStyle();
    if (!this.fitted) this.front();
    else if (fit) this.fit();
    this.fitted = true;
    this.clip();
    this.requestRender();
  }

  setColors(colors) {
    if (!this.faces) return;
    const attribute = this.faces.geometry.getAttribute('faceColor');
    if (attribute.array === colors) attribute.needsUpdate = true;
    else this.faces.geometry.setAttribute('faceColor', new THREE.BufferAttribute(colors, 3, true));
    this.requestRender();
  }

  clear() {
    this.dispose();
    this.requestRender();
  }

  dispose() {
    if (!this.faces) return;
    this.scene.remove(this.faces, this.lines);
    this.pickScene.clear();
    this.faces.geometry.dispose();
    this.lines.geometry.dispose();
    this.faces = this.lines = null;
    this.faceCount = 0;
  }

  setStyle(style) {
    Object.assign(this.style, style);
    this.applyStyle();
  }

  applyStyle() {
    const p = this.style.night ? PALETTES.night : PALETTES.day;
    this.scene.background = new THREE.Color(...p.background);
    this.faceMaterial.uniforms.ambient.value = p.ambient;
    this.faceMaterial.uniforms.light.value = p.light;
    this.lineMaterial.color.setRGB(...p.outline);
    // Outlines fade as faces get small, as the PNG's hairlines thin (io/picture.cpp's outline_width).
    const { clientWidth: w, clientHeight: h } = this.container;
    const pixelsPerFace = Math.min(w, h) / Math.sqrt(Math.max(this.faceCount || 1, 1)) / 12;
    this.lineMaterial.opacity = p.outlineAlpha * Math.min(1, Math.max(0.25, pixelsPerFace));
    if (this.lines) this.lines.visible = this.style.outlines;
    this.requestRender();
  }

  // The frustum: `halfHeight` up and down, as wide as the canvas is.
  frame() {
    const { clientWidth: w, clientHeight: h } = this.container;
    const halfWidth = this.halfHeight * (w && h ? w / h : 1);
    Object.assign(this.camera, { left: -halfWidth, right: halfWidth, top: this.halfHeight, bottom: -this.halfHeight });
    this.camera.updateProjectionMatrix();
  }

  // Looks from where the camera looks now, every corner of the mesh's bounding box in the picture.
  fit() {
    const geometry = this.faces?.geometry;
    if (!geometry) return;
    const box = geometry.boundingBox;
    const center = box.getCenter(new THREE.Vector3());
    const back = this.camera.position.clone().sub(this.controls.target);
    if (back.lengthSq() === 0) back.set(0, 0, 1);
    back.normalize();
    const right = new THREE.Vector3().crossVectors(this.camera.up, back).normalize();
    const up = new THREE.Vector3().crossVectors(back, right);
    const { clientWidth: w, clientHeight: h } = this.container;
    const aspect = w && h ? w / h : 1;
    let half = 1e-6;
    const corner = new THREE.Vector3();
    for (let i = 0; i < 8; ++i) {
      corner
        .set(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z)
        .sub(center);
      half = Math.max(half, Math.abs(corner.dot(up)), Math.abs(corner.dot(right)) / aspect);
    }
    this.halfHeight = half * 1.05;
    this.camera.zoom = 1;
    this.frame();
    const size = box.getSize(new THREE.Vector3()).length() || 1;
    this.controls.target.copy(center);
    this.camera.position.copy(center).addScaledVector(back, size * 2);
    // The controls say nothing when only the zoom changes back: render here.
    this.controls.update();
    this.clip();
    this.requestRender();
  }

  // The depth range just around the mesh, wherever the camera is: the depth buffer's precision
  // then separates faces a relief of a thousandth apart.
  clip() {
    const box = this.faces?.geometry.boundingBox;
    if (!box) return;
    const size = box.getSize(new THREE.Vector3()).length() || 1;
    const distance = this.camera.position.distanceTo(box.getCenter(new THREE.Vector3()));
    this.camera.near = Math.max(distance - size, size / 1e5);
    this.camera.far = distance + size;
    this.camera.updateProjectionMatrix();
  }

  // The front elevation: the facade's xy plane, its relief (z) towards the viewer.
  front() {
    this.camera.up.set(0, 1, 0);
    this.camera.position.copy(this.controls.target).add(new THREE.Vector3(0, 0, 1));
    this.fit();
  }

  // Where the camera looks from, as anygeo-run's --view says it: the azimuth turns about the
  // vertical (y) axis, the elevation looks down from above; 0, 0 is the front elevation. Tenths of
  // a degree, which a link carries.
  angles() {
    const back = this.camera.position.clone().sub(this.controls.target).normalize();
    const tenths = (radians) => Math.round(THREE.MathUtils.radToDeg(radians) * 10) / 10 || 0;
    return { azimuth: tenths(Math.atan2(-back.x, back.z)), elevation: tenths(Math.asin(back.y)) };
  }

  // Looks from `angles` ({azimuth, elevation} in degrees), the mesh fitted: the PNG's picture of the
  // same --view.
  setAngles({ azimuth, elevation }) {
    const a = THREE.MathUtils.degToRad(azimuth),
      e = THREE.MathUtils.degToRad(elevation);
    const back = new THREE.Vector3(-Math.sin(a) * Math.cos(e), Math.sin(e), Math.cos(a) * Math.cos(e));
    this.camera.up.set(0, 1, 0);
    this.camera.position.copy(this.controls.target).add(back);
    this.fit();
  }

  // The face under the canvas point (CSS pixels), or -1.
  pick(x, y) {
    if (!this.faces) return -1;
    if (!this.pickIds) {
      // Face f + 1 in the four bytes of each of its corners (0 is the background).
      const ids = new Uint32Array(this.starts[this.faceCount]);
      for (let f = 0; f < this.faceCount; ++f) ids.fill(f + 1, this.starts[f], this.starts[f + 1]);
      this.pickIds = new THREE.BufferAttribute(new Uint8Array(ids.buffer), 4, true);
      this.faces.geometry.setAttribute('faceId', this.pickIds);
    }
    const { clientWidth: w, clientHeight: h } = this.canvas;
    this.camera.setViewOffset(w, h, Math.floor(x), Math.floor(y), 1, 1);
    this.renderer.setRenderTarget(this.pickTarget);
    this.renderer.setClearColor(0x000000, 0);
    this.renderer.render(this.pickScene, this.camera);
    this.renderer.setRenderTarget(null);
    this.camera.clearViewOffset();
    const pixel = new Uint8Array(4);
    this.renderer.readRenderTargetPixels(this.pickTarget, 0, 0, 1, 1, pixel);
    const id = (pixel[0] | (pixel[1] << 8) | (pixel[2] << 16)) + pixel[3] * 16777216;
    return id - 1;
  }

  // Outlines face `f` on top of everything (-1: none).
  setHighlight(f) {
    this.highlight.visible = f >= 0 && !!this.faces;
    if (this.highlight.visible) {
      const positions = this.faces.geometry.getAttribute('position').array;
      this.highlight.geometry.dispose();
      this.highlight.geometry = new THREE.BufferGeometry();
      this.highlight.geometry.setAttribute(
        'position',
        new THREE.BufferAttribute(positions.slice(this.starts[f] * 3, this.starts[f + 1] * 3), 3),
      );
    }
    this.requestRender();
  }
}

// Where the browser gives no WebGL (a locked-down machine, a headless Firefox here): a focusable
// panel that says so in the view's place, its methods doing nothing, so that runs, the numbers,
// the parameters, keys and exports all still work.
export class NoView {
  constructor(container, reason) {
    this.canvas = document.createElement('div');
    this.canvas.className = 'no-view';
    this.canvas.tabIndex = 0;
    this.canvas.textContent = `This browser gives the page no WebGL, so the view cannot draw (${reason}). Runs, numbers and exports work.`;
    container.appendChild(this.canvas);
  }
  setMesh() {}
  setColors() {}
  clear() {}
  setStyle() {}
  fit() {}
  front() {}
  // The angles a design came with stay its own, for a link made here.
  angles() {
    return this.kept ?? null;
  }
  setAngles(angles) {
    this.kept = angles;
  }
  pick() {
    return -1;
  }
  setHighlight() {}
}
