// auvmag-report: the client QA report, drawn with Qt GUI (verb_table.hpp), run by the `auvmag`
// front.

#include "verb_main.hpp"
#include "verb_table.hpp"

int main(int argc, char** argv) {
  using namespace auvmag::cli;
  return verbMain(argc, argv, kReportProgram, {{"report", addReportVerb}});
}
