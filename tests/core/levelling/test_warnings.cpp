#include <catch2/catch.hpp>

#include "levelling/warnings.hpp"

using namespace auvmag;
using crossovers::CrossoverSummary;

namespace {
CrossoverSummary summary(const std::string& field, double std_nT) {
  CrossoverSummary s;
  s.field = field;
  s.count = 100;
  s.std_nT = std_nT;
  return s;
}
}  // namespace

TEST_CASE("the median that bands a wide anomaly is named, with anomaly_lev as the choice") {
  // The Sentry-like dive: tmi_filt 5.04 nT, anomaly 446.95 nT.
  const auto w =
      levelling::levellingWarnings({summary("tmi_filt", 5.04), summary("anomaly", 446.95),
                                    summary("residual", 5.03), summary("anomaly_lev", 1.2)});
  REQUIRE(w.size() == 1);
  CHECK(w[0] ==
        "per-profile median levelling raised the crossover STD from 5.04 to 446.95 nT "
        "(tmi_filt → anomaly): the anomaly is wider than the profiles; grid anomaly_lev (STD "
        "1.20 nT) or tmi_filt");
  const auto without =
      levelling::levellingWarnings({summary("tmi_filt", 5.04), summary("anomaly", 446.95)});
  REQUIRE(without.size() == 1);
  CHECK_THAT(without[0],
             Catch::EndsWith("grid anomaly_lev (levelling.model constant) or tmi_filt"));
}

TEST_CASE("tie-line levelling that does harm is named, and no warning when all improve") {
  const auto w =
      levelling::levellingWarnings({summary("tmi_filt", 5.0), summary("anomaly", 3.0),
                                    summary("residual", 5.0), summary("anomaly_lev", 8.0)});
  REQUIRE(w.size() == 1);
  CHECK(w[0] ==
        "tie-line levelling raised the crossover STD from 5.00 to 8.00 nT (residual → "
        "anomaly_lev): grid anomaly instead");
  CHECK(levelling::levellingWarnings({summary("tmi_filt", 5.0), summary("anomaly", 5.2),
                                      summary("residual", 5.0), summary("anomaly_lev", 2.0)})
            .empty());
  // The nemosens sample: 0.92 → 1.55 nT stays within the noise floor.
  CHECK(
      levelling::levellingWarnings({summary("tmi_filt", 0.92), summary("anomaly", 1.55)}).empty());
  CHECK(levelling::levellingWarnings({summary("tmi_filt", 2.0), summary("anomaly", 3.1)}).size() ==
        1);
}
