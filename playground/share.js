// Links that carry a design: the file's text, the files of the user's it needs, the generation, the
// seed, the parameters and the view's angles, as JSON deflated into the URL's fragment (#design=...), which no server
// ever sees. Opened in a fresh browser, the link runs the same design, to the same bytes.
//
// A link is data from anyone: it is decoded within limits (its length, what it inflates to) and
// checked field by field; nothing in it is ever evaluated.

// Browsers keep far longer URLs, but mail, chat and QR codes break past a few tens of kilobytes.
export const MAX_LINK_CHARS = 32768;
// What a link may inflate to: a rule file is text that people write.
const MAX_DESIGN_BYTES = 4 << 20;
const PATH = /^(?!.*\.\.)[\w][\w./ -]*\.(rules|facade)$/;
const FILE_PATH = /^(?!.*\.\.)[\w][\w./ -]*\.(rules|facade|obj|ply)$/;

export class LinkError extends Error {}

const toBase64Url = (bytes) => {
  let text = '';
  for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(text).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
};

function fromBase64Url(text) {
  const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

async function deflated(text) {
  const stream = new Blob([text]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

// Inflates at most MAX_DESIGN_BYTES, and refuses what would go on past them.
async function inflated(bytes) {
  const reader = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate-raw')).getReader();
  const chunks = [];
  let total = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    total += value.length;
    if (total > MAX_DESIGN_BYTES) {
      await reader.cancel();
      throw new LinkError(`the link's design is larger than ${MAX_DESIGN_BYTES >> 20} MB`);
    }
    chunks.push(value);
  }
  return new TextDecoder().decode(await new Blob(chunks).arrayBuffer());
}

// The fragment of a link to `design` ({path, text, generation, seed, defines, files, view}); a
// LinkError where the link would be longer than MAX_LINK_CHARS.
export async function designFragment(design) {
  const fragment = `design=${toBase64Url(await deflated(JSON.stringify(design)))}`;
  if (fragment.length > MAX_LINK_CHARS)
    throw new LinkError(
      `this design needs a link of ${Math.ceil(fragment.length / 1024)} kB, more than the ${MAX_LINK_CHARS / 1024} kB ` +
        'that mail and chat keep whole: save the file (Ctrl+S) and send it instead',
    );
  return fragment;
}

const isText = (value) => typeof value === 'string';
const isAngle = (value, most) => typeof value === 'number' && Math.abs(value) <= most;

// The design a fragment carries, checked; null where the fragment carries none.
export async function designOf(hash) {
  const encoded = new URLSearchParams(hash.replace(/^#/, '')).get('design');
  if (encoded === null) return null;
  if (encoded.length > MAX_LINK_CHARS) throw new LinkError('the link is longer than a design link can be');
  let design;
  try {
    design = JSON.parse(await inflated(fromBase64Url(encoded)));
  } catch (error) {
    if (error instanceof LinkError) throw error;
    throw new LinkError('the link is damaged: its design cannot be read');
  }
  return checkedDesign(design);
}

// `design` as a link or a configurator carries it, field by field, or a LinkError saying what is
// wrong; the view's angles ({azimuth, elevation} in degrees, as anygeo-run's --view) may be absent.
export function checkedDesign(design) {
  const { path, text, generation, seed, defines = {}, files = {}, view } = design ?? {};
  if (!isText(path) || !PATH.test(path)) throw new LinkError('the link names no rule or facade file');
  if (!isText(text)) throw new LinkError('the link carries no text');
  if (!Number.isInteger(generation) || generation < 0 || generation > 24)
    throw new LinkError('the link gives no generation from 0 to 24');
  if (!isText(seed) || !/^\d{1,20}$/.test(seed)) throw new LinkError('the link gives no seed');
  if (typeof defines !== 'object' || Object.values(defines).some((v) => typeof v !== 'number' || !Number.isFinite(v)))
    throw new LinkError("the link's parameters are not numbers");
  if (typeof files !== 'object' || Object.entries(files).some(([p, t]) => !FILE_PATH.test(p) || !isText(t)))
    throw new LinkError("the link's files are not text files of a workspace");
  if (view !== undefined && !(isAngle(view?.azimuth, 360) && isAngle(view?.elevation, 90)))
    throw new LinkError("the link's view is not an azimuth and an elevation in degrees");
  const checked = { path, text, generation, seed, defines: { ...defines }, files: { ...files } };
  if (view) checked.view = { azimuth: view.azimuth, elevation: view.elevation };
  return checked;
}
