// The 3D view with its own controls, as the studio's page and the configurator both have them: the
// toolbar's colour mode, night view, outlines, fit and front (elements #color-by, #night,
// #outlines, #fit, #front), their keys with the view focused (f, e, n, o), and the colour legend
// (#legend). Where the browser gives no WebGL, the view says so in its place and the rest works.
import { COLOR_MODES, cornerColors } from './colors.js';
import { showLegend } from './legend.js';
import { NoView, View3D } from './view3d.js';

const $ = (id) => document.getElementById(id);

export class ViewControls {
  constructor(container) {
    try {
      this.view = new View3D(container);
    } catch (error) {
      this.view = new NoView(container, error.message);
    }
    this.mesh = null; // the mesh shown
    this.colors = null; // its corners' colours
    for (const mode of COLOR_MODES) $('color-by').append(new Option(mode, mode));
    $('color-by').value = 'rule';
    $('color-by').addEventListener('change', () => this.recolor());
    $('fit').addEventListener('click', () => this.view.fit());
    $('front').addEventListener('click', () => this.view.front());
    $('night').addEventListener('change', () => this.setNight($('night').checked));
    $('outlines').addEventListener('change', () => this.setOutlines($('outlines').checked));
  }

  get colorBy() {
    return $('color-by').value;
  }

  // `mesh` drawn in the chosen colours, with their legend; `fit`: the view fitted to it.
  show(mesh, { fit }) {
    const { bytes, legend } = cornerColors(this.colorBy, mesh);
    this.mesh = mesh;
    this.colors = bytes;
    this.view.setMesh(mesh, bytes, { fit });
    showLegend($('legend'), legend);
  }

  clear() {
    this.mesh = null;
    this.view.clear();
    showLegend($('legend'), null);
  }

  recolor() {
    if (!this.mesh) return;
    const { bytes, legend } = cornerColors(this.colorBy, this.mesh, this.colors);
    this.view.setColors(bytes);
    showLegend($('legend'), legend);
  }

  setNight(night) {
    $('night').checked = night;
    this.view.setStyle({ night });
    document.body.classList.toggle('night', night);
  }

  setOutlines(outlines) {
    $('outlines').checked = outlines;
    this.view.setStyle({ outlines });
  }

  // Takes a key pressed with the view focused, where it is one of the view's: whether it was.
  key(key) {
    if (key === 'f') this.view.fit();
    else if (key === 'e') this.view.front();
    else if (key === 'n') this.setNight(!$('night').checked);
    else if (key === 'o') this.setOutlines(!$('outlines').checked);
    else return false;
    return true;
  }
}
