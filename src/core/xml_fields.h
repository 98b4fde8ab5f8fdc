// Strict reading of an XML element's attributes for the artifacts (panels.xml, book.xml): each
// attribute is claimed by name and checked for its type and range, and an attribute nobody
// claimed is an error naming the nearest known one, at the element's line.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/error.h"

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace gamecomic {

class XmlFields {
 public:
  XmlFields(const tinyxml2::XMLElement& element, const std::string& file);

  const FileLoc& loc() const { return loc_; }
  [[noreturn]] void fail(const std::string& message) const;

  std::string text(const char* name, const std::string& fallback = "");
  std::string required(const char* name);
  double number(const char* name, double fallback, double min = -1e300, double max = 1e300);
  double requiredNumber(const char* name, double min = -1e300, double max = 1e300);
  std::optional<double> optionalNumber(const char* name, double min = -1e300, double max = 1e300);
  long long integer(const char* name, long long fallback, long long min, long long max);
  long long requiredInteger(const char* name, long long min, long long max);
  bool flag(const char* name, bool fallback);  // "1" or "0"
  // One of the allowed words; returns its index.
  int choice(const char* name, const std::vector<std::string>& allowed, int fallback);
  // Throws for the first attribute nobody claimed.
  void finish() const;

 private:
  const char* find(const char* name);
  std::string badValue(const char* name, const std::string& value,
                       const std::string& expected) const;
  double parseNumber(const char* name, const char* value, double min, double max) const;

  const tinyxml2::XMLElement& element_;
  FileLoc loc_;
  std::vector<std::string> claimed_;
};

// The checks of the file's text that come before any parse (see parseXmlDocument): returns the
// text as UTF-8, which is `original` or, for UTF-16, `converted`. Throws InputError at the line.
const std::string& checkedXmlText(const std::string& original, std::string& converted,
                                  const std::string& file);

// Whether a format holds text between its tags (a balloon's words) or only in attributes.
enum class XmlText { kAllowed, kRefused };

// Parses a whole XML file into document and returns its root element. Strict: the file is XML
// 1.0 in UTF-8 (or UTF-16 that starts with a byte order mark, read as the UTF-8 it stands for;
// no other declared encoding), with no control character or character reference XML cannot
// hold, one root, no DOCTYPE, no CDATA, and no text between tags when `text` refuses it. An
// empty file, malformed XML (at the line tinyxml2 stopped) and each of those are InputErrors at
// their line of file.
const tinyxml2::XMLElement& parseXmlDocument(tinyxml2::XMLDocument& document,
                                             const std::string& text, const std::string& file,
                                             XmlText allowed = XmlText::kAllowed);

// Throws an InputError for the first child element of parent not named in allowed.
void rejectUnknownChildren(const tinyxml2::XMLElement& parent, const std::string& file,
                           const std::vector<std::string>& allowed);

}  // namespace gamecomic
