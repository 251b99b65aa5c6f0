#include "case/reader.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <exception>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>

namespace ghostfsi {

struct CaseDocument::Impl {
  std::string file;
  toml::table root;
  std::set<std::string> overridden;  // full key paths set by --set
  // Every key asked for, per table prefix: the allowed keys listed in an "unknown key" error.
  mutable std::unordered_map<std::string, std::set<std::string>> asked;
  mutable std::set<std::string> read;  // full paths of keys (and tables) that were read
};

namespace {

const toml::table& as_table(const void* node) {
  return *static_cast<const toml::table*>(node);
}

std::string join_path(const std::string& prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : prefix + "." + std::string(key);
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    default:
      return "a date/time";
  }
}

// Levenshtein distance, for "did you mean" on a mistyped key.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// Parses one --set value as TOML ("v = <text>"); a bare word that is not TOML is a string.
toml::table parse_override_value(const std::string& text) {
  try {
    return toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    toml::table t;
    t.insert("v", text);
    return t;
  }
}

void apply_override(toml::table& root, const std::string& spec, std::set<std::string>& overridden) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw CaseError(
        fmt::format("--set {}: expected section.key=value, e.g. --set fluid.dx=0.01", spec));
  }
  const std::string path = spec.substr(0, eq);
  const std::string value = spec.substr(eq + 1);
  toml::table* t = &root;
  std::size_t pos = 0;
  for (;;) {
    const auto dot = path.find('.', pos);
    const std::string part =
        path.substr(pos, dot == std::string::npos ? std::string::npos : dot - pos);
    if (part.empty()) throw CaseError(fmt::format("--set {}: empty key in '{}'", spec, path));
    if (dot == std::string::npos) {
      const toml::table parsed = parse_override_value(value);
      parsed.get("v")->visit([&](const auto& v) { t->insert_or_assign(part, v); });
      break;
    }
    // "body[2]": entry 2 (from 0) of the array of tables [[...body]], as error messages name it.
    const auto open = part.find('[');
    if (open != std::string::npos) {
      const std::string name = part.substr(0, open);
      std::size_t index = 0, used = 0;
      try {
        index = std::stoul(part.substr(open + 1), &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (name.empty() || part.back() != ']' || open + 1 + used != part.size() - 1) {
        throw CaseError(fmt::format("--set {}: '{}' is not NAME[INDEX]", spec, part));
      }
      toml::array* arr = t->get(name) ? t->get(name)->as_array() : nullptr;
      if (arr == nullptr || !arr->is_array_of_tables()) {
        throw CaseError(fmt::format("--set {}: '{}' is not an array of tables ([[{}]]) in the case",
                                    spec, path.substr(0, pos + name.size()), name));
      }
      if (index >= arr->size()) {
        throw CaseError(fmt::format("--set {}: {} has {} entries ([0] to [{}])", spec,
                                    path.substr(0, pos + name.size()), arr->size(),
                                    arr->size() - 1));
      }
      t = (*arr)[index].as_table();
      pos = dot + 1;
      continue;
    }
    toml::node* next = t->get(part);
    if (next == nullptr) {
      t->insert(part, toml::table{});
      next = t->get(part);
    }
    if (!next->is_table()) {
      throw CaseError(fmt::format("--set {}: '{}' is {}, not a table", spec, path.substr(0, dot),
                                  type_name(*next)));
    }
    t = next->as_table();
    pos = dot + 1;
  }
  overridden.insert(path);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
CaseDocument::CaseDocument(const std::string& file, const std::vector<std::string>& overrides)
    : impl_(std::make_unique<Impl>()) {
  impl_->file = file;
  std::ifstream in(file);
  if (!in) throw CaseError(fmt::format("{}: cannot open the case file (check the path)", file));
  std::stringstream text;
  text << in.rdbuf();
  try {
    impl_->root = toml::parse(text.str(), file);
  } catch (const toml::parse_error& e) {
    throw CaseError(fmt::format("{}:{}:{}: TOML syntax error: {}", file, e.source().begin.line,
                                e.source().begin.column, e.description()));
  }
  for (const auto& o : overrides) apply_override(impl_->root, o, impl_->overridden);
}

CaseDocument CaseDocument::from_text(const std::string& text, const std::string& file,
                                     const std::vector<std::string>& overrides) {
  CaseDocument doc;
  doc.impl_ = std::make_unique<Impl>();
  doc.impl_->file = file;
  try {
    doc.impl_->root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw CaseError(fmt::format("{}:{}:{}: TOML syntax error: {}", file, e.source().begin.line,
                                e.source().begin.column, e.description()));
  }
  for (const auto& o : overrides) apply_override(doc.impl_->root, o, doc.impl_->overridden);
  return doc;
}

CaseDocument::~CaseDocument() = default;
CaseDocument::CaseDocument(CaseDocument&&) noexcept = default;
CaseDocument& CaseDocument::operator=(CaseDocument&&) noexcept = default;

Table CaseDocument::root() const {
  return Table(this, &impl_->root, "");
}
const std::string& CaseDocument::file() const {
  return impl_->file;
}

std::string CaseDocument::canonical_text() const {
  std::stringstream s;
  s << impl_->root;
  return s.str();
}

void CaseDocument::reject_unread_keys() const {
  // Depth-first in file order, so the first error is the first stray key a reader meets.
  struct Walker {
    const Impl& impl;
    void table(const toml::table& t, const std::string& prefix) const {
      for (const auto& [k, v] : t) {
        const std::string path = join_path(prefix, k.str());
        if (impl.read.count(path) == 0) unknown(prefix, k.str(), v);
        if (const auto* sub = v.as_table()) table(*sub, path);
        if (const auto* arr = v.as_array()) {
          for (std::size_t i = 0; i < arr->size(); ++i) {
            if (const auto* sub = (*arr)[i].as_table()) table(*sub, fmt::format("{}[{}]", path, i));
          }
        }
      }
    }
    [[noreturn]] void unknown(const std::string& prefix, std::string_view key,
                              const toml::node& v) const {
      const std::string path = join_path(prefix, key);
      std::string where =
          impl.overridden.count(path)
              ? std::string("--set ") + path
              : fmt::format("{}:{}:{}", impl.file, v.source().begin.line, v.source().begin.column);
      // Arrays of tables are asked for under their bare name ("probe[2]" -> "probe").
      std::string generic = prefix;
      for (auto p = generic.find('['); p != std::string::npos; p = generic.find('[')) {
        generic.erase(p, generic.find(']', p) - p + 1);
      }
      std::string allowed;
      std::string best;
      std::size_t best_d = 3;
      auto it = impl.asked.find(prefix);
      if (it == impl.asked.end()) it = impl.asked.find(generic);
      if (it != impl.asked.end()) {
        for (const auto& a : it->second) {
          allowed += (allowed.empty() ? "" : ", ") + a;
          const std::size_t d = edit_distance(a, key);
          if (d < best_d) {
            best_d = d;
            best = a;
          }
        }
      }
      std::string msg = fmt::format("{}: unknown key '{}'", where, path);
      if (!best.empty()) msg += fmt::format(" (did you mean '{}'?)", join_path(prefix, best));
      if (!allowed.empty()) {
        msg += fmt::format(". Allowed in [{}]: {}", prefix.empty() ? "top level" : prefix, allowed);
      } else {
        msg += ": this section is not used by any part of GhostFSI; remove it";
      }
      throw CaseError(msg);
    }
  };
  Walker{*impl_}.table(impl_->root, "");
}

// ---------------------------------------------------------------------------------------------
const std::string& Table::file() const {
  return doc_->impl_->file;
}

std::string Table::path(std::string_view key) const {
  return join_path(prefix_, key);
}

std::string Table::where(std::string_view key) const {
  const std::string p = path(key);
  if (doc_->impl_->overridden.count(p)) return "--set " + p;
  const toml::node* n = as_table(node_).get(key);
  const auto& src = n ? n->source() : as_table(node_).source();
  if (src.begin.line == 0) return file();
  return fmt::format("{}:{}:{}", file(), src.begin.line, src.begin.column);
}

void Table::fail(std::string_view key, const std::string& message) const {
  throw CaseError(fmt::format("{}: {}: {}", where(key), path(key), message));
}

const void* Table::lookup(std::string_view key) const {
  std::string generic = prefix_;
  for (auto p = generic.find('['); p != std::string::npos; p = generic.find('[')) {
    generic.erase(p, generic.find(']', p) - p + 1);
  }
  doc_->impl_->asked[generic].insert(std::string(key));
  doc_->impl_->asked[prefix_].insert(std::string(key));
  const toml::node* n = as_table(node_).get(key);
  if (n != nullptr) doc_->impl_->read.insert(path(key));
  return n;
}

bool Table::has(std::string_view key) const {
  return as_table(node_).get(key) != nullptr;
}

namespace {
[[noreturn]] void missing(const Table& t, std::string_view key, std::string_view what) {
  const std::string section = t.path(key).substr(0, t.path(key).size() - key.size());
  throw CaseError(
      fmt::format("{}: missing required key '{}' ({}). Add it to [{}]", t.file(), t.path(key), what,
                  section.empty() ? "the top level" : section.substr(0, section.size() - 1)));
}
}  // namespace

double Table::number(std::string_view key, std::string_view what) const {
  const auto* n = static_cast<const toml::node*>(lookup(key));
  if (n == nullptr) missing(*this, key, what);
  if (auto v = n->value<double>(); v && (n->is_floating_point() || n->is_integer())) return *v;
  fail(key, fmt::format("expected {} ({}), found {}", "a number", what, type_name(*n)));
}

std::int64_t Table::integer(std::string_view key, std::string_view what) const {
  const auto* n = static_cast<const toml::node*>(lookup(key));
  if (n == nullptr) missing(*this, key, what);
  if (n->is_integer()) return *n->value<std::int64_t>();
  fail(key, fmt::format("expected an integer ({}), found {}", what, type_name(*n)));
}

std::string Table::string(std::string_view key, std::string_view what) const {
  const auto* n = static_cast<const toml::node*>(lookup(key));
  if (n == nullptr) missing(*this, key, what);
  if (n->is_string()) return *n->value<std::string>();
  fail(key, fmt::format("expected a string ({}), found {}", what, type_name(*n)));
}

bool Table::boolean(std::string_view key, std::string_view what) const {
  const auto* n = static_cast<const toml::node*>(lookup(key));
  if (n == nullptr) missing(*this, key, what);
  if (n->is_boolean()) return *n->value<bool>();
  fail(key, fmt::format("expected true or false ({}), found {}", what, type_name(*n)));
}

std::vector<double> Table::numbers(std::string_view key, std::string_view what) const {
  const auto* n = static_cast<const toml::node*>(lookup(key));
  if (n == nullptr) missing(*this, key, what);
  const auto* arr = n->as_array();
  if (arr == nullptr) fail(key, fmt::format("expected an array of numbers ({})", what));
  std::vector<double> out;
  for (const auto& e : *arr) {
    auto v = e.value<double>();
    if (!v || !(e.is_floating_point() || e.is_integer())) {
      fail(key,
           fmt::format("expected an array of numbers ({}), found {} in it", what, type_name(e)));
    }
    out.push_back(*v);
  }
  return out;
}

std::vector<std::string> Table::strings(std::string_view key, std::string_view what) const {
  const auto* n = static_cast<const toml::node*>(lookup(key));
  if (n == nullptr) missing(*this, key, what);
  const auto* arr = n->as_array();
  if (arr == nullptr) fail(key, fmt::format("expected an array of strings ({})", what));
  std::vector<std::string> out;
  for (const auto& e : *arr) {
    if (!e.is_string()) fail(key, fmt::format("expected an array of strings ({})", what));
    out.push_back(*e.value<std::string>());
  }
  return out;
}

std::array<double, 2> Table::vec2(std::string_view key, std::string_view what) const {
  const auto v = numbers(key, what);
  if (v.size() != 2)
    fail(key, fmt::format("expected two numbers [x, y] ({}), found {}", what, v.size()));
  return {v[0], v[1]};
}

std::vector<std::array<double, 2>> Table::points(std::string_view key,
                                                 std::string_view what) const {
  const auto* n = static_cast<const toml::node*>(lookup(key));
  if (n == nullptr) missing(*this, key, what);
  const auto* arr = n->as_array();
  if (arr == nullptr) fail(key, fmt::format("expected an array of [x, y] points ({})", what));
  std::vector<std::array<double, 2>> out;
  for (const auto& e : *arr) {
    const auto* p = e.as_array();
    if (p == nullptr || p->size() != 2 || !(*p)[0].value<double>() || !(*p)[1].value<double>()) {
      fail(key, fmt::format("expected an array of [x, y] points ({})", what));
    }
    out.push_back({*(*p)[0].value<double>(), *(*p)[1].value<double>()});
  }
  return out;
}

double Table::number_or(std::string_view key, double fallback, std::string_view what) const {
  return lookup(key) ? number(key, what) : fallback;
}
std::int64_t Table::integer_or(std::string_view key, std::int64_t fallback,
                               std::string_view what) const {
  return lookup(key) ? integer(key, what) : fallback;
}
std::string Table::string_or(std::string_view key, std::string_view fallback,
                             std::string_view what) const {
  return lookup(key) ? string(key, what) : std::string(fallback);
}
bool Table::boolean_or(std::string_view key, bool fallback, std::string_view what) const {
  return lookup(key) ? boolean(key, what) : fallback;
}
std::array<double, 2> Table::vec2_or(std::string_view key, std::array<double, 2> fallback,
                                     std::string_view what) const {
  return lookup(key) ? vec2(key, what) : fallback;
}

std::string Table::choice(std::string_view key, std::string_view fallback,
                          const std::vector<std::string>& allowed, std::string_view what) const {
  std::string v = fallback.empty() ? string(key, what) : string_or(key, fallback, what);
  if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
    fail(key, fmt::format("'{}' is not allowed for {}; use one of {}", v, what, list));
  }
  return v;
}

std::optional<Table> Table::table(std::string_view key) const {
  const auto* n = static_cast<const toml::node*>(lookup(key));
  if (n == nullptr) return std::nullopt;
  if (!n->is_table())
    fail(key, fmt::format("expected a table [{}], found {}", path(key), type_name(*n)));
  return Table(doc_, n->as_table(), path(key));
}

Table Table::required_table(std::string_view key, std::string_view what) const {
  auto t = table(key);
  if (!t) {
    throw CaseError(fmt::format("{}: missing required section [{}] ({})", file(), path(key), what));
  }
  return *t;
}

std::vector<Table> Table::tables(std::string_view key) const {
  const auto* n = static_cast<const toml::node*>(lookup(key));
  std::vector<Table> out;
  if (n == nullptr) return out;
  const auto* arr = n->as_array();
  if (arr == nullptr || !arr->is_array_of_tables()) {
    fail(key, fmt::format("expected [[{}]] tables", path(key)));
  }
  for (std::size_t i = 0; i < arr->size(); ++i) {
    out.push_back(Table(doc_, (*arr)[i].as_table(), fmt::format("{}[{}]", path(key), i)));
  }
  return out;
}

std::vector<std::string> Table::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : as_table(node_)) out.emplace_back(k.str());
  return out;
}

double Table::positive(std::string_view key, std::string_view what) const {
  const double v = number(key, what);
  if (!(v > 0.0)) fail(key, fmt::format("must be positive ({}), got {}", what, v));
  return v;
}
double Table::positive_or(std::string_view key, double fallback, std::string_view what) const {
  return lookup(key) ? positive(key, what) : fallback;
}
double Table::non_negative_or(std::string_view key, double fallback, std::string_view what) const {
  const double v = number_or(key, fallback, what);
  if (!(v >= 0.0)) fail(key, fmt::format("must not be negative ({}), got {}", what, v));
  return v;
}

}  // namespace ghostfsi
