// The file in the editor and its copy on disk: opening, Ctrl+S against the version it was read at
// (a 409 asks), and the long poll that follows another editor's saves.
import * as client from './client.js';

export class FileSession {
  // `editor` holds the text; `onDiskText()` is told when the buffer took the disk's new text, and
  // `onSavedChange()` when what is saved changed; `notice(text, action, onAction)` and
  // `status(text, kind)` speak to the author.
  constructor(editor, { onDiskText, onSavedChange, notice, status }) {
    Object.assign(this, { editor, onDiskText, onSavedChange, notice, status });
    this.path = null;
    this.kind = 'rules';
    this.savedText = '';
    this.version = null; // the version the buffer was read or saved at: a save against it detects conflicts
    this.diskVersion = null; // the newest version seen on disk: what the watch waits to change
    this.watching = null;
  }

  get dirty() {
    return this.editor.text !== this.savedText;
  }

  // The file at `path` in the editor (once the author agreed to leave unsaved edits); false when not.
  async open(path) {
    if (path !== this.path && this.dirty && !confirm(`${this.path} has unsaved changes. Leave them?`)) return false;
    let file;
    try {
      file = await client.readFile(path);
    } catch (error) {
      this.status(`cannot open ${path}: ${error.message}`, 'failed');
      return false;
    }
    this.path = file.path;
    this.kind = file.path.endsWith('.facade') ? 'facade' : 'rules';
    this.savedText = file.text;
    this.version = this.diskVersion = file.version;
    this.editor.open(file.text, this.kind);
    this.notice('');
    this.onSavedChange();
    this.watch();
    return true;
  }

  async save() {
    if (!this.path) return;
    const text = this.editor.text;
    let version;
    try {
      version = await client.saveFile(this.path, text, this.version).catch((error) => {
        if (!(error instanceof client.ConflictError)) throw error;
        if (!confirm(`${this.path} changed on disk since it was opened here. Overwrite it with this text?`))
          return null;
        return client.saveFile(this.path, text, null);
      });
    } catch (error) {
      this.status(`saving failed: ${error.message}`, 'failed');
      return;
    }
    if (version === null) {
      this.notice(`${this.path} changed on disk: not saved`, 'reload from disk', () => this.reload());
      return;
    }
    this.version = this.diskVersion = version;
    this.savedText = text;
    this.notice('');
    this.onSavedChange();
    this.watch();
  }

  // The disk's text in place of the buffer's, in the same history.
  take(file) {
    this.savedText = file.text;
    this.version = this.diskVersion = file.version;
    this.editor.replace(file.text);
    this.notice('');
    this.onSavedChange();
    this.onDiskText();
  }

  async reload() {
    try {
      this.take(await client.readFile(this.path));
    } catch (error) {
      this.status(`cannot reload ${this.path}: ${error.message}`, 'failed');
    }
  }

  // Another editor's save reaches the page within the server's 100 ms poll: the buffer follows it
  // when it has no edits of its own; otherwise a notice says so and the edits stay.
  watch() {
    this.watching?.abort();
    const controller = (this.watching = new AbortController());
    const path = this.path;
    (async () => {
      while (!controller.signal.aborted) {
        try {
          const file = await client.watchFile(path, this.diskVersion, controller.signal);
          if (!file || controller.signal.aborted) continue;
          this.diskVersion = file.version;
          if (file.version === this.version) continue;
          if (!this.dirty) this.take(file);
          else
            this.notice(
              `${path} changed on disk; your unsaved edits are kept (saving will ask)`,
              'reload from disk',
              () => this.reload(),
            );
        } catch {
          if (controller.signal.aborted) return;
          await new Promise((resolve) => setTimeout(resolve, 1000)); // the file is gone, or the server
        }
      }
    })();
  }
}
