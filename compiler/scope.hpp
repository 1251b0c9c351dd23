// What a name means inside a rule (or at file level), as resolved by the checker.
#pragma once

#include <optional>
#include <string>
#include <unordered_map>

#include "compiler/face_values.hpp"
#include "program/source.hpp"

namespace anygeo {

struct Symbol {
  // face_value: a per-face value a rule uses (defined in the rule's scope where first used).
  enum class Kind { param, corner, node, aux, let, face_value };
  Kind kind;
  SourcePos pos;
  int corner = 0;                 // for corners: the position in the rule's corner list
  std::optional<float> constant;  // params, lets whose value is known before the run, `corners`
  bool used = false;
  FaceValue face_value = FaceValue::generation;

  bool is_node() const { return kind == Kind::corner || kind == Kind::node || kind == Kind::aux; }
};

class Scope {
 public:
  explicit Scope(const Scope* parent = nullptr) : parent_(parent) {}

  const Symbol* find(const std::string& name) const {
    if (auto it = symbols_.find(name); it != symbols_.end()) return &it->second;
    return parent_ ? parent_->find(name) : nullptr;
  }
  Symbol* find_local(const std::string& name) {
    auto it = symbols_.find(name);
    return it == symbols_.end() ? nullptr : &it->second;
  }
  Symbol& define(const std::string& name, Symbol symbol) { return symbols_[name] = symbol; }
  const std::unordered_map<std::string, Symbol>& locals() const { return symbols_; }
  const Scope* parent() const { return parent_; }

 private:
  const Scope* parent_;
  std::unordered_map<std::string, Symbol> symbols_;
};

const char* describe(Symbol::Kind kind);

}  // namespace anygeo
