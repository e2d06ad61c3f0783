// The production job function: engine::run on the case's Model, which is built once, when the
// case's first job starts, and shared read-only by its jobs; each worker thread holds its ODE
// per-thread data.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "engine/model.hpp"
#include "engine/radiation_cache.hpp"
#include "scheduler/campaign.hpp"
#include "scheduler/pipeline.hpp"

namespace ctvsim::scheduler {

// Returns the engine inputs of case (SEA_STATE_INDEX, HEADING_INDEX) of CAMPAIGN.
engine::CaseInputs case_inputs(const Campaign& campaign, int sea_state_index, int heading_index);

// Bad input found while building a Model: the case that cannot be built, with the reason. Thrown
// by CaseModels; from a job function it is a CaseInputError (the job is not run and not stored).
class ModelBuildError : public CaseInputError {
 public:
  // The error of case DESCRIPTION ("case 3 (...)") whose build failed with REASON.
  ModelBuildError(const std::string& description, const std::string& reason);
};

// The Models of a run's cases, each built on first request, in job order, and shared const by the
// jobs of its case; a Model no job holds any more and that is not among the most recent ones is
// freed. So memory and the time before the first row do not grow with the number of cases.
class CaseModels {
 public:
  // The Models of CAMPAIGN's cases (case index = sea state * headings + heading), of which at most
  // KEEP (>= 1) stay cached once no job holds them; CAMPAIGN must outlive this object.
  CaseModels(const Campaign& campaign, std::size_t keep);

  // Returns the Model of case CASE_INDEX, building it when it is not cached; concurrent requests
  // for one case build it once. Thread-safe.
  // @throws ModelBuildError naming the case when its Model cannot be built (every request for that
  //   case throws it again), std::invalid_argument for a case that is not in the campaign.
  std::shared_ptr<const engine::Model> model(std::size_t case_index);

 private:
  struct Entry;
  const Campaign& campaign_;
  const std::size_t keep_;
  engine::RadiationCache radiation_cache_;  // a vessel's radiation fit, shared by all its cases
  std::mutex mutex_;
  std::map<std::size_t, std::shared_ptr<Entry>> entries_;  // by case index; the keep_ largest indices
};

// Describes case CASE_INDEX of CAMPAIGN for messages: "case 3 (sea state 2: Hs 1.5 m, Tp 9 s; heading 90 deg)".
std::string describe_case(const Campaign& campaign, std::size_t case_index);

// Returns the job function of CAMPAIGN (which must outlive it): engine::run with the campaign's
// time-series request, on a Model from MODELS; the calling thread's ODE data is allocated on its
// first job. A case whose Model cannot be built throws ModelBuildError (a CaseInputError).
// Requires an engine::OdeProcess alive while jobs run.
JobFunction engine_job_function(const Campaign& campaign, std::shared_ptr<CaseModels> models);

}  // namespace ctvsim::scheduler
