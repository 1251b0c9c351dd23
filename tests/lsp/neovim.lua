-- Neovim's own LSP client (0.7, built in) on anygeo-lsp, headless, started by the init.lua that
-- docs/editors.md gives: opens the rule file, waits for its diagnostics, asks for a hover and a
-- definition, renames a node, and writes what it saw as JSON for neovim_test.py to compare with the
-- command line's. Positions are found in the text, as a user's cursor would be put there.
local file = os.getenv("ANYGEO_RULE_FILE")
local out = os.getenv("ANYGEO_RESULT")

local function finish(result)
  local f = io.open(out, "w")
  f:write(vim.fn.json_encode(result))
  f:close()
  vim.cmd("qa!")
end

vim.cmd("edit " .. vim.fn.fnameescape(file))
local buf = vim.api.nvim_get_current_buf()
local result = { diagnostics = {} }
local client
if not vim.wait(20000, function()
  -- A table by client id.
  client = select(2, next(vim.lsp.buf_get_clients(buf)))
  return client ~= nil
end, 20) then
  result.error = "init.lua attached no client to the rule file"
  return finish(result)
end

if not vim.wait(20000, function() return #vim.diagnostic.get(buf) > 0 end, 20) then
  result.error = "no diagnostics within 20 s"
  return finish(result)
end
for _, d in ipairs(vim.diagnostic.get(buf)) do
  table.insert(result.diagnostics, { line = d.lnum, col = d.col, end_col = d.end_col, message = d.message })
end

-- The first line that has `pattern`, and the 0-based column where it starts.
local function position_of(pattern)
  for i, line in ipairs(vim.api.nvim_buf_get_lines(buf, 0, -1, false)) do
    local column = line:find(pattern, 1, true)
    if column then return { line = i - 1, character = column - 1 } end
  end
end

local uri = vim.uri_from_bufnr(buf)
local use = position_of("A m Cc")
use.character = use.character + 2
local hover = client.request_sync("textDocument/hover", { textDocument = { uri = uri }, position = use }, 10000, buf)
result.hover = hover and hover.result and hover.result.contents.value or vim.NIL
local definition = client.request_sync("textDocument/definition", { textDocument = { uri = uri }, position = use },
  10000, buf)
result.definition = definition and definition.result or vim.NIL

vim.api.nvim_win_set_cursor(0, { use.line + 1, use.character })
vim.lsp.buf.rename("mid_ab")
vim.wait(10000, function() return position_of("A mid_ab Cc") ~= nil end, 20)
result.lines = vim.api.nvim_buf_get_lines(buf, 0, -1, false)
finish(result)
