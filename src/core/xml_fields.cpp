// Strict attribute reading for the XML artifacts.
#include "core/xml_fields.h"

#include <tinyxml2.h>

#include <algorithm>

#include "core/text.h"

namespace gamecomic {

XmlFields::XmlFields(const tinyxml2::XMLElement& element, const std::string& file)
    : element_(element), loc_{file, element.GetLineNum()} {}

void XmlFields::fail(const std::string& message) const { throw InputError(loc_, message); }

const char* XmlFields::find(const char* name) {
  claimed_.emplace_back(name);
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
    fail(std::string("<") + element_.Name() + "> attribute '" + name + "' is '" + value +
         "', expected " + range);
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
    fail(std::string("<") + element_.Name() + "> attribute '" + name + "' is '" + value +
         "', expected a whole number from " + std::to_string(min) + " to " + std::to_string(max));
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
  fail(std::string("<") + element_.Name() + "> attribute '" + name + "' is '" + text +
       "', expected 0 or 1");
}

int XmlFields::choice(const char* name, const std::vector<std::string>& allowed, int fallback) {
  const char* value = find(name);
  if (!value) return fallback;
  const auto found = std::find(allowed.begin(), allowed.end(), value);
  if (found == allowed.end()) {
    fail(std::string("<") + element_.Name() + "> attribute '" + name + "' is '" + value +
         "', expected one of " + join(allowed, ", ") + didYouMean(value, allowed));
  }
  return static_cast<int>(found - allowed.begin());
}

void XmlFields::finish() const {
  for (const auto* attribute = element_.FirstAttribute(); attribute; attribute = attribute->Next()) {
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
    throw InputError(FileLoc{file, child->GetLineNum()},
                     "unknown element <" + name + "> in <" + parent.Name() + ">" +
                         didYouMean(name, allowed));
  }
}

}  // namespace gamecomic
