// Argument parsing and dispatch for `shaker run | check | resume`; exit codes 0 / 1 / 2.
#include "app/cli.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <new>
#include <set>

#include "core/errors.hpp"
#include "core/scene.hpp"
#include "core/scene_check.hpp"
#include "core/version.hpp"
#include "coupling/driver.hpp"
#include "coupling/dsmc_setup.hpp"
#include "coupling/setup_check.hpp"

namespace shaker {

namespace {

const char* kMainHelp =
    "shaker: event-driven MD, DSMC and continuum solvers (and, as it lands, the hybrid) of a vibrated\n"
    "granular gas (Moon, Swift & Swinney).\n\n"
    "usage:\n"
    "  shaker run SCENE.toml [-o OUT.h5] [--set KEY=VALUE]... [--force] [--quiet]\n"
    "  shaker check SCENE.toml [--set KEY=VALUE]...\n"
    "  shaker resume CHECKPOINT.h5 [-o OUT.h5] [--force] [--quiet]\n"
    "  shaker --help | COMMAND --help | --version\n\n"
    "Before any work, run checks the scene and options as `shaker check` does (see check --help).\n"
    "exit status: 0 success, 2 invalid input (scene, option, file), 1 any other failure or an\n"
    "interrupted run (a checkpoint is written; continue it with `shaker resume`).\n"
    "Guarantees (run and resume): every output path is checked and locked before the first event;\n"
    "SIGINT/SIGTERM checkpoint the last stop within about a second; checkpoints carry a checksum\n"
    "that resume verifies; --force replaces only regular files. Details: shaker run --help.\n"
    "Scene keys: docs/scene.md. Output layout: docs/output.md.\n";

const char* kRunHelp =
    "usage: shaker run SCENE.toml [-o OUT.h5] [--set KEY=VALUE]... [--force] [--quiet]\n\n"
    "Runs the scene and writes the result (HDF5) to OUT.h5 (default: the scene's name with .h5).\n"
    "  -o, --output OUT.h5   result file; an existing file is kept unless --force\n"
    "  --set KEY=VALUE       override one scene key, e.g. --set grains.restitution=0.85\n"
    "  --force               overwrite an existing result file\n"
    "  --quiet               no progress on stderr\n"
    "  --stop-after N        testing aid: stop as if interrupted after N schedule stops\n"
    "  --interrupt-after N   testing aid: act as on SIGINT at the N-th grain collision\n"
    "Checkpoints go to OUT.checkpoint.h5 every run.checkpoint_every cycles and on SIGINT/SIGTERM.\n\n"
    "Before the first event: OUT.h5 and OUT.checkpoint.h5 are checked (their folder exists and takes\n"
    "a new file; each is a regular file or nothing, never a directory or a device) and OUT.lock is\n"
    "held for the run's lifetime, so a second run on the same output is refused (exit 2).\n"
    "--force may replace a regular OUT.h5 and the waiting checkpoint of an earlier, interrupted run;\n"
    "nothing else, and without it a waiting checkpoint is never deleted.\n"
    "SIGINT/SIGTERM: within about a second the run writes a checkpoint of its last stop and exits 1;\n"
    "a second signal exits at once (128 + signal), removing its temporary and lock files. A\n"
    "checkpoint holds a checksum over its state and scene. Temporary files (OUT.h5.tmp-PID) never\n"
    "outlive a failed run. Mode hydro keeps no checkpoint: an interrupt ends it, nothing written.\n";

const char* kCheckHelp =
    "usage: shaker check SCENE.toml [--set KEY=VALUE]...\n\n"
    "Validates the scene; prints the resolved scene (defaults filled in) and derived figures\n"
    "(V_max, a_max/g, grains per area, layer depth, units, expected cost); in dsmc mode also\n"
    "warnings about the [dsmc] knobs (time step, cells). Exit 0 when valid.\n\n"
    "It applies every check `shaker run` applies before its first event: the scene file (a regular\n"
    "file, at most 4 MiB, nested at most 16 levels), each key and --set value (one TOML value each),\n"
    "the cross-key rules, the initial lattice below the lid, the cell grids and memory bounds, and in\n"
    "hydro mode its input files. A refusal is exit 2 with lines `error: FILE: KEY: ...` (FILE is\n"
    "--set for a value given there), at most 20 and a count of the rest. Details: docs/scene.md,\n"
    "\"Checked before a run\".\n";

const char* kResumeHelp =
    "usage: shaker resume CHECKPOINT.h5 [-o OUT.h5] [--force] [--quiet]\n\n"
    "Continues an interrupted run from its checkpoint; the finished output equals that of an\n"
    "uninterrupted run (same events). The result goes beside the checkpoint, under the original\n"
    "run's file name, unless -o is given. Before any computing: the checkpoint's checksum (over its\n"
    "state and scene), its solver, grains and time against its stored scene are verified (a refusal\n"
    "names the checkpoint, exit 2), and the output is checked and locked as for `shaker run`.\n";

struct Args {
  std::string command;
  std::string input;
  std::string output;
  std::vector<Override> overrides;
  bool force = false, quiet = false, help = false;
  std::int64_t stop_after = -1, interrupt_after = -1;
};

Args parse(const std::vector<std::string>& a) {
  Args r;
  r.command = a.at(0);
  // Every option but --set at most once: with two -o, which one was meant?
  std::set<std::string> seen;
  auto once = [&](const std::string& name, const std::string& given) {
    if (!seen.insert(name).second)
      throw InputError("command line", name, "given twice (second: \"" + given + "\", allowed once)");
  };
  auto output = [&](const std::string& v, const std::string& given) {
    once("-o", given == "-o" || given == "--output" ? given + " " + v : given);
    if (v.empty()) throw InputError("command line", "-o", "needs a file path (given \"\")");
    if (v[0] == '-')  // "-o --force": the option was meant, not a file of that name
      throw InputError("command line", "-o", "needs a file path (given \"" + v + "\", an option; for a file of that name write ./" +
                                                 v + ")");
    // A folder is not a result file (the output checks of the run come later; this names the
    // mistake rather than calling it an existing file).
    std::error_code ec;
    if (v.back() == '/' || std::filesystem::is_directory(v, ec))
      throw InputError(v, "", "output path is a directory (given -o " + v + ", allowed a file path, e.g. " +
                                  (std::filesystem::path(v) / "out.h5").lexically_normal().string() + ")");
    return v;
  };
  for (std::size_t i = 1; i < a.size(); ++i) {
    const std::string& x = a[i];
    auto value = [&](const char* opt) -> std::string {
      if (i + 1 >= a.size()) throw InputError("command line", opt, "needs a value");
      return a[++i];
    };
    if (x == "-h" || x == "--help") r.help = true;
    else if (x == "-o" || x == "--output") r.output = output(value("-o"), x);
    else if (x.rfind("--output=", 0) == 0) r.output = output(x.substr(9), x);
    else if (x == "--set") r.overrides.push_back(parse_override(value("--set")));
    else if (x.rfind("--set=", 0) == 0) r.overrides.push_back(parse_override(x.substr(6)));
    else if (x == "--force") once("--force", x), r.force = true;
    else if (x == "--quiet" || x == "-q") once("--quiet", x), r.quiet = true;
    else if (x == "--stop-after" || x == "--interrupt-after") {
      once(x.c_str(), x);
      const std::string v = value(x.c_str());
      std::int64_t& n = x == "--stop-after" ? r.stop_after : r.interrupt_after;
      try {
        std::size_t pos = 0;
        n = std::stoll(v, &pos);
        if (pos != v.size() || n < 0) throw std::invalid_argument(v);
      } catch (const std::out_of_range&) {
        throw InputError("command line", x, "out of range (given \"" + v + "\", allowed 0 <= value <= " +
                                                std::to_string(std::numeric_limits<std::int64_t>::max()) + ")");
      } catch (const std::exception&) {
        throw InputError("command line", x, "must be a whole number >= 0 (given \"" + v + "\")");
      }
    } else if (!x.empty() && x[0] == '-') {
      throw InputError("command line", x, "unknown option (see shaker " + r.command + " --help)");
    } else if (r.input.empty()) r.input = x;
    else throw InputError("command line", x, "unexpected argument (one input file is allowed)");
  }
  return r;
}

std::string default_output(const std::string& scene_path) {
  std::filesystem::path p(scene_path);
  return p.replace_extension(".h5").filename().string();
}

}  // namespace

int cli_main(const std::vector<std::string>& argv) {
  try {
    if (argv.empty() || argv[0] == "--help" || argv[0] == "-h" || argv[0] == "help") {
      std::cout << kMainHelp;
      return argv.empty() ? 2 : 0;
    }
    if (argv[0] == "--version") {
      std::cout << "shaker " << version() << "\n";
      return 0;
    }
    const std::string& cmd = argv[0];
    if (cmd != "run" && cmd != "check" && cmd != "resume") {
      const std::string near = nearest(cmd, {"run", "check", "resume"});
      throw InputError("command line", cmd,
                       "unknown command (allowed: run, check, resume)" +
                           (near.empty() ? std::string() : "; did you mean \"" + near + "\"?"));
    }
    const Args a = parse(argv);
    if (a.help) {
      std::cout << (cmd == "run" ? kRunHelp : cmd == "check" ? kCheckHelp : kResumeHelp);
      return 0;
    }
    if (a.input.empty()) throw InputError("command line", cmd, "needs an input file (see shaker " + cmd + " --help)");
    if (cmd == "check") {
      if (!a.output.empty() || a.force || a.stop_after >= 0 || a.interrupt_after >= 0)
        throw InputError("command line", cmd, "check takes only SCENE.toml and --set");
      const Scene s = load_scene(a.input, a.overrides);
      require_setup(s);  // what run would refuse, check refuses too
      std::cout << check_report(s);
      // DSMC knobs against the scene's own figures (warnings only: the scene is valid).
      for (const std::string& w : knob_warnings(s)) std::cout << "# warning: " << w << "\n";
      return 0;
    }
    RunOptions opt;
    opt.overwrite = a.force;
    opt.quiet = a.quiet;
    opt.stop_after = a.stop_after;
    opt.interrupt_after = a.interrupt_after;
    if (cmd == "run") {
      const Scene s = load_scene(a.input, a.overrides);
      require_setup(s);
      opt.output = a.output.empty() ? default_output(a.input) : a.output;
      return run_scene(s, opt);
    }
    if (!a.overrides.empty()) throw InputError("command line", "--set", "resume continues the scene as it was");
    opt.output = a.output;
    return resume_run(a.input, opt);
  } catch (const InputError& e) {
    std::cerr << e.report() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace shaker
