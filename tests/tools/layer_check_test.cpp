// layer_check_test.cpp — the layer check (tools/layer_check) on a small planted tree:
// a lower layer including a higher one, an unrelated include and an unlisted header are
// caught; includes down the links (directly or through them) pass.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tools/layer_check/layer_check.h"

namespace fs = std::filesystem;
using namespace sds::tools;

namespace {

struct Tree {
  fs::path root = fs::path(testing::TempDir()) / "layer_check_tree";
  Tree() {
    fs::remove_all(root);
    file("low/low.h", "#pragma once\n");
    file("low/low.cpp", "#include \"low/low.h\"\n#include <vector>\n");
    file("mid/mid.h", "#pragma once\n#include \"low/low.h\"\n");
    file("mid/mid.cpp", "#include \"mid/mid.h\"\n");
    file("top/top.cpp", "#include \"mid/mid.h\"\n#include \"low/low.h\"  // through mid\n");
    file("side/side.h", "#pragma once\n");
  }
  ~Tree() { fs::remove_all(root); }
  void file(const std::string& p, const std::string& text) {
    fs::create_directories((root / p).parent_path());
    std::ofstream(root / p) << text;
  }
  std::string manifest() const {
    const std::string r = root.string();
    return "target low\ndir " + r + "/low\nsources low.h;low.cpp\nlinks warnings\nforbid cairo\n"
           "target mid\ndir " + r + "/mid\nsources mid.h;mid.cpp\nlinks low\n"
           "target top\ndir " + r + "/top\nsources top.cpp\nlinks mid;cairo\n"
           "target side\ndir " + r + "/side\nsources " + r + "/side/side.h\nlinks\n";
  }
  std::vector<std::string> check() const {
    std::vector<std::string> v;
    for (const auto& x : check_layers(read_manifest(manifest()), root, root / "build")) v.push_back(x.text);
    return v;
  }
};

}  // namespace

TEST(LayerCheck, IncludesDownTheLinksPass) {
  Tree t;
  EXPECT_TRUE(t.check().empty()) << t.check()[0];
}

TEST(LayerCheck, ALowerLayerIncludingAHigherOneFails) {
  Tree t;
  t.file("low/low.cpp", "#include \"low/low.h\"\n#include \"mid/mid.h\"\n");
  const auto v = t.check();
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0], "low/low.cpp:2: low includes \"mid/mid.h\" of mid, which low does not link");
}

TEST(LayerCheck, AnUnrelatedIncludeFails) {
  Tree t;
  t.file("mid/mid.cpp", "#include \"mid/mid.h\"\n  #  include \"side/side.h\"\n");
  const auto v = t.check();
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0], "mid/mid.cpp:2: mid includes \"side/side.h\" of side, which mid does not link");
}

TEST(LayerCheck, AHeaderThatNoTargetListsFails) {
  Tree t;
  t.file("mid/extra.h", "#pragma once\n");
  t.file("top/top.cpp", "#include \"mid/extra.h\"\n");
  const auto v = t.check();
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0], "top/top.cpp:1: top includes \"mid/extra.h\", which no target lists");
}

TEST(LayerCheck, AForbiddenLinkFailsEvenThroughAnotherTarget) {
  Tree t;
  std::string m = t.manifest();
  m.replace(m.find("links low\n"), 10, "links low;top\n");  // mid reaches cairo through top
  m += "target extra\ndir " + t.root.string() + "\nsources\nlinks mid\nforbid cairo\n";
  const auto v = check_layers(read_manifest(m), t.root, t.root / "build");
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].text, "extra: links cairo (through its links), which it must not");
}

TEST(LayerCheck, ABadManifestLineSaysWhere) {
  try {
    read_manifest("target a\nsauces x.cpp\n", "layers.txt");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "layers.txt:2: unknown key 'sauces' (target, dir, sources, links, forbid)");
  }
}
