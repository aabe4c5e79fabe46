// auvmag-maps: the verbs that read or write GeoTIFF and GeoPackage files through GDAL
// (verb_table.hpp), run by the `auvmag` front.

#include "verb_main.hpp"
#include "verb_table.hpp"

int main(int argc, char** argv) {
  using namespace auvmag::cli;
  return verbMain(argc, argv, kMapsProgram,
                  {{"grid", addGridVerb},
                   {"targets", addTargetsVerb},
                   {"continue", addContinueVerb},
                   {"transform", addTransformVerb},
                   {"run", addRunVerb}});
}
