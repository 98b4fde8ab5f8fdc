// Reading, writing and reading again gives the same session, and the writer's output is canonical.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "log/reader.h"
#include "log/writer.h"
#include "support/synthetic_log.h"
#include "support/test_paths.h"

using namespace gamecomic;

namespace {

std::string canonical(const Session& session) {
  std::ostringstream out;
  writeSession(session, out);
  return out.str();
}

}  // namespace

TEST_CASE("the sample log survives read, write, read") {
  const Session first = readSession(testing::sourceDir() / "samples/logs/courtyard.xml");
  const std::string written = canonical(first);
  const Session second = parseSession(written, "written.xml");
  CHECK(canonical(second) == written);
  CHECK(second.entities.size() == first.entities.size());
  CHECK(second.ticks.size() == first.ticks.size());
  CHECK(second.ticks.back().events.at(0).kind == "shield");
}

TEST_CASE("a generated log survives read, write, read, spawns and extra attributes included") {
  Session session =
      testing::makeSyntheticSession({.ticks = 400, .entities = 20, .zones = 5, .seed = 3});
  Tick& tick = session.ticks.at(10);
  Entity rocket;
  rocket.id = "p1";
  rocket.entityClass = "projectile";
  rocket.kind = "rocket";
  rocket.spawnTick = tick.t;
  rocket.initial.x = 1.5;
  session.entities.push_back(rocket);
  tick.spawned.push_back(static_cast<int>(session.entities.size()) - 1);
  Event odd;
  odd.kind = "wave";
  odd.a = 0;
  odd.extra["style"] = "friendly <&> \"quoted\"";
  tick.events.push_back(odd);
  const std::string written = canonical(session);
  const Session reread = parseSession(written, "g.xml");
  CHECK(canonical(reread) == written);
  CHECK(reread.entities.back().spawnTick == tick.t);
  CHECK(reread.ticks.at(10).events.back().extra.at("style") == "friendly <&> \"quoted\"");
}

TEST_CASE("text with markup and control characters is written as inert text") {
  Session session = parseSession(
      "<gamelog format=\"gamecomic-log\" version=\"1\"><world engine=\"doom\" wad=\"w\" "
      "map=\"MAP01\"/>"
      "<entity id=\"a\" class=\"player\"/><tick t=\"1\"><event kind=\"say\" a=\"a\" "
      "text=\"&lt;script&gt;alert(1)&lt;/script&gt;\"/></tick></gamelog>",
      "x.xml");
  session.ticks[0].events[0].text += "\x01";
  const std::string written = canonical(session);
  CHECK(written.find("<script>") == std::string::npos);
  const Session reread = parseSession(written, "y.xml");
  CHECK(reread.ticks[0].events[0].text == "<script>alert(1)</script> ");
}

TEST_CASE("the writer's output passes the XML schema") {
  const auto dir = testing::scratchDir("log-schema");
  writeSessionFile(
      testing::makeSyntheticSession({.ticks = 200, .entities = 12, .zones = 4, .seed = 9}),
      dir / "generated.xml");
  const std::string command = "xmllint --noout --schema '" +
                              (testing::sourceDir() / "docs/log-format.xsd").string() + "' '" +
                              (dir / "generated.xml").string() + "' 2>&1";
  CHECK(std::system(command.c_str()) == 0);
}
