// shaker-docs: prints a reference page generated from the code's tables, e.g.
// `build/shaker-docs scene > docs/scene.md`. Not installed for users; unit tests check the
// committed pages against the same functions.
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "core/scene_doc.hpp"
#include "coupling/output_schema.hpp"

namespace {

// One entry per generated page: the subcommand and the function that writes the page.
const std::vector<std::pair<std::string, std::string (*)()>> kPages = {
    {"scene", shaker::scene_reference_page},
    {"output", shaker::output_reference_page},
    {"python", shaker::output_python_schema},
};

}  // namespace

int main(int argc, char** argv) {
  const std::string page = argc == 2 ? argv[1] : "";
  for (const auto& [name, make] : kPages) {
    if (name == page) {
      std::cout << make();
      return 0;
    }
  }
  std::cerr << "usage: shaker-docs PAGE (scene > docs/scene.md, output > docs/output.md, python > studies/shaker_output.py); PAGE one of:";
  for (const auto& p : kPages) std::cerr << " " << p.first;
  std::cerr << "\n";
  return 2;
}
