// Strict attribute reading for the XML artifacts.
#include "core/xml_fields.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "core/text.h"

namespace gamecomic {

XmlFields::XmlFields(const tinyxml2::XMLElement& element, const std::string& file)
    : element_(element), loc_{file, element.GetLineNum()} {}

void XmlFields::fail(const std::string& message) const { throw InputError(loc_, message); }

std::string XmlFields::badValue(const char* name, const std::string& value,
                                const std::string& expected) const {
  return std::string("attribute '") + name + "' of <" + element_.Name() + "> must be " + expected +
         ", not '" + value + "'";
}

const char* XmlFields::find(const char* name) {
  claimed_.emplace_back(name);
  // Its text was checked with the whole file (parseXmlDocument).
  return element_.Attribute(name);
}

std::string XmlFields::text(const char* name, const std::string& fallback) {
  const char* value = find(name);
  return value ? std::string(value) : fallback;
}

std::string XmlFields::required(const char* name) {
  const char* value = find(name);
  if (!value) fail(std::string("missing attribute '") + name + "' in <" + element_.Name() + ">");
  return value;
}

double XmlFields::parseNumber(const char* name, const char* value, double min, double max) const {
  const auto parsed = parseFiniteNumber(value);
  if (!parsed || *parsed < min || *parsed > max) {
    std::string range = "a finite number";
    if (min > -1e300 && max < 1e300) {
      range = "a number from " + formatNumber(min) + " to " + formatNumber(max);
    } else if (min > -1e300) {
      range = "a number of at least " + formatNumber(min);
    }
    fail(badValue(name, value, range));
  }
  return *parsed;
}

double XmlFields::number(const char* name, double fallback, double min, double max) {
  const char* value = find(name);
  return value ? parseNumber(name, value, min, max) : fallback;
}

double XmlFields::requiredNumber(const char* name, double min, double max) {
  const std::string value = required(name);
  return parseNumber(name, value.c_str(), min, max);
}

std::optional<double> XmlFields::optionalNumber(const char* name, double min, double max) {
  const char* value = find(name);
  if (!value) return std::nullopt;
  return parseNumber(name, value, min, max);
}

long long XmlFields::integer(const char* name, long long fallback, long long min, long long max) {
  const char* value = find(name);
  if (!value) return fallback;
  const auto parsed = parseInteger(value);
  if (!parsed || *parsed < min || *parsed > max) {
    fail(badValue(name, value,
                  "a whole number from " + std::to_string(min) + " to " + std::to_string(max)));
  }
  return *parsed;
}

long long XmlFields::requiredInteger(const char* name, long long min, long long max) {
  required(name);
  return integer(name, 0, min, max);
}

bool XmlFields::flag(const char* name, bool fallback) {
  const char* value = find(name);
  if (!value) return fallback;
  const std::string text(value);
  if (text == "1") return true;
  if (text == "0") return false;
  fail(badValue(name, text, "0 or 1"));
}

int XmlFields::choice(const char* name, const std::vector<std::string>& allowed, int fallback) {
  const char* value = find(name);
  if (!value) return fallback;
  const auto found = std::find(allowed.begin(), allowed.end(), value);
  if (found == allowed.end()) {
    fail(badValue(name, value, "one of " + join(allowed, ", ")) + didYouMean(value, allowed));
  }
  return static_cast<int>(found - allowed.begin());
}

void XmlFields::finish() const {
  for (const auto* attribute = element_.FirstAttribute(); attribute;
       attribute = attribute->Next()) {
    const std::string name = attribute->Name();
    if (std::find(claimed_.begin(), claimed_.end(), name) != claimed_.end()) continue;
    fail("unknown attribute '" + name + "' in <" + element_.Name() + ">" +
         didYouMean(name, claimed_));
  }
}

void rejectUnknownChildren(const tinyxml2::XMLElement& parent, const std::string& file,
                           const std::vector<std::string>& allowed) {
  for (const auto* child = parent.FirstChildElement(); child; child = child->NextSiblingElement()) {
    const std::string name = child->Name();
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    throw InputError(
        FileLoc{file, child->GetLineNum()},
        "unknown element <" + name + "> in <" + parent.Name() + ">" + didYouMean(name, allowed));
  }
}

namespace {

std::string xmlErrorText(tinyxml2::XMLError error) {
  switch (error) {
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      return "an element that starts here is not closed, or closed by the wrong tag";
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      return "an element that starts here is cut off or badly formed";
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      return "an attribute here is badly formed (unquoted, unterminated or repeated)";
    case tinyxml2::XML_ERROR_PARSING_TEXT:
      return "text here is badly formed";
    case tinyxml2::XML_ERROR_PARSING_CDATA:
      return "a CDATA section here is not closed";
    case tinyxml2::XML_ERROR_PARSING_COMMENT:
      return "a comment here is not closed";
    case tinyxml2::XML_ERROR_PARSING_DECLARATION:
      return "the XML declaration here is badly formed";
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN:
      return "a tag here cannot be parsed";
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      return "the document holds no element";
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
      return "elements are nested too deeply";
    default:
      return "the XML cannot be parsed";
  }
}

}  // namespace

namespace {

int lineAt(const std::string& text, size_t offset) {
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

void appendUtf8(std::string& out, unsigned code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code >> 18));
    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

// A file that starts with a UTF-16 byte order mark, in UTF-8; an InputError at the line of a
// surrogate without its pair or an odd byte at the end.
std::string utf8FromUtf16(const std::string& text, bool bigEndian, const std::string& file) {
  std::string out;
  out.reserve(text.size() / 2);
  int line = 1;
  auto unit = [&](size_t i) {
    const auto a = static_cast<unsigned char>(text[i]);
    const auto b = static_cast<unsigned char>(text[i + 1]);
    return bigEndian ? (a << 8 | b) : (b << 8 | a);
  };
  if (text.size() % 2 != 0) throw InputError({file, 0}, "UTF-16 that ends in half a character");
  for (size_t i = 2; i < text.size(); i += 2) {
    unsigned code = static_cast<unsigned>(unit(i));
    if (code >= 0xD800 && code <= 0xDBFF && i + 3 < text.size()) {
      const auto low = static_cast<unsigned>(unit(i + 2));
      if (low >= 0xDC00 && low <= 0xDFFF) {
        code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
        i += 2;
      }
    }
    if (code >= 0xD800 && code <= 0xDFFF)
      throw InputError({file, line}, "UTF-16 with a surrogate that has no pair");
    if (code == '\n') ++line;
    appendUtf8(out, code);
  }
  return out;
}

// The encoding the XML declaration names, "" when it names none.
std::string declaredEncoding(const std::string& text) {
  const size_t start = text.rfind("<?xml", 0) == 0               ? 0
                       : text.rfind("\xEF\xBB\xBF<?xml", 0) == 0 ? 3
                                                                 : std::string::npos;
  if (start == std::string::npos) return "";
  const size_t end = text.find("?>", start);
  const size_t key = text.find("encoding", start);
  if (end == std::string::npos || key == std::string::npos || key > end) return "";
  const size_t open = text.find_first_of("\"'", key);
  if (open == std::string::npos || open > end) return "";
  const size_t close = text.find(text[open], open + 1);
  if (close == std::string::npos || close > end) return "";
  std::string name = text.substr(open + 1, close - open - 1);
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}

bool isXmlChar(unsigned long code) {
  return code == 0x9 || code == 0xA || code == 0xD || (code >= 0x20 && code <= 0xD7FF) ||
         (code >= 0xE000 && code <= 0xFFFD) || (code >= 0x10000 && code <= 0x10FFFF);
}

// One character reference at i ("&#…;" or "&#x…;") stands for a character XML 1.0 holds.
void checkReference(const std::string& text, size_t i, const std::string& file) {
  const bool hex = i + 2 < text.size() && text[i + 2] == 'x';
  const size_t digits = i + (hex ? 3 : 2);
  const size_t end = text.find(';', digits);
  if (end == std::string::npos || end == digits || end - digits > 8) {
    throw InputError({file, lineAt(text, i)},
                     "a character reference that is not &#DIGITS; or &#xHEX;");
  }
  unsigned long code = 0;
  for (size_t k = digits; k < end; ++k) {
    const char c = text[k];
    const int value = c >= '0' && c <= '9'          ? c - '0'
                      : hex && c >= 'a' && c <= 'f' ? c - 'a' + 10
                      : hex && c >= 'A' && c <= 'F' ? c - 'A' + 10
                                                    : -1;
    if (value < 0) {
      throw InputError({file, lineAt(text, i)},
                       "a character reference that is not &#DIGITS; or &#xHEX;");
    }
    code = code * (hex ? 16 : 10) + static_cast<unsigned long>(value);
  }
  if (!isXmlChar(code)) {
    char name[16];
    std::snprintf(name, sizeof name, "U+%04lX", code);
    throw InputError({file, lineAt(text, i)}, "the character reference " +
                                                  text.substr(i, end - i + 1) + " stands for " +
                                                  name + ", a character XML 1.0 cannot hold");
  }
}

// Character references outside comments stand for characters XML 1.0 holds.
void checkCharacterReferences(const std::string& text, const std::string& file) {
  std::vector<std::pair<size_t, size_t>> comments;  // [start, end) of each comment, in order
  for (size_t open = text.find("<!--"); open != std::string::npos;
       open = text.find("<!--", open + 4)) {
    const size_t close = text.find("-->", open + 4);
    if (close == std::string::npos) {
      comments.push_back({open, text.size()});  // the parser says what is wrong
      break;
    }
    comments.push_back({open, close + 3});
    open = close;
  }
  size_t comment = 0;
  for (size_t i = text.find("&#"); i != std::string::npos; i = text.find("&#", i + 2)) {
    while (comment < comments.size() && comments[comment].second <= i) ++comment;
    if (comment < comments.size() && comments[comment].first <= i) continue;
    checkReference(text, i, file);
  }
}

bool isBlank(const char* text) {
  for (; text && *text; ++text) {
    if (*text != ' ' && *text != '\t' && *text != '\n' && *text != '\r') return false;
  }
  return true;
}

// One root element and nothing but elements, comments and blanks: no DOCTYPE, no text or CDATA.
void checkTree(const tinyxml2::XMLDocument& document, const std::string& file, XmlText text) {
  const tinyxml2::XMLElement* root = nullptr;
  for (const tinyxml2::XMLNode* node = document.FirstChild(); node; node = node->NextSibling()) {
    if (node->ToUnknown()) {
      throw InputError(
          {file, node->GetLineNum()},
          "a DOCTYPE or other declaration; this format has none (no DTD, no entities)");
    }
    if (const auto* text = node->ToText(); text && !isBlank(text->Value()))
      throw InputError({file, node->GetLineNum()}, "text outside the root element");
    if (const auto* element = node->ToElement()) {
      if (root) {
        throw InputError({file, node->GetLineNum()}, std::string("a second root element <") +
                                                         element->Name() + ">, after <" +
                                                         root->Name() + ">; a file holds one");
      }
      root = element;
    }
  }
  std::vector<const tinyxml2::XMLElement*> stack;
  if (root) stack.push_back(root);
  while (!stack.empty()) {
    const tinyxml2::XMLElement* element = stack.back();
    stack.pop_back();
    for (const tinyxml2::XMLNode* node = element->FirstChild(); node; node = node->NextSibling()) {
      if (const auto* child = node->ToElement()) {
        stack.push_back(child);
      } else if (const auto* words = node->ToText()) {
        if (words->CData() || (text == XmlText::kRefused && !isBlank(words->Value()))) {
          throw InputError({file, node->GetLineNum()},
                           std::string(words->CData() ? "CDATA" : "text") + " inside <" +
                               element->Name() + ">; this format keeps everything in attributes");
        }
      } else if (node->ToUnknown()) {
        throw InputError({file, node->GetLineNum()},
                         std::string("a declaration inside <") + element->Name() + ">");
      }
    }
  }
}

}  // namespace

const std::string& checkedXmlText(const std::string& original, std::string& converted,
                                  const std::string& file) {
  // UTF-16 with a byte order mark is read as the UTF-8 it stands for.
  const bool littleEndian = original.rfind("\xFF\xFE", 0) == 0;
  const bool bigEndian = original.rfind("\xFE\xFF", 0) == 0;
  if (littleEndian || bigEndian) converted = utf8FromUtf16(original, bigEndian, file);
  const std::string& bytes = littleEndian || bigEndian ? converted : original;
  if (bytes.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError({file, 0}, "the file is empty");
  const std::string encoding = declaredEncoding(bytes);
  const bool utf16 = encoding == "UTF-16" || encoding == "UTF-16LE" || encoding == "UTF-16BE";
  if (!encoding.empty() && encoding != "UTF-8" && !(utf16 && (littleEndian || bigEndian))) {
    throw InputError({file, 1},
                     "the file declares the encoding " + encoding +
                         "; this program reads UTF-8, or UTF-16 that starts with a byte order "
                         "mark (iconv -f " +
                         encoding + " -t UTF-8 converts it)");
  }
  if (const auto problem = findTextProblem(bytes)) {
    throw InputError({file, lineAt(bytes, problem->offset)},
                     "the file holds " + problem->what + " (XML 1.0 in UTF-8 cannot)");
  }
  checkCharacterReferences(bytes, file);
  return bytes;
}

const tinyxml2::XMLElement& parseXmlDocument(tinyxml2::XMLDocument& document,
                                             const std::string& original, const std::string& file,
                                             XmlText text) {
  std::string converted;
  const std::string& bytes = checkedXmlText(original, converted, file);
  if (document.Parse(bytes.data(), bytes.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError({file, document.ErrorLineNum()},
                     "malformed XML: " + xmlErrorText(document.ErrorID()));
  }
  checkTree(document, file, text);
  const tinyxml2::XMLElement* root = document.RootElement();
  if (!root) throw InputError({file, 0}, "no root element");
  return *root;
}

}  // namespace gamecomic
