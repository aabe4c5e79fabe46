// auvmag-core: the verbs that need neither GDAL nor Qt (verb_table.hpp), run by the `auvmag`
// front.

#include "verb_main.hpp"
#include "verb_table.hpp"

int main(int argc, char** argv) {
  using namespace auvmag::cli;
  return verbMain(argc, argv, kCoreProgram,
                  {{"info", addInfoVerb},
                   {"igrf", addIgrfVerb},
                   {"simulate", addSimulateVerb},
                   {"fom", addFomVerb},
                   {"calibrate", addCalibrateVerb},
                   {"process", addProcessVerb},
                   {"crossovers", addCrossoversVerb},
                   {"level", addLevelVerb}});
}
