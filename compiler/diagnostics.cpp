#include "compiler/diagnostics.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

namespace anygeo {

// Source lines longer than this are quoted in part.
constexpr std::size_t kMaxQuotedLine = 120;

void Diagnostics::error(SourcePos pos, std::string message) {
  list_.push_back({Severity::error, source_, pos, std::move(message), {}});
  ++error_count_;
}

void Diagnostics::warning(SourcePos pos, std::string message) {
  list_.push_back({Severity::warning, source_, pos, std::move(message), {}});
}

void Diagnostics::note(SourcePos pos, std::string message) {
  list_.push_back({Severity::note, source_, pos, std::move(message), {}});
}

void Diagnostics::error_without_position(std::string message) { error(SourcePos{}, std::move(message)); }

static const char* severity_name(Severity s) {
  switch (s) {
    case Severity::error: return "error";
    case Severity::warning: return "warning";
    case Severity::note: return "note";
  }
  return "error";
}

// Tabs in the quoted line stay tabs under the caret so the caret lines up in any terminal.
static std::string caret_line(std::string_view line, std::size_t column) {
  std::string out;
  for (std::size_t i = 0; i + 1 < column && i < line.size(); ++i) out += line[i] == '\t' ? '\t' : ' ';
  out += '^';
  return out;
}

// "In file imported from a.rules:3:1:", innermost first, for a file that an import brought in.
static std::string import_chain(const Source& source) {
  std::string out;
  for (const Source* s = &source; s->importer(); s = s->importer())
    out += fmt::format("In file imported from {}:{}:{}:\n", s->importer()->name(), s->import_pos().line,
                       s->import_pos().column);
  return out;
}

std::string Diagnostics::format() const {
  std::string out;
  const Source* previous = nullptr;
  for (const Diagnostic& d : list_) {
    if (d.pos.line == 0 || !d.source) {
      out += fmt::format("{}: {}: {}\n", d.source ? d.source->name() : "anygeo", severity_name(d.severity), d.message);
      continue;
    }
    if (d.source != previous) out += import_chain(*d.source);
    previous = d.source;
    std::string_view line = d.source->line(d.pos.line);
    out += fmt::format("{}:{}:{}: {}: {}\n", d.source->name(), d.pos.line, d.pos.column, severity_name(d.severity),
                       d.message);
    // A very long line is quoted as a window around the caret, so one diagnostic stays readable.
    // The caret may stand past the quoted text: carriage returns before the line break count as
    // columns but are not quoted.
    std::size_t column = std::min(d.pos.column, line.size() + 1);
    std::string prefix, suffix;
    if (line.size() > kMaxQuotedLine) {
      const std::size_t from = column > kMaxQuotedLine / 2 ? column - kMaxQuotedLine / 2 : 0;
      if (from > 0) prefix = "...";
      if (from + kMaxQuotedLine < line.size()) suffix = "...";
      line = line.substr(from, kMaxQuotedLine);
      column = column - from + prefix.size();
    }
    out += fmt::format("  {}{}{}\n  {}\n", prefix, line, suffix,
                       caret_line(std::string(prefix) + std::string(line), column));
  }
  return out;
}

// Identifiers and numbers are what diagnostics point at; an editor underlines the whole of one.
static std::optional<std::size_t> end_of_word(std::string_view line, std::size_t column) {
  auto in_word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; };
  if (column == 0 || column > line.size() || !in_word(line[column - 1])) return std::nullopt;
  std::size_t end = column;
  while (end <= line.size() && in_word(line[end - 1])) ++end;
  return end;
}

std::vector<DiagnosticRecord> Diagnostics::records() const {
  std::vector<DiagnosticRecord> out;
  for (const Diagnostic& d : list_) {
    DiagnosticRecord r;
    r.severity = d.severity;
    r.message = d.message;
    r.at.file = d.source ? d.source->name() : "anygeo";
    if (d.source && d.pos.line > 0) {
      r.at.line = d.pos.line;
      r.at.column = d.pos.column;
      r.end_column = end_of_word(d.source->line(d.pos.line), d.pos.column);
      for (const Source* s = d.source; s->importer(); s = s->importer())
        r.imported_from.push_back({s->importer()->name(), s->import_pos().line, s->import_pos().column});
      for (const Fix& f : d.fixes)
        r.fixes.push_back({f.title, {r.at.file, f.pos.line, f.pos.column}, f.pos.column + f.length, f.replacement});
    }
    if (d.severity == Severity::note && !out.empty())
      out.back().notes.push_back(std::move(r));
    else
      out.push_back(std::move(r));
  }
  return out;
}

}  // namespace anygeo
