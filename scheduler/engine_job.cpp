// engine::run as the scheduler's job function.
#include "scheduler/engine_job.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/ode_runtime.hpp"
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

ModelBuildError::ModelBuildError(const std::string& description, const std::string& reason)
    : CaseInputError("the model of " + description + " cannot be built: " + reason) {}

// One case's Model, built once by whichever job asks first.
struct CaseModels::Entry {
  std::once_flag once;
  std::shared_ptr<const engine::Model> model;  // set when the build succeeded
  std::string error;                           // the build's error otherwise
};

CaseModels::CaseModels(const Campaign& campaign, std::size_t keep)
    : campaign_(campaign), keep_(std::max<std::size_t>(1, keep)) {}

std::shared_ptr<const engine::Model> CaseModels::model(std::size_t case_index) {
  const std::size_t headings = campaign_.headings_deg.size();
  if (case_index >= campaign_.sea_states.size() * headings) {
    throw std::invalid_argument("case " + std::to_string(case_index) + " is not in campaign '" + campaign_.name + "'");
  }
  std::shared_ptr<Entry> entry;
  {
    const std::lock_guard lock(mutex_);
    auto& slot = entries_[case_index];
    if (slot == nullptr) {
      slot = std::make_shared<Entry>();
    }
    entry = slot;
    // Jobs run in canonical order, so the cases still wanted are the most recent ones; a job of an
    // evicted case keeps its Model alive through its own reference.
    while (entries_.size() > keep_) {
      entries_.erase(entries_.begin());
    }
  }
  std::call_once(entry->once, [&] {
    try {
      entry->model = std::make_shared<const engine::Model>(engine::build_model(
          case_inputs(campaign_, static_cast<int>(case_index / headings), static_cast<int>(case_index % headings)),
          &radiation_cache_));
    } catch (const std::exception& e) {
      entry->error = e.what();
    }
  });
  if (entry->model == nullptr) {
    throw ModelBuildError(describe_case(campaign_, case_index), entry->error);
  }
  return entry->model;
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

JobFunction engine_job_function(const Campaign& campaign, std::shared_ptr<CaseModels> models) {
  const bool keep_series = campaign.output.time_series != TimeSeriesKeep::none;
  const double series_dt_s = campaign.output.time_series_dt_s;
  const std::size_t headings = campaign.headings_deg.size();
  return [models = std::move(models), keep_series, series_dt_s, headings](const engine::JobKey& key) {
    // ODE's per-thread data, allocated once per worker thread on its first job.
    thread_local std::optional<engine::OdeThread> ode_thread;
    if (!ode_thread.has_value()) {
      ode_thread.emplace();
    }
    const std::shared_ptr<const engine::Model> model =
        models->model(static_cast<std::size_t>(key.sea_state_index) * headings + static_cast<std::size_t>(key.heading_index));
    return engine::run(*model, key, keep_series, series_dt_s);
  };
}

}  // namespace ctvsim::scheduler
