#include "compiler/lowering.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include <fmt/format.h>

#include "compiler/constant_folding.hpp"
#include "compiler/face_values.hpp"
#include "compiler/functions.hpp"
#include "program/bit_cast.hpp"

namespace anygeo {
namespace {

// Where a scalar's value lives: a constant known now, or a register filled at run time.
struct Value {
  bool is_constant;
  float constant;
  std::uint32_t reg;
};

class RuleLowering {
 public:
  RuleLowering(const ast::Rule& rule, const Scope& scope, ChildNames& names)
      : rule_(rule), scope_(scope), names_(names) {
    p_.name = rule.name.text;
    p_.is_default = rule.is_default;
    p_.size = static_cast<int>(rule.corners.size());
    p_.pos = rule.name.pos;
    for (const ast::Name& c : rule.corners) node_[c.text] = allocate_node(c.text);
  }

  RuleProgram run() {
    for (const ast::Statement& st : rule_.body) std::visit([this](const auto& s) { lower(s); }, st);
    // A node's homes side by side, its first child's slot first (bytecode.hpp).
    std::stable_sort(p_.homes.begin(), p_.homes.end(),
                     [](const NodeHome& a, const NodeHome& b) { return a.reg < b.reg; });
    p_.nodes_per_application += p_.size;
    // The guard comes after the body so that the body's code is the unguarded rule's; it reads
    // the corners, and per-face values in registers of their own, which its own code fills.
    if (rule_.guard && fold_condition(*rule_.guard, scope_) != true) {
      code_ = &p_.guard_code;
      lines_ = &p_.guard_lines;
      last_ = SIZE_MAX;
      emitted_.clear();
      p_.guard_result = in_register(condition(*rule_.guard), rule_.guard->pos);
    }
    return std::move(p_);
  }

 private:
  std::uint32_t allocate(std::string name) {
    p_.register_names.push_back(std::move(name));
    return static_cast<std::uint32_t>(p_.register_count++);
  }
  std::uint32_t allocate_node(const std::string& name) {
    std::uint32_t base = allocate(name + ".x");
    allocate(name + ".y");
    allocate(name + ".z");
    return base;
  }
  std::uint32_t temporary() { return allocate(fmt::format("t{}", p_.register_count)); }

  std::uint32_t constant(float k) {
    const std::uint32_t bits = bit_cast<std::uint32_t>(k);
    auto [it, inserted] = constant_index_.try_emplace(bits, static_cast<std::uint32_t>(p_.constants.size()));
    if (inserted) p_.constants.push_back(k);
    return it->second;
  }

  void emit(Op op, std::initializer_list<std::uint32_t> operands, SourcePos pos) {
    last_ = code_->size();
    code_->push_back(static_cast<std::uint32_t>(op));
    code_->insert(code_->end(), operands);
    lines_->push_back(pos.line);
  }
  // An edge point on the same edge, with the same shift, as the one just before it (the seed's
  // pairs: ab1 and ab2) joins it in one instruction, whose pass reads A, B and s once for both.
  // It keeps the first's line.
  void emit_shifted_edge(std::uint32_t dst, std::uint32_t a, std::uint32_t b, std::uint32_t k, std::uint32_t s,
                         SourcePos pos) {
    std::vector<std::uint32_t>& code = *code_;
    if (last_ < code.size() && static_cast<Op>(code[last_]) == Op::EDGEKS && code[last_ + 2] == a &&
        code[last_ + 3] == b && code[last_ + 5] == s) {
      const std::uint32_t first = code[last_ + 1], first_k = code[last_ + 4];
      code.resize(last_);
      code.insert(code.end(), {static_cast<std::uint32_t>(Op::EDGEKS2), first, dst, a, b, first_k, k, s});
      return;
    }
    emit(Op::EDGEKS, {dst, a, b, k, s}, pos);
  }
  void emit_variadic(Op op, std::initializer_list<std::uint32_t> fixed, const std::vector<ast::Name>& nodes,
                     SourcePos pos) {
    emit(op, fixed, pos);
    code_->push_back(static_cast<std::uint32_t>(nodes.size()));
    for (const ast::Name& n : nodes) code_->push_back(node_.at(n.text));
  }

  // A per-face value's register. Each is filled once per code stream (the body, the guard), where
  // first used: MEASURE fills area, perimeter and jaggedness at once.
  std::uint32_t face_value(FaceValue v, std::uint32_t stream, SourcePos pos) {
    const bool measured = v == FaceValue::area || v == FaceValue::perimeter || v == FaceValue::jaggedness;
    const std::pair<FaceValue, std::uint32_t> key{measured ? FaceValue::area : v, stream};
    auto [it, fresh] = face_registers_.try_emplace(key, 0);
    if (fresh && measured) {
      it->second = allocate("area");
      allocate("perimeter");
      allocate("jaggedness");
    } else if (fresh) {
      const bool other_stream = v == FaceValue::random && stream != 0;
      it->second = allocate(other_stream ? fmt::format("random({})", stream) : std::string(name_of(v)));
    }
    const std::uint32_t r = it->second;
    if (emitted_.insert(key).second) {
      switch (key.first) {
        case FaceValue::area: emit(Op::MEASURE, {r, r + 1, r + 2}, pos); break;
        case FaceValue::generation: emit(Op::GENERATION, {r}, pos); break;
        case FaceValue::index: emit(Op::INDEX, {r}, pos); break;
        case FaceValue::random: emit(Op::RANDOM, {r, stream}, pos); break;
        default: break;  // `corners` is the rule's size, always folded
      }
    }
    return v == FaceValue::perimeter ? r + 1 : v == FaceValue::jaggedness ? r + 2 : r;
  }

  // A condition: a register holding 1 or 0, or a constant 1 or 0 where known before the run.
  Value condition(const ast::Expr& e) {
    if (auto k = fold_condition(e, scope_)) return {true, *k ? 1.0f : 0.0f, 0};
    using Kind = ast::Expr::Kind;
    std::uint32_t r = 0;
    if (e.kind == Kind::compare) {
      const Value a = value(*e.operands[0]);
      const Value b = value(*e.operands[1]);
      r = temporary();
      // A constant on either side is the instruction's own (a condition is never two of them:
      // that folds): on the left, the comparison mirrored, which is the same for every float,
      // NaN included (k < a is a > k).
      constexpr std::string_view ops[] = {"<", "<=", ">", ">=", "==", "!="};
      constexpr Op codes[] = {Op::LT, Op::LE, Op::GT, Op::GE, Op::EQ, Op::NE};
      constexpr int mirrored[] = {2, 3, 0, 1, 4, 5};
      for (int i = 0; i < 6; ++i) {
        if (e.text != ops[i]) continue;
        if (b.is_constant)
          emit(compared_with_constant(codes[i]), {r, a.reg, constant(b.constant)}, e.pos);
        else if (a.is_constant)
          emit(compared_with_constant(codes[mirrored[i]]), {r, b.reg, constant(a.constant)}, e.pos);
        else
          emit(codes[i], {r, a.reg, b.reg}, e.pos);
      }
    } else if (e.kind == Kind::logical) {
      // An operand known here is the neutral one (true for and, false for or): else all is known.
      const Value a = condition(*e.operands[0]);
      const Value b = condition(*e.operands[1]);
      if (a.is_constant) return b;
      if (b.is_constant) return a;
      r = temporary();
      emit(e.text == "and" ? Op::AND : Op::OR, {r, a.reg, b.reg}, e.pos);
    } else {
      const std::uint32_t a = condition(*e.operands[0]).reg;
      r = temporary();
      emit(Op::NOT, {r, a}, e.pos);
    }
    return {false, 0, r};
  }

  std::uint32_t in_register(Value v, SourcePos pos) {
    if (!v.is_constant) return v.reg;
    std::uint32_t r = temporary();
    emit(Op::LOADK, {r, constant(v.constant)}, pos);
    return r;
  }

  Value value(const ast::Expr& e) {
    if (auto k = fold_constant(e, scope_)) return {true, *k, 0};
    using Kind = ast::Expr::Kind;
    switch (e.kind) {
      case Kind::number: break;  // always folded
      case Kind::name: {
        if (auto it = scalar_.find(e.text); it != scalar_.end()) return {false, 0, it->second};
        return {false, 0, face_value(scope_.find(e.text)->face_value, 0, e.pos)};
      }
      case Kind::component: return {false, 0, node_.at(e.text) + static_cast<std::uint32_t>(e.op - 'x')};
      case Kind::negate: {
        std::uint32_t a = in_register(value(*e.operands[0]), e.pos);
        std::uint32_t r = temporary();
        emit(Op::NEG, {r, a}, e.pos);
        return {false, 0, r};
      }
      case Kind::binary: return binary(e);
      case Kind::call: return call(e);
      case Kind::compare:
      case Kind::logical:
      case Kind::negation: return condition(e);
    }
    return {true, 0, 0};
  }

  // a + k and k + a are the same float (IEEE addition and multiplication commute exactly), so
  // constants on the left use the K forms too; - and / keep their operand order.
  Value binary(const ast::Expr& e) {
    const auto first_new = static_cast<std::uint32_t>(p_.register_count);
    Value a = value(*e.operands[0]);
    Value b = value(*e.operands[1]);
    if (e.op == '/' && b.is_constant && !a.is_constant && a.reg >= first_new && divides_length_xy(a.reg, b.constant))
      return a;
    std::uint32_t r = temporary();
    if (!a.is_constant && !b.is_constant) {
      const Op ops[] = {Op::ADD, Op::SUB, Op::MUL, Op::DIV};
      emit(ops[op_index(e.op)], {r, a.reg, b.reg}, e.pos);
    } else if (b.is_constant) {
      const Op ops[] = {Op::ADDK, Op::SUBK, Op::MULK, Op::DIVK};
      emit(ops[op_index(e.op)], {r, a.reg, constant(b.constant)}, e.pos);
    } else if (e.op == '+' || e.op == '*') {
      emit(e.op == '+' ? Op::ADDK : Op::MULK, {r, b.reg, constant(a.constant)}, e.pos);
    } else {
      emit(e.op == '-' ? Op::KSUB : Op::KDIV, {r, constant(a.constant), b.reg}, e.pos);
    }
    return {false, 0, r};
  }
  // `length_xy(A) / k`, the seed's shift in every rule, in one pass: the length just computed, into
  // a register of this expression's own, becomes the quotient (the same two float operations).
  bool divides_length_xy(std::uint32_t reg, float k) {
    std::vector<std::uint32_t>& code = *code_;
    if (last_ >= code.size() || static_cast<Op>(code[last_]) != Op::LENGTH_XY || code[last_ + 1] != reg) return false;
    code[last_] = static_cast<std::uint32_t>(Op::LENGTH_XY_DIVK);
    code.push_back(constant(k));
    return true;
  }
  static int op_index(char op) { return op == '+' ? 0 : op == '-' ? 1 : op == '*' ? 2 : 3; }

  Value call(const ast::Expr& e) {
    if (e.text == kRandomStream) {
      const auto stream = static_cast<std::uint32_t>(*fold_constant(*e.operands[0], scope_));
      return {false, 0, face_value(FaceValue::random, stream, e.pos)};
    }
    const FunctionInfo* f = find_function(e.text);
    std::uint32_t r = 0;
    switch (f->function) {
      case Function::sqrt: {
        std::uint32_t a = in_register(value(*e.operands[0]), e.pos);
        r = temporary();
        emit(Op::SQRT, {r, a}, e.pos);
        break;
      }
      case Function::length:
      case Function::length_xy:
        r = temporary();
        emit(f->function == Function::length ? Op::LENGTH : Op::LENGTH_XY, {r, node_.at(e.operands[0]->text)}, e.pos);
        break;
      case Function::distance:
      case Function::distance_xy:
        r = temporary();
        emit(f->function == Function::distance ? Op::DISTANCE : Op::DISTANCE_XY,
             {r, node_.at(e.operands[0]->text), node_.at(e.operands[1]->text)}, e.pos);
        break;
    }
    return {false, 0, r};
  }

  void lower(const ast::LetDecl& let) {
    const std::uint32_t first_new = static_cast<std::uint32_t>(p_.register_count);
    Value v = value(*let.value);
    if (v.is_constant) return;  // the scope already holds its value
    // Registers are written once, so a let simply names the register its value is in (a
    // temporary's: a per-face value's register keeps its name).
    if (v.reg >= first_new && p_.register_names[v.reg] == fmt::format("t{}", v.reg))
      p_.register_names[v.reg] = let.name.text;
    scalar_[let.name.text] = v.reg;
  }

  void lower(const ast::NodeDecl& n) {
    const ast::Construction& c = n.value;
    const std::uint32_t dst = allocate_node(n.name.text);
    // The shift is evaluated first (it cannot depend on the node being built), so that the common
    // `edge(...) + s` and `centroid(...) + s` fuse into one instruction.
    std::optional<Value> shift;
    if (n.shift) shift = value(*n.shift);
    const bool fuse = shift && !shift->is_constant;
    using Kind = ast::Construction::Kind;
    switch (c.kind) {
      case Kind::copy: emit(Op::COPY, {dst, node_.at(c.nodes[0].text)}, c.pos); break;
      case Kind::edge: {
        Value w = value(*c.scalars[0]);
        const std::uint32_t a = node_.at(c.nodes[0].text), b = node_.at(c.nodes[1].text);
        if (w.is_constant && fuse) {
          emit_shifted_edge(dst, a, b, constant(w.constant), shift->reg, c.pos);
          shift.reset();
        } else if (w.is_constant) {
          emit(Op::EDGEK, {dst, a, b, constant(w.constant)}, c.pos);
        } else {
          emit(Op::EDGE, {dst, a, b, w.reg}, c.pos);
        }
        break;
      }
      case Kind::centroid:
      case Kind::mid:
        if (fuse) {
          emit_variadic(Op::CENTROIDS, {dst, shift->reg}, c.nodes, c.pos);
          shift.reset();
        } else {
          emit_variadic(Op::CENTROID, {dst}, c.nodes, c.pos);
        }
        break;
      case Kind::point:
        for (std::uint32_t axis = 0; axis < 3; ++axis) {
          Value v = value(*c.scalars[axis]);
          if (v.is_constant)
            emit(Op::LOADK, {dst + axis, constant(v.constant)}, c.pos);
          else
            emit(Op::MOVE, {dst + axis, v.reg}, c.pos);
        }
        break;
    }
    if (shift) {
      if (shift->is_constant)
        emit(Op::SHIFTZK, {dst, constant(shift->constant)}, n.shift->pos);
      else
        emit(Op::SHIFTZ, {dst, shift->reg}, n.shift->pos);
    }
    node_[n.name.text] = dst;
    ++p_.nodes_per_application;
  }

  // A loop is unrolled before lowering (compiler/unrolling.hpp): a checked rule has none.
  void lower(const ast::ForStatement&) {}

  void lower(const ast::FaceDecl& f) {
    using Target = ast::FaceTarget::Kind;
    // A dropped child is never made, but it keeps its place among the face statements.
    if (f.target.kind == Target::drop) {
      ++face_statements_;
      return;
    }
    const auto size = static_cast<std::uint32_t>(f.corners.size());
    for (std::uint32_t c = 0; c < size; ++c) {
      const std::uint32_t reg = node_.at(f.corners[c].text);
      p_.homes.push_back({reg, size, static_cast<std::uint32_t>(p_.children_by_size[size]), c});
    }
    emit_variadic(Op::EMIT, {}, f.corners, f.pos);
    Child& child = p_.children.emplace_back(Child{kBySize, face_statements_++, kInheritMaterial});
    if (f.target.kind == Target::keep) child.target = kKept;
    if (f.target.kind == Target::rule) child.target = names_.rule(f.target.label.text, f.corners.size());
    if (f.material) child.material = names_.material(f.material->text);
    ++p_.children_by_size[f.corners.size()];
  }

  const ast::Rule& rule_;
  const Scope& scope_;
  ChildNames& names_;
  RuleProgram p_;
  std::vector<std::uint32_t>* code_ = &p_.code;  // the stream being written: the body, then the guard
  std::vector<std::size_t>* lines_ = &p_.instruction_lines;
  std::map<std::pair<FaceValue, std::uint32_t>, std::uint32_t>
      face_registers_;                                     // by value (area: all three) and stream
  std::set<std::pair<FaceValue, std::uint32_t>> emitted_;  // filled in this code stream
  std::unordered_map<std::string, std::uint32_t> node_;    // first register of each node
  std::unordered_map<std::string, std::uint32_t> scalar_;  // register of each run-time let
  std::unordered_map<std::uint32_t, std::uint32_t> constant_index_;
  std::uint32_t face_statements_ = 0;
  std::size_t last_ = SIZE_MAX;  // where the last instruction emitted starts in *code_
};

}  // namespace

std::uint32_t ChildNames::material(const std::string& name) {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i] == name) return static_cast<std::uint32_t>(i);
  materials.push_back(name);
  return static_cast<std::uint32_t>(materials.size() - 1);
}

RuleProgram lower_rule(const ast::Rule& rule, const Scope& scope, ChildNames& names) {
  return RuleLowering(rule, scope, names).run();
}

}  // namespace anygeo
