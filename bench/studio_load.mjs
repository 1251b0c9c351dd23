// Authors at once on one anygeo-studio, for a while: each edits its own rule file, saves it, runs
// it live (generations 5 to 8), exports it, and now and then finds it changed on disk by another
// editor. Every answer is checked against anygeo-run's own counts, so that a busy studio may
// refuse (503, with a message) but never answers a wrong mesh; the studio's resident memory is
// sampled throughout. The figures (latency by request, refusals, memory) are printed by
//   node bench/studio_load.mjs [seconds] [clients]
// and tests/studio/load.test.mjs asserts what must hold of them.
import { spawn, execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

export const SOURCE = path.resolve(import.meta.dirname, '..');
const STUDIO = process.env.ANYGEO_STUDIO || path.join(SOURCE, 'build/studio/anygeo-studio');
const RUN = process.env.ANYGEO_RUN || path.join(SOURCE, 'build/anygeo-run');

// What the authors write: three catalog rules with different counts, so that a mesh answered to
// the wrong request would show.
const VARIANTS = ['q12_t9_p2_o10', 'q3_t5', 'q12_t6_o6'];
const GENERATIONS = [5, 6, 7, 8];
const EXPORT_GENERATIONS = [5, 6];

// anygeo-run's faces and corners of `file` through generation 8, generation by generation.
function cliCounts(file) {
  const out = execFileSync(RUN, [file, '-g', '8', '--count'], { encoding: 'utf8' });
  const counts = {};
  for (const m of out.matchAll(/generation (\d+): ([\d,]+) faces.*?([\d,]+) corners/g))
    counts[m[1]] = { faces: Number(m[2].replaceAll(',', '')), corners: Number(m[3].replaceAll(',', '')) };
  return counts;
}

function startStudio(dir) {
  const child = spawn(STUDIO, [dir, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  const url = new Promise((resolve, reject) => {
    const read = (chunk) => {
      output += chunk;
      const m = /http:\/\/[^\s]+/.exec(output);
      if (m) resolve(m[0].replace(/\/$/, ''));
    };
    child.stdout.on('data', read);
    child.stderr.on('data', read);
    child.on('exit', (code) => reject(new Error(`anygeo-studio exited (${code}):\n${output}`)));
  });
  return { child, url, output: () => output };
}

// Resident memory of `pid` in MB, and its peak so far, from /proc.
function memory(pid) {
  const status = fs.readFileSync(`/proc/${pid}/status`, 'utf8');
  const field = (name) => Number(new RegExp(`${name}:\\s+(\\d+) kB`).exec(status)[1]) / 1024;
  return { rss: field('VmRSS'), peak: field('VmHWM') };
}

// The mesh format's header (docs/studio.md): "AGEO", version, header length, then the JSON.
function meshHeader(bytes) {
  const view = Buffer.from(bytes);
  if (view.toString('latin1', 0, 4) !== 'AGEO') throw new Error('not a mesh answer');
  const length = view.readUInt32LE(8);
  return JSON.parse(view.toString('utf8', 16, 16 + length));
}

// The faces of an exported file, read as a reader of its format would.
function exportedFaces(format, bytes) {
  const text = Buffer.from(bytes).toString('latin1');
  if (format === 'ply') return Number(/element face (\d+)/.exec(text)[1]);
  return (text.match(/^f /gm) || []).length;
}

class Figures {
  constructor() {
    Object.assign(this, { latencies: {}, answered: 0, busy: 0, conflicts: 0, resent: 0, wrong: [] });
  }
  time(kind, ms) {
    (this.latencies[kind] ||= []).push(ms);
  }
  percentiles() {
    const rows = {};
    for (const [kind, all] of Object.entries(this.latencies)) {
      const sorted = [...all].sort((a, b) => a - b);
      const at = (q) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
      rows[kind] = { count: sorted.length, p50: at(0.5), p99: at(0.99) };
    }
    return rows;
  }
}

// One author: `n` is its number, `file` its rule file in the workspace.
async function author({ url, dir, n, until, expected, figures }) {
  const file = `rules/author${n}.rules`;
  const onDisk = path.join(dir, file);
  const texts = Object.fromEntries(
    VARIANTS.map((v) => [v, fs.readFileSync(path.join(SOURCE, 'rules', `${v}.rules`), 'utf8')]),
  );
  let version = null;
  let sequence = 0;
  const headers = { 'Content-Type': 'application/json' };
  const timed = async (kind, request) => {
    const began = performance.now();
    let res;
    try {
      res = await request();
    } catch (error) {
      // Closed before any answer came: a kept-alive connection that the server closed as idle
      // (httplib: after 5 s) just as the request went out on it. Browsers send such a request
      // again on a new connection; so does this, and counts it (a save sent twice would be a 409).
      if (error.cause?.code !== 'UND_ERR_SOCKET') throw error;
      figures.resent += 1;
      res = await request();
    }
    const bytes = await res.arrayBuffer();
    figures.time(kind, performance.now() - began);
    if (res.status === 503) {
      figures.busy += 1;
      if (!/the studio is busy/.test(Buffer.from(bytes).toString()))
        figures.wrong.push(`${kind}: a 503 that does not say why`);
      return null;
    }
    return { res, bytes };
  };
  const expect = (holds, what) => {
    if (!holds) figures.wrong.push(`author ${n}: ${what}`);
  };

  while (performance.now() < until) {
    sequence += 1;
    const variant = VARIANTS[(n + sequence) % VARIANTS.length];
    const text = `${texts[variant]}\n# author ${n}, edit ${sequence}\n`;

    // Another editor changed the file on disk since this author's last save: saving must refuse.
    // From the second edit on, every fifth: an author slowed down (a sanitizer build) meets it too.
    const raced = sequence % 5 === 2 && version !== null;
    if (raced) fs.writeFileSync(onDisk, `${texts[variant]}\n# another editor's edit\n`);
    const saved = await timed('save', () =>
      fetch(`${url}/api/file?path=${file}`, {
        method: 'PUT',
        headers,
        body: JSON.stringify({ text, version }),
      }),
    );
    if (saved) {
      const body = JSON.parse(Buffer.from(saved.bytes).toString());
      if (raced) {
        expect(saved.res.status === 409, `a save over another editor's edit answered ${saved.res.status}`);
        expect(
          fs.readFileSync(onDisk, 'utf8').includes("another editor's edit"),
          "the other editor's edit was overwritten",
        );
        figures.conflicts += 1;
        const reread = await (await fetch(`${url}/api/file?path=${file}`)).json();
        version = reread.version;
      } else {
        expect(saved.res.status === 200, `a save answered ${saved.res.status}: ${body.error}`);
        expect(fs.readFileSync(onDisk, 'utf8') === text, 'the file on disk is not the text saved');
        version = body.version;
      }
    }

    const generation = GENERATIONS[(n * 7 + sequence) % GENERATIONS.length];
    const ran = await timed(`run g${generation}`, () =>
      fetch(`${url}/api/run`, {
        method: 'POST',
        headers,
        body: JSON.stringify({ path: file, text, generation, channel: `author ${n}`, sequence }),
      }),
    );
    if (ran) {
      expect(ran.res.status === 200, `a run answered ${ran.res.status}`);
      const header = meshHeader(ran.bytes);
      const want = expected[variant][generation];
      expect(header.ok && !header.cancelled, `a run of ${variant} g${generation} was not ok: ${header.error}`);
      expect(
        header.faces === want.faces && header.corners === want.corners,
        `${variant} g${generation}: ${header.faces} faces, ${header.corners} corners; anygeo-run makes ${want.faces}, ${want.corners}`,
      );
      figures.answered += 1;
    }

    if (sequence % 3 === 0) {
      const format = sequence % 2 ? 'ply' : 'obj';
      const g = EXPORT_GENERATIONS[sequence % EXPORT_GENERATIONS.length];
      const exported = await timed(`export g${g}`, () =>
        fetch(`${url}/api/export`, {
          method: 'POST',
          headers,
          body: JSON.stringify({ path: file, text, generation: g, format }),
        }),
      );
      if (exported) {
        expect(exported.res.status === 200, `an export answered ${exported.res.status}`);
        const faces = exportedFaces(format, exported.bytes);
        expect(
          faces === expected[variant][g].faces,
          `${variant} g${g} ${format}: ${faces} faces; anygeo-run makes ${expected[variant][g].faces}`,
        );
        figures.answered += 1;
      }
    }
  }
}

// The load: `clients` authors for `seconds` on a studio of its own over a copy of rules/.
export async function loadStudio({ seconds = 60, clients = 8 } = {}) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'anygeo-studio-load-'));
  fs.cpSync(path.join(SOURCE, 'rules'), path.join(dir, 'rules'), { recursive: true });
  for (let n = 0; n < clients; ++n)
    fs.copyFileSync(path.join(SOURCE, 'rules', `${VARIANTS[0]}.rules`), path.join(dir, `rules/author${n}.rules`));
  const expected = Object.fromEntries(VARIANTS.map((v) => [v, cliCounts(path.join(SOURCE, 'rules', `${v}.rules`))]));
  const studio = startStudio(dir);
  try {
    const url = await studio.url;
    const figures = new Figures();
    let rssMax = 0;
    const sampler = setInterval(() => {
      rssMax = Math.max(rssMax, memory(studio.child.pid).rss);
    }, 100);
    const until = performance.now() + seconds * 1000;
    await Promise.all(Array.from({ length: clients }, (_, n) => author({ url, dir, n, until, expected, figures })));
    clearInterval(sampler);
    const { peak } = memory(studio.child.pid);
    return {
      clients,
      seconds,
      latency: figures.percentiles(),
      answered: figures.answered,
      busy: figures.busy,
      conflicts: figures.conflicts,
      resent: figures.resent,
      wrong: figures.wrong,
      rssMaxMb: rssMax,
      peakMb: peak,
    };
  } finally {
    studio.child.kill('SIGTERM');
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

export function printFigures(f) {
  console.log(
    `${f.clients} authors for ${f.seconds} s: ${f.answered} answers checked, ${f.busy} refused as busy (503), ` +
      `${f.conflicts} saves over another editor's edit refused (409), ${f.resent} sent again on a new connection, ` +
      `${f.wrong.length} wrong`,
  );
  console.log(`studio memory: resident at most ${f.rssMaxMb.toFixed(0)} MB sampled, peak ${f.peakMb.toFixed(0)} MB`);
  console.log(`${'request'.padEnd(12)} ${'count'.padStart(6)} ${'p50 ms'.padStart(9)} ${'p99 ms'.padStart(9)}`);
  for (const [kind, row] of Object.entries(f.latency).sort())
    console.log(
      `${kind.padEnd(12)} ${String(row.count).padStart(6)} ${row.p50.toFixed(1).padStart(9)} ${row.p99.toFixed(1).padStart(9)}`,
    );
  for (const line of f.wrong.slice(0, 20)) console.log(`wrong: ${line}`);
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  const figures = await loadStudio({ seconds: Number(process.argv[2] || 60), clients: Number(process.argv[3] || 8) });
  printFigures(figures);
  process.exit(figures.wrong.length ? 1 : 0);
}
