// SectionReader (one section's keys: type and range checks, the exact messages, unknown keys with
// the nearest valid one), --set overrides, and the loop over the settings table that fills a Scene.
#include "core/scene_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "core/scene_table.hpp"

namespace shaker::scene_detail {

namespace {

// Shortest form that reads back, exponents as docs/scene.md writes them (1e7, not 1e+07).
std::string fmt(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  const std::string s(buf, res.ptr);
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') continue;
    if (s[i] == '0' && i > 0 && s.find('e') < i && (s[i - 1] == 'e' || s[i - 1] == '-' || s[i - 1] == '+')) continue;
    out += s[i];
  }
  return out;
}

std::string describe(const toml::node& n) {
  std::ostringstream o;
  if (n.is_string()) {
    o << '"' << n.as_string()->get() << '"';
  } else if (n.is_table()) {
    o << "a table";
  } else if (n.is_array()) {
    o << "an array";
  } else {
    n.visit([&](const auto& v) { o << v; });
  }
  return o.str();
}

std::string where(const toml::node& n) {
  const auto& src = n.source();
  if (src.begin.line == 0) return "";
  return " at line " + std::to_string(src.begin.line);
}

// Reads one section, remembering which keys were used so that the rest can be reported.
class SectionReader {
 public:
  SectionReader(const toml::table* tbl, std::string section, const std::string& file,
                Diagnostics& d)
      : tbl_(tbl), section_(std::move(section)), file_(file), d_(d) {}

  // A real number in [lo, hi] (open ends when lo_open/hi_open). Integers are accepted.
  double number(const std::string& key, double def, double lo, double hi, bool lo_open = false,
                bool hi_open = false, const std::string& note = "") {
    // Every limit is stated, the upper one too, even where the note explains the lower one.
    const std::string allowed = range_text(lo, hi, lo_open, hi_open) + (note.empty() ? "" : " (" + note + ")");
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return def;
    double x;
    if (auto f = n->as_floating_point()) {
      x = f->get();
    } else if (auto i = n->as_integer()) {
      x = static_cast<double>(i->get());
    } else {
      bad(key, "must be a number (given " + describe(*n) + where(*n) + ", allowed " +
                   allowed + ")");
      return def;
    }
    const bool ok = std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    if (!ok) {
      bad(key, "out of range (given " + describe(*n) + where(*n) + ", allowed " +
                   allowed + ")");
      return def;
    }
    return x;
  }

  std::int64_t integer(const std::string& key, std::int64_t def, std::int64_t lo, std::int64_t hi) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return def;
    auto i = n->as_integer();
    if (auto f = n->as_floating_point(); f && std::isfinite(f->get()) && std::floor(f->get()) == f->get() &&
                                         (f->get() >= 0x1p63 || f->get() < static_cast<double>(lo) || f->get() > static_cast<double>(hi))) {
      // A whole number too large for 64 bits (read as a real number): its range is the problem.
      bad(key, "out of range (given " + describe(*n) + where(*n) + ", allowed " + std::to_string(lo) +
                   " <= value <= " + std::to_string(hi) + ")");
      return def;
    }
    if (auto f = n->as_floating_point(); f && std::isfinite(f->get()) && std::floor(f->get()) == f->get()) {
      bad(key, "must be written as a whole number, without a point or exponent (given " + describe(*n) + where(*n) +
                   ", e.g. " + std::to_string(static_cast<std::int64_t>(f->get())) + "; allowed " + std::to_string(lo) +
                   " <= value <= " + std::to_string(hi) + ")");
      return def;
    }
    if (!i) {
      bad(key, "must be a whole number (given " + describe(*n) + where(*n) + ", allowed " +
                   std::to_string(lo) + " <= value <= " + std::to_string(hi) + ")");
      return def;
    }
    if (i->get() < lo || i->get() > hi) {
      bad(key, "out of range (given " + describe(*n) + where(*n) + ", allowed " +
                   std::to_string(lo) + " <= value <= " + std::to_string(hi) + ")");
      return def;
    }
    return i->get();
  }

  // One of the named options; returns the name given (def when absent or invalid).
  std::string choice(const std::string& key, const std::string& def, const std::vector<std::string>& names) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return def;
    std::string allowed;
    for (const auto& name : names) allowed += (allowed.empty() ? "" : " | ") + ("\"" + name + "\"");
    auto s = n->as_string();
    if (!s) {
      bad(key, "must be a string (given " + describe(*n) + where(*n) + ", allowed " + allowed + ")");
      return def;
    }
    for (const auto& name : names)
      if (name == s->get()) return name;
    const std::string near = nearest(s->get(), names);
    bad(key, "unknown value (given " + describe(*n) + where(*n) + ", allowed " + allowed + ")" +
                 (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
    return def;
  }

  std::vector<double> number_array(const std::string& key, std::vector<double> def, double lo,
                                   double hi, bool hi_open) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return def;
    auto a = n->as_array();
    if (!a) {
      bad(key, "must be an array of numbers (given " + describe(*n) + where(*n) + ", allowed [" +
                   range_text(lo, hi, false, hi_open) + ", ...])");
      return def;
    }
    std::vector<double> out;
    for (const auto& el : *a) {
      double x = NAN;
      if (auto f = el.as_floating_point()) x = f->get();
      else if (auto i = el.as_integer()) x = static_cast<double>(i->get());
      else {
        bad(key, "must be an array of numbers (given element " + describe(el) + where(*n) + ", allowed [" +
                     range_text(lo, hi, false, hi_open) + ", ...])");
        return def;
      }
      if (!std::isfinite(x) || x < lo || (hi_open ? x >= hi : x > hi)) {
        bad(key, "element out of range (given " + fmt(x) + where(*n) + ", allowed " +
                     range_text(lo, hi, false, hi_open) + ")");
        return def;
      }
      out.push_back(x);
    }
    if (out.empty()) {
      bad(key, "must not be empty (given [], allowed at least one value)");
      return def;
    }
    return out;
  }

  // A file path. A relative path written in the scene file is taken relative to the scene file's
  // folder, one given with --set relative to the working directory; the result is absolute, so
  // the resolved scene names the same file wherever it is read. "" stays "" (no file).
  std::string path(const std::string& key, const std::string& def) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return def;
    auto s = n->as_string();
    if (!s) {
      bad(key, "must be a string (given " + describe(*n) + where(*n) + ", allowed a file path)");
      return def;
    }
    if (s->get().empty()) return "";
    std::filesystem::path p(s->get());
    if (p.is_relative() && file_of(key) != "--set") p = std::filesystem::path(file_).parent_path() / p;
    std::error_code ec;
    const std::filesystem::path a = std::filesystem::absolute(p, ec);
    return (ec ? p : a).lexically_normal().string();
  }

  // Any string.
  std::string text(const std::string& key, const std::string& def) {
    known_.push_back(key);
    const toml::node* n = find(key);
    if (!n) return def;
    auto s = n->as_string();
    if (!s) {
      bad(key, "must be a string (given " + describe(*n) + where(*n) + ", allowed a string)");
      return def;
    }
    return s->get();
  }

  // The row's key by its type, with its range and messages.
  SettingValue read(const Setting& row, const SettingValue& def) {
    switch (row.type) {
      case SettingType::number:
        return number(row.key, std::get<double>(def), row.lo, row.hi, row.lo_open, row.hi_open, row.note);
      case SettingType::integer: return integer(row.key, std::get<std::int64_t>(def), row.int_lo, row.int_hi);
      case SettingType::choice: return choice(row.key, std::get<std::string>(def), row.options);
      case SettingType::number_array:
        return number_array(row.key, std::get<std::vector<double>>(def), row.lo, row.hi, row.hi_open);
      case SettingType::path: return path(row.key, std::get<std::string>(def));
      case SettingType::string: return text(row.key, std::get<std::string>(def));
    }
    return def;
  }

  // Reports keys that no reader asked for, with the nearest valid key.
  void finish() {
    if (!tbl_) return;
    for (const auto& [k, v] : *tbl_) {
      const std::string key(k.str());
      if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
      const std::string near = nearest(key, known_);
      if (!near.empty()) d_.mark(section_ + "." + near);
      d_.add(file_of(key), section_ + "." + key,
             "unknown key (given " + describe(v) + where(v) + ", allowed keys of [" + section_ +
                 "]: " + list(known_) + ")" +
                 (near.empty() ? "" : "; did you mean \"" + section_ + "." + near + "\"?"));
    }
  }

  void set_override_keys(const std::set<std::string>* o) { overrides_ = o; }
  const std::string& section() const { return section_; }

 private:
  const toml::node* find(const std::string& key) const { return tbl_ ? tbl_->get(key) : nullptr; }
  std::string file_of(const std::string& key) const {
    return overrides_ && overrides_->count(section_ + "." + key) ? "--set" : file_;
  }
  void bad(const std::string& key, const std::string& what) {
    d_.add(file_of(key), section_ + "." + key, what);
  }
  static std::string range_text(double lo, double hi, bool lo_open, bool hi_open) {
    std::string s;
    if (std::isfinite(lo)) s += fmt(lo) + (lo_open ? " < " : " <= ");
    s += "value";
    if (std::isfinite(hi)) s += std::string(hi_open ? " < " : " <= ") + fmt(hi);
    if (!std::isfinite(lo) && !std::isfinite(hi)) s = "a finite number";
    return s;
  }
  static std::string list(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }

  const toml::table* tbl_;
  std::string section_;
  const std::string& file_;
  Diagnostics& d_;
  std::vector<std::string> known_;
  const std::set<std::string>* overrides_ = nullptr;
};

bool is_whole_number_text(const std::string& v) {
  std::size_t i = (!v.empty() && (v[0] == '+' || v[0] == '-')) ? 1 : 0;
  if (i >= v.size()) return false;
  for (; i < v.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(v[i])) && v[i] != '_') return false;
  return true;
}

// A word the shell passes unquoted that TOML would not take (md, runs/out.h5): taken as text.
bool is_bare_word(const std::string& v) {
  if (v.empty()) return false;
  for (unsigned char c : v)
    if (!(std::isalnum(c) || c == '_' || c == '-' || c == '.' || c == '/' || c == '+' || c == ':' || c == '~' ||
          c == '@' || c == '%' || c >= 0x80))
      return false;
  return true;
}

}  // namespace

std::size_t toml_nesting_depth(std::string_view t) {
  const std::size_t n = t.size();
  // Skips the string starting at i (a quote); returns the index just past it.
  auto skip_string = [&](std::size_t i) {
    const char q = t[i];
    const bool triple = i + 2 < n && t[i + 1] == q && t[i + 2] == q;
    std::size_t j = i + (triple ? 3 : 1);
    while (j < n) {
      if (q == '"' && t[j] == '\\') {
        j += 2;
        continue;
      }
      if (!triple && t[j] == '\n') return j;
      if (t[j] == q && (!triple || (j + 2 < n && t[j + 1] == q && t[j + 2] == q))) return j + (triple ? 3 : 1);
      ++j;
    }
    return n;
  };
  struct Open {
    char bracket;
    std::size_t key_dots;  // dots of the key whose value this bracket opened
  };
  std::vector<Open> stack;
  std::size_t deepest = 0, header = 0, enclosing = 0, key_dots = 0;
  bool key_mode = true, line_start = true;
  auto note = [&] { deepest = std::max(deepest, header + enclosing + stack.size() + key_dots); };
  for (std::size_t i = 0; i < n;) {
    const char c = t[i];
    if (c == '#') {
      while (i < n && t[i] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      i = skip_string(i);
      line_start = false;
      continue;
    }
    if (c == '\n') {
      if (stack.empty()) key_mode = true, key_dots = 0;
      line_start = true;
      ++i;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
      continue;
    }
    if (key_mode && stack.empty() && line_start && c == '[') {
      // A [table] or [[array of tables]] header: its depth is its dots plus one (two).
      std::size_t dots = 0, j = i + 1;
      while (j < n && t[j] != '\n') {
        if (t[j] == '"' || t[j] == '\'') {
          j = skip_string(j);
          continue;
        }
        if (t[j] == '.') ++dots;
        if (t[j] == '#') break;
        ++j;
      }
      header = dots + (i + 1 < n && t[i + 1] == '[' ? 2 : 1);
      key_dots = 0;
      note();
      i = j;
      continue;
    }
    line_start = false;
    if (key_mode) {
      if (c == '.') ++key_dots, note();
      else if (c == '=') key_mode = false;
      else if (c == '}' && !stack.empty() && stack.back().bracket == '{') {  // "{}" or a trailing comma
        enclosing -= stack.back().key_dots + 1;
        key_dots = stack.back().key_dots;
        stack.pop_back();
        key_mode = false;
      }
    } else if (c == '[' || c == '{') {
      stack.push_back({c, key_dots});
      if (c == '{') enclosing += key_dots + 1, key_dots = 0, key_mode = true;
      note();
    } else if ((c == ']' || c == '}') && !stack.empty()) {
      if (stack.back().bracket == '{') enclosing -= stack.back().key_dots + 1;
      key_dots = stack.back().key_dots;
      stack.pop_back();
    } else if (c == ',' && !stack.empty() && stack.back().bracket == '{') {
      key_mode = true, key_dots = 0;
    }
    ++i;
  }
  return deepest;
}

void apply_overrides(toml::table& root, const std::vector<Override>& overrides, Diagnostics& d,
                     std::set<std::string>& override_keys) {
  const std::vector<std::string>& sections = scene_sections();
  std::set<std::string> given;
  for (const auto& o : overrides) {
    if (!given.insert(o.key).second) {
      d.add("--set", o.key, "set twice (second: \"" + printable(o.value) + "\", allowed once per key)");
      continue;
    }
    const auto dot = o.key.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == o.key.size() ||
        o.key.find('.', dot + 1) != std::string::npos) {
      d.add("--set", o.key, "key must be SECTION.KEY (given \"" + o.key + "\", e.g. grains.restitution)");
      continue;
    }
    const std::string sec = o.key.substr(0, dot), key = o.key.substr(dot + 1);
    if (std::find(sections.begin(), sections.end(), sec) == sections.end()) {
      const std::string near = nearest(sec, sections);
      d.add("--set", o.key, "unknown section (given \"" + sec + "\")" +
                                (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
      continue;
    }
    // The value is exactly one TOML value on one line; a bare word that does not parse is taken
    // as a string (mode=md, a path). Anything else that does not parse is refused, never cut.
    const std::string shown = "given \"" + printable(o.value) + "\"";
    if (o.value.find_first_of("\n\r") != std::string::npos) {
      d.add("--set", o.key, "must be one TOML value on one line (" + shown + ", which holds a line break)");
      continue;
    }
    if (o.value.size() > 65536 || toml_nesting_depth(o.value) > kMaxNesting) {
      d.add("--set", o.key, "value too large or nested too deep (" + shown.substr(0, 80) + "..., allowed " +
                                std::to_string(kMaxNesting) + " levels and 64 KiB)");
      continue;
    }
    toml::table parsed;
    bool ok = false;
    try {
      parsed = toml::parse("v = " + o.value);
      ok = parsed.size() == 1 && parsed.contains("v");
    } catch (const toml::parse_error&) {
    }
    if (!ok && is_whole_number_text(o.value)) {
      // Beyond 64 bits: read as a real number, so that the key's range check reports it.
      try {
        parsed = toml::parse("v = " + o.value + ".0");
        ok = true;
      } catch (const toml::parse_error&) {
      }
    }
    if (!ok && is_bare_word(o.value)) {
      parsed = toml::table{};
      parsed.insert("v", o.value);
      ok = true;
    }
    if (!ok) {
      d.add("--set", o.key, "not one TOML value (" + shown +
                                "; allowed a number, true/false, a \"quoted string\", a bare word or an [array])");
      continue;
    }
    toml::node* v = parsed.get("v");
    auto* section = root.get(sec);
    if (section && !section->is_table()) {
      d.add("--set", sec, "is not a table in the scene file");
      continue;
    }
    if (!section) {
      root.insert(sec, toml::table{});
      section = root.get(sec);
    }
    section->as_table()->insert_or_assign(key, *v);
    override_keys.insert(o.key);
  }
}


Scene read_settings(const toml::table& root, const std::string& file, const std::set<std::string>& override_keys,
                    Diagnostics& d) {
  const std::vector<std::string>& sections = scene_sections();
  std::string listed;
  for (const auto& x : sections) listed += (listed.empty() ? "" : ", ") + x;
  Scene s;
  s.file = file;
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (std::find(sections.begin(), sections.end(), key) == sections.end()) {
      const std::string near = nearest(key, sections);
      if (!near.empty()) d.mark(near);
      d.add(file, key, "unknown section (given " + describe(v) + where(v) + ", allowed: " + listed + ")" +
                           (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
    } else if (!v.is_table()) {
      d.add(file, key, "must be a table (given " + describe(v) + where(v) + ", allowed [" + key + "] with its keys)");
    }
  }
  auto table_of = [&](const std::string& name) -> const toml::table* {
    const toml::node* n = root.get(name);
    return n ? n->as_table() : nullptr;
  };
  s.has_plate_section = table_of("plate") != nullptr;
  // A section's rows are together: one reader per section, finished (unknown keys reported)
  // before the next section starts.
  std::unique_ptr<SectionReader> r;
  for (const Setting& row : scene_settings()) {
    if (!r || r->section() != row.section) {
      if (r) r->finish();
      r = std::make_unique<SectionReader>(table_of(row.section), row.section, file, d);
      r->set_override_keys(&override_keys);
    }
    row.set(s, r->read(row, row.default_from ? row.default_from(s) : row.default_value));
    if (row.resolve) row.resolve(s);
  }
  if (r) r->finish();
  return s;
}

}  // namespace shaker::scene_detail
