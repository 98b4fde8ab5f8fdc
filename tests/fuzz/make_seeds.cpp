// Writes the seed inputs of the WAD fuzz target into a folder: small WADs made here, since no
// Freedoom data may be copied into the project.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "world/wad_builder.h"

namespace {

void write(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FOLDER\n", argv[0]);
    return 2;
  }
  using namespace gamecomic::world::testing;
  const std::filesystem::path dir(argv[1]);
  std::filesystem::create_directories(dir);
  const SyntheticMap room;
  auto roomLumps = drawableLumps();
  const auto map = room.lumps();
  roomLumps.insert(roomLumps.end(), map.begin(), map.end());
  write(dir / "room.wad", makeWad(roomLumps));
  SyntheticMap doom1 = room;
  doom1.things.push_back({300, 100, 90, 3001, 7});  // an imp
  doom1.lines[4].special = 1;                       // a door in the pillar box
  auto lumps = drawableLumps();
  for (const auto& map : {doom1.lumps("E1M1"), room.lumps("E1M2")})
    lumps.insert(lumps.end(), map.begin(), map.end());
  // The levels' names, in a DEHACKED lump's BEX strings.
  const std::string dehacked =
      "Patch File for DeHackEd v3.0\n[STRINGS]\n# names\nHUSTR_E1M1 = C1M1: Outer \\\n"
      "  Prison\nHUSTR_E1M2 = E1M2\nThing 1\nHUSTR_1 = MAP01: Hydroelectric Plant\n";
  lumps.push_back({"DEHACKED", {dehacked.begin(), dehacked.end()}});
  write(dir / "two-maps.wad", makeWad(lumps, "IWAD"));
  return 0;
}
