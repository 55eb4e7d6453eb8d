// RollAdvisor's durable-state members (roll_advisor.h): restoring the last valid inputs and
// alerts at start, and the snapshot of the inputs and the alert logic the durable state keeps.
// Apart from roll_advisor.cpp so the service loop stays readable.
#include "sas/roll_advisor/roll_advisor.h"

#include <algorithm>

#include "sas/roll_advisor/conversions.h"

namespace sas::roll_advisor {

int RollAdvisor::restore(const DurableState& state) {
  const TimeNs now = clock_.now();
  int restored = 0;
  {
    std::lock_guard lock(mutex_);
    const StalenessLimits& limits = settings_.staleness;
    // Fresh by the same rules as on arrival; a stale one is simply not restored (it must not
    // count as a rejected sample and raise an invalid-input alert).
    const auto fresh = [&](TimeNs stamp, double limit_s) {
      return stamp_freshness("", stamp, now, limit_s, limits.max_future_s).empty();
    };
    InputStore store(limits);
    // Checked as a live sample is (issue 25: a file that parses may hold heading 100 rad, a NaN
    // or -5 m/s): through the DDS form and its validation. A refused one is not restored and is
    // counted as a rejection of its input, with the reason, so health and the invalid-input
    // alert say the state file held it.
    const auto valid = [&](Input input, const auto& value) {
      const auto checked = from_dds(to_dds(value));
      if (!checked) store.reject(input, "restored state: " + checked.rejection, now);
      return static_cast<bool>(checked);
    };
    if (state.nav && fresh(state.nav->stamp_ns, limits.nav_s) && valid(Input::kNav, *state.nav) &&
        store.offer(*state.nav, now).empty()) {
      ++restored;
    }
    if (state.spectrum && fresh(state.spectrum->stamp_ns, limits.wave_spectrum_s) &&
        valid(Input::kWaveSpectrum, *state.spectrum) && store.offer(*state.spectrum, now).empty()) {
      ++restored;
    }
    if (state.loading && fresh(state.loading->stamp_ns, limits.loading_s) &&
        valid(Input::kLoading, *state.loading) && store.offer(*state.loading, now).empty()) {
      ++restored;
    } else if (store_.loading()) {
      // The configuration's initial loading stays, held as before (not a sample: the ship's
      // first loading, stamped at the start, must not be refused as out of order).
      store.assume_loading(*store_.loading());
    }
    store_ = std::move(store);
    // Numbers continue above every one issued before the restart (issue 25).
    next_evaluation_id_ = std::max(next_evaluation_id_, state.evaluation_ids_reserved);
    next_assessment_id_ = std::max(next_assessment_id_, state.assessment_ids_reserved);
    reserve_ids_locked();
    if (restored > 0) trigger_locked(true, now);  // evaluates once the inputs are complete
  }
  if (alert_logic_ == nullptr) return restored;
  std::lock_guard alert_lock(alert_mutex_);
  // The exact state when the file has it; if the logic refuses it, the published alerts.
  bool exact = false;
  if (state.alert_logic) {
    guarded("exact alert restore", [&] {
      alert_logic_->restore_exact(*state.alert_logic, now, alerts_);
      exact = true;
    });
  }
  if (!exact && !state.alerts.empty()) {
    guarded("alert restore", [&] { alert_logic_->restore(state.alerts, now, alerts_); });
  }
  return restored;
}

DurableState RollAdvisor::durable_inputs() const {
  DurableState state;
  state.saved_ns = clock_.now();
  {
    std::lock_guard lock(mutex_);
    state.nav = store_.nav();
    state.spectrum = store_.spectrum();
    state.loading = store_.loading();
    state.evaluation_ids_reserved = evaluation_ids_reserved_;
    state.assessment_ids_reserved = assessment_ids_reserved_;
  }
  if (alert_logic_ != nullptr) {
    std::lock_guard alert_lock(alert_mutex_);
    state.alert_logic = alert_logic_->exact_state();
  }
  return state;
}

}  // namespace sas::roll_advisor
