// Input errors that name where they are: file, key, what is wrong, the value given and what is
// allowed. Collected so that every problem of a scene is reported at once (exit status 2), at
// most a screenful of them: the rest are counted, not kept.
#pragma once
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace shaker {

struct Diagnostic {
  std::string file;  // scene file, or "--set" for a command-line override
  std::string key;   // dotted key, e.g. "grains.restitution"; may be empty (whole file)
  std::string what;  // "what is wrong (value given, what is allowed)"
  std::string format() const;  // "error: FILE: KEY: WHAT"
};

// Problems kept in full; a file of 10^6 bad keys must not print 10^6 lines.
inline constexpr std::size_t kMaxDiagnostics = 20;
inline constexpr std::size_t kMaxDiagnosticsLines = kMaxDiagnostics + 1;  // and the count of the rest

class Diagnostics {
 public:
  void add(std::string file, std::string key, std::string what);
  bool empty() const { return items_.empty(); }
  const std::vector<Diagnostic>& items() const { return items_; }  // the first kMaxDiagnostics
  std::size_t dropped() const { return dropped_; }                 // problems past those
  // Counts key as refused without a message: a misspelt key or section meant it, so its default
  // is no one's value either.
  void mark(const std::string& key) { keys_.insert(key); }
  // True when a problem was reported for this dotted key (or its section, for "sec.key").
  bool has_key(const std::string& key) const;
  std::string format() const;  // one line per problem, then the count of the rest
  [[noreturn]] void raise() const;

 private:
  std::vector<Diagnostic> items_;
  std::set<std::string> keys_;  // every key reported, kept or dropped
  std::size_t dropped_ = 0;
};

// Invalid input: scene, option or file. The CLI maps it to exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diags, std::size_t dropped = 0);
  InputError(std::string file, std::string key, std::string what);
  const std::vector<Diagnostic>& diagnostics() const { return diags_; }
  std::size_t dropped() const { return dropped_; }  // further problems, not kept
  // The diagnostics, one "error: FILE: KEY: WHAT" line each, then "error: N more ..." if any.
  std::string report() const;

 private:
  std::vector<Diagnostic> diags_;
  std::size_t dropped_ = 0;
};

// The text with control characters shown as \n, \t, \xNN (messages stay one line each).
std::string printable(const std::string& s);

// A number as messages and reports print it: `precision` significant digits, as an ostream does.
std::string format_number(double x, int precision = 6);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
// The candidate nearest to `word`, or "" when none is reasonably close.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace shaker
