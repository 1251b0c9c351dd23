// `anygeo-run ARGS --html OUT` over the site's configurator page: what each engine's tests open.
import { execFileSync } from 'node:child_process';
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

// The page's status line says generation 6 of Subdivision 43 is shown.
export const SUB43_G6_SHOWN = /^generation 6: 33,560 faces/;
