// The extension's one job besides the grammars: start anygeo-lsp for .rules files and hand it
// the settings. Everything an editor shows of a file comes from the server (docs/editors.md).
const vscode = require('vscode');
const { LanguageClient } = require('vscode-languageclient/node');

let client;

function activate(context) {
  const settings = vscode.workspace.getConfiguration('anygeo');
  const command = settings.get('server.path') || 'anygeo-lsp';
  client = new LanguageClient(
    'anygeo',
    'anygeo',
    { command, args: ['--stdio'] },
    {
      documentSelector: [{ scheme: 'file', language: 'anygeo-rules' }],
      initializationOptions: { defines: settings.get('defines') },
      // The server reads `anygeo.defines` again from each didChangeConfiguration.
      synchronize: { configurationSection: 'anygeo', fileEvents: vscode.workspace.createFileSystemWatcher('**/*.rules') },
    },
  );
  context.subscriptions.push(client);
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
