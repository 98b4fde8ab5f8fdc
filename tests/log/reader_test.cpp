// The reader refuses each kind of bad input with the line that is wrong.
#include "log/reader.h"

#include <catch2/catch.hpp>

#include "support/test_paths.h"

using namespace gamecomic;

namespace {

const char* kHeader =
    "<?xml version=\"1.0\"?>\n"                                                 // 1
    "<gamelog format=\"gamecomic-log\" version=\"1\" tickrate=\"35\">\n"        // 2
    "  <world engine=\"doom\" wad=\"freedoom2.wad\" map=\"MAP01\"/>\n"          // 3
    "  <zone id=\"z1\" name=\"the hall\"/>\n"                                   // 4
    "  <entity id=\"green\" class=\"player\" x=\"0\" y=\"0\"/>\n"               // 5
    "  <entity id=\"m1\" class=\"monster\" kind=\"imp\" x=\"64\" y=\"0\"/>\n";  // 6

std::string withBody(const std::string& body) { return kHeader + body + "</gamelog>\n"; }

std::string errorOf(const std::string& text, const LogLimits& limits = {}) {
  try {
    parseSession(text, "s.xml", limits);
  } catch (const InputError& error) {
    return error.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("a well-formed log is read into a typed session") {
  const Session session = parseSession(
      withBody("  <tick t=\"10\">\n"
               "    <set e=\"green\" x=\"8.5\" angle=\"-90\"/>\n"
               "    <event kind=\"shoot\" a=\"green\" b=\"m1\" weapon=\"pistol\" spread=\"3\"/>\n"
               "  </tick>\n"),
      "s.xml");
  REQUIRE(session.entities.size() == 2);
  CHECK(session.entities[1].kind == "imp");
  CHECK(session.entities[0].name == "green");
  REQUIRE(session.ticks.size() == 1);
  CHECK(session.ticks[0].t == 10);
  CHECK(session.ticks[0].loc.line == 7);
  const Change& change = session.ticks[0].changes.at(0);
  CHECK(change.has(Attribute::kX));
  CHECK_FALSE(change.has(Attribute::kY));
  CHECK(change.values.x == 8.5);
  CHECK(change.values.angle == 270);  // angles are normalized to [0, 360)
  const Event& event = session.ticks[0].events.at(0);
  CHECK(event.a == 0);
  CHECK(event.b == 1);
  CHECK_FALSE(event.on);
  CHECK(event.extra.at("spread") == "3");
  CHECK(event.loc.line == 9);
}

TEST_CASE("a log may say when the session was played") {
  std::string text = withBody("");
  const std::string root = "tickrate=\"35\"";
  text.replace(text.find(root), root.size(), root + " date=\"2026-03-14T15:09:26\"");
  CHECK(parseSession(text, "s.xml").date == "2026-03-14T15:09:26");
  std::string bad = withBody("");
  bad.replace(bad.find(root), root.size(), root + " date=\"14/03/2026\"");
  CHECK(errorOf(bad) == "s.xml:2: date '14/03/2026' is not YYYY-MM-DD or YYYY-MM-DDThh:mm:ss");
}

TEST_CASE("an empty file is refused") {
  CHECK(errorOf("") == "s.xml: the file is empty, not a session log");
  CHECK(errorOf("  \n") == "s.xml: the file is empty, not a session log");
}

TEST_CASE("malformed XML is refused at its line") {
  CHECK(errorOf(withBody("  <tick t=\"1\">\n  </tik>\n")) ==
        "s.xml:8: malformed XML: an element is closed by the wrong tag here, or not closed");
  CHECK(errorOf(withBody("  <tick t=\"1\" t=\"2\"/>\n"))
            .rfind("s.xml:7: malformed XML: an attribute", 0) == 0);
}

TEST_CASE("a truncated file is refused") {
  const std::string whole =
      withBody("  <tick t=\"1\">\n    <set e=\"green\" x=\"1\"/>\n  </tick>\n");
  CHECK(errorOf(whole.substr(0, whole.size() / 2 + 20)).find("s.xml:") == 0);
  CHECK(errorOf(whole.substr(0, whole.size() / 2 + 20)).find("malformed XML") != std::string::npos);
}

TEST_CASE("the wrong root element is refused") {
  CHECK(errorOf("<comic/>\n") == "s.xml:1: the root element is <comic>, not <gamelog>");
}

TEST_CASE("the wrong format or version is refused") {
  CHECK(errorOf("<gamelog format=\"other\" version=\"1\"/>") ==
        "s.xml:1: format is 'other', not 'gamecomic-log'");
  CHECK(errorOf("<gamelog format=\"gamecomic-log\" version=\"2\"/>") ==
        "s.xml:1: log format version 2 is not supported (this program reads version 1)");
  CHECK(errorOf("<gamelog format=\"gamecomic-log\"/>") ==
        "s.xml:1: missing attribute 'version' in <gamelog>");
}

TEST_CASE("a missing required attribute is refused at its line") {
  CHECK(errorOf(withBody("  <entity class=\"item\"/>\n")) ==
        "s.xml:7: missing attribute 'id' in <entity>");
  CHECK(errorOf(withBody("  <tick t=\"3\">\n    <event a=\"green\"/>\n  </tick>\n")) ==
        "s.xml:8: missing attribute 'kind' in <event>");
}

TEST_CASE("a non-numeric attribute is refused at its line") {
  CHECK(errorOf(withBody("  <tick t=\"3\">\n    <set e=\"green\" x=\"far\"/>\n  </tick>\n")) ==
        "s.xml:8: attribute 'x' of <set> must be a number of map units from -1048576 to 1048576, "
        "not 'far'");
  CHECK(errorOf(withBody("  <tick t=\"soon\"/>\n")) ==
        "s.xml:7: attribute 't' of <tick> must be a whole number from 1 to 1000000000, not 'soon'");
}

TEST_CASE("NaN and infinite numbers are refused at their line") {
  CHECK(errorOf(withBody("  <tick t=\"3\">\n    <set e=\"green\" y=\"nan\"/>\n  </tick>\n")) ==
        "s.xml:8: attribute 'y' of <set> must be a number of map units from -1048576 to 1048576, "
        "not 'nan'");
  CHECK_THAT(errorOf(withBody("  <entity id=\"x\" class=\"item\" z=\"inf\"/>\n")),
             Catch::StartsWith("s.xml:7: attribute 'z' of <entity> must be a number of map units"));
}

TEST_CASE("ticks that do not strictly increase are refused at the later one") {
  CHECK(errorOf(withBody("  <tick t=\"5\"/>\n  <tick t=\"5\"/>\n")) ==
        "s.xml:8: tick 5 does not come after tick 5; ticks must strictly increase");
  CHECK(errorOf(withBody("  <tick t=\"9\"/>\n  <tick t=\"4\"/>\n")) ==
        "s.xml:8: tick 4 does not come after tick 9; ticks must strictly increase");
}

TEST_CASE("duplicate ids are refused at the second one") {
  CHECK(errorOf(withBody("  <entity id=\"m1\" class=\"monster\"/>\n")) ==
        "s.xml:7: duplicate entity id 'm1'");
  const std::string zones = std::string(kHeader).replace(std::string(kHeader).find("  <entity"), 0,
                                                         "  <zone id=\"z1\"/>\n");
  CHECK(errorOf(zones + "</gamelog>") == "s.xml:5: duplicate zone id 'z1'");
}

TEST_CASE("events and changes naming unknown entities or zones are refused") {
  CHECK(errorOf(withBody(
            "  <tick t=\"3\">\n    <event kind=\"hit\" a=\"green\" b=\"m99\"/>\n  </tick>\n")) ==
        "s.xml:8: attribute 'b' names unknown entity 'm99'");
  CHECK(errorOf(withBody("  <tick t=\"3\">\n    <set e=\"ghost\" x=\"1\"/>\n  </tick>\n")) ==
        "s.xml:8: attribute 'e' names unknown entity 'ghost'");
  CHECK(
      errorOf(withBody(
          "  <tick t=\"3\">\n    <event kind=\"enter\" a=\"green\" zone=\"z9\"/>\n  </tick>\n")) ==
      "s.xml:8: attribute 'zone' names unknown zone 'z9'");
}

TEST_CASE("an entity that appears later cannot be named before it appears") {
  CHECK(errorOf(withBody(
            "  <tick t=\"3\">\n    <event kind=\"see\" a=\"green\" b=\"p1\" on=\"1\"/>\n  </tick>\n"
            "  <tick t=\"4\">\n    <entity id=\"p1\" class=\"projectile\"/>\n  </tick>\n")) ==
        "s.xml:8: attribute 'b' names unknown entity 'p1'");
}

TEST_CASE("unknown elements and attributes are refused with a suggestion") {
  CHECK(errorOf(withBody("  <tik t=\"3\"/>\n")) ==
        "s.xml:7: unknown element <tik> in <gamelog> (did you mean 'tick'?)");
  CHECK(errorOf(withBody("  <tick t=\"3\">\n    <set e=\"green\" helth=\"3\"/>\n  </tick>\n")) ==
        "s.xml:8: unknown attribute 'helth' in <set> (did you mean 'health'?)");
  CHECK(errorOf(withBody("  <entity id=\"x\" class=\"item\" colour=\"red\"/>\n")) ==
        "s.xml:7: unknown attribute 'colour' in <entity> (did you mean 'color'?)");
}

TEST_CASE("flags other than 0 and 1 and unknown passage kinds are refused") {
  CHECK(errorOf(withBody("  <tick t=\"3\">\n    <event kind=\"see\" a=\"green\" b=\"m1\" "
                         "on=\"yes\"/>\n  </tick>\n")) ==
        "s.xml:8: attribute 'on' of <event> must be 0 or 1, not 'yes'");
  CHECK(errorOf(withBody("  <tick t=\"3\">\n    <event kind=\"enter\" a=\"green\" zone=\"z1\" "
                         "via=\"dor\"/>\n  </tick>\n")) ==
        "s.xml:8: attribute 'via' of <event> must be one of door, stairs, lift, outdoor, opening, "
        "teleport, "
        "not 'dor' (did you mean 'door'?)");
}

TEST_CASE("a player colour the format does not list is refused at its line") {
  CHECK(errorOf(withBody("  <entity id=\"blue\" class=\"player\" color=\"bleu\"/>\n")) ==
        "s.xml:7: attribute 'color' of <entity> must be one of green, indigo, brown, red, blue, "
        "gray, yellow, orange, white, not 'bleu' (did you mean 'blue'?)");
  for (const char* color : {"blue", "indigo", "white", ""}) {
    CHECK(errorOf(withBody(std::string("  <entity id=\"blue\" class=\"player\" color=\"") + color +
                           "\"/>\n")) == "accepted");
  }
}

TEST_CASE("a tick or entity count beyond the limit is refused before memory runs out") {
  LogLimits limits;
  limits.maxTicks = 2;
  CHECK(errorOf(withBody("  <tick t=\"1\"/>\n  <tick t=\"2\"/>\n  <tick t=\"3\"/>\n"), limits) ==
        "s.xml:9: more than 2 ticks");
  limits = {};
  limits.maxEntities = 2;
  CHECK(errorOf(withBody("  <entity id=\"x\" class=\"item\"/>\n"), limits) ==
        "s.xml:7: more than 2 entities");
}

TEST_CASE("a log without a world is refused") {
  CHECK(errorOf("<gamelog format=\"gamecomic-log\" version=\"1\">\n</gamelog>") ==
        "s.xml:1: no <world> element: the log must say which map it was played on");
}

TEST_CASE("reading a file that does not exist names it") {
  CHECK_THROWS_WITH(readSession("/nonexistent.xml"),
                    "/nonexistent.xml: cannot open file (No such file or directory)");
}

TEST_CASE("the sample log is accepted") {
  const Session session = readSession(testing::sourceDir() / "samples/logs/courtyard.xml");
  CHECK(session.entities.size() == 5);
  CHECK(session.zones.size() == 3);
  CHECK(session.lastTick() == 350);
}

TEST_CASE("text that XML 1.0 in UTF-8 cannot hold is refused at its line") {
  const std::string say = "  <tick t=\"1\">\n    <event kind=\"say\" a=\"green\" text=\"";
  const std::string end = "\"/>\n  </tick>\n";
  CHECK(errorOf(withBody(say + "clear&#27;[2J" + end)) ==
        "s.xml:8: the character reference &#27; stands for U+001B, a character XML 1.0 cannot "
        "hold");
  CHECK(errorOf(withBody(say + "bell&#7;" + end)).find("U+0007") != std::string::npos);
  CHECK(errorOf(withBody(say + "caf\xe9" + end)) ==
        "s.xml:8: the file holds bytes that are not UTF-8 (XML 1.0 in UTF-8 cannot)");
  CHECK(errorOf(withBody(say + "\xed\xa0\x80" + end)).find("not UTF-8") != std::string::npos);
  CHECK(errorOf(withBody(say + "\xc0\xaf" + end)).find("not UTF-8") != std::string::npos);
  CHECK(errorOf(withBody(say + "caf\xc3\xa9, tab\there" + end)) == "accepted");
}

TEST_CASE("character references XML 1.0 cannot hold are refused, not cut short") {
  const std::string say = "  <tick t=\"1\">\n    <event kind=\"say\" a=\"green\" text=\"";
  const std::string end = "\"/>\n  </tick>\n";
  CHECK_THAT(errorOf(withBody(say + "before&#0;after" + end)),
             Catch::StartsWith("s.xml:8: the character reference &#0; stands for U+0000"));
  CHECK_THAT(errorOf(withBody(say + "half&#xD800;" + end)), Catch::Contains("U+D800"));
  CHECK_THAT(errorOf(withBody(say + "big&#x110000;" + end)), Catch::Contains("U+110000"));
  CHECK_THAT(errorOf(withBody(say + "&#xZZ;" + end)), Catch::Contains("not &#DIGITS;"));
  CHECK(errorOf(withBody(say + "caf&#233; &#x1F600; &amp; &lt;" + end)) == "accepted");
  // A reference inside a comment is no reference.
  CHECK(errorOf(withBody("  <!-- &#0; -->\n")) == "accepted");
}

TEST_CASE("a log is one root element with everything in attributes") {
  CHECK_THAT(errorOf("<?xml version=\"1.0\"?>\n<!DOCTYPE gamelog [<!ENTITY x \"y\">]>\n" +
                     withBody("").substr(22)),
             Catch::StartsWith("s.xml:2: a DOCTYPE"));
  CHECK_THAT(errorOf(withBody("") + withBody("").substr(22)),
             Catch::Contains("a second root element <gamelog>"));
  CHECK_THAT(errorOf(withBody("  <tick t=\"1\">words</tick>\n")),
             Catch::StartsWith("s.xml:7: text inside <tick>"));
  CHECK_THAT(errorOf(withBody("  <tick t=\"1\"><![CDATA[x]]></tick>\n")),
             Catch::Contains("CDATA inside <tick>"));
  CHECK_THAT(errorOf(withBody("") + std::string(1, '\0')),
             Catch::Contains("the control character U+0000"));
}

TEST_CASE("UTF-16 with a byte order mark is read; another declared encoding is refused") {
  const std::string utf8 =
      "<?xml version=\"1.0\" encoding=\"UTF-16\"?>\n" +
      withBody("  <zone id=\"z2\" name=\"the caf\xc3\xa9 \xf0\x9f\x98\x80\"/>\n").substr(22);
  // UTF-8 to UTF-16LE, by hand: every character here is below U+10000 but the emoji.
  std::string utf16 = "\xFF\xFE";
  for (size_t i = 0; i < utf8.size();) {
    const auto byte = static_cast<unsigned char>(utf8[i]);
    unsigned code = byte;
    size_t length = 1;
    if (byte >= 0xF0) {
      code = byte & 0x07, length = 4;
    } else if (byte >= 0xE0) {
      code = byte & 0x0F, length = 3;
    } else if (byte >= 0xC0) {
      code = byte & 0x1F, length = 2;
    }
    for (size_t k = 1; k < length; ++k) code = code << 6 | (utf8[i + k] & 0x3F);
    i += length;
    auto unit = [&](unsigned u) {
      utf16 += static_cast<char>(u & 0xFF);
      utf16 += static_cast<char>(u >> 8);
    };
    if (code >= 0x10000) {
      unit(0xD800 + ((code - 0x10000) >> 10));
      unit(0xDC00 + ((code - 0x10000) & 0x3FF));
    } else {
      unit(code);
    }
  }
  const Session session = parseSession(utf16, "s.xml");
  CHECK(session.zones.at(1).name == "the caf\xc3\xa9 \xf0\x9f\x98\x80");
  CHECK_THAT(errorOf("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n" + withBody("").substr(22)),
             Catch::StartsWith("s.xml:1: the file declares the encoding ISO-8859-1") &&
                 Catch::Contains("iconv"));
  CHECK_THAT(errorOf("<?xml version=\"1.0\" encoding=\"UTF-16\"?>\n" + withBody("").substr(22)),
             Catch::Contains("declares the encoding UTF-16"));
}

TEST_CASE("the log format's own promises: any order of zones and entities, whole numbers") {
  // An entity may name a zone declared after it.
  const Session session = parseSession(
      withBody("").replace(withBody("").find("  <zone"), 0,
                           "  <entity id=\"i1\" class=\"item\" kind=\"medikit\" zone=\"z9\"/>\n"
                           "  <zone id=\"z9\" name=\"the vault\"/>\n"),
      "s.xml");
  CHECK(session.entities.at(0).initial.zone == session.findZone("z9"));
  // A whole number written with a zero fraction.
  const Session whole = parseSession(
      withBody("  <tick t=\"3.0\">\n    <set e=\"green\" health=\"100.0\"/>\n  </tick>\n"),
      "s.xml");
  CHECK(whole.ticks.at(0).changes.at(0).values.health == 100);
  CHECK_THAT(
      errorOf(withBody("  <tick t=\"3\">\n    <set e=\"green\" health=\"99.5\"/>\n  </tick>\n")),
      Catch::Contains("a whole number"));
  CHECK_THAT(errorOf(withBody("  <tick t=\"3\">\n    <set e=\"green\" y=\"+-160\"/>\n  </tick>\n")),
             Catch::StartsWith("s.xml:8: attribute 'y'"));
  CHECK_THAT(errorOf(withBody("  <tick t=\"3\">\n    <set e=\"green\" x=\"1e308\"/>\n  </tick>\n")),
             Catch::Contains("from -1048576 to 1048576"));
}

TEST_CASE("a tick past the longest session and an engine not drawn are refused") {
  CHECK_THAT(errorOf(withBody("  <tick t=\"100000000\"/>\n")),
             Catch::StartsWith("s.xml:7: tick 100000000 is 793.65 hours into the session") &&
                 Catch::Contains("longest session this program reads is 16 hours"));
  CHECK(errorOf(withBody("  <tick t=\"2016000\"/>\n")) == "accepted");  // 16 hours at 35 a second
  // A line too long to letter is refused at its line, not cut short later.
  const std::string said = "  <tick t=\"3\">\n    <event kind=\"say\" a=\"green\" text=\"" +
                           std::string(2'001, 'a') + "\"/>\n  </tick>\n";
  CHECK(errorOf(withBody(said)) ==
        "s.xml:8: its text is 2001 characters long; the longest this program letters is 2000 "
        "(split it over events)");
  // A faster clock is no way around the cost: the stages work tick by tick.
  std::string fast = withBody("  <tick t=\"57600000\"/>\n");
  fast.replace(fast.find("tickrate=\"35\""), 13, "tickrate=\"1000\"");
  CHECK(errorOf(fast) ==
        "s.xml:7: tick 57600000 is beyond tick 2016000, the last this program reads whatever the "
        "tick rate (at this log's 1000 ticks a second, a session of 33.6 minutes)");
  std::string quake = withBody("");
  quake.replace(quake.find("engine=\"doom\""), 13, "engine=\"quake\"");
  CHECK_THAT(errorOf(quake), Catch::StartsWith("s.xml:3: engine 'quake' is not one"));
  std::string digest = withBody("");
  digest.replace(digest.find(" map="), 0, " wad-sha1=\"1234\"");
  CHECK_THAT(errorOf(digest), Catch::Contains("wad-sha1 '1234' is not a SHA-1"));
  std::string noMap = withBody("");
  noMap.replace(noMap.find("map=\"MAP01\""), 11, "map=\"\"");
  CHECK(errorOf(noMap) == "s.xml:3: map is empty: name the map, MAP01 or E1M1");
}
