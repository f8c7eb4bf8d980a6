#include "case/section.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <sstream>

#include "case/expression.hpp"
#include "util/error.hpp"

namespace geosph {
namespace {
const toml::table* tbl(const void* p) { return static_cast<const toml::table*>(p); }
toml::table* tbl(void* p) { return static_cast<toml::table*>(p); }
const toml::node* node(const void* p) { return static_cast<const toml::node*>(p); }
}  // namespace

Section::Section(const void* table, std::string path, CaseContext* ctx, void* out)
    : table_(table), path_(std::move(path)), ctx_(ctx), out_(out) {}

bool Section::has(const std::string& key) const { return table_ && tbl(table_)->get(key); }

const void* Section::get(const std::string& key) {
  valid_.insert(key);
  return table_ ? tbl(table_)->get(key) : nullptr;
}

std::string Section::where(const std::string& key) const {
  const std::string k = full(key);
  if (ctx_->from_cli.count(k)) return "--set " + k + ": key '" + k + "'";
  const toml::node* n = table_ ? tbl(table_)->get(key) : nullptr;
  std::ostringstream s;
  s << ctx_->file;
  if (n && n->source().begin.line > 0)
    s << ":" << n->source().begin.line;
  else if (table_ && tbl(table_)->source().begin.line > 0)
    s << ":" << tbl(table_)->source().begin.line;
  s << ": key '" << k << "'";
  return s.str();
}

void Section::fail(const std::string& key, const std::string& why) const {
  throw InputError(where(key) + " " + why);
}

void Section::fail_section(const std::string& why) const {
  throw InputError(ctx_->file + ": [" + (path_.empty() ? std::string("top level") : path_) + "] " +
                   why);
}

Section Section::table(const std::string& key) {
  const toml::node* n = node(get(key));
  if (n && !n->is_table()) fail(key, "must be a table");
  if (!tbl(out_)->get(key)) tbl(out_)->insert(key, toml::table{});
  return Section(n ? n->as_table() : nullptr, full(key), ctx_, tbl(out_)->get(key)->as_table());
}

std::vector<std::string> Section::subtable_names() {
  std::vector<std::string> names;
  if (!table_) return names;
  for (const auto& kv : *tbl(table_))
    if (kv.second.is_table()) {
      names.emplace_back(kv.first.str());
      valid_.insert(names.back());
    }
  return names;
}

std::vector<std::string> Section::scalar_names() {
  std::vector<std::string> names;
  if (!table_) return names;
  for (const auto& kv : *tbl(table_))
    if (kv.second.is_number() || kv.second.is_string()) {
      names.emplace_back(kv.first.str());
      valid_.insert(names.back());
    }
  return names;
}

std::string Section::peek_text(const std::string& sub, const std::string& key) const {
  const toml::node* s = table_ ? tbl(table_)->get(sub) : nullptr;
  const toml::node* n = (s && s->is_table()) ? s->as_table()->get(key) : nullptr;
  return (n && n->is_string()) ? std::string(*n->value<std::string>()) : std::string();
}

double Section::to_number(const std::string& key, const void* handle) const {
  const toml::node& n = *node(handle);
  double v = 0;
  if (n.is_integer())
    v = double(*n.value<int64_t>());
  else if (n.is_floating_point())
    v = *n.value<double>();
  else if (n.is_string()) {
    try {
      v = evaluate_expression(std::string(*n.value<std::string>()), ctx_->vars);
    } catch (const InputError& e) {
      fail(key, e.what());
    }
  } else
    fail(key, "must be a number or an expression in quotes");
  if (!std::isfinite(v)) fail(key, "is not finite");
  return v;
}

double Section::number(const std::string& key) {
  const toml::node* n = node(get(key));
  if (!n) fail(key, "is missing (required)");
  const double v = to_number(key, n);
  tbl(out_)->insert_or_assign(key, v);
  return v;
}

double Section::number(const std::string& key, double fallback) {
  return has(key) ? number(key) : (get(key), tbl(out_)->insert_or_assign(key, fallback), fallback);
}

int Section::integer(const std::string& key, int fallback) {
  const toml::node* n = node(get(key));
  int v = fallback;
  if (n) {
    if (!n->is_integer()) fail(key, "must be a whole number");
    v = int(*n->value<int64_t>());
  }
  tbl(out_)->insert_or_assign(key, v);
  return v;
}

bool Section::boolean(const std::string& key, bool fallback) {
  const toml::node* n = node(get(key));
  bool v = fallback;
  if (n) {
    if (!n->is_boolean()) fail(key, "must be true or false");
    v = *n->value<bool>();
  }
  tbl(out_)->insert_or_assign(key, v);
  return v;
}

std::string Section::text(const std::string& key) {
  const toml::node* n = node(get(key));
  if (!n) fail(key, "is missing (required)");
  if (!n->is_string()) fail(key, "must be a string in quotes");
  std::string v(*n->value<std::string>());
  tbl(out_)->insert_or_assign(key, v);
  return v;
}

std::string Section::text(const std::string& key, const std::string& fallback) {
  if (has(key)) return text(key);
  get(key);
  tbl(out_)->insert_or_assign(key, fallback);
  return fallback;
}

std::vector<double> Section::numbers(const std::string& key, int size) {
  const toml::node* n = node(get(key));
  if (!n) fail(key, "is missing (required)");
  const toml::array* a = n->as_array();
  if (!a || (size >= 0 && int(a->size()) != size))
    fail(key, size >= 0 ? "must be an array of " + std::to_string(size) + " numbers"
                        : std::string("must be an array of numbers"));
  std::vector<double> v;
  toml::array echo;
  for (const auto& e : *a) {
    v.push_back(to_number(key, &e));
    echo.push_back(v.back());
  }
  tbl(out_)->insert_or_assign(key, echo);
  return v;
}

std::vector<double> Section::numbers(const std::string& key, int size,
                                     const std::vector<double>& fallback) {
  if (has(key)) return numbers(key, size);
  get(key);
  toml::array echo;
  for (double x : fallback) echo.push_back(x);
  tbl(out_)->insert_or_assign(key, echo);
  return fallback;
}

std::vector<bool> Section::booleans(const std::string& key, int size,
                                    const std::vector<bool>& fallback) {
  const toml::node* n = node(get(key));
  std::vector<bool> v = fallback;
  if (n) {
    const toml::array* a = n->as_array();
    if (!a || int(a->size()) != size)
      fail(key, "must be an array of " + std::to_string(size) + " booleans");
    v.clear();
    for (const auto& e : *a) {
      if (!e.is_boolean()) fail(key, "must be an array of " + std::to_string(size) + " booleans");
      v.push_back(*e.value<bool>());
    }
  }
  toml::array echo;
  for (bool b : v) echo.push_back(b);
  tbl(out_)->insert_or_assign(key, echo);
  return v;
}

std::vector<std::array<double, 2>> Section::points(const std::string& key) {
  const toml::node* n = node(get(key));
  if (!n) fail(key, "is missing (required)");
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of [x, y] points");
  std::vector<std::array<double, 2>> pts;
  toml::array echo;
  for (const auto& e : *a) {
    const toml::array* p = e.as_array();
    if (!p || p->size() != 2) fail(key, "must be an array of [x, y] points");
    pts.push_back({to_number(key, p->get(0)), to_number(key, p->get(1))});
    echo.push_back(toml::array{pts.back()[0], pts.back()[1]});
  }
  tbl(out_)->insert_or_assign(key, echo);
  return pts;
}

std::vector<std::string> Section::texts(const std::string& key) {
  const toml::node* n = node(get(key));
  if (!n) fail(key, "is missing (required)");
  const toml::array* a = n->as_array();
  if (!a || a->empty()) fail(key, "must be a non-empty array of strings");
  std::vector<std::string> v;
  toml::array echo;
  for (const auto& e : *a) {
    if (!e.is_string()) fail(key, "must be a non-empty array of strings");
    v.push_back(std::string(*e.value<std::string>()));
    echo.push_back(v.back());
  }
  tbl(out_)->insert_or_assign(key, echo);
  return v;
}

void Section::finish() {
  if (!table_) return;
  for (const auto& kv : *tbl(table_)) {
    const std::string k(kv.first.str());
    if (valid_.count(k)) continue;
    std::string list;
    for (const auto& v : valid_) list += (list.empty() ? "" : ", ") + v;
    fail(k, "is unknown; valid keys in [" + (path_.empty() ? std::string("top level") : path_) +
                "]: " + list);
  }
}

int read_tensor_component(Section& s) {
  const std::string comp = s.text("component");
  const char* names[] = {"xx", "yy", "zz", "xy", "xz", "yz"};
  for (int k = 0; k < 6; ++k)
    if (comp == names[k]) return k;
  s.fail("component", "must be one of xx, yy, zz, xy, xz, yz");
}

}  // namespace geosph
