// The VS Code extension as a user installs it: editors/vscode packed by @vscode/vsce into a .vsix
// that holds the client that starts anygeo-lsp (vscode-languageclient, at the version pinned), the
// grammars as files rather than links, and none of the packer's own packages.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test } from 'node:test';

const root = new URL('../../', import.meta.url).pathname;
const extension = join(root, 'editors', 'vscode');

test('the extension packs into a .vsix with its language client, its grammars and its entry point', () => {
  const folder = mkdtempSync(join(tmpdir(), 'anygeo-vsix-'));
  try {
    const vsix = join(folder, 'anygeo.vsix');
    execFileSync('npm', ['run', '--silent', 'package', '--', '--out', vsix], { cwd: extension, stdio: ['ignore', 'ignore', 'inherit'] });
    const entries = execFileSync('unzip', ['-Z1', vsix], { encoding: 'utf8' }).split('\n');
    const read = (entry) => execFileSync('unzip', ['-p', vsix, entry], { encoding: 'utf8' });
    const manifest = JSON.parse(read('extension/package.json'));
    assert.equal(manifest.main, './extension.js');
    assert.ok(entries.includes('extension/extension.js'));
    assert.match(read('extension/extension.js'), /new LanguageClient\(/);
    const pinned = JSON.parse(readFileSync(join(extension, 'package.json'), 'utf8')).dependencies['vscode-languageclient'];
    assert.equal(JSON.parse(read('extension/node_modules/vscode-languageclient/package.json')).version, pinned);
    for (const grammar of ['anygeo-rules.tmLanguage.json', 'anygeo-facade.tmLanguage.json'])
      assert.equal(read(`extension/syntaxes/${grammar}`), readFileSync(join(root, 'editors', grammar), 'utf8'));
    assert.deepEqual(entries.filter((e) => e.includes('node_modules/@vscode/vsce')), []);
  } finally {
    rmSync(folder, { recursive: true, force: true });
  }
});
