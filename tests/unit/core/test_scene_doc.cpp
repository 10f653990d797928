// docs/scene.md is the page generated from the settings table, word for word.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "core/scene_doc.hpp"

TEST(SceneDoc, CommittedPageIsTheGeneratedOne) {
  std::ifstream in(SHAKER_SCENE_DOC, std::ios::binary);
  ASSERT_TRUE(in) << "cannot read " << SHAKER_SCENE_DOC;
  std::stringstream committed;
  committed << in.rdbuf();
  const std::string generated = shaker::scene_reference_page();
  if (committed.str() == generated) return;
  std::istringstream a(committed.str()), b(generated);
  std::string la, lb;
  int line = 1;
  while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++line;
  ADD_FAILURE() << "docs/scene.md differs from the page generated from core/scene_table.cpp (first at line " << line
                << "): regenerate with `build/shaker-docs scene > docs/scene.md`";
}
