#include "compiler/lowering.hpp"

#include <bit>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>

#include "compiler/constant_folding.hpp"
#include "compiler/functions.hpp"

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
  RuleLowering(const ast::Rule& rule, const Scope& scope) : rule_(rule), scope_(scope) {
    p_.name = rule.name.text;
    p_.size = static_cast<int>(rule.corners.size());
    p_.pos = rule.name.pos;
    for (const ast::Name& c : rule.corners) node_[c.text] = allocate_node(c.text);
  }

  RuleProgram run() {
    for (const ast::Statement& st : rule_.body) std::visit([this](const auto& s) { lower(s); }, st);
    p_.nodes_per_application += p_.size;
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
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(k);
    auto [it, inserted] = constant_index_.try_emplace(bits, static_cast<std::uint32_t>(p_.constants.size()));
    if (inserted) p_.constants.push_back(k);
    return it->second;
  }

  void emit(Op op, std::initializer_list<std::uint32_t> operands, SourcePos pos) {
    p_.code.push_back(static_cast<std::uint32_t>(op));
    p_.code.insert(p_.code.end(), operands);
    p_.instruction_lines.push_back(pos.line);
  }
  void emit_variadic(Op op, std::initializer_list<std::uint32_t> fixed, const std::vector<ast::Name>& nodes,
                     SourcePos pos) {
    emit(op, fixed, pos);
    p_.code.push_back(static_cast<std::uint32_t>(nodes.size()));
    for (const ast::Name& n : nodes) p_.code.push_back(node_.at(n.text));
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
      case Kind::name: return {false, 0, scalar_.at(e.text)};
      case Kind::component: return {false, 0, node_.at(e.text) + static_cast<std::uint32_t>(e.op - 'x')};
      case Kind::negate: {
        std::uint32_t a = in_register(value(*e.operands[0]), e.pos);
        std::uint32_t r = temporary();
        emit(Op::NEG, {r, a}, e.pos);
        return {false, 0, r};
      }
      case Kind::binary: return binary(e);
      case Kind::call: return call(e);
    }
    return {true, 0, 0};
  }

  // a + k and k + a are the same float (IEEE addition and multiplication commute exactly), so
  // constants on the left use the K forms too; - and / keep their operand order.
  Value binary(const ast::Expr& e) {
    Value a = value(*e.operands[0]);
    Value b = value(*e.operands[1]);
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
  static int op_index(char op) { return op == '+' ? 0 : op == '-' ? 1 : op == '*' ? 2 : 3; }

  Value call(const ast::Expr& e) {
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
    // Registers are written once, so a let simply names the register its value is in.
    if (v.reg >= first_new) p_.register_names[v.reg] = let.name.text;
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
          emit(Op::EDGEKS, {dst, a, b, constant(w.constant), shift->reg}, c.pos);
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
    const auto size = static_cast<std::uint32_t>(f.corners.size());
    for (std::uint32_t c = 0; c < size; ++c) {
      const std::uint32_t reg = node_.at(f.corners[c].text);
      if (reg >= static_cast<std::uint32_t>(3 * p_.size) && homed_.insert(reg).second)
        p_.homes.push_back({reg, size, static_cast<std::uint32_t>(p_.children_by_size[size]), c});
    }
    emit_variadic(Op::EMIT, {}, f.corners, f.pos);
    p_.children.push_back(Child{kBySize, face_statements_++, kInheritMaterial});
    ++p_.children_by_size[f.corners.size()];
  }

  const ast::Rule& rule_;
  const Scope& scope_;
  RuleProgram p_;
  std::unordered_map<std::string, std::uint32_t> node_;    // first register of each node
  std::unordered_map<std::string, std::uint32_t> scalar_;  // register of each run-time let
  std::unordered_map<std::uint32_t, std::uint32_t> constant_index_;
  std::unordered_set<std::uint32_t> homed_;
  std::uint32_t face_statements_ = 0;
};

}  // namespace

RuleProgram lower_rule(const ast::Rule& rule, const Scope& scope) { return RuleLowering(rule, scope).run(); }

}  // namespace anygeo
