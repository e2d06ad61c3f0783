// The radiation models shared by a campaign's cases.
#include "engine/radiation_cache.hpp"

namespace ctvsim::engine {

hydro::RadiationTransfer RadiationModel::transfer() const {
  if (state_space_fit) {
    return [this](double omega_rad_s) { return hydro::fitted_transfer(*state_space_fit, omega_rad_s); };
  }
  return hydro::retardation_transfer(K);
}

std::shared_ptr<const RadiationModel> RadiationCache::get(const RadiationKey& key,
                                                          const std::function<RadiationModel()>& make) {
  std::promise<std::shared_ptr<const RadiationModel>> promise;
  std::shared_future<std::shared_ptr<const RadiationModel>> future;
  bool maker = false;  // this call makes the model
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto found = entries_.find(key);
    if (found != entries_.end()) {
      future = found->second;
    } else {
      future = promise.get_future().share();
      entries_.emplace(key, future);
      maker = true;
    }
  }
  if (!maker) {
    return future.get();
  }
  try {
    promise.set_value(std::make_shared<const RadiationModel>(make()));
  } catch (...) {
    promise.set_exception(std::current_exception());
    const std::lock_guard<std::mutex> lock(mutex_);
    entries_.erase(key);
  }
  return future.get();
}

std::size_t RadiationCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

}  // namespace ctvsim::engine
