// The vessel's radiation memory shared by the cases of a campaign. The retardation functions and
// their state-space (or convolution) model depend on the hydrodynamic database, the water density
// and the time step only, not on the sea state or the heading, and fitting them is most of
// build_model's time (the Hankel SVD of every significant pair): one fit per vessel, not per case.
#pragma once

#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>

#include "physics/hydro/radiation_convolution.hpp"
#include "physics/hydro/radiation_fit.hpp"
#include "physics/hydro/radiation_state_space.hpp"
#include "physics/hydro/retardation.hpp"

namespace ctvsim::engine {

// Everything the radiation model of one vessel depends on.
struct RadiationKey {
  std::string prefix;                  // WAMIT database prefix
  int body_index = 1;                  // body in the database (1-based)
  double rho_kg_m3 = 0.0;              // water density the database is dimensionalised with
  double dt_s = 0.0;                   // time step
  double memory_s = 0.0;               // retardation memory
  bool state_space = true;             // state space (true) or convolution (false)

  // Strict weak order for the cache's map.
  bool operator<(const RadiationKey& other) const {
    return std::tie(prefix, body_index, rho_kg_m3, dt_s, memory_s, state_space) <
           std::tie(other.prefix, other.body_index, other.rho_kg_m3, other.dt_s, other.memory_s, other.state_space);
  }
};

// The retardation functions, the time-domain radiation model made from them and its consistent A_inf.
struct RadiationModel {
  hydro::RetardationFunctions K;                                 // K_ij(t) on the time step's grid
  std::optional<hydro::StateSpaceFit> state_space_fit;           // continuous fit (with state_space)
  std::optional<hydro::RadiationStateSpace> state_space;         // fitted and discretised for dt
  std::optional<hydro::RadiationConvolution> convolution;        // sampled kernels
  hydro::AddedMassInfFit added_mass_inf_fit;                     // A_inf making the model's A(w) the database's

  // H(w) of the model the engine runs: the fitted state space, or K (the object must outlive it).
  [[nodiscard]] hydro::RadiationTransfer transfer() const;
};

// Radiation models by key, each made once; safe to use from the threads that build models.
class RadiationCache {
 public:
  // The model of KEY, made by MAKE on the first request; concurrent requests for the same key wait
  // for that one. A MAKE that throws is not cached: the exception reaches every waiting caller.
  std::shared_ptr<const RadiationModel> get(const RadiationKey& key,
                                            const std::function<RadiationModel()>& make);
  // Number of distinct models made so far.
  [[nodiscard]] std::size_t size() const;

 private:
  mutable std::mutex mutex_;                                                  // guards entries_
  std::map<RadiationKey, std::shared_future<std::shared_ptr<const RadiationModel>>> entries_;
};

}  // namespace ctvsim::engine
