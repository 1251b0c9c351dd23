// `anygeo-run ARGS --html OUT` over the site's configurator page: what each engine's tests open.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';

import { SOURCE } from '../studio/harness.mjs';

export function writeConfigurator({ run, site, args, out }) {
  execFileSync(run, [...args, '--html', out], {
    cwd: SOURCE,
    stdio: 'pipe',
    env: { ...process.env, ANYGEO_CONFIGURATOR: path.join(site, 'configurator.html') },
  });
  return out;
}

// Subdivision 43's configurator at generation 6, which each engine opens, and what it shows.
export const SUB43_G6 = { args: ['rules/q12_t9_p2_o10.rules', '-g', '6'], shown: /^generation 6: 33,560 faces/ };

// anygeo-run's PLY of the design SUB43_G6 carries, run as the page's command says (in rules/, the
// folder that holds its files), written into `folder`.
export function sub43G6Ply(run, folder) {
  const out = path.join(folder, 'cli-q12_t9_p2_o10.g6.ply');
  execFileSync(run, ['q12_t9_p2_o10.rules', '-g', '6', '-o', out, '--no-sync'], {
    cwd: path.join(SOURCE, 'rules'),
    stdio: 'pipe',
  });
  return fs.readFileSync(out);
}
