// A configurator's page for one design: the page built with the site (its worker, .wasm and catalog
// inlined, its design null), with the design's JSON put in its place. anygeo-run --html does the same
// in C++ (cli/configurator.cpp).
export const DESIGN_SLOT = '<script type="application/json" id="anygeo-design">null</script>';

// The page for `design`; JSON's "<" written as \u003c, so that no text in it ends the element.
export function designPage(page, design) {
  const at = page.indexOf(DESIGN_SLOT);
  if (at < 0 || page.indexOf(DESIGN_SLOT, at + 1) >= 0) throw new Error('this is not a configurator page');
  const json = JSON.stringify(design).replace(/</g, '\\u003c');
  return `${page.slice(0, at)}<script type="application/json" id="anygeo-design">${json}</script>${page.slice(at + DESIGN_SLOT.length)}`;
}
