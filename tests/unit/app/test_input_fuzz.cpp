// A fuzz of the scene reader and of --set through `shaker check` (cli_main in-process): random
// and mutated TOML from the regression scenes, fixed seed, a fixed number of cases (from
// SHAKER_FUZZ_CASES; 200 in the unit label, many more in the validation label). Every case must
// end with exit 0, or exit 2 and only "error: FILE: ..." lines (at most a screenful): never a
// crash, a hang, another exit status or an unexplained message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "core/errors.hpp"
#include "core/scene_table.hpp"

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

std::vector<std::string> seeds() {
  std::vector<std::string> out;
  const fs::path src(SHAKER_SOURCE_DIR);
  for (const auto& e : fs::directory_iterator(src / "tests/regression"))
    if (e.path().extension() == ".toml") out.push_back(read(e.path()));
  out.push_back(read(src / "scenes/default.toml"));
  return out;
}

class Fuzzer {
 public:
  explicit Fuzzer(std::uint64_t seed) : rng_(seed) {}

  std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }

  std::string value() {
    static const std::vector<std::string> pool = {
        "0", "-1", "1", "3", "0.5", "1.5", "1e308", "-1e308", "1e-300", "inf", "-inf", "nan", "+nan",
        "9223372036854775807", "9223372036854775808", "-9223372036854775809", "100000000", "1e7", "2e7",
        "1e9", "0x10", "0o7", "0b1", "1_000", "\"md\"", "\"dsmc\"", "\"hybrid\"", "\"hydro\"",
        "\"periodic_cube\"", "\"vibrated_bed\"", "\"walton\"", "\"snes\"", "true", "false", "[]", "[1, 2]",
        "[0.5, 0.2]", "[0, 0.2, 0.4]", "[[1]]", "[\"a\"]", "{a = 1}", "{}", "1979-05-27", "07:32:00",
        "\"\"", "\"x\"", "'lit'", "\"\"\"a\nb\"\"\"", "\"a\\u0000b\"", "md", "abc def", "\"unterminated",
        "[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]", "-0.0", "4", "5", "1e6", "300", "0.99", "2"};
    if (chance(0.3)) {
      // A number spread over many decades, either sign.
      const double x = std::pow(10.0, std::uniform_real_distribution<double>(-8.0, 12.0)(rng_));
      std::ostringstream o;
      o.precision(6);
      o << (chance(0.2) ? -x : x);
      std::string s = o.str();
      if (chance(0.5)) s = std::to_string(static_cast<long long>(x));
      return s;
    }
    return pool[pick(pool.size())];
  }

  std::string key() {
    const auto& rows = shaker::scene_settings();
    if (chance(0.85)) return rows[pick(rows.size())].name();
    static const std::vector<std::string> odd = {"grains", "grains.", ".count", "a.b.c", "nosuch.key",
                                                 "grains.cont", "scene.mode.x", "", "box.width "};
    return odd[pick(odd.size())];
  }

  std::string line() {
    switch (pick(7)) {
      case 0: {
        const std::string k = key();
        const auto dot = k.find('.');
        return dot == std::string::npos ? k + " = " + value() : "[" + k.substr(0, dot) + "]\n" + k.substr(dot + 1) + " = " + value();
      }
      case 1: return "[" + key() + "]";
      case 2: {
        std::string h = "[a";
        const std::size_t depth = pick(40);
        for (std::size_t i = 0; i < depth; ++i) h += ".a";
        return h + "]";
      }
      case 3: return key() + " = " + value();
      case 4: return "[[" + key() + "]]";
      case 5: {
        std::string g;
        for (std::size_t i = pick(30); i > 0; --i) g += static_cast<char>(pick(256));
        return g;
      }
      default: return "x = " + std::string(pick(30), '[') + std::string(pick(30), ']');
    }
  }

  std::string mutate(std::string t) {
    for (std::size_t m = 1 + pick(4); m > 0; --m) {
      std::vector<std::string> lines;
      std::stringstream in(t);
      for (std::string l; std::getline(in, l);) lines.push_back(l);
      if (lines.empty()) lines.emplace_back();
      const std::size_t i = pick(lines.size());
      switch (pick(7)) {
        case 0: {  // another value for a key
          const auto eq = lines[i].find('=');
          if (eq != std::string::npos) lines[i] = lines[i].substr(0, eq + 1) + " " + value();
          break;
        }
        case 1: lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), line()); break;
        case 2: lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(i)); break;
        case 3: lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), lines[i]); break;  // a duplicate
        case 4:
          if (!lines[i].empty()) lines[i][pick(lines[i].size())] = static_cast<char>(pick(256));
          break;
        case 5:
          if (!lines[i].empty()) lines[i].erase(pick(lines[i].size()));
          break;
        default: std::swap(lines[i], lines[pick(lines.size())]); break;
      }
      t.clear();
      for (const auto& l : lines) t += l + "\n";
    }
    return t;
  }

  std::string set_value() {
    std::string v = value();
    if (chance(0.1)) v += chance(0.5) ? "\nbox.width = 3" : " trailing";
    return v;
  }

 private:
  std::mt19937_64 rng_;
};

// Runs `shaker ARGS` in-process; returns the exit status and what it wrote to stderr.
int run_cli(const std::vector<std::string>& args, std::string& err) {
  std::ostringstream out, errs;
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  auto* old_err = std::cerr.rdbuf(errs.rdbuf());
  const int rc = shaker::cli_main(args);
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  err = errs.str();
  return rc;
}

std::size_t cases() {
  const char* env = std::getenv("SHAKER_FUZZ_CASES");
  return env ? static_cast<std::size_t>(std::strtoull(env, nullptr, 10)) : 200;
}

TEST(InputFuzz, EveryFailureIsExitTwoWithFileAndKey) {
  const std::vector<std::string> base = seeds();
  ASSERT_FALSE(base.empty());
  const fs::path dir = fs::temp_directory_path() / ("shaker_fuzz_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string file = (dir / "fuzz.toml").string();
  // Each line: "error: FILE: " or "error: --set: KEY: " or "error: command line: OPTION: ".
  const std::regex line_re("^error: (" + std::regex_replace(file, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                           "|--set|command line): .+");
  Fuzzer f(20261219);
  const std::size_t n = cases();
  std::size_t valid = 0, refused = 0;
  for (std::size_t c = 0; c < n; ++c) {
    // A third of the cases keep a valid scene and vary only --set, so that valid scenes reach the
    // setup checks too.
    const std::string& b = base[f.pick(base.size())];
    std::string text = f.chance(0.05) ? f.line() + "\n" + f.line() : f.chance(0.33) ? b : f.mutate(b);
    if (f.chance(0.02)) text = f.mutate(text) + text;
    {
      std::ofstream o(file, std::ios::binary | std::ios::trunc);
      o << text;
    }
    std::vector<std::string> args = {"check", file};
    for (std::size_t k = f.pick(4); k > 0; --k) args.insert(args.end(), {"--set", f.key() + "=" + f.set_value()});
    std::string err;
    const int rc = run_cli(args, err);
    if (rc == 0) {
      ++valid;
      continue;
    }
    ++refused;
    ASSERT_EQ(rc, 2) << "case " << c << ": exit " << rc << "\n" << err << "\n--- scene:\n" << text;
    std::stringstream lines(err);
    std::size_t count = 0;
    for (std::string l; std::getline(lines, l);) {
      ++count;
      EXPECT_TRUE(std::regex_search(l, line_re)) << "case " << c << ": line \"" << l << "\"\n--- scene:\n" << text;
    }
    EXPECT_GE(count, 1u) << "case " << c << ": exit 2 without a message";
    EXPECT_LE(count, shaker::kMaxDiagnosticsLines) << "case " << c;
    if (::testing::Test::HasFailure()) break;
  }
  fs::remove_all(dir);
  // The mutations must reach both outcomes, or the fuzz tests little.
  EXPECT_GT(valid, 0u);
  EXPECT_GT(refused, n / 2);
  std::cout << n << " cases: " << valid << " valid, " << refused << " refused\n";
}

}  // namespace
