// The roll advisor in the test process on the simulated clock, as `roll_advisor --clock dds`
// runs it: DdsNode, DdsClock (health published on request) and a RollAdvisor with the fake
// evaluator and alert logic of tests/support/roll_advisor_fakes.h.
#pragma once

#include <chrono>
#include <memory>

#include "roll_advisor_fakes.h"
#include "sas/core/units.h"
#include "sas/roll_advisor/clock.h"
#include "sas/roll_advisor/dds_node.h"
#include "sas/roll_advisor/roll_advisor.h"

namespace sas::voyage_tools::test {

class InProcessService {
 public:
  /// `evaluation_ms`: how long each fake evaluation takes (wall time).
  InProcessService(std::uint32_t domain_id, int evaluation_ms)
      : node_(options(domain_id)), clock_(node_.participant()) {
    evaluator_.delay_ms = evaluation_ms;
  }
  ~InProcessService() { stop(); }

  /// Waits for the first clock message, then starts the advisor. False on timeout.
  bool start() {
    if (!clock_.wait_for_first(std::chrono::seconds(10))) return false;
    roll_advisor::RollAdvisorSettings settings;
    settings.risk.roll_thresholds_rad = {sas::deg_to_rad(15.0)};
    settings.health_period_s = 60.0;  // health comes on request (rt/sys/clock)
    advisor_ = std::make_unique<roll_advisor::RollAdvisor>(settings, clock_, evaluator_, node_,
                                                           node_, &alerts_);
    node_.attach(*advisor_);
    advisor_->start();
    clock_.on_health_request([this] { advisor_->publish_health_now(); });
    return true;
  }
  void stop() {
    if (!advisor_) return;
    clock_.on_health_request(nullptr);
    node_.detach();
    advisor_->stop();
    advisor_.reset();
  }
  int evaluations() const { return evaluator_.calls.load(); }

 private:
  static roll_advisor::DdsNodeOptions options(std::uint32_t domain_id) {
    roll_advisor::DdsNodeOptions options;
    options.domain_id = domain_id;
    options.participant_name = "roll_advisor";
    options.nav_deadline_s = 1.0;
    return options;
  }
  roll_advisor::DdsNode node_;
  roll_advisor::DdsClock clock_;
  roll_advisor::test::FakeEvaluator evaluator_;
  roll_advisor::test::FakeAlertLogic alerts_;
  std::unique_ptr<roll_advisor::RollAdvisor> advisor_;
};

}  // namespace sas::voyage_tools::test
