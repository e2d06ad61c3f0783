// Sea states and headings of a campaign.
#include "tools/campaign/sea_state_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "physics/waves/spreading.hpp"

namespace ctvsim::campaign {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Interval kHeadingRange = Interval::closed_open(0.0, 360.0);

// Reads one sea state object at index INDEX of the list.
engine::SeaStateSpec read_sea_state(const Json& value, const std::string& json_path, ObjectReader& campaign,
                                    ResolvedJson& resolved) {
  ObjectReader reader(value, json_path, campaign.context());
  engine::SeaStateSpec sea;
  bool irregular = false;
  for (const char* key : {"hs_m", "tp_s", "gamma", "spreading_s"}) irregular = reader.has(key) || irregular;
  bool regular = false;
  for (const char* key : {"height_m", "period_s"}) regular = reader.has(key) || regular;
  if (irregular && regular) {
    reader.error("", describe_json(value),
                 "mixes irregular (hs_m, tp_s, gamma, spreading_s) and regular (height_m, period_s) keys; "
                 "give one kind");
  } else if (regular) {
    sea.regular = true;
    sea.height_m = reader.required_number("height_m", Interval::positive(), "m").value_or(0.0);
    sea.period_s = reader.required_number("period_s", Interval::positive(), "s").value_or(0.0);
  } else if (value.is_object()) {
    // Bounds of any sea a CTV could meet, well inside the spectrum's own (1 km, 1,000 s).
    sea.hs_m = reader.required_number("hs_m", Interval::open_closed(0.0, 30.0), "m").value_or(0.0);
    sea.tp_s = reader.required_number("tp_s", Interval::open_closed(0.0, 60.0), "s").value_or(0.0);
    sea.gamma = reader.number("gamma", sea.gamma, Interval::closed(1.0, 10.0), "JONSWAP peak enhancement");
    sea.spreading_s = reader.number_or_word("spreading_s", kInf, "long_crested",
                                            Interval::closed(1.0, waves::CosineSpreading::kMaxSpreadingS),
                                            "cos-2s exponent");
  }
  reader.finish();
  resolved = reader.resolved();
  return sea;
}

}  // namespace

std::vector<engine::SeaStateSpec> read_sea_states(ObjectReader& campaign) {
  std::vector<engine::SeaStateSpec> seas;
  const Json* list = campaign.raw("sea_states");
  const std::string allowed = "a non-empty array of sea states ({hs_m, tp_s, gamma, spreading_s} or "
                              "{height_m, period_s})";
  if (list == nullptr) {
    campaign.error("sea_states", "(missing)", "required: " + allowed);
    return seas;
  }
  if (!list->is_array() || list->empty()) {
    campaign.error("sea_states", describe_json(*list), "must be " + allowed);
    return seas;
  }
  ResolvedJson resolved = ResolvedJson::array();
  for (std::size_t i = 0; i < list->size(); ++i) {
    ResolvedJson one;
    seas.push_back(read_sea_state((*list)[i], campaign.path_of("sea_states") + index_token(i), campaign, one));
    resolved.push_back(std::move(one));
  }
  campaign.put("sea_states", std::move(resolved));
  return seas;
}

std::vector<double> read_headings(ObjectReader& campaign) {
  std::vector<double> headings;
  const Json* value = campaign.raw("headings_deg");
  const std::string allowed =
      "a non-empty array of distinct headings in [0, 360) (deg, coming from, 0 = head seas), or {from, to, step}";
  if (value == nullptr) {
    campaign.error("headings_deg", "(missing)", "required: " + allowed);
    return headings;
  }
  if (value->is_object()) {
    ObjectReader range(*value, campaign.path_of("headings_deg"), campaign.context());
    const std::optional<double> from = range.required_number("from", kHeadingRange, "deg");
    const std::optional<double> to = range.required_number("to", kHeadingRange, "deg");
    const std::optional<double> step = range.required_number("step", Interval::positive(), "deg");
    range.finish();
    if (!from || !to || !step) return headings;
    if (*to < *from) {
      range.error("to", format_number(*to), "must be >= from (" + format_number(*from) + ")");
      return headings;
    }
    const double count = std::floor((*to - *from) / *step * (1.0 + 1e-12) + 1e-9) + 1.0;
    if (count > kMaxHeadings) {
      range.error("step", format_number(*step),
                  "gives more than " + std::to_string(kMaxHeadings) + " headings; must be larger");
      return headings;
    }
    for (int k = 0; k < static_cast<int>(count); ++k) {
      const double h = *from + k * *step;
      if (kHeadingRange.contains(h)) headings.push_back(h);
    }
  } else if (value->is_array() && !value->empty()) {
    if (value->size() > static_cast<std::size_t>(kMaxHeadings)) {
      campaign.error("headings_deg", describe_json(*value), "must hold at most " + std::to_string(kMaxHeadings) +
                                                                " headings");
      return headings;
    }
    bool ok = true;
    for (std::size_t i = 0; i < value->size(); ++i) {
      const Json& h = (*value)[i];
      const std::string suffix = index_token(i);
      if (!h.is_number() || !kHeadingRange.contains(h.get<double>())) {
        campaign.error_below("headings_deg", suffix, describe_json(h), "must be a heading in [0, 360) (deg)");
        ok = false;
        continue;
      }
      if (std::find(headings.begin(), headings.end(), h.get<double>()) != headings.end()) {
        campaign.error_below("headings_deg", suffix, describe_json(h), "repeats an earlier heading; headings must be distinct");
        ok = false;
        continue;
      }
      headings.push_back(h.get<double>());
    }
    if (!ok) headings.clear();
  } else {
    campaign.error("headings_deg", describe_json(*value), "must be " + allowed);
    return headings;
  }
  ResolvedJson resolved = ResolvedJson::array();
  for (const double h : headings) resolved.push_back(h);
  campaign.put("headings_deg", std::move(resolved));
  return headings;
}

}  // namespace ctvsim::campaign
