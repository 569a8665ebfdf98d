// GLSL 1.20 constant expressions (section 4.3.3), folded in single precision as
// Mesa folds them, where glslang cannot: it folds in double, does not fold some
// built-ins (transpose, matrixCompMult), and its `==`/`!=` on constant vectors and
// matrices leaves a malformed constant that a further comparison reads wrong
// (`(v1 == v2) == true` is false). The sizes of declared arrays and the
// initializers of `const` (and 1.20 `uniform`) declarations are evaluated here
// and replaced in the text by their values, each on its own line, so glslang
// sees literals. What cannot be evaluated (a macro, a uniform, a user function)
// is left as it was, for glslang to judge; an array size that is a constant of
// another type than int is an error here.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "passes.h"

namespace vgpu::frontend {

namespace {

// ---- tokens ---------------------------------------------------------------------------

struct Tok {
  enum Kind { Ident, Int, Float, Op, End } kind;
  std::string text;
  size_t begin, end;  // in the source text
};

const char* kOps[] = {"<<=", ">>=", "++", "--", "<=", ">=", "==", "!=", "&&", "||", "^^", "+=", "-=", "*=",
                      "/=", "%=", "&=", "|=", "^=", "<<", ">>"};

std::vector<Tok> tokenize(const std::string& text) {
  std::vector<Tok> out;
  std::vector<SourceToken> src = lexSource(text);
  for (size_t k = 0; k < src.size(); ++k) {
    const SourceToken& t = src[k];
    if (t.kind == SourceToken::Blank || t.directive) continue;
    Tok o{Tok::Op, text.substr(t.begin, t.end - t.begin), t.begin, t.end + t.suffix};
    if (t.kind == SourceToken::Ident) o.kind = Tok::Ident;
    if (t.kind == SourceToken::Int) o.kind = Tok::Int;
    if (t.kind == SourceToken::Float) o.kind = Tok::Float;
    if (o.kind == Tok::Op) {
      for (const char* op : kOps) {
        size_t n = std::strlen(op);
        if (text.compare(t.begin, n, op) == 0) {
          bool adjacent = true;  // every char of the operator is its own Punct token, with no blank between
          for (size_t j = 1; j < n; ++j)
            adjacent = adjacent && k + j < src.size() && src[k + j].kind == SourceToken::Punct && !src[k + j].directive;
          if (!adjacent) continue;
          o.text = op;
          o.end = t.begin + n;
          k += n - 1;
          break;
        }
      }
    }
    out.push_back(o);
  }
  out.push_back({Tok::End, "", text.size(), text.size()});
  return out;
}

// ---- values ---------------------------------------------------------------------------

enum class Base { Float, Int, Bool, Struct };

struct StructDef;

// A constant: a scalar, vector or matrix (components column by column), an array
// (elements) or a struct (members).
struct Value {
  Base base = Base::Float;
  int cols = 1, rows = 1;           // vecN: cols 1, rows N; matCxR
  int array = -1;                   // element count when an array
  const StructDef* def = nullptr;   // for structs
  std::vector<float> f;             // Float components
  std::vector<int32_t> n;           // Int and Bool components (bools 0 or 1)
  std::vector<Value> elems;         // array elements or struct members

  int comps() const { return cols * rows; }
  bool scalar() const { return array < 0 && base != Base::Struct && cols == 1 && rows == 1; }
  bool vector() const { return array < 0 && base != Base::Struct && cols == 1 && rows > 1; }
  bool matrix() const { return array < 0 && base == Base::Float && cols > 1; }
  bool plain() const { return array < 0 && base != Base::Struct; }
  float fl(int i) const { return base == Base::Float ? f[size_t(i)] : float(n[size_t(i)]); }
};

struct StructDef {
  std::string name;
  std::vector<std::string> members;
  std::vector<Value> shapes;  // a zero value of each member's type
};

bool sameType(const Value& a, const Value& b) {
  if (a.array != b.array || a.base != b.base || a.def != b.def) return false;
  if (a.array >= 0) return a.elems.empty() || b.elems.empty() || sameType(a.elems[0], b.elems[0]);
  if (a.base == Base::Struct) return true;
  return a.cols == b.cols && a.rows == b.rows;
}

bool equalValues(const Value& a, const Value& b) {
  if (a.array >= 0 || a.base == Base::Struct) {
    for (size_t i = 0; i < a.elems.size(); ++i)
      if (!equalValues(a.elems[i], b.elems[i])) return false;
    return true;
  }
  for (int i = 0; i < a.comps(); ++i)
    if (a.base == Base::Float ? a.f[size_t(i)] != b.f[size_t(i)] : a.n[size_t(i)] != b.n[size_t(i)]) return false;
  return true;
}

Value make(Base base, int cols, int rows) {
  Value v;
  v.base = base;
  v.cols = cols;
  v.rows = rows;
  if (base == Base::Float) v.f.assign(size_t(cols * rows), 0.0f);
  else v.n.assign(size_t(cols * rows), 0);
  return v;
}
Value floatScalar(float x) {
  Value v = make(Base::Float, 1, 1);
  v.f[0] = x;
  return v;
}
Value intScalar(int32_t x) {
  Value v = make(Base::Int, 1, 1);
  v.n[0] = x;
  return v;
}
Value boolScalar(bool x) {
  Value v = make(Base::Bool, 1, 1);
  v.n[0] = x;
  return v;
}

// 1.20's implicit conversion of an int scalar/vector/matrix to float.
Value toFloat(const Value& v) {
  if (v.base != Base::Int || !v.plain()) return v;
  Value r = make(Base::Float, v.cols, v.rows);
  for (int i = 0; i < v.comps(); ++i) r.f[size_t(i)] = float(v.n[size_t(i)]);
  return r;
}

// Types by name: the built-in ones as zero values.
std::optional<Value> builtinType(const std::string& name) {
  static const std::map<std::string, Value> types = [] {
    std::map<std::string, Value> m;
    m["float"] = make(Base::Float, 1, 1);
    m["int"] = make(Base::Int, 1, 1);
    m["bool"] = make(Base::Bool, 1, 1);
    for (int n = 2; n <= 4; ++n) {
      const std::string s = std::to_string(n);
      m["vec" + s] = make(Base::Float, 1, n);
      m["ivec" + s] = make(Base::Int, 1, n);
      m["bvec" + s] = make(Base::Bool, 1, n);
      m["mat" + s] = make(Base::Float, n, n);
      for (int r = 2; r <= 4; ++r) m["mat" + s + "x" + std::to_string(r)] = make(Base::Float, n, r);
    }
    return m;
  }();
  auto it = types.find(name);
  if (it == types.end()) return std::nullopt;
  return it->second;
}

bool isTypeKeyword(const std::string& s) {
  static const char* others[] = {"void", "sampler1D", "sampler2D", "sampler3D", "samplerCube", "sampler1DShadow",
                                 "sampler2DShadow", "sampler2DRect", "sampler2DRectShadow"};
  if (builtinType(s)) return true;
  for (const char* o : others)
    if (s == o) return true;
  return false;
}

bool isQualifier(const std::string& s) {
  static const char* q[] = {"const", "uniform", "varying", "attribute", "in", "out", "inout", "invariant",
                            "centroid", "flat", "smooth", "noperspective", "highp", "mediump", "lowp"};
  for (const char* x : q)
    if (s == x) return true;
  return false;
}

// ---- scopes ---------------------------------------------------------------------------

struct Scopes {
  // A name declared in a scope: its value when it is a constant folded here.
  std::vector<std::map<std::string, std::optional<Value>>> names{1};
  std::vector<std::map<std::string, StructDef*>> structs{1};
  std::vector<std::unique_ptr<StructDef>> defs;

  const Value* constant(const std::string& name) const {
    for (size_t i = names.size(); i-- > 0;) {
      auto it = names[i].find(name);
      if (it != names[i].end()) return it->second ? &*it->second : nullptr;
    }
    return nullptr;
  }
  const StructDef* structDef(const std::string& name) const {
    for (size_t i = structs.size(); i-- > 0;) {
      auto it = structs[i].find(name);
      if (it != structs[i].end()) return it->second;
    }
    return nullptr;
  }
  bool isType(const std::string& name) const { return isTypeKeyword(name) || structDef(name); }
  void declare(const std::string& name, std::optional<Value> v) { names.back()[name] = std::move(v); }
  void push() {
    names.emplace_back();
    structs.emplace_back();
  }
  void pop() {
    if (names.size() > 1) {
      names.pop_back();
      structs.pop_back();
    }
  }
};

// ---- evaluation -----------------------------------------------------------------------

class Evaluator {
 public:
  Evaluator(const std::vector<Tok>& toks, const Scopes& scopes, int version)
      : t_(toks), scopes_(scopes), version_(version) {}

  // Evaluates tokens [pos, end) as one constant expression; nullopt when it is not one
  // this evaluator can vouch for (glslang then judges the text as written).
  std::optional<Value> evaluate(size_t pos, size_t end) {
    pos_ = pos;
    end_ = end;
    ok_ = true;
    callBefore120_ = false;
    Value v = conditional();
    if (!ok_ || pos_ != end_) return std::nullopt;
    return v;
  }
  // The last expression evaluated calls a built-in in GLSL before 1.20, where such a call
  // is not a constant expression (section 5.10 of 1.20 made it one).
  bool callBefore120() const { return callBefore120_; }

 private:
  const Tok& peek(size_t k = 0) const {
    static const Tok end{Tok::End, "", 0, 0};
    return pos_ + k < end_ ? t_[pos_ + k] : end;
  }
  bool is(const char* s, size_t k = 0) const { return peek(k).kind == Tok::Op && peek(k).text == s; }
  bool accept(const char* s) {
    if (!is(s)) return false;
    ++pos_;
    return true;
  }
  void expect(const char* s) {
    if (!accept(s)) fail();
  }
  Value fail() {
    ok_ = false;
    pos_ = end_;
    return floatScalar(0);
  }
  bool conversions() const { return version_ >= 120; }

  Value conditional() {
    Value c = logicalOr();
    if (!ok_ || !accept("?")) return c;
    Value a = conditional();
    expect(":");
    Value b = conditional();
    if (!ok_ || c.base != Base::Bool || !c.scalar()) return fail();
    if (conversions() && a.base != b.base) {
      a = toFloat(a);
      b = toFloat(b);
    }
    if (!sameType(a, b)) return fail();
    return c.n[0] ? a : b;
  }

  Value logical(Value (Evaluator::*next)(), const char* op) {
    Value a = (this->*next)();
    while (ok_ && accept(op)) {
      Value b = (this->*next)();
      if (!ok_ || a.base != Base::Bool || b.base != Base::Bool || !a.scalar() || !b.scalar()) return fail();
      bool x = a.n[0], y = b.n[0];
      a = boolScalar(op[0] == '&' ? x && y : op[0] == '|' ? x || y : x != y);
    }
    return a;
  }
  Value logicalOr() { return logical(&Evaluator::logicalXor, "||"); }
  Value logicalXor() { return logical(&Evaluator::logicalAnd, "^^"); }
  Value logicalAnd() { return logical(&Evaluator::equality, "&&"); }

  // Both operands of a binary operator brought to one base type (1.20 converts int to float).
  bool unify(Value* a, Value* b) {
    if (a->base == b->base) return true;
    if (!conversions()) return false;
    if (a->base == Base::Int && b->base == Base::Float) *a = toFloat(*a);
    else if (b->base == Base::Int && a->base == Base::Float) *b = toFloat(*b);
    return a->base == b->base;
  }

  Value equality() {
    Value a = relational();
    while (ok_ && (is("==") || is("!="))) {
      bool eq = peek().text == "==";
      ++pos_;
      Value b = relational();
      if (!ok_) return a;
      if (!unify(&a, &b) || !sameType(a, b)) return fail();
      a = boolScalar(equalValues(a, b) == eq);
    }
    return a;
  }

  Value relational() {
    Value a = additive();
    while (ok_ && (is("<") || is(">") || is("<=") || is(">="))) {
      std::string op = peek().text;
      ++pos_;
      Value b = additive();
      if (!ok_) return a;
      if (!unify(&a, &b) || !a.scalar() || !b.scalar() || a.base == Base::Bool) return fail();
      bool r;
      if (a.base == Base::Float) {
        float x = a.f[0], y = b.f[0];
        r = op == "<" ? x < y : op == ">" ? x > y : op == "<=" ? x <= y : x >= y;
      } else {
        int32_t x = a.n[0], y = b.n[0];
        r = op == "<" ? x < y : op == ">" ? x > y : op == "<=" ? x <= y : x >= y;
      }
      a = boolScalar(r);
    }
    return a;
  }

  // Component-wise arithmetic on same-shape operands, or a scalar with anything.
  Value arith(char op, Value a, Value b) {
    if (!unify(&a, &b) || !a.plain() || !b.plain() || a.base == Base::Bool) return fail();
    if (op == '*' && (a.matrix() || b.matrix()) && !a.scalar() && !b.scalar()) return linear(a, b);
    if (!a.scalar() && !b.scalar() && (a.cols != b.cols || a.rows != b.rows)) return fail();
    Value r = a.scalar() ? b : a;
    for (int i = 0; i < r.comps(); ++i) {
      int ia = a.scalar() ? 0 : i, ib = b.scalar() ? 0 : i;
      if (r.base == Base::Float) {
        float x = a.f[size_t(ia)], y = b.f[size_t(ib)];
        r.f[size_t(i)] = op == '+' ? x + y : op == '-' ? x - y : op == '*' ? x * y : x / y;
      } else {
        int64_t x = a.n[size_t(ia)], y = b.n[size_t(ib)];
        if (op == '/' && y == 0) return fail();  // left to glslang's division-by-zero error
        int64_t v = op == '+' ? x + y : op == '-' ? x - y : op == '*' ? x * y : x / y;
        r.n[size_t(i)] = int32_t(uint32_t(uint64_t(v)));
      }
    }
    return r;
  }

  // Matrix products: mat * mat, mat * vec, vec * mat (column-major storage).
  Value linear(const Value& a, const Value& b) {
    if (a.base != Base::Float) return fail();
    int ac = a.cols, ar = a.vector() ? 1 : a.rows;  // a vector on the left is a row
    int bc = b.vector() ? 1 : b.cols, br = b.rows;
    if (a.vector()) ac = a.rows;
    if (ac != br) return fail();
    Value r = a.vector() ? make(Base::Float, 1, bc) : b.vector() ? make(Base::Float, 1, ar) : make(Base::Float, bc, ar);
    for (int c = 0; c < bc; ++c)
      for (int row = 0; row < ar; ++row) {
        float sum = 0.0f;
        for (int k = 0; k < ac; ++k) sum += a.f[size_t(k * ar + row)] * b.f[size_t(c * br + k)];
        r.f[size_t(a.vector() ? c : c * ar + row)] = sum;
      }
    return r;
  }

  Value additive() {
    Value a = multiplicative();
    while (ok_ && (is("+") || is("-"))) {
      char op = peek().text[0];
      ++pos_;
      Value b = multiplicative();
      if (!ok_) return a;
      a = arith(op, a, b);
    }
    return a;
  }

  Value multiplicative() {
    Value a = unary();
    while (ok_ && (is("*") || is("/"))) {
      char op = peek().text[0];
      ++pos_;
      Value b = unary();
      if (!ok_) return a;
      a = arith(op, a, b);
    }
    return a;
  }

  Value unary() {
    if (accept("-")) {
      Value v = unary();
      if (!ok_ || !v.plain() || v.base == Base::Bool) return fail();
      for (float& x : v.f) x = -x;
      for (int32_t& x : v.n) x = int32_t(0u - uint32_t(x));
      return v;
    }
    if (accept("+")) {
      Value v = unary();
      if (!ok_ || !v.plain() || v.base == Base::Bool) return fail();
      return v;
    }
    if (accept("!")) {
      Value v = unary();
      if (!ok_ || v.base != Base::Bool || !v.scalar()) return fail();
      return boolScalar(!v.n[0]);
    }
    if (is("~") || is("++") || is("--")) return fail();
    return postfix(primary());
  }

  Value postfix(Value v) {
    while (ok_) {
      if (accept("[")) {
        Value i = conditional();
        expect("]");
        if (!ok_ || i.base != Base::Int || !i.scalar()) return fail();
        int k = i.n[0];
        if (v.array >= 0) {
          if (k < 0 || k >= v.array) return fail();
          Value e = v.elems[size_t(k)];
          v = e;
        } else if (v.matrix()) {
          if (k < 0 || k >= v.cols) return fail();
          Value col = make(Base::Float, 1, v.rows);
          for (int r = 0; r < v.rows; ++r) col.f[size_t(r)] = v.f[size_t(k * v.rows + r)];
          v = col;
        } else if (v.vector()) {
          if (k < 0 || k >= v.rows) return fail();
          Value s = make(v.base, 1, 1);
          if (v.base == Base::Float) s.f[0] = v.f[size_t(k)];
          else s.n[0] = v.n[size_t(k)];
          v = s;
        } else {
          return fail();
        }
      } else if (accept(".")) {
        if (peek().kind != Tok::Ident) return fail();
        std::string field = peek().text;
        ++pos_;
        if (field == "length" && v.array >= 0 && is("(") && is(")", 1)) {
          pos_ += 2;
          v = intScalar(v.array);
        } else if (v.base == Base::Struct && v.array < 0) {
          size_t m = 0;
          while (m < v.def->members.size() && v.def->members[m] != field) ++m;
          if (m == v.def->members.size()) return fail();
          Value e = v.elems[m];
          v = e;
        } else if (v.vector()) {
          v = swizzle(v, field);
        } else {
          return fail();
        }
      } else {
        return v;
      }
    }
    return v;
  }

  Value swizzle(const Value& v, const std::string& field) {
    static const char* sets[] = {"xyzw", "rgba", "stpq"};
    if (field.empty() || field.size() > 4) return fail();
    int set = -1;
    for (int s = 0; s < 3; ++s)
      if (std::strchr(sets[s], field[0])) set = s;
    if (set < 0) return fail();
    Value r = make(v.base, 1, int(field.size()));
    for (size_t i = 0; i < field.size(); ++i) {
      const char* p = std::strchr(sets[set], field[i]);
      if (!p || field[i] == 0) return fail();
      int k = int(p - sets[set]);
      if (k >= v.rows) return fail();
      if (v.base == Base::Float) r.f[i] = v.f[size_t(k)];
      else r.n[i] = v.n[size_t(k)];
    }
    return r;
  }

  std::vector<Value> arguments() {
    std::vector<Value> args;
    expect("(");
    if (accept(")")) return args;
    while (ok_) {
      args.push_back(conditional());
      if (accept(")")) break;
      expect(",");
    }
    return args;
  }

  Value primary() {
    const Tok& tok = peek();
    if (tok.kind == Tok::Int) {
      ++pos_;
      errno = 0;
      char* stop = nullptr;
      const char* s = tok.text.c_str();
      unsigned long long x = std::strtoull(s, &stop, tok.text.size() > 1 && s[0] == '0' &&
                                                           (s[1] == 'x' || s[1] == 'X') ? 16
                                                       : s[0] == '0' ? 8 : 10);
      if (errno || *stop || x > 0xffffffffull) return fail();
      return intScalar(int32_t(uint32_t(x)));
    }
    if (tok.kind == Tok::Float) {
      ++pos_;
      return floatScalar(std::strtof(tok.text.c_str(), nullptr));
    }
    if (accept("(")) {
      Value v = conditional();
      expect(")");
      return v;
    }
    if (tok.kind != Tok::Ident) return fail();
    const std::string name = tok.text;
    ++pos_;
    if (name == "true" || name == "false") return boolScalar(name == "true");
    if (std::optional<Value> type = builtinType(name)) {
      if (is("[")) return arrayConstructor(*type);
      return construct(*type, arguments());
    }
    if (const StructDef* def = scopes_.structDef(name)) {
      Value type;
      type.base = Base::Struct;
      type.def = def;
      type.elems = def->shapes;
      if (is("[")) return arrayConstructor(type);
      return constructStruct(def, arguments());
    }
    if (is("(")) {
      Value v = call(name, arguments());
      callBefore120_ = callBefore120_ || (ok_ && version_ < 120);
      return v;
    }
    if (const Value* c = scopes_.constant(name)) return *c;
    return fail();
  }

  Value arrayConstructor(const Value& element) {
    expect("[");
    int size = -1;
    if (!accept("]")) {
      Value n = conditional();
      expect("]");
      if (!ok_ || n.base != Base::Int || !n.scalar() || n.n[0] <= 0) return fail();
      size = n.n[0];
    }
    std::vector<Value> args = arguments();
    if (!ok_ || args.empty() || (size >= 0 && size_t(size) != args.size())) return fail();
    Value r;
    r.base = element.base;
    r.cols = element.cols;
    r.rows = element.rows;
    r.def = element.def;
    r.array = int(args.size());
    for (Value& a : args) {
      if (conversions() && element.base == Base::Float) a = toFloat(a);
      if (!sameType(a, element)) return fail();
      r.elems.push_back(a);
    }
    return r;
  }

  Value constructStruct(const StructDef* def, std::vector<Value> args) {
    if (!ok_ || args.size() != def->members.size()) return fail();
    Value r;
    r.base = Base::Struct;
    r.def = def;
    for (size_t i = 0; i < args.size(); ++i) {
      if (conversions() && def->shapes[i].base == Base::Float) args[i] = toFloat(args[i]);
      if (!sameType(args[i], def->shapes[i])) return fail();
      r.elems.push_back(args[i]);
    }
    return r;
  }

  // Scalar, vector and matrix constructors (section 5.4).
  Value construct(Value type, const std::vector<Value>& args) {
    if (!ok_ || args.empty()) return fail();
    for (const Value& a : args)
      if (!a.plain()) return fail();
    Value r = type;
    auto set = [&](int i, float fv, int32_t nv, bool isFloat) {
      if (r.base == Base::Float) r.f[size_t(i)] = isFloat ? fv : float(nv);
      else if (r.base == Base::Int) r.n[size_t(i)] = isFloat ? int32_t(fv) : nv;
      else r.n[size_t(i)] = isFloat ? fv != 0.0f : nv != 0;
    };
    auto setFrom = [&](int i, const Value& a, int k) {
      set(i, a.base == Base::Float ? a.f[size_t(k)] : 0.0f, a.base == Base::Float ? 0 : a.n[size_t(k)],
          a.base == Base::Float);
    };
    if (args.size() == 1 && args[0].scalar()) {
      if (r.cols > 1) {  // a diagonal matrix
        for (int c = 0; c < r.cols; ++c) setFrom(c * r.rows + c, args[0], 0);
      } else {
        for (int i = 0; i < r.comps(); ++i) setFrom(i, args[0], 0);
      }
      return r;
    }
    if (args.size() == 1 && args[0].matrix() && r.cols > 1) {  // a matrix from a matrix
      const Value& m = args[0];
      for (int c = 0; c < r.cols; ++c)
        for (int row = 0; row < r.rows; ++row)
          if (c < m.cols && row < m.rows) r.f[size_t(c * r.rows + row)] = m.f[size_t(c * m.rows + row)];
          else r.f[size_t(c * r.rows + row)] = c == row ? 1.0f : 0.0f;
      return r;
    }
    if (r.cols > 1)
      for (const Value& a : args)
        if (a.matrix()) return fail();  // a matrix among several arguments is an error
    int i = 0;
    for (size_t k = 0; k < args.size(); ++k) {
      if (i >= r.comps()) return fail();  // an argument left unused
      for (int c = 0; c < args[k].comps() && i < r.comps(); ++c) setFrom(i++, args[k], c);
    }
    if (i < r.comps() && !(r.comps() == 1)) return fail();
    return r;
  }

  // ---- built-in functions --------------------------------------------------------------

  // Applies f to each component of float-typed args (scalar args broadcast).
  template <typename F>
  Value map(std::vector<Value> args, F f, size_t scalarFrom = 99) {
    for (Value& a : args) {
      a = toFloat(a);
      if (a.base != Base::Float || !a.plain() || a.matrix()) return fail();
    }
    int n = args[0].comps();
    for (size_t k = 0; k < args.size(); ++k)
      if (args[k].comps() != n && !(k >= scalarFrom && args[k].scalar())) return fail();
    Value r = args[0];
    for (int i = 0; i < n; ++i) {
      float in[3];
      for (size_t k = 0; k < args.size(); ++k) in[k] = args[k].f[args[k].scalar() ? 0 : size_t(i)];
      r.f[size_t(i)] = f(in);
    }
    return r;
  }

  static float dot(const Value& a, const Value& b) {
    float s = 0.0f;
    for (int i = 0; i < a.comps(); ++i) s += a.f[size_t(i)] * b.f[size_t(i)];
    return s;
  }

  bool floatVectors(std::vector<Value>* args, size_t count) {
    if (args->size() != count) return false;
    for (Value& a : *args) {
      a = toFloat(a);
      if (a.base != Base::Float || !a.plain() || a.matrix()) return false;
    }
    return true;
  }

  Value call(const std::string& name, std::vector<Value> args) {
    if (!ok_) return fail();
    size_t argc = args.size();
    bool allInt = !args.empty();
    for (const Value& a : args) allInt = allInt && a.base == Base::Int && a.plain();
    // The integer abs/sign/min/max/clamp Mesa offers before 1.30.
    if (allInt && (name == "abs" || name == "sign" || name == "min" || name == "max" || name == "clamp")) {
      Value r = args[0];
      for (size_t k = 1; k < argc; ++k)
        if (args[k].comps() != r.comps() && !args[k].scalar()) return fail();
      if ((name == "abs" || name == "sign") != (argc == 1) || (name == "clamp") != (argc == 3)) return fail();
      for (int i = 0; i < r.comps(); ++i) {
        auto at = [&](size_t k) { return args[k].n[args[k].scalar() ? 0 : size_t(i)]; };
        int32_t x = at(0), out;
        if (name == "abs") out = x < 0 ? int32_t(0u - uint32_t(x)) : x;
        else if (name == "sign") out = x > 0 ? 1 : x < 0 ? -1 : 0;
        else if (name == "min") out = at(1) < x ? at(1) : x;
        else if (name == "max") out = x < at(1) ? at(1) : x;
        else out = std::min(std::max(x, at(1)), at(2));
        r.n[size_t(i)] = out;
      }
      return r;
    }
    auto unaryF = [&](float (*f)(float)) {
      if (argc != 1) return fail();
      return map(args, [f](const float* x) { return f(x[0]); });
    };
    if (name == "radians") return unaryF([](float x) { return x * 0.017453292f; });
    if (name == "degrees") return unaryF([](float x) { return x * 57.29578f; });
    if (name == "sin") return unaryF([](float x) { return std::sin(x); });
    if (name == "cos") return unaryF([](float x) { return std::cos(x); });
    if (name == "tan") return unaryF([](float x) { return std::sin(x) / std::cos(x); });
    if (name == "asin") return unaryF([](float x) { return std::asin(x); });
    if (name == "acos") return unaryF([](float x) { return std::acos(x); });
    if (name == "atan" && argc == 1) return unaryF([](float x) { return std::atan(x); });
    if (name == "atan" && argc == 2) return map(args, [](const float* x) { return std::atan2(x[0], x[1]); });
    if (name == "pow" && argc == 2) return map(args, [](const float* x) { return std::pow(x[0], x[1]); });
    if (name == "exp") return unaryF([](float x) { return std::exp(x); });
    if (name == "log") return unaryF([](float x) { return std::log(x); });
    if (name == "exp2") return unaryF([](float x) { return std::exp2(x); });
    if (name == "log2") return unaryF([](float x) { return std::log2(x); });
    if (name == "sqrt") return unaryF([](float x) { return std::sqrt(x); });
    if (name == "inversesqrt") return unaryF([](float x) { return 1.0f / std::sqrt(x); });
    if (name == "abs") return unaryF([](float x) { return std::fabs(x); });
    if (name == "sign") return unaryF([](float x) { return x > 0.0f ? 1.0f : x < 0.0f ? -1.0f : 0.0f; });
    if (name == "floor") return unaryF([](float x) { return std::floor(x); });
    if (name == "ceil") return unaryF([](float x) { return std::ceil(x); });
    if (name == "fract") return unaryF([](float x) { return x - std::floor(x); });
    if (name == "mod" && argc == 2)
      return map(args, [](const float* x) { return x[0] - x[1] * std::floor(x[0] / x[1]); }, 1);
    if (name == "min" && argc == 2) return map(args, [](const float* x) { return x[1] < x[0] ? x[1] : x[0]; }, 1);
    if (name == "max" && argc == 2) return map(args, [](const float* x) { return x[0] < x[1] ? x[1] : x[0]; }, 1);
    if (name == "clamp" && argc == 3)
      return map(args, [](const float* x) {
        float m = x[0] < x[1] ? x[1] : x[0];
        return x[2] < m ? x[2] : m;
      }, 1);
    if (name == "mix" && argc == 3)
      return map(args, [](const float* x) { return x[0] * (1.0f - x[2]) + x[1] * x[2]; }, 2);
    if (name == "step" && argc == 2) {
      std::swap(args[0], args[1]);  // the edge may be a scalar: broadcast from argument 1
      return map(args, [](const float* x) { return x[0] < x[1] ? 0.0f : 1.0f; }, 1);
    }
    if (name == "smoothstep" && argc == 3) {
      std::rotate(args.begin(), args.begin() + 2, args.end());  // x first; the edges may be scalars
      return map(args, [](const float* x) {
        float t = (x[0] - x[1]) / (x[2] - x[1]);
        t = t < 0.0f ? 0.0f : t > 1.0f ? 1.0f : t;
        return t * t * (3.0f - 2.0f * t);
      }, 1);
    }
    if (name == "length" && floatVectors(&args, 1)) return floatScalar(std::sqrt(dot(args[0], args[0])));
    if (name == "distance" && floatVectors(&args, 2)) {
      Value d = arith('-', args[0], args[1]);
      if (!ok_ || args[0].comps() != args[1].comps()) return fail();
      return floatScalar(std::sqrt(dot(d, d)));
    }
    if (name == "dot" && floatVectors(&args, 2)) {
      if (args[0].comps() != args[1].comps()) return fail();
      return floatScalar(dot(args[0], args[1]));
    }
    if (name == "cross" && floatVectors(&args, 2)) {
      const Value &a = args[0], &b = args[1];
      if (a.comps() != 3 || b.comps() != 3) return fail();
      Value r = a;
      r.f = {a.f[1] * b.f[2] - b.f[1] * a.f[2], a.f[2] * b.f[0] - b.f[2] * a.f[0], a.f[0] * b.f[1] - b.f[0] * a.f[1]};
      return r;
    }
    if (name == "normalize" && floatVectors(&args, 1)) {
      float s = 1.0f / std::sqrt(dot(args[0], args[0]));
      Value r = args[0];
      for (float& x : r.f) x *= s;
      return r;
    }
    if (name == "faceforward" && floatVectors(&args, 3)) {
      if (args[1].comps() != args[0].comps() || args[2].comps() != args[0].comps()) return fail();
      Value r = args[0];
      if (!(dot(args[2], args[1]) < 0.0f))
        for (float& x : r.f) x = -x;
      return r;
    }
    if (name == "reflect" && floatVectors(&args, 2)) {
      const Value &i = args[0], &n = args[1];
      if (i.comps() != n.comps()) return fail();
      float d = dot(n, i);
      Value r = i;
      for (int k = 0; k < r.comps(); ++k) r.f[size_t(k)] = i.f[size_t(k)] - 2.0f * d * n.f[size_t(k)];
      return r;
    }
    if (name == "refract" && floatVectors(&args, 3)) {
      const Value &i = args[0], &n = args[1];
      if (i.comps() != n.comps() || !args[2].scalar()) return fail();
      float eta = args[2].f[0], d = dot(n, i);
      float k = 1.0f - eta * eta * (1.0f - d * d);
      Value r = i;
      for (int c = 0; c < r.comps(); ++c)
        r.f[size_t(c)] = k < 0.0f ? 0.0f : eta * i.f[size_t(c)] - (eta * d + std::sqrt(k)) * n.f[size_t(c)];
      return r;
    }
    if (name == "matrixCompMult" && argc == 2) {
      if (!args[0].matrix() || !sameType(args[0], args[1])) return fail();
      Value r = args[0];
      for (int k = 0; k < r.comps(); ++k) r.f[size_t(k)] *= args[1].f[size_t(k)];
      return r;
    }
    if (name == "outerProduct" && floatVectors(&args, 2)) {
      const Value &c = args[0], &rr = args[1];
      if (!c.vector() || !rr.vector()) return fail();
      Value r = make(Base::Float, rr.rows, c.rows);
      for (int col = 0; col < rr.rows; ++col)
        for (int row = 0; row < c.rows; ++row) r.f[size_t(col * c.rows + row)] = c.f[size_t(row)] * rr.f[size_t(col)];
      return r;
    }
    if (name == "transpose" && argc == 1) {
      const Value& m = args[0];
      if (!m.matrix()) return fail();
      Value r = make(Base::Float, m.rows, m.cols);
      for (int c = 0; c < m.cols; ++c)
        for (int row = 0; row < m.rows; ++row) r.f[size_t(row * m.cols + c)] = m.f[size_t(c * m.rows + row)];
      return r;
    }
    static const char* compares[] = {"lessThan", "lessThanEqual", "greaterThan", "greaterThanEqual", "equal",
                                     "notEqual"};
    for (int op = 0; op < 6; ++op) {
      if (name != compares[op] || argc != 2) continue;
      Value a = args[0], b = args[1];
      if (!unify(&a, &b) || !a.vector() || !sameType(a, b) || (a.base == Base::Bool && op < 4)) return fail();
      Value r = make(Base::Bool, 1, a.rows);
      for (int k = 0; k < a.rows; ++k) {
        float x = a.fl(k), y = b.fl(k);
        bool v = op == 0 ? x < y : op == 1 ? x <= y : op == 2 ? x > y : op == 3 ? x >= y : op == 4 ? x == y : x != y;
        if (a.base != Base::Float) {
          int32_t p = a.n[size_t(k)], q = b.n[size_t(k)];
          v = op == 0 ? p < q : op == 1 ? p <= q : op == 2 ? p > q : op == 3 ? p >= q : op == 4 ? p == q : p != q;
        }
        r.n[size_t(k)] = v;
      }
      return r;
    }
    if ((name == "any" || name == "all" || name == "not") && argc == 1) {
      const Value& v = args[0];
      if (v.base != Base::Bool || !v.vector()) return fail();
      if (name == "not") {
        Value r = v;
        for (int32_t& x : r.n) x = !x;
        return r;
      }
      bool any = false, all = true;
      for (int32_t x : v.n) {
        any = any || x;
        all = all && x;
      }
      return boolScalar(name == "any" ? any : all);
    }
    return fail();  // a user function, a non-constant built-in, or no matching overload
  }

  const std::vector<Tok>& t_;
  const Scopes& scopes_;
  int version_;
  size_t pos_ = 0, end_ = 0;
  bool ok_ = true;
  bool callBefore120_ = false;
};

// ---- writing values back as GLSL ------------------------------------------------------

bool floatText(float x, std::string* out) {
  if (!std::isfinite(x)) return false;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", double(x));
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  if (s.find('e') != std::string::npos && s.find('.') == std::string::npos) s.insert(s.find('e'), ".0");
  *out = s;
  return true;
}

std::string typeName(const Value& v) {
  if (v.base == Base::Struct) return v.def->name;
  if (v.cols > 1) return v.cols == v.rows ? "mat" + std::to_string(v.cols)
                                          : "mat" + std::to_string(v.cols) + "x" + std::to_string(v.rows);
  const char* scalar = v.base == Base::Float ? "float" : v.base == Base::Int ? "int" : "bool";
  const char* prefix = v.base == Base::Float ? "vec" : v.base == Base::Int ? "ivec" : "bvec";
  return v.rows == 1 ? scalar : prefix + std::to_string(v.rows);
}

bool valueText(const Value& v, std::string* out) {
  std::string s;
  if (v.array >= 0 || v.base == Base::Struct) {
    if (v.array >= 0) {
      if (v.elems.empty()) return false;
      Value element = v.elems[0];
      s = typeName(element) + "[" + std::to_string(v.array) + "](";
    } else {
      s = v.def->name + "(";
    }
    for (size_t i = 0; i < v.elems.size(); ++i) {
      std::string e;
      if (!valueText(v.elems[i], &e)) return false;
      s += (i ? ", " : "") + e;
    }
    *out = s + ")";
    return true;
  }
  auto comp = [&](int i, std::string* c) {
    if (v.base == Base::Float) return floatText(v.f[size_t(i)], c);
    *c = v.base == Base::Bool ? (v.n[size_t(i)] ? "true" : "false")
         : v.n[size_t(i)] == INT32_MIN ? "(-2147483647 - 1)"
                                       : std::to_string(v.n[size_t(i)]);
    return true;
  };
  if (v.scalar()) {
    if (!comp(0, &s)) return false;
    *out = s[0] == '-' || s[0] == '(' ? "(" + s + ")" : s;
    return true;
  }
  s = typeName(v) + "(";
  for (int i = 0; i < v.comps(); ++i) {
    std::string c;
    if (!comp(i, &c)) return false;
    s += (i ? ", " : "") + c;
  }
  *out = s + ")";
  return true;
}

// ---- the declaration scan -------------------------------------------------------------

class Folder {
 public:
  Folder(const std::string& text, int version, const std::string& file, std::vector<Diagnostic>* diagnostics,
         std::set<int>* unaryPlusLines)
      : text_(text),
        t_(tokenize(text)),
        version_(version),
        file_(file),
        diagnostics_(diagnostics),
        unaryPlusLines_(unaryPlusLines) {}

  std::string run() {
    const Limits& l = limits();
    const std::pair<const char*, int> builtins[] = {
        {"gl_MaxLights", l.maxLights}, {"gl_MaxClipPlanes", l.maxClipPlanes},
        {"gl_MaxTextureUnits", l.maxTextureUnits}, {"gl_MaxTextureCoords", l.maxTextureCoords},
        {"gl_MaxVertexAttribs", l.maxVertexAttribs}, {"gl_MaxVertexUniformComponents", l.maxVertexUniformComponents},
        {"gl_MaxVaryingFloats", l.maxVaryingFloats}, {"gl_MaxVertexTextureImageUnits", l.maxVertexTextureImageUnits},
        {"gl_MaxCombinedTextureImageUnits", l.maxCombinedTextureImageUnits},
        {"gl_MaxTextureImageUnits", l.maxTextureImageUnits},
        {"gl_MaxFragmentUniformComponents", l.maxFragmentUniformComponents}, {"gl_MaxDrawBuffers", l.maxDrawBuffers}};
    for (const auto& [name, value] : builtins) scopes_.declare(name, intScalar(value));
    scopes_.push();  // the shader's globals may shadow nothing built in, but keep them apart
    checkDirectives();
    rewriteUnaryPlus();
    checkBuiltinWrites();
    size_t i = 0;
    while (i < t_.size() && t_[i].kind != Tok::End) i = statement(i);  // a statement may run past the end
    return apply();
  }

  void error(size_t pos, const std::string& message) {
    diagnostics_->push_back({Diagnostic::Kind::Error, file_, line(pos), message});
  }

  // GLSL's preprocessor has no `#` (stringification) operator in macro bodies. Only
  // #defines in groups known to be included are checked: #ifdef/#ifndef of names this
  // text #defines (or not), #if 0/1, #else; any other #if leaves its group unknown.
  void checkDirectives() {
    std::vector<SourceToken> src = lexSource(text_);
    std::set<std::string> defined;
    std::vector<std::pair<bool, bool>> groups;  // (included, known) of each open #if
    auto word = [&](size_t j) { return text_.substr(src[j].begin, src[j].end - src[j].begin); };
    auto nextWord = [&](size_t j) {
      while (j < src.size() && src[j].directive && src[j].kind == SourceToken::Blank && text_[src[j].begin] != '\n')
        ++j;
      return j;
    };
    for (size_t k = 0; k < src.size(); ++k) {
      if (!src[k].directive || text_[src[k].begin] != '#') continue;
      size_t j = nextWord(k + 1);
      const std::string directive = j < src.size() && src[j].directive ? word(j) : "";
      size_t argument = nextWord(j + 1);
      const std::string arg = argument < src.size() && src[argument].directive ? word(argument) : "";
      bool active = true;
      for (const auto& g : groups) active = active && g.first && g.second;
      if (directive == "ifdef" || directive == "ifndef") {
        groups.push_back({defined.count(arg) == (directive == "ifdef"), true});
      } else if (directive == "if") {
        groups.push_back({arg == "1", arg == "0" || arg == "1"});
      } else if (directive == "elif" && !groups.empty()) {
        groups.back().second = false;
      } else if (directive == "else" && !groups.empty()) {
        groups.back().first = !groups.back().first;
      } else if (directive == "endif" && !groups.empty()) {
        groups.pop_back();
      } else if (directive == "undef" && active) {
        defined.erase(arg);
      }
      if (directive != "define" || !active) {
        while (k + 1 < src.size() && src[k + 1].directive) ++k;
        continue;
      }
      defined.insert(arg);
      for (++j; j < src.size() && src[j].directive; ++j) {
        if (src[j].kind != SourceToken::Punct || text_[src[j].begin] != '#') continue;
        bool paste = (j + 1 < src.size() && src[j + 1].directive && src[j + 1].kind == SourceToken::Punct &&
                      text_[src[j + 1].begin] == '#');
        if (paste) {
          ++j;
          continue;
        }
        error(src[j].begin, "'#': the stringification operator is not part of GLSL's preprocessor");
        break;
      }
      k = j - 1;
    }
  }

  // Unary `+` must check its operand like unary `-` (not void, bool, an array or a
  // struct); glslang drops it unchecked, so it becomes a double negation, the same value.
  void rewriteUnaryPlus() {
    for (size_t k = 0; t_[k].kind != Tok::End; ++k) {
      if (!op(k, "+")) continue;
      bool unaryPosition = k == 0 || (t_[k - 1].kind == Tok::Op && !op(k - 1, ")") && !op(k - 1, "]") &&
                                      !op(k - 1, "++") && !op(k - 1, "--")) ||
                           (t_[k - 1].kind == Tok::Ident && t_[k - 1].text == "return");
      if (!unaryPosition) continue;
      edits_[t_[k].begin] = {t_[k].end, "- -"};
      if (unaryPlusLines_) unaryPlusLines_->insert(line(t_[k].begin));
    }
  }

  // gl_TexCoord indexed past gl_MaxTextureCoords, and a fragment shader writing both
  // gl_FragColor and gl_FragData (GLSL 1.10 section 7.2: static assignments count).
  void checkBuiltinWrites() {
    size_t colorAt = 0, dataAt = 0;
    bool color = false, data = false;
    for (size_t k = 0; t_[k].kind != Tok::End; ++k) {
      if (t_[k].kind != Tok::Ident || (k > 0 && op(k - 1, "."))) continue;
      const std::string& name = t_[k].text;
      if (name != "gl_FragColor" && name != "gl_FragData" && name != "gl_TexCoord") continue;
      if (k > 0 && t_[k - 1].kind == Tok::Ident && isTypeKeyword(t_[k - 1].text)) continue;  // a redeclaration
      size_t j = k + 1;
      while (op(j, "[") || op(j, ".")) {
        if (op(j, "[")) {
          size_t close = skipGroup(j) - 1;
          if (name == "gl_TexCoord") {
            Evaluator ev(t_, scopes_, version_);
            std::optional<Value> v = ev.evaluate(j + 1, close);
            if (v && v->base == Base::Int && v->scalar() && v->n[0] >= limits().maxTextureCoords)
              error(t_[k].begin, "gl_TexCoord[" + std::to_string(v->n[0]) + "] is past gl_MaxTextureCoords (" +
                                     std::to_string(limits().maxTextureCoords) + ")");
          }
          j = close + 1;
        } else {
          j += 2;
        }
      }
      bool assigned = op(j, "=") || op(j, "+=") || op(j, "-=") || op(j, "*=") || op(j, "/=");
      if (!assigned) continue;
      if (name == "gl_FragColor" && !color) color = true, colorAt = t_[k].begin;
      if (name == "gl_FragData" && !data) data = true, dataAt = t_[k].begin;
    }
    if (color && data)
      error(std::max(colorAt, dataAt), "a fragment shader may write gl_FragColor or gl_FragData, not both");
  }

 private:
  bool op(size_t i, const char* s) const { return t_[i].kind == Tok::Op && t_[i].text == s; }

  // The token after the bracketed group starting at i (which is `(`, `[` or `{`).
  size_t skipGroup(size_t i) const {
    int depth = 0;
    for (; t_[i].kind != Tok::End; ++i) {
      if (op(i, "(") || op(i, "[") || op(i, "{")) ++depth;
      if (op(i, ")") || op(i, "]") || op(i, "}")) {
        if (--depth == 0) return i + 1;
      }
    }
    return i;
  }

  // End of an expression starting at i: a top-level `,`, `;` or closing bracket.
  size_t expressionEnd(size_t i) const {
    int depth = 0;
    for (; t_[i].kind != Tok::End; ++i) {
      if (op(i, "(") || op(i, "[") || op(i, "{")) ++depth;
      else if (op(i, ")") || op(i, "]") || op(i, "}")) {
        if (depth-- == 0) return i;
      } else if (depth == 0 && (op(i, ",") || op(i, ";"))) {
        return i;
      }
    }
    return i;
  }

  int line(size_t pos) const {
    int l = 1;
    for (size_t k = 0; k < pos && k < text_.size(); ++k) l += text_[k] == '\n';
    return l;
  }

  void replace(size_t first, size_t last, const std::string& with) {
    size_t b = t_[first].begin, e = t_[last - 1].end;
    std::string r = with;
    for (size_t k = b; k < e; ++k)
      if (text_[k] == '\n') r += '\n';  // keep every later token on its line
    edits_[b] = {e, r};
  }

  // An array size [i+1, close): folded to an int literal, or an error when it is a constant
  // of another type. Returns the token after `]`.
  size_t arraySize(size_t open) {
    size_t close = skipGroup(open) - 1;
    if (!op(close, "]") || close == open + 1) return close + 1;
    Evaluator ev(t_, scopes_, version_);
    if (std::optional<Value> v = ev.evaluate(open + 1, close)) {
      if (ev.callBefore120()) {
        diagnostics_->push_back({Diagnostic::Kind::Error, file_, line(t_[open].begin),
                                 "array size must be a constant integer expression (a built-in function call "
                                 "is one from GLSL 1.20 on)"});
      } else if (v->base == Base::Int && v->scalar()) {
        replace(open + 1, close, std::to_string(v->n[0]));
      } else {
        diagnostics_->push_back({Diagnostic::Kind::Error, file_, line(t_[open].begin),
                                 "array size must be a constant integer expression, not " + typeName(*v)});
      }
    }
    return close + 1;
  }

  // Array sizes after a type in an expression (array constructors `float[N](...)`).
  void arraySizesIn(size_t b, size_t e) {
    for (size_t k = b; k < e; ++k)
      if (t_[k].kind == Tok::Ident && scopes_.isType(t_[k].text) && op(k + 1, "[")) k = arraySize(k + 1) - 1;
  }

  size_t structDecl(size_t i, size_t* typeEnd) {
    // struct NAME { members } ...
    std::string name = t_[i + 1].kind == Tok::Ident ? t_[i + 1].text : "";
    size_t open = name.empty() ? i + 1 : i + 2;
    if (!op(open, "{")) {
      *typeEnd = open;
      return open;
    }
    size_t close = skipGroup(open) - 1;
    auto def = std::make_unique<StructDef>();
    def->name = name;
    if (name.rfind("gl_", 0) == 0) error(t_[i + 1].begin, "'" + name + "': names starting with gl_ are reserved");
    bool known = true;
    size_t k = open + 1;
    while (k < close) {
      // TYPE NAME[, NAME]... ;
      size_t s = k;
      while (k < close && t_[k].kind == Tok::Ident && isQualifier(t_[k].text)) ++k;
      std::optional<Value> type;
      if (t_[k].kind == Tok::Ident) {
        type = builtinType(t_[k].text);
        if (const StructDef* inner = scopes_.structDef(t_[k].text)) {
          type = Value();
          type->base = Base::Struct;
          type->def = inner;
          type->elems = inner->shapes;
        }
      }
      if (!type) known = false;
      if (t_[k].kind == Tok::Ident && (t_[k].text.rfind("sampler", 0) == 0 || samplerStructs_.count(t_[k].text)) &&
          !name.empty())
        samplerStructs_.insert(name);
      ++k;
      if (op(k, "[")) {
        known = false;
        k = arraySize(k);
      }
      while (k < close && !op(k, ";")) {
        if (t_[k].kind == Tok::Ident) {
          def->members.push_back(t_[k].text);
          if (type) def->shapes.push_back(*type);
        } else if (op(k, "[")) {
          known = false;  // arrays as members: their constructors are left to glslang
          k = arraySize(k) - 1;
        }
        ++k;
      }
      if (k == s) ++k;
      ++k;
    }
    if (!name.empty() && known) {
      scopes_.structs.back()[name] = def.get();
      scopes_.defs.push_back(std::move(def));
    } else if (!name.empty()) {
      unknownTypes_.insert(name);  // declarations of it are still declarations
    }
    *typeEnd = close + 1;
    return close + 1;
  }

  // One statement or declaration starting at i; returns the index after it.
  size_t statement(size_t i) {
    if (op(i, "{")) {
      scopes_.push();
      for (auto& p : pendingParams_) scopes_.declare(p, std::nullopt);
      pendingParams_.clear();
      return i + 1;
    }
    if (op(i, "}")) {
      scopes_.pop();
      return i + 1;
    }
    if (op(i, ";")) return i + 1;
    size_t s = i;
    bool isConst = false, isUniform = false;
    while (t_[i].kind == Tok::Ident && isQualifier(t_[i].text)) {
      isConst = isConst || t_[i].text == "const";
      isUniform = isUniform || t_[i].text == "uniform";
      ++i;
    }
    if (t_[i].kind == Tok::Ident && t_[i].text == "precision") return expressionEnd(i) + 1;
    size_t typeEnd = i + 1;
    std::optional<Value> type;
    bool isType = false;
    if (t_[i].kind == Tok::Ident && t_[i].text == "struct") {
      structDecl(i, &typeEnd);
      isType = true;
    } else if (t_[i].kind == Tok::Ident && (scopes_.isType(t_[i].text) || unknownTypes_.count(t_[i].text)) &&
               !op(i + 1, "(") && !op(i + 1, ".")) {
      isType = true;
      type = builtinType(t_[i].text);
      if (const StructDef* def = scopes_.structDef(t_[i].text)) {
        type = Value();
        type->base = Base::Struct;
        type->def = def;
        type->elems = def->shapes;
      }
    }
    if (!isType) {
      // An expression statement or control flow: array constructors inside it, and the
      // declarations in `for (` and conditions.
      size_t e = i;
      while (t_[e].kind != Tok::End && !op(e, ";") && !op(e, "{") && !op(e, "}")) {
        if (op(e, "(") && e > 0 && t_[e - 1].kind == Tok::Ident && t_[e - 1].text == "for") {
          arraySizesIn(s, e);
          return e + 1;  // the init statement follows
        }
        ++e;
      }
      arraySizesIn(s, e);
      recordIndexes(s, e);
      return op(e, ";") ? e + 1 : e;
    }
    // TYPE [size] declarator (, declarator)* ;   or a function.
    size_t k = typeEnd;
    int typeArray = -2;  // -2: not an array type; -1: unsized
    if (op(k, "[")) {
      size_t close = skipGroup(k) - 1;
      k = arraySize(k);
      typeArray = sizeOf(close);
    }
    while (t_[k].kind == Tok::Ident) {
      const std::string name = t_[k].text;
      ++k;
      if (op(k, "(")) {  // a function: its parameters are declared in its body's scope
        size_t close = skipGroup(k) - 1;
        checkParameters(i, name, k, close);
        for (size_t p = k + 1; p < close; ++p) {
          if (op(p, "[")) p = arraySize(p) - 1;
          else if (t_[p].kind == Tok::Ident && (op(p + 1, ",") || op(p + 1, ")") || op(p + 1, "[")) &&
                   !scopes_.isType(t_[p].text))
            pendingParams_.push_back(t_[p].text);
        }
        scopes_.declare(name, std::nullopt);
        if (op(close + 1, ";")) pendingParams_.clear();
        return close + 1;
      }
      int array = typeArray;
      if (op(k, "[")) {
        size_t close = skipGroup(k) - 1;
        k = arraySize(k);
        array = sizeOf(close);
      }
      std::optional<Value> value;
      int initializerSize = -1;
      if (op(k, "=")) {
        size_t b = k + 1, e = expressionEnd(b);
        if (unsized_.count(name)) {
          Evaluator ev(t_, scopes_, version_);
          std::optional<Value> v = ev.evaluate(b, e);
          if (v && v->array >= 0) initializerSize = v->array;
        }
        if ((isConst || (isUniform && version_ >= 120)) && type) {
          Evaluator ev(t_, scopes_, version_);
          std::optional<Value> v = ev.evaluate(b, e);
          if (v && ev.callBefore120() && isConst) {
            diagnostics_->push_back({Diagnostic::Kind::Error, file_, line(t_[b].begin),
                                     "'" + name + "': the initializer of a const variable must be a constant "
                                     "expression (a built-in function call is one from GLSL 1.20 on)"});
          } else if (v && !ev.callBefore120() && conforms(&*v, *type, array)) {
            std::string text;
            if (valueText(*v, &text)) replace(b, e, text);
            if (isConst) value = v;
          } else {
            arraySizesIn(b, e);
          }
        } else {
          arraySizesIn(b, e);
        }
        k = e;
      }
      scopes_.declare(name, value);
      const int size = array >= 0 ? array : initializerSize;
      auto used = unsized_.find(name);
      if (used != unsized_.end() && size >= 0 && used->second >= size) {
        error(t_[k - 1].begin, "'" + name + "': array sized " + std::to_string(size) + ", but element " +
                                   std::to_string(used->second) + " was used before");
      } else if (array == -1 && !op(k, "=") && used == unsized_.end()) {
        unsized_[name] = -1;
      }
      if (!op(k, ",")) break;
      ++k;
    }
    size_t e = k;
    while (t_[e].kind != Tok::End && !op(e, ";") && !op(e, "{") && !op(e, "}")) ++e;
    return op(e, ";") ? e + 1 : e;
  }

  // The largest constant index used with each array declared without a size.
  void recordIndexes(size_t b, size_t e) {
    for (size_t k = b; k + 1 < e; ++k) {
      if (t_[k].kind != Tok::Ident || !op(k + 1, "[") || (k > 0 && op(k - 1, "."))) continue;
      auto it = unsized_.find(t_[k].text);
      if (it == unsized_.end()) continue;
      size_t close = skipGroup(k + 1) - 1;
      Evaluator ev(t_, scopes_, version_);
      std::optional<Value> v = ev.evaluate(k + 2, close);
      if (v && v->base == Base::Int && v->scalar()) it->second = std::max(it->second, v->n[0]);
    }
  }

  // Samplers are only `in` parameters (GLSL 1.10 section 4.1.7), also inside structs, and
  // are not returned; before 1.20 an array cannot be an out or inout parameter.
  void checkParameters(size_t returnType, const std::string& function, size_t open, size_t close) {
    if (samplerStructs_.count(t_[returnType].text))
      error(t_[returnType].begin, "'" + function + "': a function cannot return a structure containing a sampler");
    size_t p = open + 1;
    while (p < close) {
      size_t end = p;
      int depth = 0;
      while (end < close && !(depth == 0 && op(end, ","))) {
        if (op(end, "[") || op(end, "(")) ++depth;
        if (op(end, "]") || op(end, ")")) --depth;
        ++end;
      }
      bool out = false, array = false, sampler = false;
      for (size_t q = p; q < end; ++q) {
        if (t_[q].kind == Tok::Ident && (t_[q].text == "out" || t_[q].text == "inout")) out = true;
        if (op(q, "[")) array = true;
        if (t_[q].kind == Tok::Ident && samplerStructs_.count(t_[q].text)) sampler = true;
      }
      if (out && sampler)
        error(t_[p].begin, "'" + function + "': a structure containing a sampler can only be an in parameter");
      if (out && array && version_ < 120)
        error(t_[p].begin, "'" + function + "': an array cannot be an out or inout parameter before GLSL 1.20");
      p = end + 1;
    }
  }

  // The folded size of the array whose `]` is at close (-1 when unsized or unknown).
  int sizeOf(size_t close) {
    size_t open = close;
    int depth = 0;
    for (; open > 0; --open) {
      if (op(open, "]")) ++depth;
      if (op(open, "[") && --depth == 0) break;
    }
    if (close == open + 1) return -1;
    Evaluator ev(t_, scopes_, version_);
    std::optional<Value> v = ev.evaluate(open + 1, close);
    return v && v->base == Base::Int && v->scalar() ? v->n[0] : -3;
  }

  // Whether an initializer's value has the declared type (1.20 converts int to float).
  bool conforms(Value* v, const Value& type, int array) const {
    if (array == -3) return false;
    if (array != -2) {
      if (v->array < 0 || (array >= 0 && v->array != array)) return false;
      for (Value& e : v->elems) {  // no implicit conversion of arrays (section 4.1.10)
        Value element = e;
        element.array = -1;
        if (!sameType(element, type)) return false;
      }
      return true;
    }
    if (version_ >= 120 && type.base == Base::Float) *v = toFloat(*v);
    return sameType(*v, type);
  }

  std::string apply() const {
    std::string out;
    size_t at = 0;
    for (const auto& [begin, edit] : edits_) {
      if (begin < at) continue;
      out.append(text_, at, begin - at);
      out += edit.second;
      at = edit.first;
    }
    out.append(text_, at, std::string::npos);
    return out;
  }

  const std::string& text_;
  std::vector<Tok> t_;
  int version_;
  std::string file_;
  std::vector<Diagnostic>* diagnostics_;
  std::set<int>* unaryPlusLines_;
  Scopes scopes_;
  std::vector<std::string> pendingParams_;
  std::set<std::string> unknownTypes_;
  std::set<std::string> samplerStructs_;                    // structs with a sampler member, at any depth
  std::map<std::string, int> unsized_;                       // arrays declared without a size: largest index used
  std::map<size_t, std::pair<size_t, std::string>> edits_;  // begin -> (end, replacement)
};

}  // namespace

std::string foldConstantExpressions(const std::string& text, int version, const std::string& file,
                                    std::vector<Diagnostic>* diagnostics, std::set<int>* unaryPlusLines) {
  return Folder(text, version, file, diagnostics, unaryPlusLines).run();
}

}  // namespace vgpu::frontend
