// A whole edit of a rule file through anygeo-lsp's stdio, by the JSON-RPC client VS Code's own
// extensions use (vscode-languageserver-protocol): initialize, open an empty file, type it
// character by character, take a completion and a quick fix, format it, close it, shut down. ANYGEO_LSP names the server.
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { test } from 'node:test';
import { pathToFileURL } from 'node:url';

const root = new URL('../../', import.meta.url).pathname;
const require = createRequire(join(root, 'studio', 'web', 'package.json'));
const rpc = require('vscode-languageserver-protocol/node');

const typed = `param w = 0.5
rule T <A B C> {
  node m = edge(A, B, w)
  face A m C -> TT
  face m B C
}
`;

test('a file typed character by character is diagnosed once quiet, completed, formatted, closed and the server exits with 0', async () => {
  const folder = mkdtempSync(join(tmpdir(), 'anygeo-lsp-'));
  const server = spawn(process.env.ANYGEO_LSP, ['--stdio'], { stdio: ['pipe', 'pipe', 'inherit'] });
  const exited = new Promise((resolve) => server.on('exit', (code) => resolve(code)));
  const connection = rpc.createProtocolConnection(new rpc.StreamMessageReader(server.stdout), new rpc.StreamMessageWriter(server.stdin));
  const published = [];
  let onPublished = () => {};
  connection.onNotification(rpc.PublishDiagnosticsNotification.type, (params) => {
    published.push(params);
    onPublished();
  });
  connection.listen();
  try {
    const init = await connection.sendRequest(rpc.InitializeRequest.type, {
      processId: process.pid,
      rootUri: pathToFileURL(folder).href,
      capabilities: {},
      workspaceFolders: null,
    });
    assert.equal(init.capabilities.textDocumentSync.change, rpc.TextDocumentSyncKind.Incremental);
    assert.equal(init.serverInfo.name, 'anygeo-lsp');
    await connection.sendNotification(rpc.InitializedNotification.type, {});

    const uri = pathToFileURL(join(folder, 'typed.rules')).href;
    await connection.sendNotification(rpc.DidOpenTextDocumentNotification.type, {
      textDocument: { uri, languageId: 'anygeo-rules', version: 0, text: '' },
    });
    let line = 0;
    let character = 0;
    for (let i = 0; i < typed.length; ++i) {
      const at = { line, character };
      await connection.sendNotification(rpc.DidChangeTextDocumentNotification.type, {
        textDocument: { uri, version: i + 1 },
        contentChanges: [{ range: { start: at, end: at }, text: typed[i] }],
      });
      if (typed[i] === '\n') {
        line += 1;
        character = 0;
      } else {
        character += 1;
      }
    }
    // Typing faster than the quiet time is answered once, for the last version.
    const last = await new Promise((resolve) => {
      const check = () => {
        const done = published.find((p) => p.version === typed.length);
        if (done) resolve(done);
      };
      onPublished = check;
      check();
    });
    assert.ok(published.length < typed.length / 4, `${published.length} publications for ${typed.length} keystrokes`);
    assert.deepEqual(
      last.diagnostics.map((d) => [d.range.start.line, d.range.start.character, d.message]),
      [[3, 16, "there is no rule 'TT' to send the face to; did you mean 'T'? (the rules: T; or -> keep, -> drop)"]],
    );

    const completion = await connection.sendRequest(rpc.CompletionRequest.type, {
      textDocument: { uri },
      position: { line: 3, character: 16 },
    });
    assert.deepEqual(completion.map((item) => item.label), ['T', 'keep', 'drop']);
    const actions = await connection.sendRequest(rpc.CodeActionRequest.type, {
      textDocument: { uri },
      range: { start: { line: 3, character: 0 }, end: { line: 3, character: 0 } },
      context: { diagnostics: last.diagnostics },
    });
    assert.deepEqual(actions.map((a) => a.title), ["change 'TT' to 'T'"]);
    assert.deepEqual(actions[0].edit.changes[uri], [{ range: last.diagnostics[0].range, newText: 'T' }]);
    const hover = await connection.sendRequest(rpc.HoverRequest.type, { textDocument: { uri }, position: { line: 3, character: 9 } });
    assert.match(hover.contents.value, /node m = edge\(A, B, w\)/);

    // What was typed is in the layout; the same squeezed together comes back as it was typed.
    const format = () => connection.sendRequest(rpc.DocumentFormattingRequest.type, { textDocument: { uri }, options: { tabSize: 2, insertSpaces: true } });
    assert.deepEqual(await format(), []);
    await connection.sendNotification(rpc.DidChangeTextDocumentNotification.type, {
      textDocument: { uri, version: typed.length + 1 },
      contentChanges: [{ text: typed.replaceAll(' = ', '=').replaceAll(', ', ',').replaceAll('\n  ', '\n') }],
    });
    const edits = await format();
    assert.equal(edits.length, 1);
    assert.equal(edits[0].newText, typed);

    published.length = 0;
    const cleared = new Promise((resolve) => (onPublished = () => resolve(published.at(-1))));
    await connection.sendNotification(rpc.DidCloseTextDocumentNotification.type, { textDocument: { uri } });
    assert.deepEqual((await cleared).diagnostics, []);

    assert.equal(await connection.sendRequest(rpc.ShutdownRequest.type), null);
    await connection.sendNotification(rpc.ExitNotification.type);
    assert.equal(await exited, 0);
  } finally {
    connection.dispose();
    server.kill();
    rmSync(folder, { recursive: true, force: true });
  }
});

test('a server whose input closes without shutdown ends, with 1', async () => {
  const server = spawn(process.env.ANYGEO_LSP, [], { stdio: ['pipe', 'ignore', 'inherit'] });
  const exited = new Promise((resolve) => server.on('exit', (code) => resolve(code)));
  server.stdin.end();
  assert.equal(await exited, 1);
});
