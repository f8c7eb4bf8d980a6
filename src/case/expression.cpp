#include "case/expression.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "util/error.hpp"

namespace geosph {
namespace {

class Parser {
 public:
  Parser(const std::string& s, const std::map<std::string, double>& v) : s_(s), vars_(v) {}

  double parse() {
    const double v = sum();
    skip();
    if (pos_ != s_.size()) fail("unexpected '" + s_.substr(pos_, 1) + "'");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError("in expression \"" + s_ + "\": " + why);
  }
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  double sum() {
    double v = product();
    for (;;) {
      if (eat('+'))
        v += product();
      else if (eat('-'))
        v -= product();
      else
        return v;
    }
  }
  double product() {
    double v = unary();
    for (;;) {
      if (eat('*'))
        v *= unary();
      else if (eat('/')) {
        const double d = unary();
        if (d == 0) fail("division by zero");
        v /= d;
      } else
        return v;
    }
  }
  double unary() {  // binds looser than ^, so -a^2 = -(a^2)
    if (eat('-')) return -unary();
    if (eat('+')) return unary();
    return power();
  }
  double power() {
    const double b = atom();
    if (eat('^')) return std::pow(b, unary());
    return b;
  }
  double atom() {
    skip();
    if (eat('(')) {
      const double v = sum();
      if (!eat(')')) fail("missing ')'");
      return v;
    }
    if (pos_ >= s_.size()) fail("expected a number or a name");
    const char c = s_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* begin = s_.c_str() + pos_;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin) fail("bad number");
      pos_ += std::size_t(end - begin);
      return v;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t b = pos_;
      while (pos_ < s_.size() &&
             (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'))
        ++pos_;
      const std::string name = s_.substr(b, pos_ - b);
      if (eat('(')) {  // a function of one argument
        const double x = sum();
        if (!eat(')')) fail("missing ')' after " + name + "(");
        if (name == "sqrt") {
          if (x < 0) fail("sqrt of a negative number");
          return std::sqrt(x);
        }
        if (name == "sin") return std::sin(x);
        if (name == "cos") return std::cos(x);
        if (name == "tan") return std::tan(x);
        if (name == "abs") return std::fabs(x);
        fail("unknown function '" + name + "' (known: sqrt, sin, cos, tan, abs)");
      }
      if (name == "pi") return 3.14159265358979323846;
      auto it = vars_.find(name);
      if (it == vars_.end()) {
        std::string known;
        for (const auto& kv : vars_) known += (known.empty() ? "" : ", ") + kv.first;
        fail("unknown name '" + name + "' (known: " + (known.empty() ? "none" : known) + ", pi)");
      }
      return it->second;
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  const std::string& s_;
  const std::map<std::string, double>& vars_;
  std::size_t pos_ = 0;
};

}  // namespace

double evaluate_expression(const std::string& text, const std::map<std::string, double>& vars) {
  return Parser(text, vars).parse();
}

}  // namespace geosph
