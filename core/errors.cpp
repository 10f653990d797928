// Collected input diagnostics and "did you mean" suggestions.
#include "core/errors.hpp"

#include <algorithm>
#include <sstream>
#include <numeric>

namespace shaker {

std::string format_number(double x, int precision) {
  std::ostringstream o;
  o.precision(precision);
  o << x;
  return o.str();
}

// The text with control characters shown as \n, \t, \xNN, for messages.
std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else out += static_cast<char>(c);
  }
  return out;
}

// One line whatever the input held: a line break in a value or key would forge another line.
std::string Diagnostic::format() const {
  std::string s = "error: " + file + ": ";
  if (!key.empty()) s += key + ": ";
  return printable(s + what);
}

void Diagnostics::add(std::string file, std::string key, std::string what) {
  keys_.insert(key);
  if (items_.size() >= kMaxDiagnostics) {
    ++dropped_;
    return;
  }
  items_.push_back({std::move(file), std::move(key), std::move(what)});
}

bool Diagnostics::has_key(const std::string& key) const {
  if (keys_.count(key)) return true;
  // A whole section refused ("box = 3") refuses each of its keys.
  const auto dot = key.find('.');
  return dot != std::string::npos && keys_.count(key.substr(0, dot));
}

static std::string join_messages(const std::vector<Diagnostic>& d, std::size_t dropped) {
  std::string s;
  for (const auto& x : d) {
    if (!s.empty()) s += '\n';
    s += x.format();
  }
  if (dropped > 0) {
    if (!s.empty()) s += '\n';
    s += "error: " + (d.empty() ? std::string("input") : d.back().file) + ": " + std::to_string(dropped) +
         " more problem" + (dropped == 1 ? "" : "s") + " not shown (the first " + std::to_string(d.size()) +
         " are above)";
  }
  return s;
}

std::string Diagnostics::format() const { return items_.empty() ? "" : join_messages(items_, dropped_) + "\n"; }

void Diagnostics::raise() const { throw InputError(items_, dropped_); }

InputError::InputError(std::vector<Diagnostic> diags, std::size_t dropped)
    : std::runtime_error(join_messages(diags, dropped)), diags_(std::move(diags)), dropped_(dropped) {}

std::string InputError::report() const { return what(); }

InputError::InputError(std::string file, std::string key, std::string what)
    : InputError(std::vector<Diagnostic>{{std::move(file), std::move(key), std::move(what)}}) {}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  std::iota(prev.begin(), prev.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Close enough to be a typo: at most a third of the word, and at least one edit allowed.
  const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  return best_d <= limit ? best : std::string{};
}

}  // namespace shaker
