#include "core/svg_ids.h"

#include <map>

namespace gamecomic {

std::string canonicalSvgIds(const std::string& svg) {
  static const char* const kPrefixes[] = {"image", "surface", "source", "pattern", "clip", "mask"};
  std::map<std::string, std::string> renamed;
  std::map<std::string, int> counts;
  std::string out;
  out.reserve(svg.size());
  size_t i = 0;
  while (i < svg.size()) {
    const char c = svg[i];
    out += c;
    ++i;
    if (c != '"' && c != '#') continue;
    for (const char* prefix : kPrefixes) {
      const size_t length = std::char_traits<char>::length(prefix);
      if (svg.compare(i, length, prefix) != 0) continue;
      size_t end = i + length;
      while (end < svg.size() && svg[end] >= '0' && svg[end] <= '9') ++end;
      if (end == i + length || end >= svg.size() || (svg[end] != '"' && svg[end] != ')')) break;
      const std::string id = svg.substr(i, end - i);
      auto found = renamed.find(id);
      if (found == renamed.end()) {
        found = renamed.emplace(id, prefix + std::to_string(++counts[prefix])).first;
      }
      out += found->second;
      i = end;
      break;
    }
  }
  return out;
}

}  // namespace gamecomic
