// layer_check.h — the CMake targets are the layers: a file may include the headers of
// its own target and of the targets it links (directly or through them), nothing else.
//
//   Manifest m = read_manifest(text);      // written by CMake (file(GENERATE), layers.txt)
//   auto bad = check_layers(m, "/src", "/src/build");
//   bad[0].text == "emulator/cpu.cpp:7: sds_cpu includes \"listings/reproduce.h\" of
//                   sds_listings, which sds_cpu does not link"
//
// The manifest names every layer target with its folder, its files (headers included)
// and what it links, as CMake knows them, so ownership is never a second table:
//   target sds_cpu
//   dir /src/emulator
//   sources isa.h;isa.cpp;cpu.h;cpu.cpp
//   links sds_warnings
//   forbid PkgConfig::CAIRO                 (optional: must not be linked, even indirectly)
// An include is `#include "PATH"`, PATH taken from the source root (then from the
// including file's folder). A project file under the root that no target lists is an
// error too (its layer would be unknown); the build folder is not looked at.
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace sds::tools {

struct LayerTarget {
  std::string name;
  std::filesystem::path dir;
  std::vector<std::string> sources;  // as CMake lists them: relative to dir, or absolute
  std::vector<std::string> links;    // LINK_LIBRARIES: layer targets and others (Cairo ...)
  std::vector<std::string> forbid;   // link items that must not be in its closure
};

struct Manifest {
  std::vector<LayerTarget> targets;
};

// Parses the manifest; throws std::runtime_error("layers.txt:N: ...") on a bad line.
Manifest read_manifest(const std::string& text, const std::string& name = "layers.txt");

struct LayerViolation {
  std::string text;  // "file:line: what" (file relative to the root)
};

// Every include that crosses the layers the wrong way, every forbidden link.
std::vector<LayerViolation> check_layers(const Manifest& m, const std::filesystem::path& root,
                                         const std::filesystem::path& build_dir);

}  // namespace sds::tools
