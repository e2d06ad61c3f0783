// engine::run as the scheduler's job function.
#include "scheduler/engine_job.hpp"

#include <sstream>
#include <stdexcept>
#include <string>

#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "engine/ode_runtime.hpp"
#include "engine/radiation_cache.hpp"
#include "engine/run.hpp"

namespace ctvsim::scheduler {

engine::CaseInputs case_inputs(const Campaign& campaign, int sea_state_index, int heading_index) {
  if (sea_state_index < 0 || static_cast<std::size_t>(sea_state_index) >= campaign.sea_states.size() ||
      heading_index < 0 || static_cast<std::size_t>(heading_index) >= campaign.headings_deg.size()) {
    throw std::invalid_argument("case (sea state " + std::to_string(sea_state_index) + ", heading " +
                                std::to_string(heading_index) + ") is not in campaign '" + campaign.name + "'");
  }
  engine::CaseInputs inputs;
  inputs.site = campaign.site;
  inputs.vessel = campaign.vessel;
  inputs.landing = campaign.landing;
  inputs.sea_state = campaign.sea_states[static_cast<std::size_t>(sea_state_index)];
  inputs.heading_deg = campaign.headings_deg[static_cast<std::size_t>(heading_index)];
  inputs.simulation = campaign.simulation;
  inputs.waves = campaign.waves;
  inputs.operation = campaign.operation;
  inputs.criteria = campaign.criteria;
  return inputs;
}

ModelBuildError::ModelBuildError(const std::vector<std::string>& failures, std::size_t cases)
    : std::invalid_argument([&] {
        std::string text = "the model of " + std::to_string(failures.size()) + " of " + std::to_string(cases) +
                           " cases cannot be built:";
        for (const std::string& failure : failures) {
          text += "\n  " + failure;
        }
        return text;
      }()) {}

CaseModels::CaseModels(const Campaign& campaign, const std::vector<std::size_t>& cases, int threads)
    : campaign_(campaign), models_(campaign.sea_states.size() * campaign.headings_deg.size()) {
  const std::size_t headings = campaign.headings_deg.size();
  for (const std::size_t c : cases) {
    if (c >= models_.size()) {
      throw std::invalid_argument("case " + std::to_string(c) + " is not in campaign '" + campaign.name + "'");
    }
  }
  // Each case's build error, by position in CASES (empty = built).
  std::vector<std::string> errors(cases.size());
  const int workers = threads > 0 ? threads : tbb::info::default_concurrency();
  // The cases of a vessel share its radiation fit (the slow part of a build): made once here.
  engine::RadiationCache radiation_cache;
  tbb::task_arena arena(workers);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, cases.size(), [&](std::size_t i) {
      const std::size_t c = cases[i];
      const int sea_state = static_cast<int>(c / headings);
      const int heading = static_cast<int>(c % headings);
      try {
        models_[c].emplace(engine::build_model(case_inputs(campaign_, sea_state, heading), &radiation_cache));
      } catch (const std::exception& e) {
        errors[i] = describe_case(campaign_, c) + ": " + e.what();
      }
    });
  });
  std::vector<std::string> failures;
  for (const std::string& e : errors) {
    if (!e.empty()) {
      failures.push_back(e);
    }
  }
  if (!failures.empty()) {
    throw ModelBuildError(failures, cases.size());
  }
}

const engine::Model& CaseModels::model(int sea_state_index, int heading_index) const {
  const std::size_t index = static_cast<std::size_t>(sea_state_index) * campaign_.headings_deg.size() +
                            static_cast<std::size_t>(heading_index);
  if (sea_state_index < 0 || heading_index < 0 ||
      static_cast<std::size_t>(heading_index) >= campaign_.headings_deg.size() || index >= models_.size() ||
      !models_[index].has_value()) {
    throw std::invalid_argument("case (sea state " + std::to_string(sea_state_index) + ", heading " +
                                std::to_string(heading_index) + ") of campaign '" + campaign_.name +
                                "' has no Model built for this run");
  }
  return *models_[index];
}

std::size_t CaseModels::built() const {
  std::size_t n = 0;
  for (const auto& m : models_) {
    n += m.has_value() ? 1 : 0;
  }
  return n;
}

std::vector<std::size_t> cases_in_range(const JobSpace& space, JobRange range) {
  std::vector<std::size_t> cases;
  if (range.begin >= range.end) {
    return cases;
  }
  for (std::size_t c = space.case_of(range.begin); c <= space.case_of(range.end - 1); ++c) {
    cases.push_back(c);
  }
  return cases;
}

std::string describe_case(const Campaign& campaign, std::size_t case_index) {
  const std::size_t headings = campaign.headings_deg.size();
  const std::size_t s = case_index / headings;
  const engine::SeaStateSpec& sea = campaign.sea_states.at(s);
  const auto number = [](double x) {
    std::ostringstream out;
    out << x;
    return out.str();
  };
  const std::string waves = sea.regular ? "regular H " + number(sea.height_m) + " m, T " + number(sea.period_s) + " s"
                                        : "Hs " + number(sea.hs_m) + " m, Tp " + number(sea.tp_s) + " s";
  return "case " + std::to_string(case_index) + " (sea state " + std::to_string(s) + ": " + waves + "; heading " +
         number(campaign.headings_deg.at(case_index % headings)) + " deg)";
}

JobFunction engine_job_function(const Campaign& campaign, std::shared_ptr<const CaseModels> models) {
  const bool keep_series = campaign.output.time_series != TimeSeriesKeep::none;
  const double series_dt_s = campaign.output.time_series_dt_s;
  return [models = std::move(models), keep_series, series_dt_s](const engine::JobKey& key) {
    // ODE's per-thread data, allocated once per worker thread on its first job.
    thread_local std::optional<engine::OdeThread> ode_thread;
    if (!ode_thread.has_value()) {
      ode_thread.emplace();
    }
    return engine::run(models->model(key.sea_state_index, key.heading_index), key, keep_series, series_dt_s);
  };
}

}  // namespace ctvsim::scheduler
