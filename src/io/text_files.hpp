// Small text outputs, each written atomically: a temporary file in the same folder, then rename,
// so a reader (or a crash) never sees half a file.
#pragma once
#include <string>

namespace geosph {

void write_file_atomically(const std::string& path, const std::string& content);
std::string json_escape(const std::string& s);

}  // namespace geosph
