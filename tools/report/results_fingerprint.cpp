// A fingerprint of a database's results.
#include "tools/report/results_fingerprint.hpp"

#include <fmt/format.h>

#include "tools/campaign/fingerprint.hpp"
#include "tools/report/criteria_catalogue.hpp"

namespace ctvsim::report {

std::string results_fingerprint(std::span<const ReportRun> runs) {
  std::string text;
  for (const ReportRun& run : runs) {
    text += fmt::format("{} {} {} {}", run.case_id, run.seed, run.status == engine::RunStatus::ok ? "ok" : "failed",
                        run.failure_reason);
    for (const auto& list : {criteria_quantities(), figure_quantities()}) {
      for (const Quantity& q : list) {
        text += fmt::format(" {:.17g}", q.value(run.criteria));
      }
    }
    text += '\n';
  }
  return campaign::hex_64(campaign::fnv1a_64(text));
}

}  // namespace ctvsim::report
