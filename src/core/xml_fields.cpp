// Strict attribute reading for the XML artifacts.
#include "core/xml_fields.h"

#include <tinyxml2.h>

#include <algorithm>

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
  const char* value = element_.Attribute(name);
  if (value) {
    if (const std::string problem = attributeTextProblem(element_, name, value); !problem.empty())
      fail(problem);
  }
  return value;
}

std::string attributeTextProblem(const tinyxml2::XMLElement& element, const char* name,
                                 const char* value) {
  const std::string problem = textProblem(value);
  return problem.empty()
             ? problem
             : std::string("attribute '") + name + "' of <" + element.Name() + "> holds " + problem;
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

const tinyxml2::XMLElement& parseXmlDocument(tinyxml2::XMLDocument& document,
                                             const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError({file, 0}, "the file is empty");
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError({file, document.ErrorLineNum()},
                     "malformed XML: " + xmlErrorText(document.ErrorID()));
  }
  const tinyxml2::XMLElement* root = document.RootElement();
  if (!root) throw InputError({file, 0}, "no root element");
  return *root;
}

}  // namespace gamecomic
