// The roll advisor for the rig and bridge tests: the service code of the roll_advisor executable
// (RollAdvisor, DdsNode, libs/risk's RiskAlertLogic) on the system clock and shared memory, in
// this process, with the fake evaluator of roll_advisor_fakes.h (p95 = 0.15 rad per metre of Hs,
// 20 ms per evaluation) in place of the hydrodynamic ensemble, so a run takes seconds. Short
// staleness limits and a 0.2 s health period let the rig's faults show within a few seconds.
#pragma once

#include <limits>

#include "roll_advisor_fakes.h"
#include "sas/core/units.h"
#include "sas/roll_advisor/dds_node.h"
#include "sas/roll_advisor/risk_alert_logic.h"

namespace sas::hil_test {

using namespace sas::roll_advisor;

struct ServiceUnderTest {
  static constexpr double kNavStaleS = 0.5;
  static constexpr double kSpectrumStaleS = 1.5;

  explicit ServiceUnderTest(std::uint32_t domain_id) : node(options(domain_id)) {
    evaluator.delay_ms = 20;
    node.attach(advisor);
    advisor.start();
  }
  ~ServiceUnderTest() {
    node.detach();
    advisor.stop();
  }
  static DdsNodeOptions options(std::uint32_t domain_id) {
    DdsNodeOptions options;
    options.participant_name = "roll_advisor";
    options.domain_id = domain_id;
    options.transport = dds_common::Transport::kSharedMemory;
    options.nav_deadline_s = 1.0;
    return options;
  }
  static RollAdvisorSettings settings() {
    RollAdvisorSettings settings;
    settings.service_name = "roll_advisor";
    settings.risk.roll_thresholds_rad = {sas::deg_to_rad(15.0), sas::deg_to_rad(25.0)};
    settings.risk.ensemble_size = 4;
    settings.staleness.nav_s = kNavStaleS;
    settings.staleness.wave_spectrum_s = kSpectrumStaleS;
    settings.health_period_s = 0.2;
    LoadingCondition loading;
    loading.name = "LC1";
    loading.source = "config";
    loading.displacement_kg = std::numeric_limits<double>::quiet_NaN();
    loading.gm_m = 1.973;
    loading.kg_m = std::numeric_limits<double>::quiet_NaN();
    loading.draught_fore_m = 12.34;
    loading.draught_aft_m = 12.34;
    loading.measured_roll_period_s = std::numeric_limits<double>::quiet_NaN();
    settings.initial_loading = loading;
    return settings;
  }
  SystemClock clock;
  sas::roll_advisor::test::FakeEvaluator evaluator;
  RiskAlertLogic alert_logic;
  DdsNode node;
  RollAdvisor advisor{settings(), clock, evaluator, node, node, &alert_logic};
};

}  // namespace sas::hil_test
