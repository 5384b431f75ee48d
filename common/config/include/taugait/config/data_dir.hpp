// Where taugait's data are (configs/, scripts/): "<prefix>/share/taugait" beside an installed
// binary ("<prefix>/bin/taugait", found through /proc/self/exe) or an installed Python module
// ("<prefix>/lib/python3.X/dist-packages/taugait/_taugait.so", found through dladdr), else the
// source tree the binary was built from (a build tree; the development fallback).
#pragma once

#include <filesystem>

namespace taugait::config {

std::filesystem::path data_dir();

}  // namespace taugait::config
