// The one main() of every test program. A test program is not the installed program: it finds
// the data (styles, templates, samples) where the program in the build tree does, through the
// links of share/gamecomic beside it.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <cstdlib>

int main(int argc, char* argv[]) {
  ::setenv("GAMECOMIC_DATA_DIR", GAMECOMIC_BUILD_DATA_DIR, /*overwrite=*/0);
  return Catch::Session().run(argc, argv);
}
