#!/usr/bin/env python3
"""Neovim's LSP client on anygeo-lsp, configured by the snippet docs/editors.md gives: the
diagnostics it shows are the command line's (line, column, message), a hover shows the node's
declaration, go to definition lands on it, and a rename changes the node and its uses.
Arguments: the anygeo-run and anygeo-lsp executables."""
import json
import os
import re
import subprocess
import sys
import tempfile

RULES = """param w = 0.5
rule T <A B C> {
  node m = edge(A, B, w)
  face A m Cc
}
"""


ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def documented_config():
    """The first lua block of docs/editors.md's Neovim section: what a user pastes into init.lua."""
    with open(os.path.join(ROOT, "docs", "editors.md")) as f:
        page = f.read()
    section = page[page.index("## Neovim"):]
    return re.search(r"```lua\n(.*?)```", section, re.S).group(1)


def main(run, server):
    with tempfile.TemporaryDirectory() as folder:
        rule_file = os.path.join(folder, "typo.rules")
        with open(rule_file, "w") as f:
            f.write(RULES)
        cli = subprocess.run([run, rule_file, "-g", "1", "--diagnostics", "json"], capture_output=True, text=True)
        expected = json.loads(cli.stderr)["diagnostics"]  # the diagnostics go where the text would, to stderr
        result_file = os.path.join(folder, "result.json")
        init = os.path.join(folder, "init.lua")
        with open(init, "w") as f:
            f.write(documented_config())
        # The snippet starts `anygeo-lsp` by name, from the PATH, as a user's would.
        path = os.path.dirname(os.path.abspath(server)) + os.pathsep + os.environ.get("PATH", "")
        env = dict(os.environ, PATH=path, ANYGEO_RULE_FILE=rule_file, ANYGEO_RESULT=result_file,
                   XDG_CONFIG_HOME=folder, XDG_DATA_HOME=folder, XDG_STATE_HOME=folder)
        script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "neovim.lua")
        subprocess.run(["nvim", "--headless", "-n", "-i", "NONE", "-u", init, "-c", "luafile " + script], env=env,
                       timeout=120, check=True, stdin=subprocess.DEVNULL, capture_output=True, cwd=folder)
        with open(result_file) as f:
            seen = json.load(f)
    failures = []

    def check(condition, what):
        if not condition:
            failures.append(what)

    check("error" not in seen, seen.get("error"))
    shown = sorted((d["line"], d["col"], d["message"]) for d in seen["diagnostics"])
    printed = sorted((d["line"] - 1, d["column"] - 1, d["message"]) for d in expected)
    check(shown == printed, f"Neovim shows {shown}, the command line prints {printed}")
    check(printed and printed[0][2] == "unknown name 'Cc'; did you mean 'C'?", f"the message: {printed}")
    check("node m = edge(A, B, w)" in (seen.get("hover") or ""), f"the hover: {seen.get('hover')}")
    definition = seen.get("definition") or {}
    if isinstance(definition, list):
        definition = definition[0] if definition else {}
    check(definition.get("range", {}).get("start") == {"line": 2, "character": 7}, f"the definition: {definition}")
    check(seen.get("lines", [])[2:4] == ["  node mid_ab = edge(A, B, w)", "  face A mid_ab Cc"],
          f"after the rename: {seen.get('lines')}")
    for f in failures:
        print("FAILED:", f)
    if failures:
        print("Neovim saw:", json.dumps(seen))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
