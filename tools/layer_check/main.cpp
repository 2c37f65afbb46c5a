// main.cpp — `sds_layer_check LAYERS.txt SOURCE_DIR BUILD_DIR`: the CTest `layers`
// (tools/layer_check/layer_check.h). Prints every violation; exit status 1 if any.
#include <fstream>
#include <iostream>
#include <sstream>

#include "tools/layer_check/layer_check.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: sds_layer_check LAYERS.txt SOURCE_DIR BUILD_DIR\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << argv[1] << ": cannot read the layer manifest (written by CMake at generate time)\n";
    return 2;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    const sds::tools::Manifest m = sds::tools::read_manifest(ss.str(), argv[1]);
    const auto bad = sds::tools::check_layers(m, argv[2], argv[3]);
    for (const auto& v : bad) std::cerr << v.text << '\n';
    std::size_t files = 0;
    for (const auto& t : m.targets) files += t.sources.size();
    std::cout << m.targets.size() << " layer targets, " << files << " files, " << bad.size() << " violations\n";
    return bad.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
}
